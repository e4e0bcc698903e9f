// Liquid migration of pair wet/hertz/mindlin (pair_style ... migration d_film): bridges draw their
// liquid from the two grains' films at formation and return it at rupture (liquid_migration.h's
// rules), each bridge with its own volume; film + bridge liquid is conserved exactly.
#include "history_probe.h"
#include "lmp_session.h"
#include "scenes.h"

#include "atom.h"
#include "capillary_law.h"
#include "force.h"
#include "liquid_migration.h"
#include "pair.h"

#include <cmath>
#include <cstdio>
#include <gmock/gmock.h>
#include <map>
#include <unistd.h>

using namespace gwtest;
using namespace GranularWet;

namespace {

constexpr double VMAX = 2e-3;
const double Q = liquid_quantum(VMAX);    // the pair's quantum: the largest bridge volume 2^-42

// grains of diameter 1 at x = 0, x1, x2 (three if x2 > 0), films given in quanta of Q
std::string grains(double x1, double x2, quanta_t f1, quanta_t f2, quanta_t f3,
                   const std::string &style = "draw 0.5")
{
  std::string s = fmt::format(R"(units lj
atom_style sphere
atom_modify map array sort 0 0
boundary f f f
comm_modify vel yes
region box block -2 6 -2 2 -2 2
create_box 1 box
create_atoms 1 single 0 0 0
create_atoms 1 single {:.17g} 0 0
)",
                              x1);
  if (x2 > 0.0) s += fmt::format("create_atoms 1 single {:.17g} 0 0\n", x2);
  s += "set atom * diameter 1.0 density 1.0\nfix liquid all property/atom d_film\n";
  s += fmt::format("set atom 1 d_film {:.17g}\nset atom 2 d_film {:.17g}\n", to_volume(f1, Q),
                   to_volume(f2, Q));
  if (x2 > 0.0) s += fmt::format("set atom 3 d_film {:.17g}\n", to_volume(f3, Q));
  s += "pair_style wet/hertz/mindlin migration d_film " + style + "\n" +
      fmt::format("pair_coeff * * 1e5 0.3 0.0 0.0 gamma 1.0 volume {}\ntimestep 1e-5\n", VMAX);
  return s;
}

quanta_t film(Session &s, int tag)
{
  int flag, cols;
  const int index = s.lmp->atom->find_custom("film", flag, cols);
  return to_quanta(s.lmp->atom->dvector[index][s.lmp->atom->map(tag)], Q);
}

// total, film, bridge liquid (in quanta), film mean and variance, liquid moved, liquid come in or
// gone other than by migration
std::array<double, 7> liquid(Session &s)
{
  int dim = 0;
  const auto *l = (const double *) s.lmp->force->pair->extract("liquid", dim);
  return {l[0], l[1], l[2], l[3], l[4], l[5], l[6]};
}

void place(Session &s, int tag, double x)
{
  s.cmd(fmt::format("set atom {} x {:.17g}", tag, x));
  s.cmd("run 0 post no");
}

// the force on grain 1 along x
double f1(Session &s)
{
  return s.lmp->atom->f[s.lmp->atom->map(1)][0];
}

}    // namespace

