// Unit tests of capillary_law.h: each law against its published formula written out here
// independently (several gaps, volumes, contact angles, unequal radii), the rupture criteria, the
// energies (zero at rupture, derivative equal to the force, against an independent quadrature) and
// each law's rule in overlap.
#include "capillary_law.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace GranularWet;

namespace {

constexpr double GAMMA = 0.7;

struct Case {
  double ri, rj, vstar, theta_deg;    // vstar = V/R_h^3
  double volume() const
  {
    const double rh = 2.0 * ri * rj / (ri + rj);
    return vstar * rh * rh * rh;
  }
  double theta() const { return theta_deg * PI / 180.0; }
};

// equal and unequal grains (size ratios 1, 2, 4), V* from 1e-5 to 0.1, theta from 0 to 50 degrees
std::vector<Case> cases()
{
  std::vector<Case> out;
  for (auto r : {std::pair<double, double>{0.5, 0.5}, {0.5, 1.0}, {1.2, 0.3}})
    for (double vs : {1e-5, 1e-3, 8e-3, 0.1})
      for (double th : {0.0, 20.0, 40.0, 50.0}) out.push_back({r.first, r.second, vs, th});
  return out;
}

// the gaps at which a law is checked, as fractions of a rupture distance
const double GAP_FRACTIONS[] = {1e-9, 1e-6, 1e-3, 0.01, 0.1, 0.3, 0.6, 0.99};

double rel(double a, double b)
{
  return std::fabs(a - b) / std::fabs(b);
}

/* ---------------- the published formulas, written out independently ---------------- */

// Willett et al. 2000, Langmuir 16, 9396, appendix: ln F* = f1 - f2 exp(f3 ln S+ + f4 (ln S+)^2),
// S+ = S_half sqrt(R/V) with S_half half the gap, each f_i = sum_k (c_k0 + c_k1 th + c_k2 th^2) (ln V*)^k
double willett_paper(double gamma, double r, double v, double th, double gap)
{
  const double c1[4][3] = {{-0.44507, 0.050832, -1.1466},
                           {-0.1119, -0.000411, -0.1490},
                           {-0.012101, -0.0036456, -0.01255},
                           {-0.0005, -0.0003505, -0.00029076}};
  const double c2[3][3] = {{1.9222, -0.57473, -1.2918},
                           {-0.0668, -0.1201, -0.22574},
                           {-0.0013375, -0.0068988, -0.01137}};
  const double c3[4][3] = {{1.268, -0.01396, -0.23566},
                           {0.198, 0.092, -0.06418},
                           {0.02232, 0.02238, -0.009853},
                           {0.0008585, 0.001318, -0.00053}};
  const double c4[3][3] = {{-0.010703, 0.073776, -0.34742},
                           {0.03345, 0.04543, -0.09056},
                           {0.0018574, 0.004456, -0.006257}};
  const double lv = std::log(v / std::pow(r, 3));
  double f[4] = {0, 0, 0, 0};
  for (int k = 0; k < 4; k++) {
    const double p = std::pow(lv, k);
    f[0] += (c1[k][0] + c1[k][1] * th + c1[k][2] * th * th) * p;
    f[2] += (c3[k][0] + c3[k][1] * th + c3[k][2] * th * th) * p;
    if (k < 3) {
      f[1] += (c2[k][0] + c2[k][1] * th + c2[k][2] * th * th) * p;
      f[3] += (c4[k][0] + c4[k][1] * th + c4[k][2] * th * th) * p;
    }
  }
  const double splus = 0.5 * gap * std::sqrt(r / v);
  const double ls = std::log(splus);
  return 2.0 * PI * r * gamma * std::exp(f[0] - f[1] * std::exp(f[2] * ls + f[3] * ls * ls));
}

// Willett's force at contact, the limit S+ -> 0 (f4 < 0): 2 pi R gamma exp(f1)
double willett_contact(double gamma, double r, double v, double th)
{
  const double lv = std::log(v / (r * r * r));
  const double f1 = (-0.44507 + 0.050832 * th - 1.1466 * th * th) +
      (-0.1119 - 0.000411 * th - 0.1490 * th * th) * lv +
      (-0.012101 - 0.0036456 * th - 0.01255 * th * th) * lv * lv +
      (-0.0005 - 0.0003505 * th - 0.00029076 * th * th) * lv * lv * lv;
  return 2.0 * PI * r * gamma * std::exp(f1);
}

// Rabinovich et al. 2005, Langmuir 21, 11208: with the immersion height d_sp and the filling angle alpha
double rabinovich_paper(double gamma, double r, double v, double th, double h,
                        double *first = nullptr)
{
  const double dsp = 0.5 * h * (-1.0 + std::sqrt(1.0 + 2.0 * v / (PI * r * h * h)));
  const double alpha = std::sqrt(h / r * (-1.0 + std::sqrt(1.0 + 2.0 * v / (PI * r * h * h))));
  const double f1 = 2.0 * PI * r * gamma * std::cos(th) / (1.0 + h / (2.0 * dsp));
  if (first) *first = f1;
  return f1 + 2.0 * PI * gamma * r * std::sin(alpha) * std::sin(th + alpha);
}

// Soulie et al. 2006: R2 the larger radius
double soulie_paper(double gamma, double r1, double r2, double v, double th, double d)
{
  const double big = std::max(r1, r2);
  const double vs = v / std::pow(big, 3);
  const double a = -1.1 * std::pow(vs, -0.53);
  const double b = (-0.148 * std::log(vs) - 0.96) * th * th - 0.0082 * std::log(vs) + 0.48;
  const double c = 0.0018 * std::log(vs) + 0.078;
  return PI * gamma * std::sqrt(r1 * r2) * (c + std::exp(a * d / big + b));
}

// Maugis as the paper prints it (eq. 5 with R_h): 2 pi gamma R_h cos(theta) [1 - 1/sqrt(1 + 2V/(pi R_h d^2))]
double maugis_paper(double gamma, double rh, double v, double th, double d)
{
  return 2.0 * PI * gamma * rh * std::cos(th) *
      (1.0 - 1.0 / std::sqrt(1.0 + 2.0 * v / (PI * rh * d * d)));
}

/* ---------------- an independent reference quadrature ---------------- */

// adaptive Simpson in long double
template <class F>
long double simpson(const F &f, long double a, long double b, long double fa, long double fm,
                    long double fb, long double whole, long double tol, int depth)
{
  const long double m = 0.5L * (a + b), lm = 0.5L * (a + m), rm = 0.5L * (m + b);
  const long double flm = f(lm), frm = f(rm);
  const long double left = (m - a) / 6.0L * (fa + 4.0L * flm + fm);
  const long double right = (b - m) / 6.0L * (fm + 4.0L * frm + fb);
  if (depth <= 0 || std::fabs(left + right - whole) <= 15.0L * tol)
    return left + right + (left + right - whole) / 15.0L;
  return simpson(f, a, m, fa, flm, fm, left, 0.5L * tol, depth - 1) +
      simpson(f, m, b, fm, frm, fb, right, 0.5L * tol, depth - 1);
}

// int_lo^hi f, the interval cut at hi 10^-k so that a steep start near zero gap is resolved
template <class F> double reference_integral(const F &f, double lo, double hi)
{
  std::vector<double> cuts{lo};
  for (int k = 14; k >= 1; k--)
    if (hi * std::pow(10.0, -k) > lo) cuts.push_back(hi * std::pow(10.0, -k));
  cuts.push_back(hi);
  long double sum = 0.0L;
  for (size_t i = 0; i + 1 < cuts.size(); i++) {
    const long double a = cuts[i], b = cuts[i + 1], m = 0.5L * (a + b);
    const long double fa = f(a), fm = f(m), fb = f(b);
    const long double whole = (b - a) / 6.0L * (fa + 4.0L * fm + fb);
    sum += simpson(f, a, b, fa, fm, fb, whole, 1e-15L * (b - a) * std::fabs(fm), 40);
  }
  return static_cast<double>(sum);
}

// the checks every law passes, with its rupture distance drupt
template <class Law> void check_energy(const Law &law, double drupt, const char *what)
{
  SCOPED_TRACE(what);
  const double f0 = law.force(0.0);
  // zero at rupture
  EXPECT_LE(std::fabs(law.energy(drupt, drupt)), 1e-14 * f0 * drupt);
  for (double x : GAP_FRACTIONS) {
    const double d = x * drupt;
    // the capillary work against an independent quadrature of the force
    const double w = reference_integral(
        [&](long double s) {
          return law.force(double(s));
        },
        d, drupt);
    EXPECT_LT(rel(-law.energy(d, drupt), w), 1e-10) << "d/D = " << x;
    // dU/dd = F (the attraction): central differences, step small against d and drupt - d (at the
    // smallest gaps round-off in U swamps the difference: the quadrature check above covers them)
    if (x < 1e-3) continue;
    const double h = 1e-4 * std::min(d, drupt - d);
    const double du = (law.energy(d + h, drupt) - law.energy(d - h, drupt)) / (2.0 * h);
    EXPECT_LT(rel(du, law.force(d)), 1e-6) << "d/D = " << x;
  }
  // in overlap: F(0) and U(0) + F(0) d, continuous through contact
  for (double x : {-1e-3, -0.05, -0.3}) {
    const double d = x * drupt;
    EXPECT_EQ(law.force(d), f0);
    EXPECT_LT(rel(law.energy(d, drupt), law.energy(0.0, drupt) + f0 * d), 1e-13);
    const double h = 1e-3 * drupt;
    EXPECT_LT(rel((law.energy(d + h, drupt) - law.energy(d - h, drupt)) / (2.0 * h), f0), 1e-9);
  }
  EXPECT_LT(rel(law.energy(-1e-14 * drupt, drupt), law.energy(1e-14 * drupt, drupt)), 1e-11);
  EXPECT_LT(law.energy(0.0, drupt), 0.0);
}

}    // namespace

