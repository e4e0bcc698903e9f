// compute wet/liquid: the liquid of pair wet/hertz/mindlin with liquid migration as a global vector
// (total, film, bridge liquid, films' mean and variance, bridges holding liquid, liquid moved, liquid
// come in or gone, moved per unit strain); films set from a total liquid content (doc/compute_wet_liquid.rst).
#include "lmp_session.h"
#include "scenes.h"

#include "atom.h"
#include "compute.h"
#include "force.h"
#include "liquid_migration.h"
#include "modify.h"
#include "pair.h"

#include <cmath>
#include <gmock/gmock.h>
#include <vector>

using namespace gwtest;
using namespace GranularWet;

namespace {

constexpr double VMAX = 2e-3;
const double Q = liquid_quantum(VMAX);

// the compute's vector, 1-based as in an input script (the compute invoked at the last step: thermo)
double c(Session &s, int k)
{
  return s.lmp->modify->get_compute_by_id("liq")->vector[k - 1];
}

const double *pair_liquid(Session &s)
{
  int dim = 0;
  return static_cast<const double *>(s.lmp->force->pair->extract("liquid", dim));
}

// the films by compute property/atom, summed with compute reduce: sum, sum of squares
const char *FILM_SUMS = "compute film all property/atom d_film\n"
                        "compute fsum all reduce sum c_film\ncompute fsq all reduce sumsq c_film\n";

// grain 1 at rest at the origin; grain 2 at y = 0.9 slides past it along x at speed 1 from x = -1
// (a shear of rate 1/0.9 between the two layers: strain = t/0.9); films of 1e-3 each
std::string sliding_pair(const std::string &compute)
{
  return fmt::format(R"(units lj
atom_style sphere
atom_modify map array sort 0 0
boundary f f f
comm_modify vel yes
region box block -4 4 -4 4 -4 4
create_box 1 box
create_atoms 1 single 0 0 0
create_atoms 1 single -1.0 0.9 0
set atom * diameter 1.0 density 1.0
fix liquid all property/atom d_film
set atom * d_film 1e-3
pair_style wet/hertz/mindlin migration d_film draw 0.5
pair_coeff * * 1e5 0.3 0.0 0.0 gamma 1.0 volume {}
group one id 1
group two id 2
fix m1 one move linear 0 0 0
fix m2 two move linear 1 0 0
timestep 1e-4
variable strain equal step*dt/0.9
{}
thermo_style custom step c_liq[1] c_liq[3] c_liq[6] c_liq[7] c_liq[9]
thermo 2000
)",
                     VMAX, compute);
}

}    // namespace

// in a sheared, shaken packing the compute gives the pair's own totals, and the film part, mean and
// variance are those of the films as compute property/atom reads them
TEST(ComputeWetLiquid, ValuesAreThePairsAndTheFilms)
{
  Session s;
  s.cmds(dense_box(3, 3, 3) + migration_coeffs() + FILM_SUMS +
         "compute liq all wet/liquid\n"
         "thermo_style custom step c_liq[1] c_liq[2] c_fsum c_fsq\nthermo 500\n"
         "fix 1 all nve/sphere\nfix 2 all deform 1 xy erate 1.0 remap v\n"
         "velocity all scale 3.0\n");
  s.cmd("run 0 post no");
  const double total0 = c(s, 1);
  s.cmd("run 1500 post no");
  const double *l = pair_liquid(s);
  const double n = s.lmp->atom->natoms;
  for (int k = 0; k < 5; k++) EXPECT_EQ(c(s, k + 1), l[k]) << "value " << k + 1;
  EXPECT_EQ(c(s, 7), l[5]);
  EXPECT_EQ(c(s, 8), l[6]);
  EXPECT_GT(c(s, 7), 0.0) << "no liquid moved: the test would not mean anything";
  EXPECT_NEAR(c(s, 1), total0, 1e-12 * total0);
  EXPECT_NEAR(c(s, 1), c(s, 2) + c(s, 3), 1e-12 * total0);
  const double fsum = s.eval("c_fsum"), fsq = s.eval("c_fsq");
  EXPECT_NEAR(c(s, 2), fsum, 1e-12 * fsum);
  EXPECT_NEAR(c(s, 4), fsum / n, 1e-12 * fsum / n);
  const double var = fsq / n - (fsum / n) * (fsum / n);
  EXPECT_GT(var, 0.0);
  EXPECT_NEAR(c(s, 5), var, 1e-9 * var);
  // every bridge holds at most the pair_coeff volume and at least a quantum
  const double nb = c(s, 6);
  EXPECT_GT(nb, 0.0);
  EXPECT_EQ(nb, std::floor(nb));
  EXPECT_LE(c(s, 3), 1e-3 * nb);
  // liquid put in between runs (the films doubled) is value 8, not migration's
  EXPECT_EQ(c(s, 8), 0.0) << "no liquid came in or went yet";
  const double films = c(s, 2), moved = c(s, 7);
  s.cmds("variable twice atom 2.0*d_film\nset group all d_film v_twice\n");
  s.cmd("run 0 post no");
  EXPECT_NEAR(c(s, 8), films, 1e-12 * films);
  EXPECT_NEAR(c(s, 1), total0 + films, 1e-12 * total0);
  EXPECT_EQ(c(s, 7), moved);
}