// two grains: at contact the bridge takes half of each film (draw 0.5), its force and rupture follow
// its own volume (Maugis with V = the bridge's), and at rupture it gives its liquid back in halves,
// the odd quantum to the grain of the smaller ID
TEST(Migration, TwoGrainsFormAndBreak)
{
  const quanta_t a = 3 * (quanta_t(1) << 40) + 7, b = (quanta_t(1) << 40) + 4;    // ~1.5, 0.5 mL
  Session s;
  s.cmds(grains(1.05, 0.0, a, b, 0));
  s.cmd("run 0 post no");
  EXPECT_EQ(film(s, 1), a);
  EXPECT_EQ(film(s, 2), b);
  EXPECT_EQ(liquid(s)[2], 0.0);
  place(s, 2, 1.0 - 1e-6);    // contact: the bridge forms
  const quanta_t bridge = a / 2 + b / 2;
  EXPECT_EQ(film(s, 1), a - a / 2);
  EXPECT_EQ(film(s, 2), b - b / 2);
  EXPECT_EQ(liquid(s)[2], to_volume(bridge, Q));
  EXPECT_EQ(liquid(s)[0], to_volume(a + b, Q));
  const double vb = to_volume(bridge, Q);
  const MaugisLaw law = MaugisLaw::make(1.0, vb, 0.0, 0.5, 0.5);
  const double drupt = capillary_rupture_distance(RUPTURE_LIAN, vb, 0.0, 0.5, 0.5);
  for (double frac : {0.01, 0.5, 0.99}) {
    place(s, 2, 1.0 + frac * drupt);
    const double d = s.lmp->atom->x[s.lmp->atom->map(2)][0] - 1.0;
    EXPECT_NEAR(f1(s), law.force(d), 1e-12 * law.force(0.0)) << frac;
  }
  EXPECT_EQ(liquid(s)[2], to_volume(bridge, Q)) << "the bridge holds below its D";
  place(s, 2, 1.0 + 1.01 * drupt);
  EXPECT_EQ(f1(s), 0.0);
  EXPECT_EQ(liquid(s)[2], 0.0);
  const quanta_t half = bridge / 2, odd = bridge - 2 * half;
  EXPECT_EQ(film(s, 1), a - a / 2 + half + odd);
  EXPECT_EQ(film(s, 2), b - b / 2 + half);
  EXPECT_EQ(liquid(s)[0], to_volume(a + b, Q));
  EXPECT_GT(liquid(s)[5], 0.0);
}

// a bridge never holds more than the pair_coeff volume (the shares are scaled down together) and none
// forms below vmin (the contact stays dry: no capillary force)
TEST(Migration, LargestAndSmallestBridge)
{
  const quanta_t big = 3 * (quanta_t(1) << 42);    // 3 VMAX each: draw 1 would give 6 VMAX
  {
    Session s;
    s.cmds(grains(1.05, 0.0, big, big / 3, 0, "draw 1"));
    place(s, 2, 1.0 - 1e-6);
    const LiquidShares sh = capped_shares(big, big / 3, to_quanta(VMAX, Q));
    EXPECT_EQ(liquid(s)[2], to_volume(sh.i + sh.j, Q));
    EXPECT_LE(liquid(s)[2], VMAX);
    EXPECT_EQ(film(s, 1), big - sh.i);
    EXPECT_EQ(liquid(s)[0], to_volume(big + big / 3, Q));
  }
  {
    Session s;
    s.cmds(grains(1.05, 0.0, 1000, 1000, 0, "draw 1 vmin 1e-4"));
    place(s, 2, 1.0 - 1e-6);
    EXPECT_EQ(liquid(s)[2], 0.0);
    EXPECT_EQ(film(s, 1), 1000);
    // the contact has no bridge: Hertz alone pushes grain 1 to -x
    EXPECT_LT(f1(s), 0.0);
    place(s, 2, 1.0 + 1e-3);
    EXPECT_EQ(f1(s), 0.0);
  }
}

// three grains: grain 2 touches 1 and 3 in the same step, and its film is shared equally between the
// two new bridges (not by who comes first); then the 1-2 bridge breaks and gives its liquid back in
// halves: grain 1's to its film, grain 2's to its film (spread 0) or on to its 2-3 bridge (spread 1)
TEST(Migration, ThreeGrainsShareAndPassOn)
{
  const quanta_t f2q = (quanta_t(1) << 40) + 5;
  for (double spread : {0.0, 1.0}) {
    Session s;
    s.cmds(grains(1.05, 2.1, 0, f2q, 0, fmt::format("draw 1 spread {}", spread)));
    s.cmd("run 0 post no");
    s.cmd("set atom 1 x 0.050001");
    place(s, 3, 2.05 - 1e-6);    // grain 2 at 1.05 touches 1 and 3 at once
    const quanta_t each = formation_offer(f2q, 2, 1.0);
    EXPECT_EQ(each, f2q / 2);
    EXPECT_EQ(liquid(s)[2], to_volume(2 * each, Q));
    EXPECT_EQ(film(s, 2), f2q - 2 * each);
    EXPECT_EQ(film(s, 1), 0);
    EXPECT_EQ(film(s, 3), 0);
    // the 1-2 bridge breaks (grain 1 pulled away beyond its D)
    place(s, 1, 0.05 - 0.2);
    const LiquidShares back = rupture_shares(each, 1, 2);
    EXPECT_EQ(film(s, 1), back.i);
    if (spread == 0.0) {
      EXPECT_EQ(film(s, 2), f2q - 2 * each + back.j);
      EXPECT_EQ(liquid(s)[2], to_volume(each, Q));
    } else {
      EXPECT_EQ(film(s, 2), f2q - 2 * each);
      EXPECT_EQ(liquid(s)[2], to_volume(each + back.j, Q)) << "grain 2's half on to bridge 2-3";
    }
    EXPECT_EQ(film(s, 3), 0);
    EXPECT_EQ(liquid(s)[0], to_volume(f2q, Q));
  }
}

