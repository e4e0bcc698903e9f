// Pure control law of fix sigma22/ly (no LAMMPS includes): the box height L_y is driven so that the
// measured normal stress sigma22 reaches and holds a target.
//
// Law (first order, "cell viscosity" eta = sigma_t * tau * tau0):
//
//     d ln L_y / dt = clamp( (sigma_f - sigma_t) / (sigma_t * tau * tau0),  -maxrate/tau0, +maxrate/tau0 )
//
//   sigma_f   measured sigma22, optionally smoothed by an exponential average of time constant tavg*tau0
//   sigma_t   target sigma22 (> 0)
//   tau0      a sqrt(rho / sigma_t): inertial time of the grains under the target stress
//   tau       dimensionless response time of the cell (default 10)
//   maxrate   dimensionless bound on |d ln L_y/dt| * tau0 (default 0.1)
//
// Properties (see doc/fix_sigma22_ly.rst):
// - No bias: integrating the law gives  <sigma_f - sigma_t>_T = sigma_t tau tau0 [ln L_y(T) - ln L_y(0)] / T,
//   so the time average of the controlled stress equals the target in any window where L_y is stationary,
//   at any gain (as long as the rate bound is not active).
// - Stability: with affine deformation an elastic packing answers d sigma = -kappa_eff sigma d ln L_y with
//   kappa_eff ~ 0.25 kappa for Hertz contacts (kappa = (E/(1-nu^2)/sigma22)^(2/3)). The explicit update every
//   interval Dt then has the loop gain  g = kappa_eff * Dt / (tau * tau0): the error decays monotonically for g < 1
//   and is stable for g < 2 (smoothing lowers the bound, see max_gain()).
// The loop state lives in State; Params holds the dimensionless parameters.
#ifndef GRANULAR_WET_STRESS_CONTROL_H
#define GRANULAR_WET_STRESS_CONTROL_H

#include <algorithm>
#include <cmath>

namespace GranularWet {
namespace StressControl {

struct Params {
  double tau = 10.0;        // cell response time in units of tau0
  double maxrate = 0.1;     // bound on |d ln L_y/dt| in units of 1/tau0
  double tavg = 0.0;        // smoothing time of the measured stress in units of tau0 (0: none)
};

struct State {
  double sigma_f = 0.0;     // smoothed stress
  double rate = 0.0;        // current d ln L_y / dt (1/time)
  bool primed = false;      // sigma_f holds a value
};

// inertial time of the grains: tau0 = a sqrt(rho / sigma_t)
inline double tau0(double a, double rho, double sigma_t) { return a * std::sqrt(rho / sigma_t); }

// exponential average with time constant tavg*tau0 sampled every dt_c (first sample taken as is)
inline double smooth(const Params &p, State &s, double sigma, double dt_c, double t0)
{
  if (!s.primed || p.tavg <= 0.0) {
    s.sigma_f = sigma;
    s.primed = true;
  } else {
    const double w = dt_c / (p.tavg * t0 + dt_c);
    s.sigma_f += w * (sigma - s.sigma_f);
  }
  return s.sigma_f;
}

// the law: d ln L_y/dt for the smoothed stress, bounded by maxrate/tau0
inline double log_rate(const Params &p, double sigma_f, double sigma_t, double t0)
{
  const double r = (sigma_f - sigma_t) / (sigma_t * p.tau * t0);
  const double rmax = p.maxrate / t0;
  return std::clamp(r, -rmax, rmax);
}

// one control step: sample, smooth, new rate (1/time); returns d ln L_y/dt
inline double step(const Params &p, State &s, double sigma, double sigma_t, double t0, double dt_c)
{
  smooth(p, s, sigma, dt_c, t0);
  s.rate = log_rate(p, s.sigma_f, sigma_t, t0);
  return s.rate;
}

// stiffness of an affinely deformed Hertz packing in units of sigma22: -d ln sigma22 / d ln L_y ~ 0.9 a/h with
// h/a ~ 3.9/kappa at coordination 6, Phi 0.6 (an estimate; sheared packings are softer)
inline double hertz_kappa_eff(double kappa) { return 0.25 * kappa; }

// loop gain of the explicit update for an elastic plant of stiffness kappa_eff, interval dt_c
inline double loop_gain(const Params &p, double kappa_eff, double dt_c, double t0)
{
  return kappa_eff * dt_c / (p.tau * t0);
}

// largest loop gain with a non-oscillating response. With smoothing weight w = dt_c/(tavg tau0 + dt_c) the loop
//   f' = (1-w) f + w s,  s' = s - g f'   (s: stress error, f: its smoothed value)
// has real eigenvalues (no oscillation) for g <= [2 (1 - sqrt(1-w)) - w] / w  (= 1 for w = 1, ~ w/4 for w << 1)
// and is stable for g < 2 (2-w)/w.
inline double max_gain(const Params &p, double dt_c, double t0)
{
  if (p.tavg <= 0.0) return 1.0;
  const double w = dt_c / (p.tavg * t0 + dt_c);
  return (2.0 * (1.0 - std::sqrt(1.0 - w)) - w) / w;
}

// smallest tau for which the loop gain stays within max_gain for an elastic plant kappa_eff
inline double min_tau(const Params &p, double kappa_eff, double dt_c, double t0)
{
  Params q = p;
  q.tau = 1.0;
  return loop_gain(q, kappa_eff, dt_c, t0) / max_gain(p, dt_c, t0);
}

}    // namespace StressControl
}    // namespace GranularWet

#endif
