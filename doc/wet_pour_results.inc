.. csv-table:: Collapse of the same poured column (W0 = 8), dry and wet
   :header: "case", "Bo", "N", "front L_f", "(L_f - W0)/W0", "H_f", "deposit angle (deg)"

   "dry", 0, 423, 41, 4.125, 6.86, 10
   "Bo1", 1, 423, 34, 3.25, 7.29, 13.6
   "Bo4", 4, 423, 25, 2.125, 8.25, 19.3
