// Two grains of unequal radii with each capillary law and rupture criterion of pair wet/hertz/mindlin
// (pair_coeff law, rupture): the force, the energy (pe and single()) and the rupture distance of the
// pair against capillary_law.h's functions, which tests/unit/test_capillary_law.cpp checks against the
// published formulas.
#include "lmp_session.h"
#include "scenes.h"

#include "atom.h"
#include "capillary_law.h"
#include "contact_law.h"
#include "force.h"
#include "pair.h"

#include <cmath>
#include <functional>
#include <gmock/gmock.h>

using namespace gwtest;
using namespace GranularWet;

namespace {

constexpr double E = 1e5, NU = 0.3, GAMMA = 0.8, V = 2e-3;
constexpr double RI = 0.5, RJ = 0.3;    // diameters 1 and 0.6
const double KN = 4.0 / 3.0 * effective_youngs(E, NU, E, NU);

// the law's force and energy at gap d (overlap: the value at contact, U(0) + F(0) d), as the
// pair is to compute them
struct Expected {
  std::function<double(double)> force;
  std::function<double(double)> energy;
  double drupt;
};

template <class Law> Expected expected(double theta_deg, int rule, double volume)
{
  const double th = contact_angle(theta_deg);
  const Law law = Law::make(GAMMA, volume, th, RI, RJ);
  const double drupt = capillary_rupture_distance(rule, volume, th, RI, RJ);
  return {[law](double d) {
            return law.force(d);
          },
          [law, drupt](double d) {
            return law.energy(d, drupt);
          },
          drupt};
}

Expected expected_of(const std::string &law, double theta, int rule, double volume)
{
  if (law == "willett") return expected<WillettLaw>(theta, rule, volume);
  if (law == "rabinovich") return expected<RabinovichLaw>(theta, rule, volume);
  if (law == "soulie") return expected<SoulieLaw>(theta, rule, volume);
  return expected<MaugisLaw>(theta, rule, volume);
}

// grain 1 (radius 0.5) at the origin, grain 2 (radius 0.3) touching it; forces, pe and single()
// (compute pair/local: p2 the capillary force, eng the energy) after run 0
void setup(Session &s, const std::string &coeff, bool newton)
{
  s.cmds(
      (newton ? "" : "newton off\n") + two_grains(0.8 - 1e-9) + "set atom 2 diameter 0.6\n" +
      "pair_style wet/hertz/mindlin\npair_coeff * * " + coeff + "\n" +
      "compute pl all pair/local p2 eng\ncompute sl all reduce sum c_pl[1] c_pl[2] inputs local\n"
      "thermo_style custom step pe c_sl[1] c_sl[2]\nthermo_modify norm no\n");
  s.cmd("run 0 post no");    // the bridge forms at contact
}

struct State {
  double fx, fy, pe, fcap_single, e_single, gap, h;
};

State place(Session &s, double x2)
{
  s.cmd(fmt::format("set atom 2 x {:.17g}", x2));
  s.cmd("run 0 post no");
  LAMMPS_NS::Atom *atom = s.lmp->atom;
  const int i = atom->map(1), j = atom->map(2);
  const double r = atom->x[j][0] - atom->x[i][0];
  const double radsum = atom->radius[i] + atom->radius[j];
  return {atom->f[i][0],     atom->f[i][1], s.eval("pe"), s.eval("c_sl[1]"),
          s.eval("c_sl[2]"), r - radsum,    radsum - r};
}

}    // namespace

