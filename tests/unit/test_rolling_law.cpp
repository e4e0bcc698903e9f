// Unit tests of rolling_law.h (rolling and twisting resistance) against analytic results.
#include "rolling_law.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace GranularWet;

namespace {

RollingParam sds(double kr, double gr, double mur, double kt, double gt, double mut)
{
  RollingParam p;
  p.roll = ROLL_SDS;
  p.k_roll = kr;
  p.gamma_roll = gr;
  p.mu_roll = mur;
  p.twist = TWIST_SDS;
  p.k_twist = kt;
  p.gamma_twist = gt;
  p.mu_twist = mut;
  return p;
}

RollingContact contact(const double *n, const double *wrel, double fn)
{
  RollingContact c{};
  for (int k = 0; k < 3; k++) {
    c.n[k] = n[k];
    c.wrel[k] = wrel[k];
  }
  c.rstar = 0.25;
  c.a = c.a_prev = 0.01;
  c.fn = fn;
  c.kt8g = 1e5;
  c.ct = 0.5;
  c.mu = 0.3;
  return c;
}

}    // namespace

// a grain rolling at constant rate on a fixed one: the spring grows as R* w t until the slider holds
// the force at mu_roll N, then the torque stays R* mu_roll N against the rolling
TEST(Rolling, SpringThenSliderAtMuRollN)
{
  const double n[3] = {0.0, 0.0, 1.0}, w[3] = {2.0, 0.0, 0.0};    // v_r = R* w x n = -0.5 y
  const RollingParam p = sds(100.0, 0.0, 0.1, 1.0, 0.0, 0.0);
  const RollingContact c = contact(n, w, 10.0);
  double h[ROLL_NHIST] = {0.0, 0.0, 0.0, 0.0};
  const double dt = 1e-3;
  RollingOut o{};
  for (int s = 1; s <= 10; s++) {
    o = rolling_twisting(p, c, h, dt, true);
    // spring: u = v_r t, F_r = -k u
    EXPECT_NEAR(h[1], -0.5 * s * dt, 1e-15);
    EXPECT_NEAR(o.fr[1], 100.0 * 0.5 * s * dt, 1e-12);
  }
  for (int s = 0; s < 100; s++) o = rolling_twisting(p, c, h, dt, true);
  EXPECT_NEAR(std::hypot(o.fr[0], o.fr[1]), 0.1 * 10.0, 1e-12);
  // the torque on i, R* n x F_r, opposes its rolling (w along +x)
  EXPECT_NEAR(o.torque[0], -0.25 * 1.0, 1e-12);
  EXPECT_NEAR(h[1], -1.0 / 100.0, 1e-15);    // u held on the cone: F_r = -k u
  // the slider dissipates the work of the torque: F_r . v_r dt per step, the spring stays
  EXPECT_NEAR(o.dissipated, 1.0 * 0.5 * dt, 1e-12);
}

// no resistance to sliding without rolling: equal spins of both grains (w_i - w_j = 0) and a spin
// about the normal leave the rolling spring alone
TEST(Rolling, OnlyRelativeRollingCounts)
{
  const double n[3] = {0.6, 0.0, 0.8}, w[3] = {0.6, 0.0, 0.8};
  RollingParam p = sds(100.0, 1.0, 0.1, 1.0, 0.0, 1.0);
  p.twist = TWIST_NONE;
  const RollingContact c = contact(n, w, 10.0);
  double h[ROLL_NHIST] = {0.0, 0.0, 0.0, 0.0};
  const RollingOut o = rolling_twisting(p, c, h, 1e-3, true);
  for (int k = 0; k < 3; k++) {
    EXPECT_EQ(h[k], 0.0);
    EXPECT_NEAR(o.torque[k], 0.0, 1e-15);
  }
}

// seen from j (-n, w_j - w_i) with the same history: the same rolling and twisting velocity and
// spring, and the opposite torque, i.e. the torque the pair computed from i's side puts on j. The
// histories therefore do not change sign when the pair is stored from j's side
TEST(Rolling, SameHistoryFromEitherGrain)
{
  const double n[3] = {0.48, 0.6, 0.64}, w[3] = {1.0, -2.0, 0.5};
  const double mn[3] = {-n[0], -n[1], -n[2]}, mw[3] = {-w[0], -w[1], -w[2]};
  const RollingParam p = sds(100.0, 0.3, 0.1, 2.0, 0.1, 0.1);
  double hi[ROLL_NHIST] = {1e-3, 2e-4, -5e-4, 0.01}, hj[ROLL_NHIST];
  for (int k = 0; k < ROLL_NHIST; k++) hj[k] = hi[k];
  const RollingOut oi = rolling_twisting(p, contact(n, w, 50.0), hi, 1e-3, true);
  const RollingOut oj = rolling_twisting(p, contact(mn, mw, 50.0), hj, 1e-3, true);
  for (int k = 0; k < ROLL_NHIST; k++) EXPECT_NEAR(hi[k], hj[k], 1e-16);
  for (int k = 0; k < 3; k++) EXPECT_NEAR(oi.torque[k], -oj.torque[k], 1e-14);
  EXPECT_NEAR(oi.energy, oj.energy, 1e-16);
}

