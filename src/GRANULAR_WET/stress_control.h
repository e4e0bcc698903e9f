// Pure control law of fix sigma22/ly (no LAMMPS includes): the box height L_y is driven so that the
// measured normal stress sigma22 reaches and holds a target.
//
// Law (first order, "cell viscosity" eta = sigma_t * tau * tau0):
//
//     d ln L_y / dt = clamp( (sigma_f - sigma_t) / (sigma_t * tau * tau0),
//                            -maxrate/tau0, +maxrate/tau0 )
//
//   sigma_f   measured sigma22 smoothed by an exponential average of time constant
//             tavg*tau0 + nsmooth*dt
//   sigma_t   target sigma22 (> 0)
//   tau0      a sqrt(rho / sigma_t): inertial time of the grains under the target stress
//   tau       dimensionless response time of the cell (default 10)
//   maxrate   dimensionless bound on |d ln L_y/dt| * tau0 (default 0.1)
//
// Properties (see doc/fix_sigma22_ly.rst):
// - No bias: integrating the law gives
//     <sigma_f - sigma_t>_T = sigma_t tau tau0 [ln L_y(T) - ln L_y(0)] / T,
//   so the time average of the controlled stress equals the target in any window where L_y is
//   stationary, at any gain (as long as the rate bound is not active).
// - Stability: with affine deformation an elastic packing answers
//   d sigma = -kappa_eff sigma d ln L_y with kappa_eff ~ 0.25 kappa for Hertz contacts
//   (kappa = (E/(1-nu^2)/sigma22)^(2/3)). The explicit update every interval Dt then has the loop
//   gain  g = kappa_eff * Dt / (tau * tau0): the error decays monotonically for g < 1 and is stable
//   for g < 2 (smoothing lowers the bound). The update is implicit in the viscous answer of the
//   contact damping (rate_law, step), which removes the step-to-step alternation it causes.
// The loop state lives in State; Params holds the dimensionless parameters.
#ifndef GRANULAR_WET_STRESS_CONTROL_H
#define GRANULAR_WET_STRESS_CONTROL_H

#include <algorithm>
#include <cmath>

namespace GranularWet::StressControl {

struct Params {
  double tau = 10.0;       // cell response time in units of tau0
  double maxrate = 0.1;    // bound on |d ln L_y/dt| in units of 1/tau0
  double tavg = 0.0;       // smoothing time of the measured stress in units of tau0 (0: none)
  double nsmooth = 0.0;    // plus this many MD time steps
  double dt = 0.0;         // the MD time step (set by the fix)
  double forget = 0.99;    // forgetting factor of the feedthrough regression (per control step)
  double eta_b_max =
      100.0;    // bound of the feedthrough estimate in units of eta = sigma_t tau tau0
  double eta_b_prior =
      10.0;    // initial estimate in units of eta, forgotten at the rate of the regression: a fresh
               // controller starts sluggish rather than alternating (overestimating eta_b is safe)
};

struct State {
  double sigma_f = 0.0;    // smoothed stress
  double rate = 0.0;       // current d ln L_y / dt (1/time)
  bool primed = false;     // sigma_f holds a value
  // online estimate of the viscous feedthrough eta_b (in units of sigma_t * time)
  double sigma_prev = 0.0;    // raw stress at the previous control step (units of sigma_t)
  double drate = 0.0;         // rate change applied after the previous control step
  double sxy = 0.0, sxx = 0.0;
  double eta_b = 0.0;
  double nsteps = 0.0;    // control steps taken
};

// inertial time of the grains: tau0 = a sqrt(rho / sigma_t)
inline double tau0(double a, double rho, double sigma_t)
{
  return a * std::sqrt(rho / sigma_t);
}

// smoothing time and weight per control interval dt_c
inline double smoothing_time(const Params &p, double t0)
{
  return p.tavg * t0 + p.nsmooth * p.dt;
}
inline double weight(const Params &p, double dt_c, double t0)
{
  const double tf = smoothing_time(p, t0);
  return tf > 0.0 ? dt_c / (tf + dt_c) : 1.0;
}

// exponential average sampled every dt_c (first sample taken as is)
inline double smooth(const Params &p, State &s, double sigma, double dt_c, double t0)
{
  if (!s.primed) {
    s.sigma_f = sigma;
    s.primed = true;
  } else {
    s.sigma_f += weight(p, dt_c, t0) * (sigma - s.sigma_f);
  }
  return s.sigma_f;
}

// the law, implicit in the viscous answer eta_b of the stress to the rate (see step()):
//   d ln L_y/dt = (sigma_f/sigma_t - 1 + eta_b rate) / (eta + eta_b),  eta = tau tau0,
// bounded by maxrate/tau0; eta_b = 0 is the plain law (sigma_f - sigma_t)/(sigma_t tau tau0)
inline double rate_law(const Params &p, double sigma_f, double sigma_t, double t0,
                       double eta_b = 0.0, double rate = 0.0)
{
  const double eta = p.tau * t0;
  const double r = (sigma_f / sigma_t - 1.0 + eta_b * rate) / (eta + eta_b);
  const double rmax = p.maxrate / t0;
  return std::clamp(r, -rmax, rmax);
}

// feedthrough regression: the stress jump that follows each rate change,
// eta_b = -<dsigma drate>/<drate^2>
inline void update_feedthrough(const Params &p, State &s, double sig_n, double t0)
{
  const double eta = p.tau * t0;
  double est = 0.0;
  if (s.primed) {
    const double ds = sig_n - s.sigma_prev;
    s.sxy = p.forget * s.sxy + ds * s.drate;
    s.sxx = p.forget * s.sxx + s.drate * s.drate;
    if (s.sxx > 0.0) est = std::clamp(-s.sxy / s.sxx, 0.0, p.eta_b_max * eta);
  }
  const double prior = p.eta_b_prior * eta * std::pow(p.forget, s.nsteps);
  s.eta_b = std::max(est, prior);
  s.nsteps += 1.0;
  s.sigma_prev = sig_n;
}

// one control step: sample, smooth, new rate (1/time); returns d ln L_y/dt.
// The measured stress holds the viscous answer -eta_b * rate to the current rate; the update is
// implicit in it,
//   rate' = (sigma_f/sigma_t - 1 + eta_b rate) / (eta + eta_b),   eta = tau tau0,
// i.e. exactly the law applied to the stress that will be measured at the new rate (eta_b = 0: the
// plain law).
inline double step(const Params &p, State &s, double sigma, double sigma_t, double t0, double dt_c)
{
  update_feedthrough(p, s, sigma / sigma_t, t0);
  smooth(p, s, sigma, dt_c, t0);
  const double rnew = rate_law(p, s.sigma_f, sigma_t, t0, s.eta_b, s.rate);
  s.drate = rnew - s.rate;
  s.rate = rnew;
  return s.rate;
}

}    // namespace GranularWet::StressControl

#endif
