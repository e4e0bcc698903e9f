Clue 2 (``examples/flow_curves/clue2.json``):

=============  ==================  ===================  =============  =========  =================  =====  ===================
point          CPU per strain (s)  option's CPU factor  steady strain  mu* error  tolerance reached  CPU s  CPU s at max_strain
=============  ==================  ===================  =============  =========  =================  =====  ===================
I0.1_P3_mig    28                  2.18 (mig)           3.00           0.0038     yes                114    312
I0.1_P2_mig    27                  2.18 (mig)           3.00           0.0034     yes                109    299
I0.03_P3_mig   94                  2.18 (mig)           2.00           0.0046     yes                283    850
I0.03_P2_mig   90                  2.18 (mig)           2.00           0.0041     yes                271    814
I0.01_P3_mig   283                 2.18 (mig)           1.62           0.0050     yes                741    1697
I0.01_P2_mig   271                 2.18 (mig)           1.50           0.0046     yes                677    1625
I0.003_P3_mig  941                 2.18 (mig)           1.57           0.0050     yes                1947   3292
I0.003_P2_mig  901                 2.18 (mig)           1.24           0.0050     yes                1568   3152
=============  ==================  ===================  =============  =========  =================  =====  ===================

Total: 1.6 CPU hours on one core (3.3 if every point runs to its max_strain).

Clue 4 (``examples/flow_curves/clue4.json``):

====================  ==================  ===================  =============  =========  =================  =====  ===================
point                 CPU per strain (s)  option's CPU factor  steady strain  mu* error  tolerance reached  CPU s  CPU s at max_strain
====================  ==================  ===================  =============  =========  =================  =====  ===================
I0.1_P3_willett       31                  2.35 (willett)       3.00           0.0038     yes                122    337
I0.1_P2_willett       29                  2.35 (willett)       3.00           0.0034     yes                117    322
I0.003_P3_willett     1013                2.35 (willett)       1.57           0.0050     yes                2097   3546
I0.003_P2_willett     970                 2.35 (willett)       1.24           0.0050     yes                1689   3395
I0.1_P3_rabinovich    26                  2.02 (rabinovich)    3.00           0.0038     yes                105    290
I0.1_P2_rabinovich    25                  2.02 (rabinovich)    3.00           0.0034     yes                101    277
I0.003_P3_rabinovich  872                 2.02 (rabinovich)    1.57           0.0050     yes                1805   3053
I0.003_P2_rabinovich  835                 2.02 (rabinovich)    1.24           0.0050     yes                1454   2923
I0.1_P3_soulie        24                  1.87 (soulie)        3.00           0.0038     yes                98     268
I0.1_P2_soulie        23                  1.87 (soulie)        3.00           0.0034     yes                93     257
I0.003_P3_soulie      808                 1.87 (soulie)        1.57           0.0050     yes                1672   2828
I0.003_P2_soulie      774                 1.87 (soulie)        1.24           0.0050     yes                1347   2707
I0.1_P3_rupwillett    24                  1.81 (rupwillett)    3.00           0.0038     yes                94     259
I0.1_P2_rupwillett    23                  1.81 (rupwillett)    3.00           0.0034     yes                90     248
I0.003_P3_rupwillett  779                 1.81 (rupwillett)    1.57           0.0050     yes                1611   2725
I0.003_P2_rupwillett  745                 1.81 (rupwillett)    1.24           0.0050     yes                1298   2609
I0.1_P3_spread        14                  1.09 (spread)        3.00           0.0038     yes                57     156
I0.1_P2_spread        14                  1.09 (spread)        3.00           0.0034     yes                54     150
I0.003_P3_spread      470                 1.09 (spread)        1.57           0.0050     yes                973    1646
I0.003_P2_spread      450                 1.09 (spread)        1.24           0.0050     yes                784    1576
I0.1_P3_V1e-4         13                  1 (not measured)     3.00           0.0038     yes                52     143
I0.1_P2_V1e-4         12                  1 (not measured)     3.00           0.0034     yes                50     137
I0.003_P3_V1e-4       431                 1 (not measured)     1.57           0.0050     yes                893    1510
I0.003_P2_V1e-4       413                 1 (not measured)     1.24           0.0050     yes                719    1445
I0.1_P3_V1e-2         13                  1 (not measured)     3.00           0.0038     yes                52     143
I0.1_P2_V1e-2         12                  1 (not measured)     3.00           0.0034     yes                50     137
I0.003_P3_V1e-2       431                 1 (not measured)     1.57           0.0050     yes                893    1510
I0.003_P2_V1e-2       413                 1 (not measured)     1.24           0.0050     yes                719    1445
====================  ==================  ===================  =============  =========  =================  =====  ===================

Total: 5.3 CPU hours on one core (10.0 if every point runs to its max_strain).

