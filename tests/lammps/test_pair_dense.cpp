// Dense sheared packings: dry limit against stock pair granular, newton on/off, force = -dE/dx.
#include "lmp_session.h"
#include "scenes.h"

#include "contact_batch.h"

#include "atom.h"
#include "compute.h"
#include "integrate.h"
#include "modify.h"
#include "timer.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <gmock/gmock.h>

using namespace gwtest;

namespace {

// restitution coefficient e -> LAMMPS's tsuji damping prefactor; ours is zeta = that / sqrt(6)
double tsuji(double e)
{
  return 1.2728 - 4.2783 * e + 11.087 * e * e - 22.348 * std::pow(e, 3) + 27.467 * std::pow(e, 4) -
      18.022 * std::pow(e, 5) + 4.8218 * std::pow(e, 6);
}

struct Diff {
  double force = 0.0, torque = 0.0;    // max deviation relative to the largest value
  double fmax = 0.0;
};

// largest deviation of forces and torques of b from a, matched by tag
Diff compare(Session &a, Session &b)
{
  auto *A = a.lmp->atom, *B = b.lmp->atom;
  Diff d;
  double tmax = 0.0, df = 0.0, dtq = 0.0;
  for (int i = 0; i < A->nlocal; i++) {
    const int j = B->map(A->tag[i]);
    for (int k = 0; k < 3; k++) {
      d.fmax = std::max(d.fmax, std::fabs(A->f[i][k]));
      tmax = std::max(tmax, std::fabs(A->torque[i][k]));
      df = std::max(df, std::fabs(A->f[i][k] - B->f[j][k]));
      dtq = std::max(dtq, std::fabs(A->torque[i][k] - B->torque[j][k]));
    }
  }
  d.force = df / d.fmax;
  d.torque = tmax > 0 ? dtq / tmax : dtq;
  return d;
}

// copy the state of a into b so that two codes stay on one trajectory (round-off cannot grow)
void sync(Session &a, Session &b)
{
  auto *A = a.lmp->atom, *B = b.lmp->atom;
  for (int i = 0; i < A->nlocal; i++) {
    const int j = B->map(A->tag[i]);
    for (int k = 0; k < 3; k++) {
      B->x[j][k] = A->x[i][k];
      B->v[j][k] = A->v[i][k];
      B->omega[j][k] = A->omega[i][k];
    }
  }
}

// one run of n steps driven step by step (as the run command does, without its per-call setup)
void begin_run(Session &s, int n)
{
  auto *u = s.lmp->update;
  u->whichflag = 1;
  u->nsteps = n;
  u->beginstep = u->firststep = u->ntimestep;
  u->endstep = u->laststep = u->ntimestep + n;
  s.lmp->init();
  s.lmp->timer->init();
  s.lmp->timer->barrier_start();
  u->integrate->setup(1);
}

void end_run(Session &s)
{
  auto *u = s.lmp->update;
  s.lmp->timer->barrier_stop();
  u->integrate->cleanup();
  u->whichflag = 0;
  u->firststep = u->laststep = 0;
  u->beginstep = u->endstep = 0;
}

// steps both sessions one step at a time inside one run; returns the worst deviation seen
Diff lockstep(Session &a, Session &b, int nsteps)
{
  Diff worst;
  begin_run(a, nsteps);
  begin_run(b, nsteps);
  for (int n = 0; n < nsteps; n++) {
    a.lmp->update->integrate->run(1);
    b.lmp->update->integrate->run(1);
    const Diff d = compare(a, b);
    worst.force = std::max(worst.force, d.force);
    worst.torque = std::max(worst.torque, d.torque);
    worst.fmax = std::max(worst.fmax, d.fmax);
    sync(a, b);
  }
  end_run(a);
  end_run(b);
  return worst;
}

// rows of a local compute (e.g. compute pair/local), computed now
std::vector<std::vector<double>> local_rows(Session &s, const std::string &id)
{
  auto *c = s.lmp->modify->get_compute_by_id(id);
  c->compute_local();
  std::vector<std::vector<double>> rows;
  for (int r = 0; r < c->size_local_rows; r++) {
    if (c->size_local_cols == 0)
      rows.push_back({c->vector_local[r]});
    else
      rows.emplace_back(c->array_local[r], c->array_local[r] + c->size_local_cols);
  }
  return rows;
}

const char *SHEAR =
    "fix 1 all nve/sphere\nfix 2 all deform 1 xy erate 0.5 remap v\nthermo 1000000\n";

// the same sheared scene in two sessions with different pair commands (then the extra commands),
// stepped together: forces and torques must agree to 1e-10 relative
Diff expect_same_forces(Session &a, Session &b, const std::string &scene, const std::string &pair_a,
                        const std::string &pair_b, int nsteps, const std::string &extra = "")
{
  for (auto [s, pair] : {std::pair<Session *, const std::string *>{&a, &pair_a}, {&b, &pair_b}}) {
    s->cmds(scene);
    s->cmds(*pair);
    s->cmds(extra + SHEAR);
  }
  const Diff d = lockstep(a, b, nsteps);
  EXPECT_LT(d.force, 1e-10);
  EXPECT_LT(d.torque, 1e-10);
  EXPECT_GT(d.fmax, 0.0);
  return d;
}

}    // namespace

