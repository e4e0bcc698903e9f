No point has statistics yet.

Not started yet: I0.1_Pdry, I0.1_P2, I0.1_P3, I0.03_Pdry, I0.03_P2, I0.03_P3, I0.01_Pdry, I0.01_P2, I0.01_P3, I0.003_Pdry, I0.003_P2, I0.003_P3.