namespace {

// the films by atom ID, in quanta of the scene's quantum (the largest bridge 1e-3)
std::map<int, quanta_t> films(Session &s)
{
  int flag, cols;
  const int index = s.lmp->atom->find_custom("film", flag, cols);
  std::map<int, quanta_t> m;
  for (int i = 0; i < s.lmp->atom->nlocal; i++)
    m[s.lmp->atom->tag[i]] = to_quanta(s.lmp->atom->dvector[index][i], liquid_quantum(1e-3));
  return m;
}

const char *SHEARED =
    "fix 1 all nve/sphere\nfix 2 all deform 1 xy erate 1.0 remap v flip yes\nthermo 1000000\n";

}    // namespace

// a sheared, shaken wet packing (newton on and off: with newton off the pairs across the periodic
// boundaries are computed twice, once from each grain): neighbour list rebuilds, a flip of the box at
// strain 0.5, bridges forming and breaking; film + bridge liquid the same to the quantum at every
// check, films never negative, and a restart in the middle continues with the same films
class MigrationNewton : public ::testing::TestWithParam<const char *> {};

TEST_P(MigrationNewton, ConservedInAShearedPackingWithFlipAndRestart)
{
  const std::string file = fmt::format("/tmp/gw_migration_{}.restart", getpid());
  const double q = liquid_quantum(1e-3);
  Session a;
  a.cmds(std::string("newton ") + GetParam() + "\n" + dense_box(4, 4, 4) + migration_coeffs() +
         SHEARED);
  a.cmd("run 0 post no");
  const auto l0 = liquid(a);
  ASSERT_GT(l0[2], 0.0) << "no bridge formed";
  const quanta_t total = to_quanta(l0[0], q);
  EXPECT_EQ(to_quanta(l0[1], q) + to_quanta(l0[2], q), total);
  a.cmd("velocity all scale 3.0");
  for (int chunk = 0; chunk < 6; chunk++) {
    a.cmd("run 1000 post no");
    const auto l = liquid(a);
    EXPECT_EQ(to_quanta(l[0], q), total) << "after " << 1000 * (chunk + 1) << " steps";
    EXPECT_EQ(to_quanta(l[1], q) + to_quanta(l[2], q), total);
    for (const auto &[tag, f] : films(a)) ASSERT_GE(f, 0) << "atom " << tag;
    if (chunk == 2) a.cmd("write_restart " + file);
  }
  const auto l = liquid(a);
  EXPECT_GT(l[5], 2.0 * l0[2]) << "too little liquid moved for the test to mean something";
  EXPECT_NE(l[4], l0[4]) << "the films' variance did not change";
  EXPECT_GT(a.eval("xy/lx"), -0.5);    // the box flipped (strain 0.6 of a tilt limited to 0.5)
  EXPECT_LT(a.eval("xy/lx"), 0.2);

  // the restart at step 3000, continued for the last 3000 steps (newton on), gives the same films
  Session b;
  b.cmd("read_restart " + file);
  b.cmds("pair_style wet/hertz/mindlin migration d_film draw 0.5 spread 0.5\n"
         "fix liquid all property/atom d_film\n" +
         std::string(SHEARED));
  b.cmd("run 3000 post no");
  EXPECT_EQ(to_quanta(liquid(b)[0], q), total);
  const auto fa = films(a), fb = films(b);
  ASSERT_EQ(fa.size(), fb.size());
  int differ = 0;
  for (const auto &[tag, f] : fa) differ += fb.at(tag) != f;
  EXPECT_EQ(differ, 0);
  std::remove(file.c_str());
}

INSTANTIATE_TEST_SUITE_P(Newton, MigrationNewton, ::testing::Values("on", "off"));