// the dry limit equals stock pair granular (hertz/material, mindlin_rescale, tsuji, limit_damping)
TEST(Dense, DryLimitMatchesStockGranular)
{
  const double e = 0.5, xt = 0.5;
  Session stock, ours;
  expect_same_forces(
      stock, ours, dense_box(10, 10, 10),
      fmt::format("pair_style granular\npair_coeff * * hertz/material 1e5 {} 0.3 tangential "
                  "mindlin_rescale NULL {} 0.3 damping tsuji limit_damping",
                  e, xt),
      fmt::format("pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.3 {:.17g} damp_t {}\n",
                  tsuji(e) / std::sqrt(6.0), xt),
      400);
  ASSERT_EQ(stock.lmp->atom->natoms, 4000);
  // count sliding contacts at the end to be sure the test exercised the Coulomb limit
  ours.cmd("compute pl all pair/local p1 p3");
  ours.cmd("run 0 post no");
  int sliding = 0, contacts = 0;
  for (const auto &row : local_rows(ours, "pl"))
    if (row[0] > 0.0) {
      contacts++;
      if (row[1] >= 0.3 * row[0] * (1 - 1e-9)) sliding++;
    }
  EXPECT_GT(contacts, 8000);
  EXPECT_GT(sliding, 10) << "no sliding contact: the Coulomb limit was not exercised";
}

// rolling sds and twisting sds (the sub-models of stock pair granular of the same names) with the
// dry contact law: forces and torques equal stock's, newton on and off; twisting contacts reach their
// slider (mu_twist N) within the run
static const char *ROLL_TWIST = " rolling sds 2e4 5.0 0.05 twisting sds 200 0.5 0.05";
// within one neighbour list: at a rebuild stock pair granular flips the sign of the rolling and
// twisting histories of a pair whose storage moves to the other grain (its default transfer
// factor -1), which ours keeps (they are the same seen from either grain: rolling_law.h,
// test_rolling_law.cpp). Ours across rebuilds, migration and restarts: the newton, MPI and restart
// tests of rolling
static const char *NO_REBUILD = "neighbor 0.4 bin\nneigh_modify delay 0 every 1000 check no\n";

static void rolling_twisting_match_stock(const std::string &newton)
{
  const double e = 0.5, xt = 0.5;
  Session stock, ours;
  expect_same_forces(
      stock, ours, "newton " + newton + "\n" + dense_box(6, 6, 6),
      fmt::format("pair_style granular\npair_coeff * * hertz/material 1e5 {} 0.3 tangential "
                  "mindlin_rescale NULL {} 0.3 damping tsuji limit_damping{}",
                  e, xt, ROLL_TWIST),
      fmt::format("pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.3 {:.17g} damp_t {}{}\n",
                  tsuji(e) / std::sqrt(6.0), xt, ROLL_TWIST),
      400, NO_REBUILD);
  // the rolling and twisting torques act: without them the torques differ
  Session plain;
  plain.cmds("newton " + newton + "\n" + dense_box(6, 6, 6));
  plain.cmds(fmt::format("pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.3 {:.17g} damp_t "
                         "{}\n",
                         tsuji(e) / std::sqrt(6.0), xt));
  plain.cmds(std::string(NO_REBUILD) + SHEAR);
  sync(ours, plain);
  plain.cmd("run 0 post no");
  ours.cmd("run 0 post no");
  EXPECT_GT(compare(ours, plain).torque, 1e-3);
  // single(): normal force and twisting torque of each contact
  ours.cmd("compute pl all pair/local p1 p18");
  ours.cmd("run 0 post no");
  int sliding = 0;
  for (const auto &row : local_rows(ours, "pl"))
    if (row[0] > 0.0 && std::fabs(row[1]) >= 0.05 * row[0] * (1 - 1e-9)) sliding++;
  EXPECT_GT(sliding, 10) << "no twisting contact at its slider";
  // single()'s energy (with the rolling and twisting springs) summed over the pairs is the pair's
  // energy of the same step (the kernel's; the energy balance test shows that it holds the springs)
  ours.cmd("compute pe all pair/local eng");
  ours.cmd("compute spe all reduce sum c_pe inputs local");
  ours.cmd("compute ppe all pe pair");
  ours.cmd("thermo_style custom step c_spe c_ppe");
  ours.cmd("run 0 post no");
  EXPECT_NEAR(ours.eval("c_spe"), ours.eval("c_ppe"), 1e-10 * std::fabs(ours.eval("c_ppe")));
}