// one bridge forms and breaks as grain 2 slides past grain 1: the liquid moved is, by hand, the
// bridge's volume twice (drawn at contact, given back at rupture), and the moved per strain of
// each thermo interval is what moved in it over its strain
TEST(ComputeWetLiquid, MovedPerStrainOfASlidingPair)
{
  Session s;
  s.cmds(sliding_pair("compute liq all wet/liquid strain v_strain"));
  s.cmd("run 0 post no");
  int flag, cols;
  const int index = s.lmp->atom->find_custom("film", flag, cols);
  const quanta_t f1 = to_quanta(s.lmp->atom->dvector[index][s.lmp->atom->map(1)], Q);
  const quanta_t f2 = to_quanta(s.lmp->atom->dvector[index][s.lmp->atom->map(2)], Q);
  const double bridge = to_volume(f1 / 2 + f2 / 2, Q);    // draw 0.5 of each film
  EXPECT_EQ(c(s, 6), 0.0);
  EXPECT_EQ(c(s, 9), 0.0) << "no interval before the first invocation";
  const double dstrain = 2000 * 1e-4 / 0.9;
  double moved = 0.0, by_strain = 0.0, prev = c(s, 7);
  int nonzero = 0, bridged = 0;
  for (int k = 0; k < 10; k++) {
    s.cmd("run 2000 post no");
    const double dm = c(s, 7) - prev;
    prev = c(s, 7);
    EXPECT_NEAR(c(s, 9), dm / dstrain, 1e-9 * bridge / dstrain) << "interval " << k;
    by_strain += c(s, 9) * dstrain;
    moved += dm;
    nonzero += c(s, 9) != 0.0;
    bridged += c(s, 6) == 1.0;
    if (c(s, 6) == 1.0) EXPECT_EQ(c(s, 3), bridge);
    EXPECT_EQ(c(s, 1), to_volume(f1 + f2, Q));
  }
  // contact over |x2| < 0.436 (t in 0.56 .. 1.44), rupture at |x2| = 0.63 (t = 1.63) with the
  // bridge's V^(1/3) = 0.1: formation and rupture in two different intervals, the bridge seen at the
  // six thermo steps t = 0.6 .. 1.6
  EXPECT_EQ(nonzero, 2);
  EXPECT_EQ(bridged, 6);
  EXPECT_NEAR(moved, 2.0 * bridge, 1e-12 * bridge);
  EXPECT_NEAR(by_strain, 2.0 * bridge, 1e-9 * bridge);
  EXPECT_EQ(c(s, 3), 0.0);
  // a pair style made anew (here after another style; or by read_restart) restarts the liquid moved
  // at 0: no interval across it (not a negative rate)
  s.cmd("pair_style zero 2.0");
  s.cmds(fmt::format("pair_style wet/hertz/mindlin migration d_film draw 0.5\n"
                     "pair_coeff * * 1e5 0.3 0.0 0.0 gamma 1.0 volume {}\n",
                     VMAX));
  s.cmd("run 2000 post no");
  EXPECT_EQ(c(s, 7), 0.0);
  EXPECT_EQ(c(s, 9), 0.0);
}

// films from a total liquid content, set before the first run (a bridge draws only when it forms):
// a content w = V_L / V_S as a film proportional to each grain's volume, or the saturation Sw = V_L /
// V_pores of the packing at set-up (grains of density 1: V_S = mass(all)); the total stays the content
// while the packing is sheared
TEST(ComputeWetLiquid, FilmsFromALiquidContent)
{
  const std::string scene = dense_box(3, 3, 3) +
      "fix liquid all property/atom d_film\nvariable vg atom 4.0/3.0*PI*radius^3\n";
  const std::string pair = "pair_style wet/hertz/mindlin migration d_film draw 0.5\n"
                           "pair_coeff * * 1e5 0.3 0.3 0.2 gamma 1.0 volume 1e-3\n"
                           "compute liq all wet/liquid\nthermo_style custom step c_liq[1]\n"
                           "fix 1 all nve/sphere\nfix 2 all deform 1 xy erate 1.0 remap v\n";
  auto solids = [](Session &s) {
    double vs = 0.0;
    for (int i = 0; i < s.lmp->atom->nlocal; i++)
      vs += 4.0 / 3.0 * M_PI * std::pow(s.lmp->atom->radius[i], 3);
    return vs;
  };
  {
    Session s;
    s.cmds(scene +
           "variable w equal 0.004\nvariable film atom v_w*v_vg\n"
           "set group all d_film v_film\n" +
           pair);
    s.cmd("run 0 post no");
    const double vs = solids(s);
    EXPECT_NEAR(c(s, 1), 0.004 * vs, 1e-12 * 0.004 * vs);
    EXPECT_GT(c(s, 3), 0.0) << "the set-up formed bridges from the films";
    s.cmd("run 500 post no");
    EXPECT_NEAR(c(s, 1), 0.004 * vs, 1e-12 * 0.004 * vs);
  }
  {
    Session s;
    s.cmds(scene +
           "variable sw equal 0.01\nvariable vs equal mass(all)\n"
           "variable film atom v_sw*(vol-v_vs)/v_vs*v_vg\nset group all d_film v_film\n" +
           pair);
    s.cmd("run 0 post no");
    const double pores = s.eval("vol") - solids(s);
    EXPECT_NEAR(c(s, 1), 0.01 * pores, 1e-12 * 0.01 * pores);
    EXPECT_GT(c(s, 3), 0.0);
  }
}

