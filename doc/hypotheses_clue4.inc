==========  ======  ===============  ==============  ===========  ===============  ===========  ==================  =====
change      P*      mu* at I = 3e-3  mu* at I = 0.1  rise of mu*  campaign's rise  excess rise  paper's rise needs  CPU s
==========  ======  ===============  ==============  ===========  ===============  ===========  ==================  =====
willett     P* = 3  (unfinished)     0.396 +- 0.002  --           --               --           0.261               390
willett     P* = 2  (unfinished)     0.427 +- 0.003  --           --               --           0.319               379
rabinovich  P* = 3  (unfinished)     0.403 +- 0.002  --           --               --           0.266               318
rabinovich  P* = 2  (unfinished)     0.436 +- 0.002  --           --               --           0.326               320
soulie      P* = 3  (unfinished)     0.392 +- 0.002  --           --               --           0.259               297
soulie      P* = 2  (unfinished)     0.426 +- 0.002  --           --               --           0.318               285
rupwillett  P* = 3  (unfinished)     0.395 +- 0.002  --           --               --           0.261               218
rupwillett  P* = 2  (unfinished)     0.427 +- 0.002  --           --               --           0.319               217
spread      P* = 3  (unfinished)     0.394 +- 0.002  --           --               --           0.260               143
spread      P* = 2  (unfinished)     0.427 +- 0.002  --           --               --           0.319               145
V1e-4       P* = 3  (unfinished)     (unfinished)    --           --               --           --                  18
V1e-4       P* = 2  (unfinished)     (unfinished)    --           --               --           --                  --
V1e-2       P* = 3  (unfinished)     (unfinished)    --           --               --           --                  --
V1e-2       P* = 2  (unfinished)     (unfinished)    --           --               --           --                  --
==========  ======  ===============  ==============  ===========  ===============  ===========  ==================  =====