// newton off gives the films, atom by atom, and the bridge liquid of newton on: a pair across the
// periodic boundary, computed from both of its grains, forms and breaks once, each copy booking its
// own grain's share. 6000 steps of the sheared, shaken packing (rebuilds, the box flipped)
TEST(Migration, NewtonOffTheSameFilmsAsNewtonOn)
{
  const double q = liquid_quantum(1e-3);
  Session on, off;
  for (Session *s : {&on, &off}) {
    s->cmds(std::string("newton ") + (s == &on ? "on" : "off") + "\n" + dense_box(4, 4, 4) +
            migration_coeffs() + SHEARED);
    s->cmd("run 0 post no");
    s->cmd("velocity all scale 3.0");
  }
  const quanta_t total = to_quanta(liquid(on)[0], q);
  for (int chunk = 0; chunk < 6; chunk++) {
    on.cmd("run 1000 post no");
    off.cmd("run 1000 post no");
    const auto lon = liquid(on), loff = liquid(off);
    EXPECT_EQ(to_quanta(loff[0], q), total) << "after " << 1000 * (chunk + 1) << " steps";
    EXPECT_EQ(loff[2], lon[2]) << "bridge liquid after " << 1000 * (chunk + 1) << " steps";
    const auto fon = films(on), foff = films(off);
    ASSERT_EQ(fon.size(), foff.size());
    int differ = 0;
    for (const auto &[tag, f] : fon) differ += foff.at(tag) != f;
    EXPECT_EQ(differ, 0) << "films after " << 1000 * (chunk + 1) << " steps";
  }
  EXPECT_GT(liquid(off)[5], 2.0 * liquid(off)[2]) << "too little liquid moved to test";
  EXPECT_LT(on.eval("xy/lx"), 0.2) << "the box did not flip";
}

// delete_atoms of grains with bridges (newton on and off): each bridge's liquid goes to the film of
// its surviving grain, the deleted grains' films (and the bridges between two of them) leave with them,
// and the pair reports that liquid as gone (extract("liquid")[6]); the rest is conserved to the
// quantum, in the next run too
TEST_P(MigrationNewton, DeletedGrainsGiveTheirBridgesToTheirPartners)
{
  const double q = liquid_quantum(1e-3);
  Session s;
  s.cmds(std::string("newton ") + GetParam() + "\n" + dense_box(4, 4, 4) + migration_coeffs() +
         SHEARED);
  s.cmd("run 0 post no");
  s.cmd("velocity all scale 3.0");
  s.cmd("run 300 post no");
  const auto l0 = liquid(s);
  ASSERT_GT(l0[2], 0.0);
  EXPECT_EQ(l0[6], 0.0);
  // the grains near one corner of the box (some across its periodic boundaries from the others)
  s.cmds("region corner sphere 0 0 0 1.6\ngroup gone region corner\n");
  const DeletionForecast f = forecast_deletion(s, "gone", 4, q);
  ASSERT_GE(f.crossing, 3) << "too few bridges to the deleted grains to test";
  const quanta_t total = to_quanta(l0[0], q);
  s.cmd("delete_atoms group gone compress no");
  s.cmd("run 0 post no");
  const auto l1 = liquid(s);
  EXPECT_EQ(to_quanta(l1[0], q), total - f.gone) << "the bridges of the deleted grains lost";
  EXPECT_EQ(to_quanta(l1[6], q), -f.gone);
  EXPECT_EQ(to_quanta(l1[1], q) + to_quanta(l1[2], q), total - f.gone);
  const auto after = films_of(s, q);
  ASSERT_EQ(after.size(), f.films.size());
  int differ = 0;
  for (const auto &[tag, n] : f.films) differ += after.at(tag) != n;
  EXPECT_EQ(differ, 0) << "films of the grains that stay";
  s.cmd("run 500 post no");
  EXPECT_EQ(to_quanta(liquid(s)[0], q), total - f.gone);
  EXPECT_EQ(to_quanta(liquid(s)[6], q), -f.gone);
}