TEST(Dense, RollingTwistingMatchStockGranular)
{
  rolling_twisting_match_stock("on");
}

TEST(Dense, RollingTwistingMatchStockGranularNewtonOff)
{
  rolling_twisting_match_stock("off");
}

// two materials (per-type E, nu, mu): the kernel's per-contact parameters instead of the one-type
// fast path. Stock granular mixes the Mindlin stiffness of unlike grains from the mixed E* and a
// geometric-mean nu, ours with the exact two-material G*: stock gets the 1-2 pair explicitly, with
// the E*, G* and mu that ours derives
TEST(Dense, TwoMaterialsMatchStockGranular)
{
  const double e = 0.5, xt = 0.5;
  const double E1 = 1e5, nu1 = 0.3, mu1 = 0.3, E2 = 3e5, nu2 = 0.2, mu2 = 0.5;
  const double estar = 1.0 / ((1 - nu1 * nu1) / E1 + (1 - nu2 * nu2) / E2);
  const double gstar = 1.0 / (2 * (2 - nu1) * (1 + nu1) / E1 + 2 * (2 - nu2) * (1 + nu2) / E2);
  const double nu12 = 0.25, E12 = 2 * (1 - nu12 * nu12) * estar;    // stock: E* = E/(2(1-nu^2))
  Session stock, ours;
  const char *tail = "damping tsuji limit_damping\n";
  const double zeta = tsuji(e) / std::sqrt(6.0);
  expect_same_forces(
      stock, ours, dense_box(6, 6, 6, 4128, 2),
      fmt::format("pair_style granular\n"
                  "pair_coeff 1 1 hertz/material {} {} {} tangential mindlin_rescale NULL {} {} {}"
                  "pair_coeff 2 2 hertz/material {} {} {} tangential mindlin_rescale NULL {} {} {}"
                  "pair_coeff 1 2 hertz/material {:.17g} {} {} tangential mindlin_rescale {:.17g} "
                  "{} {:.17g} {}",
                  E1, e, nu1, xt, mu1, tail, E2, e, nu2, xt, mu2, tail, E12, e, nu12, 8 * gstar, xt,
                  std::sqrt(mu1 * mu2), tail),
      fmt::format("pair_style wet/hertz/mindlin\npair_coeff 1 1 {} {} {} {:.17g} damp_t {}\n"
                  "pair_coeff 2 2 {} {} {} {:.17g} damp_t {}\n",
                  E1, nu1, mu1, zeta, xt, E2, nu2, mu2, zeta, xt),
      300, "group two type 2\n");
  EXPECT_GT(ours.eval("count(two)"), 300.0);
  EXPECT_LT(ours.eval("count(two)"), 564.0);
}

// contacts with frozen grains (fix freeze): the damping uses the mass of the moving grain, as stock
TEST(Dense, FrozenGrainsMatchStockGranular)
{
  const double e = 0.3;
  const std::string freeze =
      "region low block INF INF INF 2.0 INF INF units box\ngroup low region low\n"
      "fix 0 low freeze\n";
  Session stock, ours;
  expect_same_forces(
      stock, ours, dense_box(6, 6, 6),
      fmt::format("pair_style granular\npair_coeff * * hertz/material 1e5 {} 0.3 tangential "
                  "mindlin_rescale NULL 0.0 0.3 damping tsuji limit_damping",
                  e),
      fmt::format("pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.3 {:.17g}\n",
                  tsuji(e) / std::sqrt(6.0)),
      200, freeze);
  EXPECT_GT(ours.eval("count(low)"), 50.0);
}

