// Two grains with pair wet/hertz/mindlin against analytic results.
#include "lmp_session.h"

#include "scenes.h"
#include <array>

#include "atom.h"
#include "compute.h"
#include "contact_law.h"
#include "force.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <gmock/gmock.h>
#include <sstream>
#include <unistd.h>

using namespace gwtest;
using GranularWet::PI;

namespace {

constexpr double E = 1e5, NU = 0.3;
const double KN = 4.0 / 3.0 * GranularWet::effective_youngs(E, NU, E, NU);
const double KT = 8.0 * GranularWet::effective_shear(E, NU, E, NU);
constexpr double RSTAR = 0.25;

// force and torque on grain with tag 1
double f1(Session &s, int k)
{
  return s.lmp->atom->f[s.lmp->atom->map(1)][k];
}
double t1(Session &s, int k)
{
  return s.lmp->atom->torque[s.lmp->atom->map(1)][k];
}

void place(Session &s, double x2)
{
  s.cmd(fmt::format("set atom 2 x {:.17g}", x2));
  s.cmd("run 0 post no");
}

}    // namespace

TEST(TwoGrains, HertzNormalForce)
{
  Session s;
  s.cmds(two_grains(1.0) + "pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.0 0.0\n");
  for (double hh : {1e-5, 1e-4, 1e-3, 1e-2}) {
    place(s, 1.0 - hh);
    const double h = 1.0 - (1.0 - hh);    // the overlap as LAMMPS sees it (round-off of x)
    const double expect = KN * std::sqrt(RSTAR * h) * h;
    EXPECT_NEAR(-f1(s, 0), expect, 1e-12 * expect) << "h = " << h;
    EXPECT_EQ(f1(s, 1), 0.0);
    // equal grains: (E~ sqrt(a)/3) h^(3/2)
    EXPECT_NEAR(-f1(s, 0), E / (1 - NU * NU) / 3.0 * std::pow(h, 1.5), 1e-10 * expect);
  }
  place(s, 1.001);
  EXPECT_EQ(f1(s, 0), 0.0);
}

TEST(TwoGrains, DampingNeverTensile)
{
  Session s;
  s.cmds(two_grains(1.0 - 1e-4) + "pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.0 0.9\n");
  // grain 2 flies away fast: viscous force would exceed the elastic one
  s.cmd("velocity all set 0 0 0");
  s.cmd("set atom 2 vx 10.0");
  s.cmd("run 0 post no");
  EXPECT_EQ(f1(s, 0), 0.0);
  // approaching: elastic + 2 zeta sqrt(m* K_N) |vn|
  s.cmd("set atom 2 vx -0.1");
  s.cmd("run 0 post no");
  const double h = 1e-4, a = std::sqrt(RSTAR * h), m = PI / 6.0;
  const double expect = KN * a * h + 2 * 0.9 * std::sqrt(m / 2 * 1.5 * KN * a) * 0.1;
  EXPECT_NEAR(-f1(s, 0), expect, 1e-10 * expect);
}

// constant slip by spinning grain 2 about z: elastic loading with slope K_T = 8 G* a_c, sliding at
// mu F_N, elastic unloading with the same slope after reversal, down to -mu F_N
TEST(TwoGrains, MindlinLoadingUnloadingSliding)
{
  const double h = 1e-3, mu = 0.3, R = 0.5, w = 0.2, dt = 1e-5;
  Session s;
  s.cmds(two_grains(1.0 - h) + "pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.3 0.0\n");
  s.cmd("set atom 2 omega 0 0 0.2");
  s.cmd("thermo 1000000");
  const double a = std::sqrt(RSTAR * h);
  const double fn = KN * a * h, kt = KT * a, fmax = mu * fn;
  const double per_step = kt * R * w * dt;    // slip R w dt per step
  const int nslide = (int) std::ceil(fmax / per_step);
  int n = 0;
  for (int chunk : {nslide / 4, nslide / 4, nslide, nslide}) {
    s.cmd(fmt::format("run {} post no", chunk));
    n += chunk;
    const double ft = std::min(n * per_step, fmax);
    EXPECT_NEAR(f1(s, 1), -ft, 1e-9 * fmax) << "step " << n;
    EXPECT_NEAR(t1(s, 2), -ft * (R - 0.5 * h), 1e-9 * fmax) << "step " << n;
    EXPECT_NEAR(-f1(s, 0), fn, 1e-12 * fn);
  }
  // reverse the slip: elastic unloading from the Coulomb cone
  s.cmd("set atom 2 omega 0 0 -0.2");
  int m = 0;
  for (int chunk : {nslide / 2, nslide, nslide}) {
    s.cmd(fmt::format("run {} post no", chunk));
    m += chunk;
    const double ft = std::max(fmax - m * per_step, -fmax);
    EXPECT_NEAR(f1(s, 1), -ft, 1e-9 * fmax) << "reversed step " << m;
  }
}