// each law at theta 0, 20, 40 degrees with its rupture criteria, newton on and off: beyond contact
// F and U(d) of capillary_law.h; in overlap Hertz minus F(0), Hertz energy plus U(0) - F(0) h; the
// bridge holds just below D of the criterion and is gone just above it, and does not come back
TEST(CapillaryLaws, TwoUnequalGrainsForceEnergyRupture)
{
  const double rstar = RI * RJ / (RI + RJ);
  int ncases = 0;
  for (const std::string law : {"maugis", "willett", "rabinovich", "soulie"})
    for (const char *rupture : {"lian", "cbrt", "willett"})
      for (double theta : {0.0, 20.0, 40.0})
        for (bool newton : {true, false}) {
          const int rule = std::string(rupture) == "cbrt" ? RUPTURE_CBRT
              : std::string(rupture) == "lian"            ? RUPTURE_LIAN
                                                          : RUPTURE_WILLETT;
          const Expected x = expected_of(law, theta, rule, V);
          Session s;
          setup(s,
                fmt::format("{} {} 0.0 0.0 gamma {} volume {} theta {} law {} rupture {}", E, NU,
                            GAMMA, V, theta, law, rupture),
                newton);
          const std::string what =
              fmt::format("law {} rupture {} theta {} newton {}", law, rupture, theta, newton);
          const double f0 = x.force(0.0), w = -x.energy(0.0);
          ASSERT_GT(f0, 0.0) << what;
          ASSERT_GT(w, 0.0) << what;
          // in overlap (the flag of contact: a bridge at once)
          for (double hh : {1e-6, 1e-4}) {
            const State st = place(s, 0.8 - hh);
            const double fel = KN * std::sqrt(rstar * st.h) * st.h;
            EXPECT_NEAR(st.fx, f0 - fel, 1e-12 * (f0 + fel)) << what << " overlap " << hh;
            const double e =
                hertz_energy(KN, std::sqrt(rstar * st.h), st.h) + x.energy(0.0) - f0 * st.h;
            EXPECT_NEAR(st.pe, e, 1e-12 * w) << what << " overlap " << hh;
            EXPECT_NEAR(st.e_single, e, 1e-12 * w) << what;
            EXPECT_NEAR(st.fcap_single, f0, 1e-12 * f0) << what;
          }
          // beyond contact, up to just below rupture
          for (double frac : {1e-6, 1e-3, 0.01, 0.1, 0.3, 0.6, 0.9, 1.0 - 1e-6}) {
            const State st = place(s, 0.8 + frac * x.drupt);
            const double f = x.force(st.gap), e = x.energy(st.gap);
            EXPECT_GT(f, 0.0);
            EXPECT_NEAR(st.fx, f, 1e-12 * f0) << what << " gap " << st.gap;
            EXPECT_EQ(st.fy, 0.0);
            EXPECT_NEAR(st.pe, e, 1e-12 * w) << what << " gap " << st.gap;
            EXPECT_NEAR(st.e_single, e, 1e-12 * w) << what << " gap " << st.gap;
            EXPECT_NEAR(st.fcap_single, f, 1e-12 * f0) << what << " gap " << st.gap;
          }
          // ruptured just beyond D, and no bridge on the way back short of contact
          for (double x2 : {0.8 + (1.0 + 1e-6) * x.drupt, 0.8 + 0.5 * x.drupt}) {
            const State st = place(s, x2);
            EXPECT_EQ(st.fx, 0.0) << what;
            EXPECT_EQ(st.pe, 0.0) << what;
          }
          // the neighbour cutoff: contact of the largest grains plus the criterion's D there
          EXPECT_NEAR(s.lmp->force->pair->cutforce,
                      1.0 + capillary_rupture_distance(rule, V, contact_angle(theta), 0.5, 0.5),
                      1e-14)
              << what;
          ncases++;
        }
  EXPECT_EQ(ncases, 4 * 3 * 3 * 2);
}

// the volume as a ratio (vratio r: V = r a_h^3 with a_h = 2 R_h) with each law
TEST(CapillaryLaws, VolumeRatio)
{
  const double r = 1e-3, rh = harmonic_radius(RI, RJ), vol = r * 8.0 * rh * rh * rh;
  for (const std::string law : {"maugis", "willett", "rabinovich", "soulie"}) {
    const Expected x = expected_of(law, 20.0, RUPTURE_WILLETT, vol);
    Session s;
    setup(s,
          fmt::format("{} {} 0.0 0.0 gamma {} vratio {} theta 20 law {} rupture willett", E, NU,
                      GAMMA, r, law),
          true);
    for (double frac : {0.01, 0.5, 0.99}) {
      const State st = place(s, 0.8 + frac * x.drupt);
      EXPECT_NEAR(st.fx, x.force(st.gap), 1e-12 * x.force(0.0)) << law << " " << frac;
      EXPECT_NEAR(st.pe, x.energy(st.gap), 1e-12 * x.force(0.0)) << law << " " << frac;
    }
    EXPECT_EQ(place(s, 0.8 + 1.001 * x.drupt).fx, 0.0) << law;
  }
}

// law maugis with rupture lian, given or not, is the type pair's Maugis kernel of the default: the
// same forces bit for bit; law maugis with rupture willett (made per contact) agrees to round-off
// below Willett's D
TEST(CapillaryLaws, MaugisKeywordsAreTheDefault)
{
  Session a, b, c;
  const std::string base =
      fmt::format("{} {} 0.0 0.0 gamma {} volume {} theta 30", E, NU, GAMMA, V);
  setup(a, base, true);
  setup(b, base + " law maugis rupture lian", true);
  setup(c, base + " law maugis rupture willett", true);
  for (double x2 : {0.8 - 1e-4, 0.8 + 1e-3, 0.8 + 0.05}) {
    const State sa = place(a, x2), sb = place(b, x2), sc = place(c, x2);
    EXPECT_EQ(sa.fx, sb.fx) << x2;
    EXPECT_EQ(sa.pe, sb.pe) << x2;
    EXPECT_NEAR(sa.fx, sc.fx, 1e-13 * std::fabs(sa.fx)) << x2;
  }
}