// the contact-law-identical dry style with a liquid-free pair_coeff and damping off still agrees:
// the dry/no-damping kernel against stock with damping none
TEST(Dense, DryUndampedMatchesStock)
{
  Session stock, ours;
  expect_same_forces(
      stock, ours, dense_box(6, 6, 6),
      "pair_style granular\npair_coeff * * hertz/material 1e5 0.0 0.3 tangential mindlin_rescale "
      "NULL 0.0 0.4 damping velocity",
      "pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.4 0.0\n", 200);
}

static void newton_on_off_identical(const std::string &coeffs)
{
  Session on, off;
  on.cmds("newton on\n" + dense_box(6, 6, 6) + coeffs + SHEAR);
  off.cmds("newton off\n" + dense_box(6, 6, 6) + coeffs + SHEAR);
  const Diff d = lockstep(on, off, 300);
  EXPECT_LT(d.force, 1e-10);
  EXPECT_LT(d.torque, 1e-10);
  // same bridges and virial
  for (Session *s : {&on, &off})
    s->cmds("compute pl all pair/local p5\ncompute nb all reduce sum c_pl inputs local\n"
            "compute p all pressure NULL pair\nthermo_style custom step c_nb c_p[1] c_p[2] "
            "c_p[4]\nrun 0 post no\n");
  EXPECT_GT(on.eval("c_nb"), 0.0);
  EXPECT_EQ(on.eval("c_nb"), off.eval("c_nb"));
  for (const char *c : {"c_p[1]", "c_p[2]", "c_p[4]"})
    EXPECT_NEAR(on.eval(c), off.eval(c), 1e-12 * std::fabs(on.eval("c_p[1]"))) << c;
}

TEST(Dense, NewtonOnOffIdenticalWet)
{
  newton_on_off_identical(wet_coeffs());
}

// lubricated bridges (normal, and normal + tangential: the kernel's WET levels 2 and 3)
TEST(Dense, NewtonOnOffIdenticalViscous)
{
  newton_on_off_identical(wet_coeffs("viscosity 0.05"));
}
// rolling and twisting with the bridges, across neighbour list rebuilds
TEST(Dense, NewtonOnOffIdenticalRolling)
{
  newton_on_off_identical(wet_coeffs("rolling sds 2e4 5.0 0.05 twisting marshall damp_t 0.5"));
}

TEST(Dense, NewtonOnOffIdenticalViscousTangential)
{
  newton_on_off_identical(wet_coeffs("viscosity 0.05 visc_t yes"));
}

// the AVX2 and AVX-512 batch loops and the portable one compute the same law (round-off apart), wet,
// with friction, damping and tangential damping
static void simd_against_portable(const char *isa, const std::string &extra = "")
{
  Session fast, portable;
  const std::string coeff =
      "pair_coeff * * 1e5 0.3 0.3 0.2 damp_t 0.5 gamma 1.0 volume 1e-3 " + extra + "\n";
  const Diff d =
      expect_same_forces(fast, portable, dense_box(6, 6, 6),
                         fmt::format("pair_style wet/hertz/mindlin simd {}\n", isa) + coeff,
                         "pair_style wet/hertz/mindlin simd no\n" + coeff, 300);
  // FMA rounds differently: bit-identical forces would mean that the simd keyword did not take effect
  EXPECT_GT(d.force, 0.0);
}

TEST(Dense, Avx2AndPortableLoopsAgree)
{
  if (!GranularWet::cpu_has(GranularWet::Simd::AVX2)) GTEST_SKIP() << "CPU without AVX2/FMA";
  simd_against_portable("avx2");
}

TEST(Dense, Avx2AndPortableLoopsAgreeViscous)
{
  if (!GranularWet::cpu_has(GranularWet::Simd::AVX2)) GTEST_SKIP() << "CPU without AVX2/FMA";
  simd_against_portable("avx2", "viscosity 0.05");
  simd_against_portable("avx2", "viscosity 0.05 visc_t yes hmin 2e-3");
}