/* ---------------- rupture criteria ---------------- */

TEST(CapillaryLaw, RuptureCriteria)
{
  for (const Case &k : cases()) {
    const double v = k.volume(), th = k.theta();
    const double rh = 2.0 * k.ri * k.rj / (k.ri + k.rj);
    const double cbrt = std::pow(v, 1.0 / 3.0);
    EXPECT_LT(rel(capillary_rupture_distance(RUPTURE_CBRT, v, th, k.ri, k.rj), cbrt), 1e-14);
    EXPECT_LT(
        rel(capillary_rupture_distance(RUPTURE_LIAN, v, th, k.ri, k.rj), (1.0 + th / 2.0) * cbrt),
        1e-14);
    // the pair's today's criterion is Lian's
    EXPECT_EQ(capillary_rupture_distance(RUPTURE_LIAN, v, th, k.ri, k.rj), rupture_distance(v, th));
    const double vs = v / std::pow(rh, 3);
    const double willett =
        (1.0 + th / 2.0) * (std::pow(vs, 1.0 / 3.0) + 0.1 * std::pow(vs, 2.0 / 3.0)) * rh;
    EXPECT_LT(rel(capillary_rupture_distance(RUPTURE_WILLETT, v, th, k.ri, k.rj), willett), 1e-13);
  }
  // theta = 0: Lian is V^(1/3)
  EXPECT_EQ(capillary_rupture_distance(RUPTURE_LIAN, 1e-3, 0.0, 0.5, 0.5),
            capillary_rupture_distance(RUPTURE_CBRT, 1e-3, 0.0, 0.5, 0.5));
}