// capillary force vs the Maugis table of doc/validation.rst (eq. 5 of the paper, V = 1e-3 a^3, D_rupt = 0.1 a)
TEST(TwoGrains, CapillaryForceCurveAndHysteresis)
{
  Session s;
  s.cmds(two_grains(1.05) +
         "pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.0 0.0 gamma 1.0 volume 1e-3\n");
  const double f0 = PI;    // pi Gamma a
  // approaching from afar: nothing until contact
  for (double d : {0.05, 0.01, 1e-4}) {
    place(s, 1.0 + d);
    EXPECT_EQ(f1(s, 0), 0.0) << "no bridge before contact, d = " << d;
  }
  // touch (overlap 1e-6): elastic minus F0
  place(s, 1.0 - 1e-6);
  EXPECT_NEAR(-f1(s, 0), KN * std::sqrt(RSTAR * 1e-6) * 1e-6 - f0, 1e-12);
  const double table[][2] = {
      {1e-4, 0.9972}, {1e-3, 0.9720}, {1e-2, 0.7301}, {0.05, 0.1860}, {0.0999, 0.0583}};
  for (const auto &row : table) {
    place(s, 1.0 + row[0]);
    EXPECT_NEAR(f1(s, 0) / f0, row[1], 6e-5) << "d = " << row[0];
    // exact formula, tight
    const double exact = f0 * (1.0 - row[0] / std::sqrt(row[0] * row[0] + 2e-3 / (PI * 0.5)));
    EXPECT_NEAR(f1(s, 0), exact, 1e-13);
  }
  // rupture at D_rupt: zero, and it does not come back when the grains approach again without touching
  place(s, 1.0 + 0.1 + 1e-9);
  EXPECT_EQ(f1(s, 0), 0.0);
  place(s, 1.05);
  EXPECT_EQ(f1(s, 0), 0.0);
}

TEST(TwoGrains, RatioVolumeAndContactAngle)
{
  // vratio with theta: V = r a_h^3, D = (1 + theta/2) V^(1/3), F0 = 2 pi Gamma R_h cos(theta)
  Session s;
  s.cmds(two_grains(1.0 - 1e-6) +
         "pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.0 0.0 gamma 2.0 vratio 1e-3 theta "
         "20\n");
  s.cmd("run 0 post no");
  const double th = 20.0 * PI / 180.0, f0 = 2 * PI * 2.0 * 0.5 * std::cos(th),
               D = (1 + th / 2) * 0.1;
  place(s, 1.0 + 0.03);
  EXPECT_NEAR(f1(s, 0), f0 * (1.0 - 0.03 / std::sqrt(0.03 * 0.03 + 2e-3 / (PI * 0.5))), 1e-12);
  place(s, 1.0 + D - 1e-6);
  EXPECT_GT(f1(s, 0), 0.0);
  place(s, 1.0 + D + 1e-6);
  EXPECT_EQ(f1(s, 0), 0.0);
}

// grains pulled apart from contact: the kinetic energy lost to rupture equals the work of the
// bridge force, 0.0295 F0 a, and the tallied energy is -W at contact and 0 after rupture
TEST(TwoGrains, EnergyLostOverOneBridgeCycle)
{
  Session s;
  s.cmds(two_grains(1.0 - 1e-9) +
         "pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.0 0.0 gamma 1.0 volume 1e-3\n");
  s.cmds(
      "fix 1 all nve/sphere\ncompute pe all pe\nthermo_style custom step pe ke\nthermo 100000\n");
  s.cmd("run 0 post no");
  const double W =
      0.0295 * PI;    // work of eq. 5 from contact to rupture, 0.0295 F0 a (doc/validation.rst)
  EXPECT_NEAR(s.eval("pe*atoms"), -W, 5e-5 * PI);
  // relative speed v: kinetic energy of the relative motion m*/2 v^2 with m* = m/2 = pi/12
  const double v = 1.0, ke0 = 0.5 * (PI / 12.0) * v * v;
  s.cmd("set atom 1 vx -0.5");
  s.cmd("set atom 2 vx 0.5");
  s.cmd("timestep 1e-5");
  s.cmd("run 30000 post no");    // gap grows to ~0.3 > D_rupt
  const double ke1 = s.eval("ke*atoms");
  EXPECT_EQ(s.eval("pe"), 0.0);
  const double Wexact = -GranularWet::capillary_energy(PI, 2e-3 / (PI * 0.5), 0.0, 0.1);
  EXPECT_NEAR(ke0 - ke1, Wexact, 1e-4 * Wexact);
  EXPECT_NEAR(Wexact / PI, 0.0295, 5e-5);
}