TEST(ComputeWetLiquid, Errors)
{
  const std::string wet = "pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.0 0.0 gamma 1.0 "
                          "volume 1e-3\n";
  {
    Session s;
    s.cmds(two_grains(1.05));
    EXPECT_LMP_ERROR(s, "group one id 1\ncompute liq one wet/liquid\n", "group must be all");
    EXPECT_LMP_ERROR(s, "compute liq all wet/liquid strain\n",
                     "strain needs an equal-style variable");
    EXPECT_LMP_ERROR(s, "compute liq all wet/liquid strain 0.5\n",
                     "strain takes an equal-style variable as v_name .*got 0.5");
    EXPECT_LMP_ERROR(s, "compute liq all wet/liquid every 2\n",
                     "unknown keyword every \\(allowed: strain v_name\\)");
  }
  auto run_error = [&](const std::string &pair, const std::string &compute) {
    Session s;
    s.cmds(two_grains(1.05) + pair + "fix liquid all property/atom d_film\n");
    return error_of(s, compute + "thermo_style custom step c_liq[1]\nrun 0 post no\n");
  };
  EXPECT_THAT(run_error(wet, "compute liq all wet/liquid\n"),
              ::testing::ContainsRegex("Compute wet/liquid needs liquid migration: pair style "
                                       "wet/hertz/mindlin migration d_name"));
  EXPECT_THAT(run_error("pair_style zero 2.0\npair_coeff * *\n", "compute liq all wet/liquid\n"),
              ::testing::ContainsRegex("Compute wet/liquid requires pair style wet/hertz/mindlin "
                                       "\\(alone or as one sub-style of pair hybrid\\), got zero"));
  const std::string two_subs =
      "pair_style hybrid/overlay wet/hertz/mindlin wet/hertz/mindlin\n"
      "pair_coeff * * wet/hertz/mindlin 1 1e5 0.3 0.0 0.0 gamma 1.0 volume 1e-3\n"
      "pair_coeff * * wet/hertz/mindlin 2 1e5 0.3 0.0 0.0\n";
  EXPECT_THAT(run_error(two_subs, "compute liq all wet/liquid\n"),
              ::testing::ContainsRegex("more than one wet/hertz/mindlin sub-style"));
  const std::string migp = "pair_style wet/hertz/mindlin migration d_film\npair_coeff * * 1e5 0.3 "
                           "0.0 0.0 gamma 1.0 volume 1e-3\n";
  EXPECT_THAT(run_error(migp, "compute liq all wet/liquid strain v_none\n"),
              ::testing::ContainsRegex("strain variable none does not exist"));
  EXPECT_THAT(run_error(migp, "variable a atom x\ncompute liq all wet/liquid strain v_a\n"),
              ::testing::ContainsRegex("strain variable a must be equal-style"));
  // under pair hybrid/overlay the compute reads its one wet/hertz/mindlin sub-style
  Session h;
  h.cmds(two_grains(1.0 - 1e-6) +
         "fix liquid all property/atom d_film\nset atom * d_film 1e-3\n"
         "pair_style hybrid/overlay wet/hertz/mindlin migration d_film zero 2.0\n"
         "pair_coeff * * wet/hertz/mindlin 1e5 0.3 0.0 0.0 gamma 1.0 volume 1e-3\n"
         "pair_coeff * * zero\ncompute liq all wet/liquid\n"
         "thermo_style custom step c_liq[1] c_liq[3] c_liq[6]\n");
  h.cmd("run 0 post no");
  EXPECT_EQ(c(h, 6), 1.0);
  EXPECT_NEAR(c(h, 1), 2e-3, 1e-15);
  EXPECT_NEAR(c(h, 3), 1e-3, 1e-15);
}