/* ---------------- the forces against the published formulas ---------------- */

TEST(CapillaryLaw, MaugisIsThePairsLaw)
{
  for (const Case &k : cases()) {
    const double v = k.volume(), th = k.theta();
    const double rh = 2.0 * k.ri * k.rj / (k.ri + k.rj);
    const MaugisLaw law = MaugisLaw::make(GAMMA, v, th, k.ri, k.rj);
    const BridgeLaw pair =
        bridge_law(GAMMA, v, false, k.theta_deg);    // today's pair_coeff constants
    const double drupt = rupture_distance(v, th);
    for (double x : GAP_FRACTIONS) {
      const double d = x * drupt;
      EXPECT_LT(rel(law.force(d), maugis_paper(GAMMA, rh, v, th, d)), 1e-9);
      EXPECT_EQ(law.force(d), capillary_force(pair.f0(rh), pair.c(rh), d));
    }
  }
}

TEST(CapillaryLaw, WillettClosedForm)
{
  for (const Case &k : cases()) {
    const double v = k.volume(), th = k.theta();
    const double rh = 2.0 * k.ri * k.rj / (k.ri + k.rj);
    const WillettLaw law = WillettLaw::make(GAMMA, v, th, k.ri, k.rj);
    const double drupt = capillary_rupture_distance(RUPTURE_WILLETT, v, th, k.ri, k.rj);
    for (double x : GAP_FRACTIONS) {
      const double d = x * drupt;
      EXPECT_LT(rel(law.force(d), willett_paper(GAMMA, rh, v, th, d)), 1e-12)
          << "V* " << k.vstar << " theta " << k.theta_deg << " d/D " << x;
    }
    // contact and overlap: the limit S+ -> 0, which the smallest gaps approach
    const double fc = willett_contact(GAMMA, rh, v, th);
    EXPECT_LT(rel(law.force(0.0), fc), 1e-13);
    EXPECT_EQ(law.force(-0.1 * drupt), law.force(0.0));
    EXPECT_LT(rel(law.force(1e-12 * drupt), fc), 1e-3);
    // the force decreases with the gap
    EXPECT_GT(law.force(0.0), law.force(0.01 * drupt));
    EXPECT_GT(law.force(0.01 * drupt), law.force(0.5 * drupt));
  }
}

