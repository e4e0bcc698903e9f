/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR_WET: wet frictional spheres for LAMMPS (GPL-2.0, as LAMMPS).

   Rolling and twisting resistance of a contact: contact laws (they act only
   while the grains touch), named and parameterised as the rolling and
   twisting sub-models of stock pair granular (rolling sds; twisting sds and
   marshall), so that a script's numbers carry over. Pure functions, no
   LAMMPS includes; the pair's glue is pair_wet_hertz_mindlin_rolling.cpp.
------------------------------------------------------------------------- */

#ifndef GRANULAR_WET_ROLLING_LAW_H
#define GRANULAR_WET_ROLLING_LAW_H

#include "contact_law.h"

#include <cmath>

namespace GranularWet {

enum { ROLL_NONE = 0, ROLL_SDS = 1 };
enum { TWIST_NONE = 0, TWIST_SDS = 1, TWIST_MARSHALL = 2 };

// the rolling and twisting coefficients of a type pair (pair_coeff rolling sds k gamma mu,
// twisting sds k gamma mu | marshall: the latter's from the tangential law, per contact)
struct RollingParam {
  int roll = ROLL_NONE;
  double k_roll = 0.0, gamma_roll = 0.0, mu_roll = 0.0;
  int twist = TWIST_NONE;
  double k_twist = 0.0, gamma_twist = 0.0, mu_twist = 0.0;
};

// history values per contact: the rolling displacement (3) and the twist angle
constexpr int ROLL_NHIST = 4;

// rolling velocity v_r = R* (w_i - w_j) x n (Wang et al., Particuology 23, 49 (2015), eq. 31: the
// form of stock pair granular). Seen from j (w_j - w_i, -n) it is the same vector, as is the twist
// rate (w_i - w_j).n: their histories do not change sign when a pair is stored from j's side
inline void rolling_velocity(double rstar, const double *wrel, const double *n, double *vr)
{
  vr[0] = rstar * (wrel[1] * n[2] - wrel[2] * n[1]);
  vr[1] = rstar * (wrel[2] * n[0] - wrel[0] * n[2]);
  vr[2] = rstar * (wrel[0] * n[1] - wrel[1] * n[0]);
}

// The rolling spring-dashpot-slider of one step: the displacement u (UPDATE: turned into the
// tangent plane at its old length when its normal part matters, as the tangential spring, then
// advanced by v_r dt), the force F_r = -k u - gamma v_r capped at |F_r| <= mu N with u put back so
// that F_r = -k u - gamma v_r holds at the cap. k > 0. Returns F_r in fr; u updated in place
inline void rolling_sds(double k, double gamma, double frcrit, const double *n, const double *vr,
                        double dt, bool update, double *u, double *fr)
{
  if (update) {
    const double un = u[0] * n[0] + u[1] * n[1] + u[2] * n[2];
    if (std::fabs(un) * k > 1e-10 * frcrit) {
      const double len = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
      for (int m = 0; m < 3; m++) u[m] -= un * n[m];
      const double plen = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
      const double s = plen > 0.0 ? len / plen : 0.0;
      for (int m = 0; m < 3; m++) u[m] *= s;
    }
    for (int m = 0; m < 3; m++) u[m] += vr[m] * dt;
  }
  for (int m = 0; m < 3; m++) fr[m] = -k * u[m] - gamma * vr[m];
  const double mag = std::sqrt(fr[0] * fr[0] + fr[1] * fr[1] + fr[2] * fr[2]);
  if (mag > frcrit) {
    if (u[0] != 0.0 || u[1] != 0.0 || u[2] != 0.0) {
      const double s = frcrit / mag;
      for (int m = 0; m < 3; m++) {
        fr[m] *= s;
        u[m] = -(fr[m] + gamma * vr[m]) / k;
      }
    } else {
      fr[0] = fr[1] = fr[2] = 0.0;
    }
  }
}

// The twisting spring-dashpot-slider of one step: angle theta (UPDATE: advanced by w_t dt), torque
// M = -k theta - c w_t, capped at |M| <= M_crit as Marshall (2009, eq. 34) and stock pair granular
// do: sliding, the torque opposes the twist rate, M = -M_crit sign(w_t), and theta is set so that
// M = -k theta - c w_t holds. k > 0. Returns M (along n, on grain i)
inline double twisting_sds(double k, double damp, double mtcrit, double wt, double dt, bool update,
                           double &theta)
{
  if (update) theta += wt * dt;
  double mt = -k * theta - damp * wt;
  if (std::fabs(mt) > mtcrit) {
    const double sign = (wt > 0.0) - (wt < 0.0);
    theta = (mtcrit * sign - damp * wt) / k;
    mt = -mtcrit * sign;
  }
  return mt;
}

// Marshall's twisting law (J. Comput. Phys. 228, 1541 (2009), eq. 32 and 44) from the contact's
// tangential law at contact radius a: stiffness k_T = k_t a^2/2 with the Mindlin k_t = 8 G* a,
// damping c_T = c_t a^2/2 with the tangential damping c_t, slider (2/3) mu a
struct TwistCoeff {
  double k, damp, mu;
};
inline TwistCoeff marshall_twisting(double kt8g, double ct, double mu, double a)
{
  return TwistCoeff{0.5 * kt8g * a * a * a, 0.5 * ct * a * a, 2.0 / 3.0 * mu * a};
}

// the energy held by the rolling and twisting springs of a contact (history h) of contact radius a:
// what is lost when the grains separate and the springs are cleared
inline double rolling_spring_energy(const RollingParam &p, const double *h, double kt8g, double a)
{
  double e = 0.0;
  if (p.roll == ROLL_SDS) e += mindlin_energy(p.k_roll, h);
  if (p.twist == TWIST_SDS) e += 0.5 * p.k_twist * h[3] * h[3];
  if (p.twist == TWIST_MARSHALL) e += 0.5 * marshall_twisting(kt8g, 0.0, 0.0, a).k * h[3] * h[3];
  return e;
}

// a contact as the rolling and twisting laws see it: unit normal n (from j to i), w_i - w_j, R*,
// contact radius a now and at the last step (a_prev), the normal force N of the Coulomb bound, the
// tangential law's 8 G*, damping c_t and friction mu (for twisting marshall)
struct RollingContact {
  double n[3], wrel[3], rstar, a, a_prev, fn, kt8g, ct, mu;
};

// what the contact's rolling and twisting do in the step: the torque on i (on j: its negative),
// F_r (the rolling force) and M_t (the twisting torque), the energy stored in the two springs, and
// (dissipated) the work the torques took from the grains in the step minus the change of that
// energy, with the spring parts at the mean of the step's start and end as for the tangential
// spring (contact_law.h, tangential_dissipation)
struct RollingOut {
  double torque[3], fr[3], mt, energy, dissipated;
};

// h: the contact's ROLL_NHIST history values (rolling u, twist angle), updated when update
inline RollingOut rolling_twisting(const RollingParam &p, const RollingContact &c, double *h,
                                   double dt, bool update)
{
  RollingOut o{};
  const double *n = c.n;
  if (p.roll == ROLL_SDS) {
    double vr[3];
    rolling_velocity(c.rstar, c.wrel, n, vr);
    const double u_old[3] = {h[0], h[1], h[2]};
    double u[3] = {h[0], h[1], h[2]};
    rolling_sds(p.k_roll, p.gamma_roll, p.mu_roll * c.fn, n, vr, dt, update, u, o.fr);
    // torque R* n x F_r on i
    o.torque[0] = c.rstar * (n[1] * o.fr[2] - n[2] * o.fr[1]);
    o.torque[1] = c.rstar * (n[2] * o.fr[0] - n[0] * o.fr[2]);
    o.torque[2] = c.rstar * (n[0] * o.fr[1] - n[1] * o.fr[0]);
    const double e = mindlin_energy(p.k_roll, u);
    const double fd[3] = {-p.gamma_roll * vr[0], -p.gamma_roll * vr[1], -p.gamma_roll * vr[2]};
    // the torques' power on the grains is F_r . v_r
    o.dissipated += tangential_dissipation(u_old, p.k_roll, o.fr, fd, vr, dt, e);
    o.energy += e;
    if (update)
      for (int m = 0; m < 3; m++) h[m] = u[m];
  }
  if (p.twist != TWIST_NONE) {
    const double wt = c.wrel[0] * n[0] + c.wrel[1] * n[1] + c.wrel[2] * n[2];
    TwistCoeff t{p.k_twist, p.gamma_twist, p.mu_twist}, t_old = t;
    if (p.twist == TWIST_MARSHALL) {
      t = marshall_twisting(c.kt8g, c.ct, c.mu, c.a);
      t_old = marshall_twisting(c.kt8g, c.ct, c.mu, c.a_prev);
    }
    double theta = h[3];
    const double th_old[3] = {theta, 0.0, 0.0};
    // k_T = 0 only at a vanishing contact radius (marshall): no twisting torque there
    o.mt = t.k > 0.0 ? twisting_sds(t.k, t.damp, t.mu * c.fn, wt, dt, update, theta) : 0.0;
    if (!(t.k > 0.0)) theta = 0.0;
    for (int m = 0; m < 3; m++) o.torque[m] += o.mt * n[m];
    const double th[3] = {theta, 0.0, 0.0}, mt[3] = {o.mt, 0.0, 0.0};
    const double md[3] = {-t.damp * wt, 0.0, 0.0}, w[3] = {wt, 0.0, 0.0};
    const double e = mindlin_energy(t.k, th);
    o.dissipated += tangential_dissipation(th_old, t_old.k, mt, md, w, dt, e);
    o.energy += e;
    if (update) h[3] = theta;
  }
  return o;
}

}    // namespace GranularWet

#endif