// twisting sds: a spring k theta up to mu_twist N, then -mu_twist N sign(w_t) (Marshall 2009,
// eq. 34); the torque along n
TEST(Twisting, SpringThenSlider)
{
  const double n[3] = {1.0, 0.0, 0.0}, w[3] = {3.0, 1.0, 0.0};    // w_t = 3
  RollingParam p = sds(1.0, 0.0, 0.0, 50.0, 0.0, 0.02);
  p.roll = ROLL_NONE;
  const RollingContact c = contact(n, w, 10.0);
  double h[ROLL_NHIST] = {0.0, 0.0, 0.0, 0.0};
  RollingOut o = rolling_twisting(p, c, h, 1e-3, true);
  EXPECT_NEAR(h[3], 3e-3, 1e-16);
  EXPECT_NEAR(o.mt, -50.0 * 3e-3, 1e-14);
  EXPECT_NEAR(o.torque[0], o.mt, 1e-16);
  EXPECT_EQ(o.torque[1], 0.0);
  EXPECT_NEAR(o.energy, 0.5 * 50.0 * 9e-6, 1e-16);
  for (int s = 0; s < 10; s++) o = rolling_twisting(p, c, h, 1e-3, true);
  EXPECT_NEAR(o.mt, -0.02 * 10.0, 1e-14);
  EXPECT_NEAR(h[3], 0.2 / 50.0, 1e-15);
}

// twisting marshall: k_T = k_t a^2 / 2 with the Mindlin k_t = 8 G* a, c_T = c_t a^2 / 2, slider
// (2/3) mu a N (Marshall 2009, eqs. 32, 44)
TEST(Twisting, MarshallFromTheTangentialLaw)
{
  const TwistCoeff t = marshall_twisting(8.0e4, 0.6, 0.3, 0.02);
  EXPECT_NEAR(t.k, 0.5 * (8.0e4 * 0.02) * 0.02 * 0.02, 1e-15);
  EXPECT_NEAR(t.damp, 0.5 * 0.6 * 0.02 * 0.02, 1e-18);
  EXPECT_NEAR(t.mu, 2.0 / 3.0 * 0.3 * 0.02, 1e-18);
  RollingParam p;
  p.twist = TWIST_MARSHALL;
  const double n[3] = {0.0, 1.0, 0.0}, w[3] = {0.0, -1.0, 0.0};
  RollingContact c = contact(n, w, 5.0);
  c.a = c.a_prev = 0.02;
  c.kt8g = 8.0e4;
  c.ct = 0.6;
  double h[ROLL_NHIST] = {0.0, 0.0, 0.0, 0.0};
  const RollingOut o = rolling_twisting(p, c, h, 1e-3, true);
  EXPECT_NEAR(o.mt, -t.k * (-1e-3) - t.damp * (-1.0), 1e-15);
}

// a damped rolling spring released from rest: the work of its torque on the grains equals the
// energy it lost (dissipated, summed over the steps, plus the energy still stored)
TEST(Rolling, DissipationClosesTheBalance)
{
  const double n[3] = {0.0, 0.0, 1.0};
  RollingParam p = sds(100.0, 2.0, 10.0, 50.0, 0.5, 10.0);
  double h[ROLL_NHIST] = {0.0, 0.0, 0.0, 0.0};
  // a relative spin that rises and falls (the springs load and unload), no slider
  double work = 0.0, lost = 0.0, e = 0.0;
  const double dt = 1e-4;
  for (int s = 0; s < 20000; s++) {
    const double t = (s + 0.5) * dt;
    const double w[3] = {std::sin(3.0 * t), 0.5 * std::cos(2.0 * t), std::sin(t)};
    RollingContact c = contact(n, w, 10.0);
    const RollingOut o = rolling_twisting(p, c, h, dt, true);
    work += (o.torque[0] * w[0] + o.torque[1] * w[1] + o.torque[2] * w[2]) * dt;
    lost += o.dissipated;
    e = o.energy;
  }
  // the torques' work on the grains = -(stored + dissipated), to the O(dt) of the mean rule
  EXPECT_GT(lost, 0.0);
  EXPECT_NEAR(-work, e + lost, 1e-3 * (e + lost));
}