/* ---------------- lubrication of the bridge (viscosity keyword) ---------------- */

namespace {

// Pitois et al. (2000) as printed, in long double: 6 pi eta R*^2 (v/h) [1 - 1/sqrt(1 + V/(pi R* h^2))]^2
double pitois(double eta, double rstar, double V, double h, double v)
{
  const long double b =
      1.0L - 1.0L / std::sqrt(1.0L + (long double) V / (PI * rstar * (long double) h * h));
  return (double) (6.0L * PI * eta * rstar * rstar * v / h * b * b);
}

double maugis(double f0, double V, double rstar, double d)
{
  return d <= 0.0 ? f0 : f0 * (1.0 - d / std::sqrt(d * d + V / (PI * rstar)));
}

// grain 2 at x2 moving along x at v (grain 1 at rest), forces of run 0
void place_moving(Session &s, double x2, double v)
{
  s.cmd(fmt::format("set atom 2 x {:.17g} vx {:.17g}", x2, v));
  s.cmd("run 0 post no");
}

}    // namespace

// F_v against the formula beyond contact (gaps above and below h_min) and in overlap, separating
// (v > 0: attractive, pulls grain 1 towards +x) and approaching; single() p11 gives the same
TEST(TwoGrains, LubricationForceAgainstFormula)
{
  const double eta = 0.5, V = 1e-3, hmin = 0.01 * RSTAR, f0 = PI;
  Session s;
  s.cmds(two_grains(1.0 - 1e-9) +
         "pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.0 0.0 gamma 1.0 volume 1e-3 "
         "viscosity 0.5\n");
  s.cmd("compute pl all pair/local p2 p11");
  s.cmd("compute sl all reduce sum c_pl[1] c_pl[2] inputs local");
  s.cmd("thermo_style custom step c_sl[1] c_sl[2]");
  s.cmd("run 0 post no");    // the bridge forms
  int n = 0;
  for (double d : {1e-3, 5e-3, 0.02, 0.06, 0.099})
    for (double v : {0.3, -0.3, 1e-2, -2.0}) {
      place_moving(s, 1.0 + d, v);
      const double gap = (1.0 + d) - 1.0;    // as LAMMPS sees it
      const double fv = pitois(eta, RSTAR, V, std::max(gap, hmin), v);
      EXPECT_NEAR(f1(s, 0) - maugis(f0, V, RSTAR, gap), fv, 1e-12 * std::fabs(fv) + 1e-15)
          << "d " << d << " v " << v;
      EXPECT_GT(fv * v,
                0.0);    // separating pulls grain 1 after grain 2, approaching pushes it back
      EXPECT_EQ(f1(s, 1), 0.0);
      s.cmd("run 0 post no");
      EXPECT_NEAR(s.eval("c_sl[2]"), -fv,
                  1e-12 * std::fabs(fv) + 1e-15);    // p11: positive = repulsive
      n++;
    }
  // in overlap: h = h_min, on top of Hertz and F0
  for (double hh : {1e-6, 1e-3})
    for (double v : {0.3, -0.3}) {
      place_moving(s, 1.0 - hh, v);
      const double h = 1.0 - (1.0 - hh);
      const double fel = KN * std::sqrt(RSTAR * h) * h;
      const double fv = pitois(eta, RSTAR, V, hmin, v);
      EXPECT_NEAR(f1(s, 0) - (f0 - fel), fv, 1e-12 * (fel + f0 + std::fabs(fv)))
          << "overlap " << hh;
      n++;
    }
  EXPECT_EQ(n, 24);
  // ruptured: nothing, also when approaching again without touching
  place_moving(s, 1.0 + 0.1 + 1e-6, 0.3);
  EXPECT_EQ(f1(s, 0), 0.0);
  place_moving(s, 1.0 + 0.05, -0.3);
  EXPECT_EQ(f1(s, 0), 0.0);
  EXPECT_EQ(s.eval("c_sl[2]"), 0.0);
}

TEST(TwoGrains, NoLubricationBeforeTheBridgeForms)
{
  Session s;
  s.cmds(two_grains(1.05) +
         "pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.0 0.0 gamma 1.0 volume 1e-3 "
         "viscosity 0.5\n");
  for (double v : {-1.0, 1.0}) {
    place_moving(s, 1.0 + 1e-3, v);
    EXPECT_EQ(f1(s, 0), 0.0) << v;
  }
}

