==========  ======  ===============  ===============================  ===========  ===============  ===========  =====
change      P*      mu* at I = 3e-3  mu* at I = 0.1                   rise of mu*  campaign's rise  excess rise  CPU s
==========  ======  ===============  ===============================  ===========  ===============  ===========  =====
willett     P* = 3  (unfinished)     0.396 +- 0.002                   --           --               --           390
willett     P* = 2  (unfinished)     0.427 +- 0.003                   --           --               --           379
rabinovich  P* = 3  (unfinished)     0.403 +- 0.002                   --           --               --           318
rabinovich  P* = 2  (unfinished)     0.436 +- 0.002                   --           --               --           320
soulie      P* = 3  (unfinished)     0.392 +- 0.002                   --           --               --           297
soulie      P* = 2  (unfinished)     0.426 +- 0.002                   --           --               --           285
rupwillett  P* = 3  (unfinished)     0.395 +- 0.002                   --           --               --           218
rupwillett  P* = 2  (unfinished)     0.429 +- 0.003 (x) (unfinished)  --           --               --           141
spread      P* = 3  (unfinished)     (unfinished)                     --           --               --           --
spread      P* = 2  (unfinished)     (unfinished)                     --           --               --           --
V1e-4       P* = 3  (unfinished)     (unfinished)                     --           --               --           --
V1e-4       P* = 2  (unfinished)     (unfinished)                     --           --               --           --
V1e-2       P* = 3  (unfinished)     (unfinished)                     --           --               --           --
V1e-2       P* = 2  (unfinished)     (unfinished)                     --           --               --           --
==========  ======  ===============  ===============================  ===========  ===============  ===========  =====
