# GRANULAR_WET (GPL-2.0): synthetic series with known statistics, shared by the python tests.
import numpy as np


def ar1(phi, n, seed, mean=0.0):
    """x_t = phi x_{t-1} + e_t, e ~ N(0, 1), started in its stationary distribution.
    var(x) = 1/(1-phi^2), tau_int = (1+phi)/(1-phi)."""
    rng = np.random.default_rng(seed)
    e = rng.normal(size=n)
    x = np.empty(n)
    x[0] = e[0] / np.sqrt(1 - phi ** 2)
    for t in range(1, n):
        x[t] = phi * x[t - 1] + e[t]
    return x + mean