// unequal grains (diameters 1 and 0.5): R* = 1/6, h_min = 0.01 R* or given, c = V/(pi R*)
TEST(TwoGrains, LubricationUnequalGrains)
{
  const double rstar = 0.5 * 0.25 / 0.75, V = 2e-3, eta = 0.3;
  for (const char *hm : {"", " hmin 4e-3"}) {
    const double hmin = *hm ? 4e-3 : 0.01 * rstar;
    Session s;
    s.cmds(two_grains(0.75 - 1e-9) + "set atom 2 diameter 0.5\n" +
           fmt::format(
               "pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.0 0.0 gamma 1.0 volume {} "
               "viscosity {}{}\n",
               V, eta, hm));
    s.cmd("run 0 post no");
    for (double d : {1e-3, 3e-3, 0.03})
      for (double v : {0.4, -0.1}) {
        place_moving(s, 0.75 + d, v);
        const double gap = (0.75 + d) - 0.75;
        const double fv = pitois(eta, rstar, V, std::max(gap, hmin), v);
        EXPECT_NEAR(f1(s, 0) - maugis(2.0 * PI * 2.0 * rstar, V, rstar, gap), fv,
                    1e-12 * std::fabs(fv))
            << "d " << d << " v " << v << hm;
      }
  }
}

// visc_t yes: F_t = 6 pi eta R* v_t (8/15 ln(R*/h) + 0.9588) against the tangential relative velocity of
// the contact points, with its torque, beyond contact and in overlap; not bounded by Coulomb (mu = 0.1)
TEST(TwoGrains, TangentialLubrication)
{
  const double eta = 0.5, vy = 0.2, hmin = 0.01 * RSTAR;
  for (int on : {1, 0}) {
    Session s;
    s.cmds(two_grains(1.0 - 1e-9) +
           fmt::format(
               "pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.0 0.0 gamma 1.0 volume 1e-3 "
               "viscosity 0.5 visc_t {}\n",
               on ? "yes" : "no"));
    s.cmd("run 0 post no");
    for (double x2 : {1.0 + 0.03, 1.0 + 1e-3, 1.0 - 1e-4}) {
      s.cmd(fmt::format("set atom 2 x {:.17g} vy {} vx 0", x2, vy));
      s.cmd("run 0 post no");
      const double d = x2 - 1.0;
      const double h = std::max(d, hmin);
      const double ft = on ? 6 * PI * eta * RSTAR * (8.0 / 15.0 * std::log(RSTAR / h) + 0.9588) * vy
                           : 0.0;
      EXPECT_NEAR(f1(s, 1), ft, 1e-12 * std::fabs(ft) + 1e-300) << "d " << d;
      // torque on grain 1: -(n x F_t) (R + d/2), n = -x
      EXPECT_NEAR(t1(s, 2), ft * (0.5 + 0.5 * d), 1e-12 * std::fabs(ft) + 1e-300) << "d " << d;
      // on grain 2 the same torque (lever arm of the same length, reaction force, opposite normal)
      EXPECT_NEAR(s.lmp->atom->torque[s.lmp->atom->map(2)][2], ft * (0.5 + 0.5 * d),
                  1e-12 * std::fabs(ft) + 1e-300);
      EXPECT_NEAR(s.lmp->atom->f[s.lmp->atom->map(2)][1], -ft, 1e-12 * std::fabs(ft) + 1e-300);
      // grain 2 spinning so that the surface points facing each other move together (v_t = v - (R_i w_i
      // + R_j w_j) x n = 0): no tangential force
      s.cmd(fmt::format("set atom 2 omega 0 0 {:.17g}", 2.0 * vy));
      s.cmd("run 0 post no");
      EXPECT_NEAR(f1(s, 1), 0.0, 1e-14) << "d " << d;
      s.cmd("set atom 2 omega 0 0 0");
    }
  }
}

