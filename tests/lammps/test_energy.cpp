// Energy balance of two-grain collisions with pair wet/hertz/mindlin (doc/stability.rst, "Energy"):
// (1) an elastic head-on collision (no damping, no friction) conserves energy, with the error of velocity
// Verlet converging at second order in dt; (2) with damping, the coefficient of restitution is the one of
// the damping model (the Hertz-dashpot equation of motion, integrated here independently), independent of
// the impact velocity, and that of stock pair granular with the Tsuji damping of the same force law (whose
// input e is not the restitution); (3) a bridge cycle (approach from afar, elastic contact, separation past rupture)
// dissipates exactly the capillary work, the integral of the Maugis force from contact to rupture, which
// the pair's dissipation tally (pair_style dissipation yes) books; (4) a sheared dense packing, dry and wet:
// the work of the Lees-Edwards boundaries equals the change of the stored energy (kinetic, rotational,
// elastic, capillary) plus the dissipation the pair tallies (normal damping, tangential contact, capillary
// hysteresis, lubrication).
#include "lmp_session.h"
#include "scenes.h"

#include "atom.h"
#include "contact_law.h"

#include <gmock/gmock.h>

#include <cmath>
#include <vector>

using namespace gwtest;
using GranularWet::PI;

namespace {

constexpr double E = 1e5, NU = 0.3, RSTAR = 0.25;
const double ESTAR = GranularWet::effective_youngs(E, NU, E, NU);    // E* = E / (2 (1 - nu^2))
const double MASS = PI / 6.0, MSTAR = MASS / 2.0;                    // d = 1, rho = 1

// two grains of diameter 1 on the x axis with a gap `gap`, approaching head-on at relative speed v
void head_on(Session &s, double gap, double v, const std::string &coeffs, double dt)
{
  s.cmds(two_grains(1.0 + gap) + "pair_style wet/hertz/mindlin\n" + coeffs + "\n" +
         "fix nve all nve/sphere\nthermo 1000000\n" + fmt::format("timestep {:.17g}\n", dt));
  s.cmd(fmt::format("set atom 1 vx {:.17g}", 0.5 * v));
  s.cmd(fmt::format("set atom 2 vx {:.17g}", -0.5 * v));
}

double x_of(Session &s, int tag)
{
  return s.lmp->atom->x[s.lmp->atom->map(tag)][0];
}
double vx_of(Session &s, int tag)
{
  return s.lmp->atom->v[s.lmp->atom->map(tag)][0];
}

// kinetic energy of both grains (translation and rotation) and the Hertz energy (2/5) F_N h of the pair,
// from the state, not from the pair's tally
double kinetic(Session &s)
{
  auto *atom = s.lmp->atom;
  double k = 0.0;
  for (int tag : {1, 2}) {
    const int i = atom->map(tag);
    const double m = atom->rmass[i], r = atom->radius[i];
    for (int d = 0; d < 3; d++)
      k += 0.5 * m * atom->v[i][d] * atom->v[i][d] +
          0.2 * m * r * r * atom->omega[i][d] * atom->omega[i][d];
  }
  return k;
}
double hertz_potential(Session &s)
{
  const double h = 1.0 - (x_of(s, 2) - x_of(s, 1));
  return h > 0.0 ? 0.4 * (4.0 / 3.0) * ESTAR * std::sqrt(RSTAR * h) * h * h : 0.0;
}

// the largest relative energy error over an undamped collision at time step dt (every step sampled),
// and the error once the grains have separated again
struct Drift {
  double max_err = 0.0, final_err = 0.0, v_out = 0.0;
  int contact_steps = 0;
};
Drift elastic_collision(double dt, double v)
{
  Session s;
  head_on(s, 0.01, v, "pair_coeff * * 1e5 0.3 0.0 0.0", dt);
  const double e0 = kinetic(s);
  Drift d;
  s.cmd("run 1 post no");
  bool touched = false;
  for (int n = 0; n < 1000000; n++) {
    const double gap = x_of(s, 2) - x_of(s, 1) - 1.0;
    const double err = std::fabs(kinetic(s) + hertz_potential(s) - e0) / e0;
    d.max_err = std::max(d.max_err, err);
    if (gap < 0.0) {
      touched = true;
      d.contact_steps++;
    }
    if (touched && gap > 0.005) {
      d.final_err = err;
      d.v_out = vx_of(s, 2) - vx_of(s, 1);
      break;
    }
    s.cmd("run 1 pre no post no");
  }
  return d;
}

// restitution of the Hertz dashpot of the pair style, integrated here (RK4, 1e5 steps over the contact):
// m* h'' = -max(0, (4/3) E* sqrt(R* h) h + 2 zeta sqrt(m* 2 E* sqrt(R* h)) h'), h the overlap, from
// h = 0, h' = v until h = 0 again; e = -h'/v then
double restitution_ode(double zeta, double v)
{
  auto acc = [&](double h, double hd) {
    if (h <= 0.0) return 0.0;
    const double a = std::sqrt(RSTAR * h);
    const double f =
        4.0 / 3.0 * ESTAR * a * h + 2.0 * zeta * std::sqrt(MSTAR * 2.0 * ESTAR * a) * hd;
    return -std::max(0.0, f) / MSTAR;
  };
  // duration scale of the undamped collision: 2.94 h_max / v
  const double hmax = std::pow(15.0 * MSTAR * v * v / (16.0 * ESTAR * std::sqrt(RSTAR)), 0.4);
  const double dt = 3.0 * hmax / v / 1e5;
  double h = 0.0, hd = v;
  for (int n = 0; n < 10000000; n++) {
    const double k1h = hd, k1v = acc(h, hd);
    const double k2h = hd + 0.5 * dt * k1v, k2v = acc(h + 0.5 * dt * k1h, hd + 0.5 * dt * k1v);
    const double k3h = hd + 0.5 * dt * k2v, k3v = acc(h + 0.5 * dt * k2h, hd + 0.5 * dt * k2v);
    const double k4h = hd + dt * k3v, k4v = acc(h + dt * k3h, hd + dt * k3v);
    const double hn = h + dt / 6.0 * (k1h + 2 * k2h + 2 * k3h + k4h);
    const double hdn = hd + dt / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (hn <= 0.0 && n > 0) return -hdn / v;
    h = hn;
    hd = hdn;
  }
  return NAN;
}

// LAMMPS's (and our doc's) Tsuji polynomial alpha(e), alpha = damping / sqrt(m* k_n) with the secant
// stiffness k_n = (4/3) E* a_c; our damping 2 zeta sqrt(m* K_N), K_N = 1.5 k_n, is alpha = sqrt(6) zeta
double alpha_tsuji(double e)
{
  return 1.2728 - 4.2783 * e + 11.087 * e * e - 22.348 * std::pow(e, 3) + 27.467 * std::pow(e, 4) -
      18.022 * std::pow(e, 5) + 4.8218 * std::pow(e, 6);
}
// the e_in with alpha_tsuji(e_in) = sqrt(6) zeta (alpha decreases with e on [0, 1]): bisection
double restitution_tsuji(double zeta)
{
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < 60; k++) {
    const double mid = 0.5 * (lo + hi);
    (alpha_tsuji(mid) > std::sqrt(6.0) * zeta ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// restitution measured in LAMMPS: grains approaching at v, run until they separate (gap > 0.002 after
// contact), e = outgoing relative speed / v
double restitution_lammps(double zeta, double v, double dt, const std::string &pair = "")
{
  Session s;
  if (pair.empty())
    head_on(s, 1e-3, v, fmt::format("pair_coeff * * 1e5 0.3 0.0 {}", zeta), dt);
  else {
    s.cmds(two_grains(1.001) + pair + "\nfix nve all nve/sphere\nthermo 1000000\n" +
           fmt::format("timestep {:.17g}\n", dt));
    s.cmd(fmt::format("set atom 1 vx {:.17g}", 0.5 * v));
    s.cmd(fmt::format("set atom 2 vx {:.17g}", -0.5 * v));
  }
  s.cmd("run 1 post no");
  bool touched = false;
  for (int n = 0; n < 100000; n++) {
    s.cmd("run 20 pre no post no");
    const double gap = x_of(s, 2) - x_of(s, 1) - 1.0;
    if (gap < 0.0) touched = true;
    if (touched && gap > 0.002) return (vx_of(s, 2) - vx_of(s, 1)) / v;
  }
  return NAN;
}

}    // namespace

// (1) Undamped, frictionless head-on collision at v = 1 (h_max = 0.0093, contact time sqrt(m*/K_N) =
// 7.0e-3 at h_max): the energy (kinetic + Hertz, from the state) is conserved to O(dt^2). dt = 7e-4 (0.1 of
// the contact time at h_max, 39 steps in contact), 3.5e-4, 1.75e-4: the largest error over the collision
// falls by 4 per halving (observed order > 1.8), and the grains leave with their approach speed.
TEST(Energy, ElasticCollisionConservesEnergyAtSecondOrder)
{
  const double dt0 = 7e-4;
  std::vector<Drift> d;
  for (double f : {1.0, 0.5, 0.25}) d.push_back(elastic_collision(dt0 * f, 1.0));
  for (size_t k = 0; k < d.size(); k++) {
    EXPECT_GT(d[k].contact_steps, 30 << k)
        << "dt = dt0 / " << (1 << k) << ": the collision was not resolved";
    EXPECT_LT(d[k].max_err, 2e-2) << "dt = dt0 / " << (1 << k);
    // after the collision the energy error is no larger than its largest value during it
    EXPECT_LE(d[k].final_err, d[k].max_err);
    EXPECT_NEAR(d[k].v_out, 1.0, d[k].max_err + 1e-12)
        << "outgoing relative speed, dt = dt0 / " << (1 << k);
  }
  const double p1 = std::log2(d[0].max_err / d[1].max_err),
               p2 = std::log2(d[1].max_err / d[2].max_err);
  EXPECT_GT(p1, 1.8) << "errors " << d[0].max_err << " " << d[1].max_err;
  EXPECT_GT(p2, 1.8) << "errors " << d[1].max_err << " " << d[2].max_err;
  std::printf(
      "[energy] elastic collision: max |dE|/E = %.4g, %.4g, %.4g at dt = 7e-4, 3.5e-4, 1.75e-4 "
      "(order %.3f, %.3f); after the collision %.3g, %.3g, %.3g\n",
      d[0].max_err, d[1].max_err, d[2].max_err, p1, p2, d[0].final_err, d[1].final_err,
      d[2].final_err);
}

// (2) Damped head-on collision: the restitution e of LAMMPS equals that of the damping model's equation
// of motion (integrated above; to 1e-3), does not depend on the impact velocity (v = 0.3 and 3, 1e-3), and
// stock pair granular with damping tsuji and the "restitution" e_in whose Tsuji prefactor is sqrt(6) zeta
// (doc/pair_wet_hertz_mindlin.rst) bounces with the same e (the same force law), which is not e_in:
// the Tsuji polynomial does not give the restitution of this (non-tensile) Hertz dashpot (zeta 0.2:
// e = 0.545, e_in = 0.360).
TEST(Energy, RestitutionOfTheDampingModel)
{
  const double expect[][2] = {{0.05, 0.8468}, {0.2, 0.5454}, {0.5, 0.2732}};    // doc/stability.rst
  for (const auto &row : expect) {
    const double zeta = row[0];
    const double e_ode = restitution_ode(zeta, 1.0);
    const double e_slow = restitution_lammps(zeta, 0.3, 5e-5),
                 e_fast = restitution_lammps(zeta, 3.0, 2.5e-5);
    const double e_in = restitution_tsuji(zeta);
    EXPECT_NEAR(e_slow, e_ode, 1e-3) << "zeta " << zeta;
    EXPECT_NEAR(e_fast, e_ode, 1e-3) << "zeta " << zeta;
    EXPECT_NEAR(e_slow, e_fast, 1e-3) << "zeta " << zeta << ": e depends on the impact velocity";
    EXPECT_NEAR(restitution_ode(zeta, 0.1), e_ode, 1e-4) << "the model's e is velocity independent";
    EXPECT_NEAR(e_ode, row[1], 1e-4)
        << "zeta " << zeta << ": the value documented in doc/stability.rst";
    const double e_stock = restitution_lammps(
        zeta, 1.0, 5e-5,
        fmt::format("pair_style granular\npair_coeff * * hertz/material 1e5 {:.17g} 0.3 tangential "
                    "linear_nohistory 0.0 0.0 damping tsuji limit_damping",
                    e_in));
    EXPECT_NEAR(e_stock, e_ode, 1e-3) << "stock tsuji with e = " << e_in;
    EXPECT_GT(std::fabs(e_stock - e_in), 0.05) << "zeta " << zeta;
    std::printf("[energy] zeta %.2f: e = %.5f (v = 0.3), %.5f (v = 3), model %.5f; stock tsuji "
                "with e = %.5f: "
                "%.5f\n",
                zeta, e_slow, e_fast, e_ode, e_in, e_stock);
  }
  // undamped: e = 1
  EXPECT_NEAR(restitution_lammps(0.0, 1.0, 2e-4), 1.0, 1e-4);
}

// (3) A bridge cycle, slowly: grains approach from a gap of 0.02 at v = 1 (the relative kinetic energy
// 0.131 is 1.4 times the capillary work W = 0.0927; no force before contact), touch (the bridge forms),
// rebound elastically (no damping, no friction) and separate past rupture (D = V^(1/3) = 0.1). The kinetic
// energy lost is W = int_0^D F_cap(d) dd, here by Simpson's rule on the Maugis force (2e4 intervals); the
// tallied energy (pe) jumps to -W when the bridge forms and ke + pe stays KE0 - W from then on (through
// contact and rupture). dt = 1e-5: to 1e-5 W with overlap_cap zero (no force in overlap), to F0 v dt
// (3.4e-4 W) with overlap_cap F0 (the bridge forms one step into the overlap, below).
TEST(Energy, BridgeCycleDissipatesTheCapillaryWork)
{
  const double gamma = 1.0, V = 1e-3, f0 = PI * gamma, D = std::cbrt(V);
  const double c = 2.0 * V / (PI * 0.5);    // 2V/(pi R_h), R_h = 0.5
  auto maugis = [&](double d) {
    return f0 * (1.0 - d / std::sqrt(d * d + c));
  };
  const int n = 20000;
  double W = maugis(0.0) + maugis(D);
  for (int k = 1; k < n; k++) W += (k % 2 ? 4.0 : 2.0) * maugis(k * D / n);
  W *= D / n / 3.0;
  EXPECT_NEAR(W / f0, 0.0295, 5e-5);    // doc/validation.rst: 0.0295 F0 a
  for (const char *cap : {"F0", "zero"}) {
    Session s;
    head_on(s, 0.02, 1.0,
            fmt::format("pair_coeff * * 1e5 0.3 0.0 0.0 gamma {} volume {} overlap_cap {}", gamma,
                        V, cap),
            1e-5);
    s.cmds("pair_style wet/hertz/mindlin dissipation yes\ncompute pe all pe\ncompute dis all pair "
           "wet/hertz/mindlin\n"
           "thermo_style custom step pe ke c_dis[3]\n");
    const double ke0 = kinetic(s);
    EXPECT_NEAR(ke0, 0.5 * MSTAR, 1e-12);
    s.cmd("run 1 post no");
    // approach: no force, no bridge energy
    s.cmd("run 1000 pre no post no");
    EXPECT_NEAR(kinetic(s), ke0, 1e-12) << cap;
    EXPECT_EQ(s.eval("pe*atoms"), 0.0);
    // through the contact and the separation, sampled every 500 steps: after the bridge formed,
    // ke + pe = KE0 - W
    bool touched = false, ruptured = false;
    double worst = 0.0;
    for (int k = 0; k < 200 && !ruptured; k++) {
      s.cmd("run 500 pre no post no");
      const double gap = x_of(s, 2) - x_of(s, 1) - 1.0;
      if (gap < 0.0) touched = true;
      if (touched) worst = std::max(worst, std::fabs(kinetic(s) + s.eval("pe*atoms") - (ke0 - W)));
      if (touched && gap > D + 0.02) ruptured = true;
    }
    ASSERT_TRUE(touched && ruptured) << cap;
    EXPECT_EQ(s.eval("pe"), 0.0) << cap << ": bridge energy left after rupture";
    // the bridge forms on the first step with an overlap h1 < v dt: with overlap_cap F0 its energy starts
    // at U(0) - F0 h1, not U(0), an error below F0 v dt (3.4e-4 W here, first order in dt); with
    // overlap_cap zero U is flat in overlap and the loss is W up to the O(dt^2) error of the integration
    const double tol = std::string(cap) == "F0" ? f0 * 1.0 * 1e-5 : 1e-5 * W;
    EXPECT_NEAR(ke0 - kinetic(s), W, tol) << cap;
    EXPECT_LT(worst, tol) << cap << ": ke + pe drifted from KE0 - W";
    // the tally books -U at the formation: W up to the same first-step error
    EXPECT_NEAR(s.eval("c_dis[3]"), W, tol) << cap << ": the capillary dissipation tallied";
    std::printf(
        "[energy] bridge cycle (overlap_cap %s): KE lost %.7f, W %.7f (relative %.2g); |ke + pe - "
        "(KE0 - W)| <= %.2g W\n",
        cap, ke0 - kinetic(s), W, (ke0 - kinetic(s) - W) / W, worst / W);
  }
}

// (4) The energy balance of a sheared dense packing (256 grains, fcc at a solid fraction of 0.73, d in
// [0.95, 1.05]) under fix deform xy erate 0.2 remap v, no thermostat, 1 time unit (strain 0.2) after a
// warm-up: the work of the boundaries, -int gammadot V P_xy dt (P_xy with the peculiar kinetic part of
// compute temp/deform, by the trapezoid rule every step), equals the change of ke (peculiar) + erotate +
// pe plus the energy the pair tallies as dissipated (compute pair, pair_style dissipation yes). Measured
// (doc/stability.rst): |residual| <= 3.4e-4 of the dissipated energy (7.5e-5 of the work) at dt = 5e-5.
// The bound, 1e-3 of the dissipated energy, fails without any one of the terms (measured with each left
// out): the torques' lever arms in the work of the tangential forces (residual 1 to 3 % of the dissipated
// energy), the damping part of the tangential force (2 % at damp_t 0.5 wet, 60 % at damp_t 1 dry), the
// capillary hysteresis (24 %).
namespace {
struct Balance {
  double work = 0.0, stored = 0.0, dissipated = 0.0, parts[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
  double residual() const { return work - stored - dissipated; }
};

Balance sheared_packing(const std::string &coeff_extra, const std::string &newton, double dt)
{
  Session s;
  s.cmds("newton " + newton + "\n" + dense_box(4, 4, 4) + fmt::format("timestep {:.17g}\n", dt) +
         "pair_style wet/hertz/mindlin dissipation yes\npair_coeff * * 1e5 0.3 0.3 0.2 " +
         coeff_extra + "\n" +
         R"(fix nve all nve/sphere
fix def all deform 1 xy erate 0.2 remap v flip yes
compute tdef all temp/deform
compute_modify tdef extra/dof 0
compute p all pressure tdef
compute erot all erotate/sphere
compute dis all pair wet/hertz/mindlin
variable pw equal -0.2*vol*c_p[4]
compute pe all pe
variable E equal 1.5*atoms*c_tdef+c_erot+c_pe
variable D equal c_dis[1]+c_dis[2]+c_dis[3]+c_dis[4]+c_dis[5]
thermo_style custom step v_pw v_E v_D
thermo 1000
)");
  // warm-up: contacts and bridges form, and a run sets fix deform's rate (run 0 leaves it zero, which
  // temp/deform would then not subtract)
  s.cmd("run 1000 post no");
  const double e0 = s.eval("v_E"), d0 = s.eval("v_D"), p0 = s.eval("v_pw");
  double parts0[5];
  for (int k = 0; k < 5; k++) parts0[k] = s.eval(fmt::format("c_dis[{}]", k + 1));
  const int n = static_cast<int>(std::lround(1.0 / dt));
  s.cmd("fix wb all ave/time 1 1 1 v_pw ave running");
  s.cmd(fmt::format("run {} post no", n));
  Balance b;
  // samples at the n + 1 steps from the start of the run: their sum, less half of both ends
  b.work = (s.eval("f_wb") * (n + 1) - 0.5 * (p0 + s.eval("v_pw"))) * dt;
  b.stored = s.eval("v_E") - e0;
  b.dissipated = s.eval("v_D") - d0;
  for (int k = 0; k < 5; k++) b.parts[k] = s.eval(fmt::format("c_dis[{}]", k + 1)) - parts0[k];
  return b;
}
}    // namespace

TEST(Energy, ShearedPackingBoundaryWorkIsStoredPlusDissipated)
{
  const struct {
    const char *name, *coeffs;
    bool wet, viscous;
  } cases[] = {
      {"dry", "", false, false},
      {"dry, tangential damping", "damp_t 1.0", false, false},
      {"wet", "gamma 20 volume 1e-3", true, false},
      {"wet, viscous (normal and tangential), tangential damping",
       "gamma 20 volume 1e-3 viscosity 0.5 visc_t yes damp_t 0.5", true, true},
      {"wet, coulomb total, overlap_cap zero",
       "gamma 20 volume 1e-3 coulomb total overlap_cap zero", true, false},
  };
  for (const auto &c : cases) {
    for (const char *newton : {"on", "off"}) {
      if (std::string(newton) == "off" && !c.viscous)
        continue;    // newton off: the case with every term
      const Balance b = sheared_packing(c.coeffs, newton, 5e-5);
      const std::string what = std::string(c.name) + ", newton " + newton;
      EXPECT_GT(b.work, 1e3) << what;
      EXPECT_LT(std::fabs(b.residual()), 1e-3 * b.dissipated)
          << what << ": work " << b.work << " stored " << b.stored << " dissipated "
          << b.dissipated;
      // the damping and lubrication forces only dissipate; the bridges' hysteresis is there when wet
      EXPECT_GT(b.parts[0], 0.0) << what;
      EXPECT_GT(b.parts[1], 0.0) << what << ": friction";
      if (c.wet)
        EXPECT_GT(b.parts[2], 0.0) << what;
      else
        EXPECT_EQ(b.parts[2], 0.0) << what;
      if (c.viscous)
        EXPECT_GT(b.parts[3], 0.0) << what;
      else
        EXPECT_EQ(b.parts[3], 0.0) << what;
      std::printf("[energy] sheared packing, %s: work %.2f = stored %.2f + dissipated %.2f (normal "
                  "%.2f, tangential "
                  "%.2f, capillary %.2f, lubrication %.2f); residual %.3g of the work\n",
                  what.c_str(), b.work, b.stored, b.dissipated, b.parts[0], b.parts[1], b.parts[2],
                  b.parts[3], b.residual() / b.work);
    }
  }
}

// rolling and twisting resistance: their springs' energy is in pe (the pair's energy), their
// dissipation in compute pair's fifth value; the balance closes as without them
TEST(Energy, ShearedPackingBalanceWithRollingAndTwisting)
{
  const struct {
    const char *name, *coeffs, *newton;
  } cases[] = {
      {"dry, rolling sds, twisting sds", "rolling sds 2e4 5 0.05 twisting sds 200 0.5 0.05", "on"},
      {"wet, rolling sds, twisting marshall, tangential damping",
       "gamma 20 volume 1e-3 damp_t 0.5 rolling sds 2e4 5 0.05 twisting marshall", "off"},
  };
  for (const auto &c : cases) {
    const Balance b = sheared_packing(c.coeffs, c.newton, 5e-5);
    const std::string what = std::string(c.name) + ", newton " + c.newton;
    EXPECT_GT(b.work, 1e3) << what;
    EXPECT_GT(b.parts[4], 1e-2 * b.dissipated) << what << ": rolling and twisting dissipation";
    EXPECT_LT(std::fabs(b.residual()), 1e-3 * b.dissipated)
        << what << ": work " << b.work << " stored " << b.stored << " dissipated " << b.dissipated;
    std::printf("[energy] sheared packing, %s: work %.2f = stored %.2f + dissipated %.2f (rolling "
                "and twisting %.2f); residual %.3g of the work\n",
                what.c_str(), b.work, b.stored, b.dissipated, b.parts[4], b.residual() / b.work);
  }
}

// Without pair_style dissipation yes compute pair has no vector: its c_x[1] is LAMMPS's error for a compute
// without one, not a zero. A repeated pair_style command restarts the tally from zero
TEST(Energy, DissipationTallyOnlyWhenAskedFor)
{
  Session s;
  s.cmds(dense_box(3, 3, 3) + dry_coeffs() +
         "fix nve all nve/sphere\ncompute dis all pair wet/hertz/mindlin\n");
  EXPECT_LMP_ERROR(s, "variable dn equal c_dis[1]\nprint \"$(v_dn)\"", "Mismatched compute");
  Session t;
  t.cmds(dense_box(3, 3, 3) +
         "pair_style wet/hertz/mindlin dissipation yes\npair_coeff * * 1e5 0.3 0.3 0.2\n"
         "fix nve all nve/sphere\ncompute dis all pair wet/hertz/mindlin\nthermo_style custom step "
         "c_dis[1]\n"
         "run 200 post no\n");
  EXPECT_GT(t.eval("c_dis[1]"), 0.0);
  t.cmds("pair_style wet/hertz/mindlin dissipation yes\nrun 0 post no\n");
  EXPECT_EQ(t.eval("c_dis[1]"), 0.0);
  // a minimization tallies nothing (its iterations have no time step)
  t.cmds("minimize 0 0 20 200\n");
  EXPECT_EQ(t.eval("c_dis[1]"), 0.0);
  t.cmds("run 100 post no\n");
  EXPECT_GT(t.eval("c_dis[1]"), 0.0);
  // turned off, the vector that compute pair already has reads zeros
  t.cmds("pair_style wet/hertz/mindlin\nrun 100 post no\n");
  EXPECT_EQ(t.eval("c_dis[1]"), 0.0);
  EXPECT_EQ(t.eval("c_dis[2]"), 0.0);
}