TEST(CapillaryLaw, WillettFitHasAContactLimit)
{
  // f4 < 0 wherever the fit is used (and beyond: V* up to 1), so that F* -> exp(f1) at contact
  for (double lv = -6.0; lv <= 0.0; lv += 0.1)
    for (double deg = 0.0; deg <= 50.0; deg += 1.0) {
      const WillettLaw law = WillettLaw::make(1.0, std::pow(10.0, lv), deg * PI / 180.0, 1.0, 1.0);
      EXPECT_LT(law.f4, -0.005) << "V* 1e" << lv << " theta " << deg;
    }
}

TEST(CapillaryLaw, WillettPerfectWettingContactNearTwoPiGammaR)
{
  // theta = 0, small volumes: the fit tends to the Derjaguin value F* = 1 at contact (within 2 %
  // at V* = 1e-5, falling to 0.92 at V* = 1e-3: the finite-volume toroidal bridge is weaker)
  const double r = 1.0;
  const WillettLaw small = WillettLaw::make(1.0, 1e-5, 0.0, r, r);
  EXPECT_NEAR(small.force(0.0) / (2.0 * PI * r), 1.0, 0.02);
  const WillettLaw larger = WillettLaw::make(1.0, 1e-3, 0.0, r, r);
  EXPECT_LT(larger.force(0.0), small.force(0.0));
}

TEST(CapillaryLaw, RabinovichFirstTermIsMaugis)
{
  for (const Case &k : cases()) {
    const double v = k.volume(), th = k.theta();
    const double rh = 2.0 * k.ri * k.rj / (k.ri + k.rj);
    const RabinovichLaw law = RabinovichLaw::make(GAMMA, v, th, k.ri, k.rj);
    const MaugisLaw maugis = MaugisLaw::make(GAMMA, v, th, k.ri, k.rj);
    const double drupt = rupture_distance(v, th);
    for (double x : GAP_FRACTIONS) {
      const double d = x * drupt;
      double first = 0.0;
      const double paper = rabinovich_paper(GAMMA, rh, v, th, d, &first);
      // the paper's expression (d_sp form, which loses a few digits to cancellation) against ours
      EXPECT_LT(rel(law.force(d), paper), 1e-10) << "V* " << k.vstar << " theta " << k.theta_deg;
      // its first term is today's law
      EXPECT_LT(rel(first, maugis.force(d)), 1e-10);
      EXPECT_EQ(law.first.force(d), maugis.force(d));
      EXPECT_EQ(law.force(d), maugis.force(d) + law.second_term(d));
      EXPECT_GT(law.second_term(d), 0.0);
    }
    // theta = 0: the second term is 2 pi gamma R sin^2(alpha); at contact alpha^2 = sqrt(2V/(pi R^3))
    const double a0 = std::sqrt(std::sqrt(2.0 * v / (PI * rh * rh * rh)));
    EXPECT_LT(rel(law.alpha(0.0), a0), 1e-14);
    EXPECT_EQ(law.force(-0.2 * drupt), law.force(0.0));
  }
  const RabinovichLaw wet = RabinovichLaw::make(GAMMA, 1e-3, 0.0, 0.5, 0.5);
  const double a = wet.alpha(0.02);
  EXPECT_LT(rel(wet.second_term(0.02), 2.0 * PI * GAMMA * 0.5 * std::sin(a) * std::sin(a)), 1e-14);
}