// grains pulled apart from contact through a lubricated bridge (no friction, no damping): the kinetic
// energy lost equals the capillary work to rupture plus the work of F_v, summed over the steps as
// p11 v_n dt; the tallied energy does not contain F_v
TEST(TwoGrains, LubricationWorkEqualsKineticEnergyLost)
{
  const double dt = 1e-5;
  const int nsteps = 30000;
  double ke0 = 0.0, ke1 = 0.0, work = 0.0, pe_visc = 0.0, pe_dry = 0.0;
  for (int visc : {0, 1}) {
    Session s;
    s.cmds(two_grains(1.0 - 1e-9) +
           fmt::format("pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.0 0.0 gamma 1.0 "
                       "volume 1e-3{}\n",
                       visc ? " viscosity 0.005" : ""));
    s.cmds("fix 1 all nve/sphere\ncompute pe all pe\ncompute pl all pair/local p11\n"
           "compute fv all reduce sum c_pl inputs local\nvariable P equal c_fv*(vx[2]-vx[1])\n"
           "thermo_style custom step pe ke c_fv\nthermo 100000\n");
    s.cmd(fmt::format("timestep {}", dt));
    // a state with the bridge open and the grains moving: pe at frozen positions, with or without F_v
    s.cmd("run 0 post no");
    s.cmd("set atom 2 x 1.02 vx 0.5");
    s.cmd("run 0 post no");
    (visc ? pe_visc : pe_dry) = s.eval("pe");
    s.cmd("set atom 2 x 0.999999999 vx 0.5");
    s.cmd("set atom 1 vx -0.5");
    s.cmd("run 0 post no");
    ke0 = s.eval("ke*atoms");
    // the mean of P over the steps of the run (sampled at the end of each step)
    s.cmd(fmt::format("fix W all ave/time 1 {} {} v_P", nsteps, nsteps));
    s.cmd(fmt::format("run {} post no", nsteps));
    ke1 = s.eval("ke*atoms");
    EXPECT_EQ(s.eval("pe"), 0.0) << "bridge not ruptured";
    work = s.eval("f_W") * nsteps * dt;
    const double wcap = -GranularWet::capillary_energy(PI, 2e-3 / (PI * 0.5), 0.0, 0.1);
    if (!visc) {
      EXPECT_EQ(work, 0.0);
      EXPECT_NEAR(ke0 - ke1, wcap, 1e-4 * wcap);
    } else {
      EXPECT_LT(work, -0.05 * ke0)
          << "the viscous loss is too small for the test to mean something";
      EXPECT_NEAR(ke0 - ke1 - wcap, -work, 2e-3 * std::fabs(work));
    }
  }
  EXPECT_EQ(pe_visc, pe_dry);
  EXPECT_NE(pe_visc, 0.0);
}

// stability: a bridged pair at a gap below h_min (the largest viscous coefficient c_v = 6 pi eta R*^2/h_min
// [..]^2), capillarity negligible, grains released with a small relative velocity. Velocity Verlet
// multiplies the half-step velocity by 1 - dt c_v/m* per step: stable up to dt = 2 m*/c_v, and beyond it the pair refuses to run. The set-up
// warning gives that limit
TEST(TwoGrains, LargestStableTimestepWithViscosity)
{
  const double eta = 1.0, hmin = 0.01, V = 1e-3, v0 = 1e-8, meff = PI / 12.0;
  const double cv =
      GranularWet::lubrication_coefficient(6.0 * PI * eta, RSTAR, V / (PI * RSTAR), hmin);
  const double dtc = GranularWet::lubrication_stable_dt(meff, cv);
  EXPECT_NEAR(cv, pitois(eta, RSTAR, V, hmin, 1.0), 1e-12 * cv);
  for (double frac : {0.98, 1.02}) {
    Session s;
    s.cmds(two_grains(1.0 - 1e-9) +
           "pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.0 0.0 gamma 1e-10 volume 1e-3 "
           "viscosity 1.0 "
           "hmin 0.01\n");
    s.cmd("run 0 post no");
    s.cmds(fmt::format(
        "set atom 2 x 1.005 vx {}\nfix 1 all nve/sphere\nthermo 100000\ntimestep {:.17g}\n", v0,
        frac * dtc));
    if (frac > 1.0) {
      // beyond the limit the pair refuses to run, naming it
      EXPECT_LMP_ERROR(
          s, "run 400 post no",
          fmt::format("exceeds the stability limit 2 m\\*/c_v = {:.6g} of the lubricated bridges",
                      dtc));
      continue;
    }
    // the set-up force uses the full-step v0: the first half kick leaves |1 - dt c_v/(2 m*)| v0, 0.02 v0 here
    s.cmd("run 400 post no");
    const double v = s.eval("vx[2]-vx[1]");
    EXPECT_LT(std::fabs(v), 1e-2 * v0) << "dt = " << frac << " x 2 m*/c_v";
    const double gap = s.eval("x[2]-x[1]") - 1.0;
    EXPECT_GT(gap, 0.0);
    EXPECT_LT(gap, hmin);
  }
  // the set-up warning names the limit
  Session s;
  const std::string log = fmt::format("/tmp/gw_viscdt_{}.log", getpid());
  s.cmds(two_grains(1.0 - 1e-9) +
         "pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.0 0.0 gamma 1e-10 volume 1e-3 "
         "viscosity 1.0 "
         "hmin 0.01\nthermo 100000\n");
  s.cmd("log " + log);
  for (double dt : {0.5 * dtc, 0.04 * dtc / 2.0}) {
    s.cmd(fmt::format("timestep {:.17g}", dt));
    s.cmd("run 0 post no");
  }
  s.cmd("log none");
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  std::remove(log.c_str());
  const std::string msg = fmt::format(
      "of the shortest viscous time m*/c_v = {:.6g} of the lubricated bridges", dtc / 2);
  EXPECT_THAT(text.str(), ::testing::HasSubstr(msg));
  EXPECT_THAT(text.str(),
              ::testing::HasSubstr(fmt::format("unstable above 2 m*/c_v = {:.6g}", dtc)));
  // once: only the first run (dt = 0.5 x the limit) warns, the second is below 0.05 m*/c_v
  const auto first = text.str().find(msg);
  EXPECT_EQ(text.str().find(msg, first + 1), std::string::npos);
}