// a grain lost through a non-periodic boundary (thermo_modify lost ignore) with a bridge: the bridge's
// liquid goes to its partner's film, the lost grain's film leaves with it, and extract("liquid")[6]
// says so
TEST(Migration, LostGrainGivesItsBridgeToItsPartner)
{
  const quanta_t f2 = (quanta_t(1) << 40) + 3, f3 = (quanta_t(1) << 39) + 1;
  Session s;
  s.cmds(grains(1.05, 2.1, 0, f2, f3, "draw 0.5") + "thermo_modify lost ignore\n");
  place(s, 3, 2.05 - 1e-6);    // grains 2 and 3 touch: their bridge forms
  const quanta_t bridge = f2 / 2 + f3 / 2;
  ASSERT_EQ(liquid(s)[2], to_volume(bridge, Q));
  place(s, 3, 20.0);    // grain 3 out of the box (boundary f): lost at the set-up of the run
  ASSERT_EQ(s.lmp->atom->natoms, 2);
  EXPECT_EQ(film(s, 2), f2 - f2 / 2 + bridge) << "the bridge's liquid lost with grain 3";
  EXPECT_EQ(liquid(s)[2], 0.0);
  EXPECT_EQ(liquid(s)[0], to_volume(f2 + f3 - (f3 - f3 / 2), Q));
  EXPECT_EQ(liquid(s)[6], -to_volume(f3 - f3 / 2, Q)) << "grain 3's film is gone";
}

TEST(Migration, BadInput)
{
  const std::string two = grains(1.05, 0.0, 1000, 1000, 0);
  auto error_with = [&](const std::string &style, const std::string &coeff,
                        const std::string &before = "") {
    Session s;
    std::string block = two;
    block.replace(block.find("pair_style"), std::string::npos,
                  "pair_style wet/hertz/mindlin " + style + "\n" + coeff + "\n");
    return error_of(s, before + block + "run 0 post no\n");
  };
  const std::string wet = "pair_coeff * * 1e5 0.3 0.0 0.0 gamma 1.0 volume 2e-3";
  EXPECT_THAT(error_with("migration film", wet),
              ::testing::ContainsRegex("migration needs the film vector of a fix property/atom, "
                                       "d_name .*got film"));
  EXPECT_THAT(error_with("migration d_none", wet),
              ::testing::ContainsRegex("needs the per-atom vector d_none of a fix property/atom"));
  EXPECT_THAT(error_with("migration d_film vmin -1", wet),
              ::testing::ContainsRegex("vmin must be a volume >= 0, got -1"));
  EXPECT_THAT(error_with("migration d_film draw 0", wet),
              ::testing::ContainsRegex("draw must be a fraction in \\(0, 1\\], got 0"));
  EXPECT_THAT(error_with("migration d_film spread 2", wet),
              ::testing::ContainsRegex("spread must be a fraction in \\[0, 1\\], got 2"));
  EXPECT_THAT(error_with("draw 0.5", wet),
              ::testing::ContainsRegex("draw is a parameter of liquid migration: add migration"));
  EXPECT_THAT(error_with("migration d_film vmin 3e-3", wet),
              ::testing::ContainsRegex("maximum bridge volume must not be below the minimum"));
  EXPECT_THAT(error_with("migration d_film", "pair_coeff * * 1e5 0.3 0.0 0.0"),
              ::testing::ContainsRegex("migration needs capillary bridges: no type pair is wet"));
  EXPECT_THAT(error_with("migration d_film", wet + " viscosity 0.1"),
              ::testing::ContainsRegex("migration with viscosity .* is not implemented"));
  EXPECT_THAT(error_with("migration d_film", "pair_coeff * * 1e5 0.3 0.0 0.0 gamma 1 vratio 1e-3"),
              ::testing::ContainsRegex("gives vratio; with migration the pair_coeff volume is the "
                                       "largest bridge"));
  // its bridge volume and the rolling springs would share one history slot
  EXPECT_THAT(error_with("migration d_film",
                         "pair_coeff * * 1e5 0.3 0.3 0.0 gamma 1.0 volume 2e-3 "
                         "rolling sds 5000 50 0.1"),
              ::testing::ContainsRegex("liquid migration \\(pair_style migration\\) and rolling "
                                       "or twisting resistance .* cannot be used together"));
  {
    Session s;
    s.cmds(grains(1.05, 0.0, 1000, 1000, 0));
    s.cmd("set atom 2 d_film -1e-6");
    EXPECT_LMP_ERROR(s, "run 0 post no", "the film d_film of atom 2 is -1e-06, not a volume >= 0");
    s.cmd("set atom 2 d_film 0.6");
    EXPECT_LMP_ERROR(s, "run 0 post no",
                     "the film d_film of atom 2 is 0.6, more than its grain can hold");
  }
}
