// fix sigma22/ly's reduced pressure P* = sigma22 a^2 / F0 with F0 the force at contact of the pair's
// capillary law (type pair 1-1, grains of the mean diameter a, the pair_coeff volume): each law's F0
// from capillary_law.h's law structs, and Maugis's 2 pi Gamma R cos(theta) = pi Gamma a cos(theta)
// whatever the rupture criterion (the default, unchanged).
#include "lmp_session.h"
#include "scenes.h"

#include "atom.h"
#include "capillary_law.h"
#include "fix.h"
#include "modify.h"

#include <gmock/gmock.h>

#include <cmath>
#include <string>

using namespace gwtest;
using namespace GranularWet;

namespace {

constexpr double SIGMA = 2.0, GAMMA = 0.5;

// P* (f_s22[9]) after a run 0 of a small polydisperse packing with the given pair_coeff extras, and
// (a) the grains' mean diameter
double pstar(const std::string &extra, double &a)
{
  Session s;
  s.cmds(dense_box(2, 2, 2) + "pair_style wet/hertz/mindlin\n" +
         fmt::format("pair_coeff * * 1e5 0.3 0.3 0.2 gamma {} {}\n", GAMMA, extra) +
         fmt::format("fix s22 all sigma22/ly {} erate 0.1\n", SIGMA) +
         "variable dxy equal f_s22[12]\nvariable vxy equal f_s22[13]\n"
         "fix def all deform 1 xy variable v_dxy v_vxy remap v\nfix nve all nve/sphere\n");
  s.cmd("run 0 post no");
  double sum = 0.0;
  for (int i = 0; i < s.lmp->atom->nlocal; i++) sum += 2.0 * s.lmp->atom->radius[i];
  a = sum / s.lmp->atom->natoms;
  return s.lmp->modify->get_fix_by_id("s22")->compute_vector(8);
}

}    // namespace

TEST(FixSigma22LyF0, MaugisWhateverTheRupture)
{
  for (const char *extra : {"volume 1e-3", "volume 1e-3 theta 20 rupture willett",
                            "volume 5e-3 theta 40 rupture cbrt", "vratio 1e-3 theta 20"}) {
    double a;
    const double p = pstar(extra, a);
    const double th = (std::string(extra).find("theta 20") != std::string::npos       ? 20.0
                           : std::string(extra).find("theta 40") != std::string::npos ? 40.0
                                                                                      : 0.0) *
        M_PI / 180.0;
    const double f0 = M_PI * GAMMA * a * std::cos(th);
    EXPECT_NEAR(p, SIGMA * a * a / f0, 1e-13 * p) << extra;
  }
}

TEST(FixSigma22LyF0, EachLawsForceAtContact)
{
  struct Case {
    const char *extra;
    double v, theta_deg;
    bool ratio;
    int law;
  };
  const Case cases[] = {
      {"volume 1e-3 law willett", 1e-3, 0.0, false, LAW_WILLETT},
      {"volume 2e-3 theta 20 law willett rupture willett", 2e-3, 20.0, false, LAW_WILLETT},
      {"volume 1e-3 theta 40 law rabinovich", 1e-3, 40.0, false, LAW_RABINOVICH},
      {"volume 1e-3 law soulie", 1e-3, 0.0, false, LAW_SOULIE},
      {"vratio 2e-3 theta 20 law soulie", 2e-3, 20.0, true, LAW_SOULIE},
  };
  for (const Case &c : cases) {
    double a;
    const double p = pstar(c.extra, a);
    const double r = 0.5 * a, th = c.theta_deg * M_PI / 180.0;
    const double v = c.ratio ? c.v * a * a * a : c.v;
    double f0 = 0.0;
    if (c.law == LAW_WILLETT) f0 = WillettLaw::make(GAMMA, v, th, r, r).force(0.0);
    if (c.law == LAW_RABINOVICH) f0 = RabinovichLaw::make(GAMMA, v, th, r, r).force(0.0);
    if (c.law == LAW_SOULIE) f0 = SoulieLaw::make(GAMMA, v, th, r, r).force(0.0);
    const double maugis = M_PI * GAMMA * a * std::cos(th);
    EXPECT_GT(std::fabs(f0 / maugis - 1.0), 1e-3) << c.extra << ": the law's F0 is Maugis's";
    EXPECT_NEAR(p, SIGMA * a * a / f0, 1e-12 * p) << c.extra;
  }
}