// two types with viscosities 0.1 and 0.4 (h_min given for both): the 1-2 pair lubricates with the
// geometric means, eta = 0.2 and h_min = sqrt(2e-3 x 8e-3) = 4e-3, as the other coefficients mix
TEST(TwoGrains, LubricationMixing)
{
  Session s;
  s.cmds(
      "units lj\natom_style sphere\natom_modify map array sort 0 0\nboundary p p p\ncomm_modify "
      "vel yes\n"
      "region box block -4 4 -4 4 -4 4\ncreate_box 2 box\ncreate_atoms 1 single 0 0 0\n"
      "create_atoms 2 single 0.999999999 0 0\nset atom * diameter 1.0 density 1.0\ntimestep 1e-5\n"
      "pair_style wet/hertz/mindlin\n"
      "pair_coeff 1 1 1e5 0.3 0.0 0.0 gamma 1.0 volume 1e-3 viscosity 0.1 hmin 2e-3\n"
      "pair_coeff 2 2 1e5 0.3 0.0 0.0 gamma 1.0 volume 1e-3 viscosity 0.4 hmin 8e-3\n");
  s.cmd("run 0 post no");
  for (double d : {2e-3, 0.02}) {
    place_moving(s, 1.0 + d, 0.3);
    const double gap = (1.0 + d) - 1.0;
    const double fv = pitois(0.2, RSTAR, 1e-3, std::max(gap, 4e-3), 0.3);
    EXPECT_NEAR(f1(s, 0) - maugis(PI, 1e-3, RSTAR, gap), fv, 1e-12 * fv) << "d " << d;
  }
}

/* ---------------- the model's choices: coulomb contact|total, overlap_cap F0|zero ---------------- */

namespace {

// slide the contact at overlap h (grain 2 spinning about z) until the spring has reached the Coulomb
// cone; returns |F_T| (force on grain 1 along y)
double sliding_force(const std::string &extra, double h, double &fnormal)
{
  Session s;
  s.cmds(two_grains(1.0 - h) +
         "pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.3 0.0 gamma 1.0 volume 1e-3 " +
         extra + "\n");
  s.cmd("set atom 2 omega 0 0 0.2");
  s.cmd("thermo 1000000");
  // spring stiffness K_T a_c, slip R w dt = 1e-6 per step: 4000 steps reach a force of ~ 8 G* a_c 4e-3 > mu F_N
  s.cmd("run 4000 post no");
  fnormal = -f1(s, 0);
  return std::fabs(f1(s, 1));
}

}    // namespace

// The Coulomb bound with a bridge at a contact: coulomb contact slides at mu F_N whatever the bridge,
// coulomb total at mu (F_N - F0), and not at all (|F_T| = 0) when the bridge outpulls the contact force
TEST(TwoGrains, CoulombBoundWithBridge)
{
  const double mu = 0.3, f0 = PI;
  for (double h : {3e-3, 1e-3}) {
    const double fn = KN * std::sqrt(RSTAR * h) * h;    // F_N: 6.0 (> F0) and 1.16 (< F0)
    double fx = 0.0;
    const double ft_contact = sliding_force("", h, fx);
    EXPECT_NEAR(fx, fn - f0, 1e-9 * fn)
        << "h = " << h;    // the grains do not move: no damping, no spin of 1
    EXPECT_NEAR(ft_contact, mu * fn, 1e-9 * fn) << "h = " << h;
    EXPECT_EQ(sliding_force("coulomb contact", h, fx), ft_contact) << "explicit default";
    const double ft_total = sliding_force("coulomb total", h, fx);
    EXPECT_NEAR(ft_total, mu * std::max(0.0, fn - f0), 1e-9 * fn) << "h = " << h;
    if (fn < f0) EXPECT_EQ(ft_total, 0.0);
  }
}

