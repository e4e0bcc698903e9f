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
I0.1_P3_willett       13                  1 (not measured)     3.00           0.0039     yes                54     148
I0.1_P2_willett       12                  1 (not measured)     3.00           0.0034     yes                49     135
I0.003_P3_willett     440                 1 (not measured)     1.65           0.0050     yes                944    1540
I0.003_P2_willett     402                 1 (not measured)     1.26           0.0050     yes                708    1408
I0.1_P3_rabinovich    13                  1 (not measured)     3.00           0.0039     yes                54     148
I0.1_P2_rabinovich    12                  1 (not measured)     3.00           0.0034     yes                49     135
I0.003_P3_rabinovich  440                 1 (not measured)     1.65           0.0050     yes                944    1540
I0.003_P2_rabinovich  402                 1 (not measured)     1.26           0.0050     yes                708    1408
I0.1_P3_soulie        13                  1 (not measured)     3.00           0.0039     yes                54     148
I0.1_P2_soulie        12                  1 (not measured)     3.00           0.0034     yes                49     135
I0.003_P3_soulie      440                 1 (not measured)     1.65           0.0050     yes                944    1540
I0.003_P2_soulie      402                 1 (not measured)     1.26           0.0050     yes                708    1408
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

Total: 3.4 CPU hours on one core (6.3 if every point runs to its max_strain).

