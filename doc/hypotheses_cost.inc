Clue 2 (``examples/flow_curves/clue2.json``):

=============  ==================  ===================  =============  =========  =================  =====  ===================
point          CPU per strain (s)  option's CPU factor  steady strain  mu* error  tolerance reached  CPU s  CPU s at max_strain
=============  ==================  ===================  =============  =========  =================  =====  ===================
I0.1_P3_mig    29                  2.18 (mig)           3.00           0.0039     yes                117    322
I0.1_P2_mig    27                  2.18 (mig)           3.00           0.0034     yes                107    294
I0.03_P3_mig   97                  2.18 (mig)           2.00           0.0047     yes                291    873
I0.03_P2_mig   89                  2.18 (mig)           2.00           0.0041     yes                266    798
I0.01_P3_mig   290                 2.18 (mig)           1.71           0.0050     yes                784    1737
I0.01_P2_mig   265                 2.18 (mig)           1.50           0.0047     yes                662    1588
I0.003_P3_mig  960                 2.18 (mig)           1.65           0.0050     yes                2059   3359
I0.003_P2_mig  877                 2.18 (mig)           1.26           0.0050     yes                1544   3071
=============  ==================  ===================  =============  =========  =================  =====  ===================

Total: 1.6 CPU hours on one core (3.3 if every point runs to its max_strain).

Clue 4 (``examples/flow_curves/clue4.json``):

====================  ==================  ===================  =============  =========  =================  =====  ===================
point                 CPU per strain (s)  option's CPU factor  steady strain  mu* error  tolerance reached  CPU s  CPU s at max_strain
====================  ==================  ===================  =============  =========  =================  =====  ===================
I0.1_P3_willett       32                  2.35 (willett)       3.00           0.0039     yes                126    347
I0.1_P2_willett       29                  2.35 (willett)       3.00           0.0034     yes                115    317
I0.003_P3_willett     1034                2.35 (willett)       1.65           0.0050     yes                2218   3617
I0.003_P2_willett     945                 2.35 (willett)       1.26           0.0050     yes                1663   3307
I0.1_P3_rabinovich    27                  2.02 (rabinovich)    3.00           0.0039     yes                109    299
I0.1_P2_rabinovich    25                  2.02 (rabinovich)    3.00           0.0034     yes                99     273
I0.003_P3_rabinovich  890                 2.02 (rabinovich)    1.65           0.0050     yes                1909   3114
I0.003_P2_rabinovich  814                 2.02 (rabinovich)    1.26           0.0050     yes                1431   2847
I0.1_P3_soulie        25                  1.87 (soulie)        3.00           0.0039     yes                101    277
I0.1_P2_soulie        23                  1.87 (soulie)        3.00           0.0034     yes                92     253
I0.003_P3_soulie      824                 1.87 (soulie)        1.65           0.0050     yes                1769   2885
I0.003_P2_soulie      754                 1.87 (soulie)        1.26           0.0050     yes                1326   2638
I0.1_P3_rupwillett    13                  1 (not measured)     3.00           0.0039     yes                54     148
I0.1_P2_rupwillett    12                  1 (not measured)     3.00           0.0034     yes                49     135
I0.003_P3_rupwillett  440                 1 (not measured)     1.65           0.0050     yes                944    1540
I0.003_P2_rupwillett  402                 1 (not measured)     1.26           0.0050     yes                708    1408
I0.1_P3_spread        13                  1 (not measured)     3.00           0.0039     yes                54     148
I0.1_P2_spread        12                  1 (not measured)     3.00           0.0034     yes                49     135
I0.003_P3_spread      440                 1 (not measured)     1.65           0.0050     yes                944    1540
I0.003_P2_spread      402                 1 (not measured)     1.26           0.0050     yes                708    1408
I0.1_P3_V1e-4         13                  1 (not measured)     3.00           0.0039     yes                54     148
I0.1_P2_V1e-4         12                  1 (not measured)     3.00           0.0034     yes                49     135
I0.003_P3_V1e-4       440                 1 (not measured)     1.65           0.0050     yes                944    1540
I0.003_P2_V1e-4       402                 1 (not measured)     1.26           0.0050     yes                708    1408
I0.1_P3_V1e-2         13                  1 (not measured)     3.00           0.0039     yes                54     148
I0.1_P2_V1e-2         12                  1 (not measured)     3.00           0.0034     yes                49     135
I0.003_P3_V1e-2       440                 1 (not measured)     1.65           0.0050     yes                944    1540
I0.003_P2_V1e-2       402                 1 (not measured)     1.26           0.0050     yes                708    1408
====================  ==================  ===================  =============  =========  =================  =====  ===================

Total: 5.0 CPU hours on one core (9.2 if every point runs to its max_strain).