// overlap_cap: the bridge force in overlap is F0 (default) or zero; at positive gaps the two agree
// (the bridge formed at contact in both), and the bridge ruptures at D_rupt in both
TEST(TwoGrains, OverlapCapForce)
{
  Session a, z;
  const std::string coeff =
      "pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.0 0.0 gamma 1.0 volume 1e-3";
  a.cmds(two_grains(1.05) + coeff + "\n");
  z.cmds(two_grains(1.05) + coeff + " overlap_cap zero\n");
  const double f0 = PI;
  for (double h : {1e-6, 1e-4, 1e-3}) {
    place(a, 1.0 - h);
    place(z, 1.0 - h);
    const double hh = 1.0 - (1.0 - h), fel = KN * std::sqrt(RSTAR * hh) * hh;
    EXPECT_NEAR(-f1(a, 0), fel - f0, 1e-12 * f0) << "h = " << h;
    EXPECT_NEAR(-f1(z, 0), fel, 1e-12 * f0) << "h = " << h;
  }
  for (double d : {1e-4, 0.01, 0.05}) {
    place(a, 1.0 + d);
    place(z, 1.0 + d);
    EXPECT_GT(f1(a, 0), 0.0);
    EXPECT_EQ(f1(z, 0), f1(a, 0)) << "d = " << d;
  }
  place(z, 1.0 + 0.1 + 1e-9);
  EXPECT_EQ(f1(z, 0), 0.0);
}

// the tallied energy is the potential of the force with overlap_cap zero (flat bridge potential in
// overlap): -dE/dx2 = F_x on grain 2, in overlap and beyond contact, by central differences
TEST(TwoGrains, OverlapZeroEnergyIsPotentialOfForce)
{
  Session s;
  s.cmds(two_grains(1.0 - 1e-3) +
         "pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.0 0.0 gamma 1.0 volume 1e-3 "
         "overlap_cap zero\n");
  s.cmds("compute pe all pe\nthermo_style custom step pe\n");
  s.cmd("run 0 post no");    // the bridge forms
  auto energy = [&](double x2) {
    place(s, x2);
    return s.eval("pe*atoms");
  };
  for (double x2 : {1.0 - 2e-3, 1.0 - 1e-4, 1.0 + 1e-3, 1.0 + 0.03}) {
    const double e = 1e-7;
    const double dEdx = (energy(x2 + e) - energy(x2 - e)) / (2 * e);
    place(s, x2);
    const double f2 = s.lmp->atom->f[s.lmp->atom->map(2)][0];
    EXPECT_NEAR(-dEdx, f2, 1e-5 * std::max(1.0, std::fabs(f2))) << "x2 = " << x2;
  }
  // in overlap the bridge adds the constant U(0): E = Hertz energy + U(0)
  place(s, 1.0 - 1e-3);
  const double h = 1.0 - (1.0 - 1e-3);
  const double u0 = GranularWet::capillary_energy(PI, 2e-3 / (PI * 0.5), 0.0, 0.1);
  EXPECT_NEAR(s.eval("pe*atoms"), GranularWet::hertz_energy(KN, std::sqrt(RSTAR * h), h) + u0,
              1e-10);
}