TEST(CapillaryLaw, SoulieFitUnequalRadii)
{
  for (const Case &k : cases()) {
    const double v = k.volume(), th = k.theta();
    const SoulieLaw law = SoulieLaw::make(GAMMA, v, th, k.ri, k.rj);
    const SoulieLaw swapped = SoulieLaw::make(GAMMA, v, th, k.rj, k.ri);
    const double drupt = rupture_distance(v, th);
    for (double x : GAP_FRACTIONS) {
      const double d = x * drupt;
      EXPECT_LT(rel(law.force(d), soulie_paper(GAMMA, k.ri, k.rj, v, th, d)), 1e-13);
      EXPECT_EQ(law.force(d), swapped.force(d));
    }
    EXPECT_LT(rel(law.force(-0.1 * drupt), soulie_paper(GAMMA, k.ri, k.rj, v, th, 0.0)), 1e-14);
  }
}

/* ---------------- energies ---------------- */

TEST(CapillaryLaw, EnergiesZeroAtRuptureAndMinusIntegralOfForce)
{
  for (const Case &k : cases()) {
    const double v = k.volume(), th = k.theta();
    const double dl = rupture_distance(v, th);
    const double dw = capillary_rupture_distance(RUPTURE_WILLETT, v, th, k.ri, k.rj);
    char what[128];
    std::snprintf(what, sizeof(what), "Ri %g Rj %g V* %g theta %g", k.ri, k.rj, k.vstar,
                  k.theta_deg);
    check_energy(MaugisLaw::make(GAMMA, v, th, k.ri, k.rj), dl, what);
    check_energy(WillettLaw::make(GAMMA, v, th, k.ri, k.rj), dw, what);
    check_energy(RabinovichLaw::make(GAMMA, v, th, k.ri, k.rj), dl, what);
    check_energy(SoulieLaw::make(GAMMA, v, th, k.ri, k.rj), dl, what);
  }
}

TEST(CapillaryLaw, EnergyQuadratureOverLongLogRange)
{
  // Willett's quadrature in ln S+ is cut 40 below rupture: gaps far below the cut give the full work
  const WillettLaw law = WillettLaw::make(1.0, 1e-6, 0.3, 1.0, 1.0);
  const double drupt = capillary_rupture_distance(RUPTURE_WILLETT, 1e-6, 0.3, 1.0, 1.0);
  const double w0 = -law.energy(0.0, drupt);
  EXPECT_LT(rel(-law.energy(1e-30 * drupt, drupt), w0), 1e-15);
  EXPECT_LT(rel(-law.energy(1e-15 * drupt, drupt), w0 - law.force(0.0) * 1e-15 * drupt), 1e-14);
  const double ref = reference_integral(
      [&](long double s) {
        return law.force(double(s));
      },
      0.0, drupt);
  EXPECT_LT(rel(w0, ref), 1e-10);
}

TEST(CapillaryLaw, ForceAtContactOfEachLaw)
{
  // fix sigma22/ly's F0: each law's force at zero gap, against the published forms at contact
  // (Rabinovich's at a gap of 1e-10 R_h, where its filling angle has reached the contact value)
  for (const Case &k : cases()) {
    if (k.vstar > 0.01) continue;
    const double v = k.volume(), th = k.theta();
    const double rh = 2.0 * k.ri * k.rj / (k.ri + k.rj);
    auto f0 = [&](int kind) {
      return capillary_force_at_contact(kind, GAMMA, v, th, k.ri, k.rj);
    };
    EXPECT_LT(rel(f0(LAW_MAUGIS), 2.0 * PI * GAMMA * rh * std::cos(th)), 1e-15);
    EXPECT_LT(rel(f0(LAW_WILLETT), willett_contact(GAMMA, rh, v, th)), 1e-13);
    EXPECT_LT(rel(f0(LAW_RABINOVICH), rabinovich_paper(GAMMA, rh, v, th, 1e-10 * rh)), 1e-6);
    EXPECT_LT(rel(f0(LAW_SOULIE), soulie_paper(GAMMA, k.ri, k.rj, v, th, 0.0)), 1e-14);
  }
}
