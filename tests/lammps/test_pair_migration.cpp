// Liquid migration of pair wet/hertz/mindlin (pair_style ... migration d_film): bridges draw their
// liquid from the two grains' films at formation and return it at rupture (liquid_migration.h's
// rules), each bridge with its own volume; film + bridge liquid is conserved exactly.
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

// total, film, bridge liquid (in quanta), film mean and variance, liquid moved
std::array<double, 6> liquid(Session &s)
{
  int dim = 0;
  const auto *l = (const double *) s.lmp->force->pair->extract("liquid", dim);
  return {l[0], l[1], l[2], l[3], l[4], l[5]};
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
