# GRANULAR_WET (GPL-2.0): block transform, tau_int and steady-state detection on series with known answers.
import numpy as np
import pytest

from granular_wet import stats

from synthetic import ar1


def test_ar1_tau_and_block_error():
    phi, n = 0.9, 2 ** 16
    x = ar1(phi, n, seed=2024)
    tau = (1 + phi) / (1 - phi)  # 19
    exact = np.sqrt(1 / (1 - phi ** 2)) * np.sqrt(tau / n)
    t, window = stats.tau_int(x, return_window=True)
    assert t == pytest.approx(tau, rel=0.15)
    assert window >= 5 * t  # Sokal's window condition
    b = stats.block_transform(x)
    assert b.plateau
    assert b.error == pytest.approx(exact, rel=0.15)
    # the plateau is not at the unblocked level: the naive error is ~sqrt(tau) too small
    assert b.plateau_level > 2
    assert b.levels[0].error < 0.35 * b.error
    s = stats.summarize(x, discard_transient=False)
    assert s.plateau and s.n_eff == pytest.approx(n / tau, rel=0.15)
    assert s.error_tau == pytest.approx(exact, rel=0.15)


def test_both_plateau_rules_on_ar1():
    phi, n = 0.8, 2 ** 15
    x = ar1(phi, n, seed=77)
    exact = np.sqrt(1 / (1 - phi ** 2)) * np.sqrt((1 + phi) / (1 - phi) / n)
    lee = stats.block_transform(x)                     # the default, as fix flow/stats
    con = stats.block_transform(x, rule="consistency")
    assert lee.plateau and con.plateau
    assert lee.error == pytest.approx(exact, rel=0.15) and con.error == pytest.approx(exact, rel=0.15)
    # Lee's level is the smallest with B^3 > 2 n (v_B/v_1)^2 and >= 16 blocks
    k = lee.plateau_level
    lv = lee.levels
    assert lv[k].block_size ** 3 > 2 * n * (lv[k].var_mean / lv[0].var_mean) ** 2 and lv[k].n_blocks >= 16
    assert all(lv[j].block_size ** 3 <= 2 * n * (lv[j].var_mean / lv[0].var_mean) ** 2 for j in range(k))
    with pytest.raises(ValueError, match="rule must be"):
        stats.block_transform(x, rule="pyblock")


def test_levels_follow_flyvbjerg_petersen():
    x = np.arange(8.0)
    lv = stats.block_levels(x)
    assert [l.n_blocks for l in lv] == [8, 4, 2]
    # level 0: c0 = mean((x - 3.5)^2) = 5.25, var_mean = c0/(n-1) = 0.75, its error 0.75 sqrt(2/7)
    assert lv[0].var_mean == pytest.approx(0.75)
    assert lv[0].var_mean_err == pytest.approx(0.75 * np.sqrt(2 / 7))
    # level 1: blocks 0.5, 2.5, 4.5, 6.5: c0 = 5, var_mean = 5/3
    assert lv[1].var_mean == pytest.approx(5 / 3)


def test_white_noise():
    n = 2 ** 15
    x = np.random.default_rng(7).normal(2.0, 3.0, n)
    assert stats.tau_int(x) == pytest.approx(1.0, abs=0.1)
    b = stats.block_transform(x)
    assert b.plateau
    assert b.error == pytest.approx(3.0 / np.sqrt(n), rel=0.1)


def test_too_short_correlated_series_has_no_plateau():
    # tau_int = 1999 with only 2000 samples: the block estimate doubles at every level.
    x = ar1(0.999, 2000, seed=11)
    b = stats.block_transform(x)
    assert not b.plateau
    assert b.plateau_level == -1
    # the error returned is then the largest estimate seen, still below the true one
    exact = np.sqrt(1 / (1 - 0.999 ** 2)) * np.sqrt(1999 / 2000)
    assert b.error < exact


def test_drift_has_no_plateau():
    n = 2 ** 14
    x = np.random.default_rng(3).normal(size=n) + np.linspace(0, 5, n)  # not stationary
    assert not stats.block_transform(x).plateau


def test_steady_state_after_transient():
    n, t_relax, mean = 20000, 500.0, 1.5
    t = np.arange(n)
    x = mean + 8.0 * np.exp(-t / t_relax) + 0.5 * ar1(0.5, n, seed=5)
    t0, tau, neff = stats.detect_steady_state(x)
    # the transient is 8 exp(-t/500): below the noise (0.5 sqrt(1/(1-0.25)) = 0.58) after ~1300 steps
    assert 1000 <= t0 <= 6000
    s = stats.summarize(x)
    assert s.start == t0
    assert s.plateau
    assert abs(s.mean - mean) < 3 * s.error
    # without discarding, the transient biases the mean by many error bars, and the block
    # transform sees a non-stationary series
    s0 = stats.summarize(x, discard_transient=False)
    assert abs(s0.mean - mean) > 10 * s.error
    assert not s0.plateau


def test_steady_state_of_stationary_series_keeps_almost_everything():
    x = ar1(0.8, 10000, seed=9)
    t0, _, _ = stats.detect_steady_state(x)
    assert t0 < 1000


def test_constant_series():
    x = np.full(1000, 0.3)
    s = stats.summarize(x)
    assert s.mean == 0.3 and s.error == 0.0 and s.tau_int == 1.0 and s.plateau


def test_steady_state_long_series_is_scanned_in_blocks():
    # 2^18 samples > max_samples = 2^15: the scan runs on averages of 8 samples
    n, mean = 2 ** 18, -0.7
    t = np.arange(n)
    x = mean + 5.0 * np.exp(-t / 4000.0) + ar1(0.3, n, seed=21)
    t0, tau, _ = stats.detect_steady_state(x)
    assert t0 % 8 == 0 and 8000 <= t0 <= 80000  # the transient 5 exp(-t/4000) is 0.7 at t = 8000
    s = stats.summarize(x)
    assert s.start == t0 and s.plateau
    assert abs(s.mean - mean) < 3 * s.error
    assert s.tau_int == pytest.approx((1 + 0.3) / (1 - 0.3), rel=0.15)