TEST(Dense, Avx512AndPortableLoopsAgree)
{
  if (!GranularWet::cpu_has(GranularWet::Simd::AVX512)) GTEST_SKIP() << "CPU without AVX-512";
  simd_against_portable("avx512");
}

// force = -dE/dx of the tallied energy (elastic + capillary, frozen history) at zero velocity,
// with bridges in contact and beyond contact
static void force_is_minus_gradient_of_energy(const std::string &coeffs)
{
  Session s;
  s.cmds(dense_box(3, 3, 3) + coeffs);
  s.cmd("velocity all set 0 0 0");
  s.cmd("run 0 post no");    // bridges form at the contacts
  // open some contacts: their bridges live on beyond contact
  s.cmd("change_box all x scale 1.02 y scale 1.02 z scale 1.02 remap");
  s.cmd("compute pl all pair/local p5 p9");
  s.cmds("fix nd all numdiff 1 1e-6\nvariable df atom "
         "\"(fx-f_nd[1])^2+(fy-f_nd[2])^2+(fz-f_nd[3])^2\"\n"
         "variable ff atom fx^2+fy^2+fz^2\ncompute sdf all reduce sum v_df\ncompute sff all reduce "
         "sum v_ff\n"
         "thermo_style custom step pe c_sdf c_sff\nthermo 1\n");
  s.cmd("run 2 post no");
  int bridges = 0, open = 0;
  for (const auto &row : local_rows(s, "pl")) {
    bridges += row[0] > 0.5;
    open += row[0] > 0.5 && row[1] < 0.5;
  }
  EXPECT_GT(open, 10) << "no bridge beyond contact: the test would not check the bridge energy";
  EXPECT_GT(bridges, open);
  EXPECT_LT(std::sqrt(s.eval("c_sdf") / s.eval("c_sff")), 1e-6);
}

TEST(Dense, ForceIsMinusGradientOfEnergy)
{
  force_is_minus_gradient_of_energy(wet_coeffs());
}

// with no bridge force in overlap the tallied bridge potential is flat there (U(0)): still -dE/dx
TEST(Dense, ForceIsMinusGradientOfEnergyOverlapZero)
{
  force_is_minus_gradient_of_energy(wet_coeffs("overlap_cap zero"));
}

// the defaults of the model's choices: the keywords given explicitly change no bit of a sheared wet
// run (with lubrication, so that every WET level's kernel is the one compared); each other choice does
// change the forces, which shows the comparison can fail
TEST(Dense, DefaultChoicesAreTheImplicitOnes)
{
  for (const std::string visc : {"", "viscosity 0.05 visc_t yes"}) {
    Session a, b;
    const Diff same = expect_same_forces(a, b, dense_box(5, 5, 5), wet_coeffs(visc),
                                         wet_coeffs(visc + " coulomb contact overlap_cap F0"), 200);
    EXPECT_EQ(same.force, 0.0) << visc;
    EXPECT_EQ(same.torque, 0.0) << visc;
  }
  for (const std::string choice : {"coulomb total", "overlap_cap zero"}) {
    Session a, b;
    for (Session *s : {&a, &b}) s->cmds(dense_box(5, 5, 5));
    a.cmds(wet_coeffs() + SHEAR);
    b.cmds(wet_coeffs(choice) + SHEAR);
    const Diff d = lockstep(a, b, 50);
    EXPECT_GT(d.force + d.torque, 1e-6) << choice << " does not change the forces";
  }
}

// two atom types with the same coefficients run the kernel's per-contact gather of the parameters
// (one type: set once for all lanes); with the non-default choices both give the same forces
TEST(Dense, ChoicesGatheredPerContactWithTwoTypes)
{
  for (const std::string choice :
       {"coulomb total", "overlap_cap zero", "coulomb total overlap_cap zero"}) {
    Session one, two;
    one.cmds(dense_box(5, 5, 5) + wet_coeffs(choice) + SHEAR);
    two.cmds(dense_box(5, 5, 5, 4128, 2) + wet_coeffs(choice) + SHEAR);
    two.cmd("group t2 type 2");
    EXPECT_GT(two.eval("count(t2)"), 100.0);    // both types present
    const Diff d = lockstep(one, two, 100);
    EXPECT_LT(d.force, 1e-14) << choice;
    EXPECT_LT(d.torque, 1e-14) << choice;
  }
}