// Pairs excluded by special bonds (special_lj = 0, as stock granular styles) get no force: no
// contact force, no bridge, no energy, and compute flow/stress does not count them. This LAMMPS
// build has no atom style with bonds (no MOLECULE package), so the special bits a bonded pair
// carries are set on the neighbour list entry by hand; neigh_modify exclude, which removes a pair
// from the list instead, is checked as the input-level equivalent
TEST(TwoGrains, ExcludedPairsGetNoForce)
{
  const std::string scene = two_grains(1.0 - 1e-3) +
      "pair_style wet/hertz/mindlin\n"
      "pair_coeff * * 1e5 0.3 0.3 0.2 gamma 1 volume 1e-3\n"
      "fix 1 all nve/sphere\n"
      "set atom 2 vy 0.1 omega 0 0 0.2\n"
      "compute fs all flow/stress NULL\n"
      "thermo_style custom step pe c_fs[5]\n";
  {
    Session s;
    s.cmds(scene);
    s.cmd("run 0 post no");
    ASSERT_NE(f1(s, 0), 0.0);    // in contact, with a bridge
    EXPECT_EQ(s.eval("c_fs[5]"), 1.0);
  }
  {
    Session s;
    s.cmds(scene + "group a id 1\ngroup b id 2\nneigh_modify exclude group a b\n");
    s.cmd("run 0 post no");
    for (int k = 0; k < 3; k++) {
      EXPECT_EQ(f1(s, k), 0.0);
      EXPECT_EQ(t1(s, k), 0.0);
    }
    EXPECT_EQ(s.eval("pe"), 0.0);
    EXPECT_EQ(s.eval("c_fs[5]"), 0.0);
  }
  {
    Session s;
    s.cmds(scene);
    s.cmd("run 0 post no");
    auto *lmp = s.lmp;
    LAMMPS_NS::Pair *pair = lmp->force->pair;
    ASSERT_EQ(lmp->force->special_lj[1], 0.0);    // the LAMMPS default: 1-2 pairs excluded
    // mark the pair as 1-2 bonded in the pair's own list
    LAMMPS_NS::NeighList *list = pair->list;
    int marked = 0;
    for (int ii = 0; ii < list->inum; ii++) {
      const int i = list->ilist[ii];
      for (int jj = 0; jj < list->numneigh[i]; jj++) {
        list->firstneigh[i][jj] |= 1 << SBBITS;
        marked++;
      }
    }
    ASSERT_EQ(marked, 1);
    auto force_now = [&]() {
      for (int i = 0; i < lmp->atom->nlocal; i++)
        for (int k = 0; k < 3; k++) lmp->atom->f[i][k] = lmp->atom->torque[i][k] = 0.0;
      pair->compute(1, 0);
    };
    force_now();
    for (int k = 0; k < 3; k++) {
      EXPECT_EQ(f1(s, k), 0.0);
      EXPECT_EQ(t1(s, k), 0.0);
    }
    EXPECT_EQ(pair->eng_vdwl, 0.0);
    double fforce = 1.0;
    EXPECT_EQ(pair->single(0, 1, 1, 1, 0.998001, 1.0, 0.0, fforce), 0.0);
    EXPECT_EQ(fforce, 0.0);
    auto *fs = lmp->modify->get_compute_by_id("fs");
    fs->compute_vector();
    EXPECT_EQ(fs->vector[4], 0.0);    // contacts
    // special_lj 1 for 1-2 pairs: the marked pair is a full contact again
    lmp->force->special_lj[1] = 1.0;
    force_now();
    EXPECT_NE(f1(s, 0), 0.0);
    EXPECT_NE(t1(s, 2), 0.0);
    fs->compute_vector();
    EXPECT_EQ(fs->vector[4], 1.0);
  }
}

// rolling and twisting resistance are contact laws: a bridge between grains apart transmits none.
// Grain 1 spins (rolling and twisting relative to grain 2) in contact, then the pair is pulled apart
// within the rupture distance: the bridge holds, the torques vanish and the springs are cleared (back
// in contact they start again from zero, as a fresh contact does)
TEST(TwoGrains, RollingAndTwistingOnlyInContact)
{
  auto torque = [](Session &s, int id) {
    auto *a = s.lmp->atom;
    const int i = a->map(id);
    return std::array<double, 3>{a->torque[i][0], a->torque[i][1], a->torque[i][2]};
  };
  const std::string coeff = "pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.3 0.1 gamma 1 "
                            "volume 1e-3 rolling sds 1e3 0 0.5 twisting sds 10 0 0.5\n";
  Session s, fresh;
  for (Session *t : {&s, &fresh}) {
    t->cmds(two_grains(0.999) + coeff);
    t->cmd("set atom 1 omega 1 0 2");    // twist about x (the normal), roll about z
  }
  s.cmd("run 50 post no");
  const auto in_contact = torque(s, 1);
  EXPECT_LT(in_contact[0], 0.0);    // twisting resists the spin about the normal
  EXPECT_GT(std::fabs(in_contact[2]), 0.0);
  s.cmd("set atom 2 x 1.02");    // a gap of 0.02 < D_rupt = 0.1
  s.cmd("run 1 post no");
  int dim;
  double *counts = (double *) s.lmp->force->pair->extract("bridge_counts", dim);
  EXPECT_EQ(counts[2], 1.0) << "the bridge beyond contact";
  for (double t : torque(s, 1)) EXPECT_EQ(t, 0.0);
  // back in contact: the torques of a fresh contact (with its first step's spring)
  s.cmd("set atom 2 x 0.999");
  s.cmd("set atom 1 x 0 y 0 z 0");
  s.cmd("run 1 post no");
  fresh.cmd("run 1 post no");
  const auto again = torque(s, 1), first = torque(fresh, 1);
  for (int k = 0; k < 3; k++) EXPECT_NEAR(again[k], first[k], 1e-9 * std::fabs(first[2])) << k;
}
