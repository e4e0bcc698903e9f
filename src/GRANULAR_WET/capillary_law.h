/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR_WET: wet frictional spheres for LAMMPS (GPL-2.0, as LAMMPS).

   Capillary force laws and rupture criteria of a pendular bridge between two spheres of radii Ri,
   Rj holding a liquid volume V, surface tension gamma, contact angle theta (radians). Pure functions,
   no LAMMPS includes (unit-tested in tests/unit/test_capillary_law.cpp); see doc/capillary_laws.rst.

   Every law is a small struct with the same interface, so that a kernel can be a template on it:
     Law::make(gamma, volume, theta, ri, rj)  the constants of one bridge
     force(d)                                 attractive magnitude at gap d; d <= 0 (overlap): the
                                              value at zero gap, the law's own rule for overlap
     energy(d, drupt)                         potential U(d) = -int_d^drupt F ds, zero at rupture,
                                              U(d) = U(0) + F(0) d in overlap, so dU/dd = F always
   The caller decides whether the bridge is alive (formed at contact, d < drupt), as for
   contact_law.h's capillary_force, and which rupture criterion gives drupt (rupture_distance below).
------------------------------------------------------------------------- */

#ifndef GRANULAR_WET_CAPILLARY_LAW_H
#define GRANULAR_WET_CAPILLARY_LAW_H

#include "contact_law.h"

#include <cmath>
#include <type_traits>

namespace GranularWet {

// the laws and rupture criteria, in the order the pair's keywords will list them
enum CapillaryLawKind { LAW_MAUGIS = 0, LAW_WILLETT = 1, LAW_RABINOVICH = 2, LAW_SOULIE = 3 };
enum RuptureRule { RUPTURE_CBRT = 0, RUPTURE_LIAN = 1, RUPTURE_WILLETT = 2 };

// radii of a pair: R_h = 2RiRj/(Ri+Rj) (Derjaguin's harmonic mean, used by Maugis, Willett and
// Rabinovich for unequal spheres) and the larger radius (Soulie's reference length)
inline double harmonic_radius(double ri, double rj)
{
  return 2.0 * ri * rj / (ri + rj);
}

inline double larger_radius(double ri, double rj)
{
  return ri > rj ? ri : rj;
}

/* ---------------- rupture criteria ---------------- */

// RUPTURE_CBRT: D = V^(1/3) (the paper's eq. 6, whatever theta);
// RUPTURE_LIAN: D = (1 + theta/2) V^(1/3) (Lian, Thornton, Adams, J. Colloid Interface Sci. 161, 138
//   (1993)); contact_law.h's rupture_distance, which is what the pair uses today (= CBRT at theta = 0);
// RUPTURE_WILLETT: D = (1 + theta/2) (V*^(1/3) + 0.1 V*^(2/3)) R_h, V* = V/R_h^3 (Willett et al.,
//   Langmuir 16, 9396 (2000), their equal-sphere criterion with the harmonic mean radius)
inline double capillary_rupture_distance(int rule, double volume, double theta, double ri,
                                         double rj)
{
  const double v3 = std::cbrt(volume);
  const double rh = harmonic_radius(ri, rj);
  const double willett = (1.0 + 0.5 * theta) * (v3 + 0.1 * v3 * v3 / rh);
  return rule == RUPTURE_WILLETT ? willett
                                 : (rule == RUPTURE_LIAN ? rupture_distance(volume, theta) : v3);
}

/* ---------------- Gauss-Legendre quadrature for the laws without a closed-form energy ---------------- */

// 16-point rule on [-1, 1], the positive nodes and their weights
constexpr double GAUSS16_X[8] = {0.095012509837637454, 0.28160355077925892, 0.45801677765722737,
                                 0.61787624440264377,  0.755404408355003,   0.86563120238783176,
                                 0.9445750230732326,   0.98940093499164994};
constexpr double GAUSS16_W[8] = {0.18945061045506859,  0.18260341504492361, 0.16915651939500262,
                                 0.14959598881657676,  0.12462897125553403, 0.095158511682492591,
                                 0.062253523938647706, 0.027152459411754037};

// int_lo^hi f(x) dx with the 16-point rule
template <class F> inline double gauss16(const F &f, double lo, double hi)
{
  const double m = 0.5 * (hi + lo), h = 0.5 * (hi - lo);
  double sum = 0.0;
  for (int k = 0; k < 8; k++)
    sum += GAUSS16_W[k] * (f(m - h * GAUSS16_X[k]) + f(m + h * GAUSS16_X[k]));
  return h * sum;
}

/* ---------------- Maugis (the paper's law, today's pair) ---------------- */

// F = 2 pi gamma R_h cos(theta) (1 - d/sqrt(d^2 + 2V/(pi R_h))): the functions of contact_law.h,
// not a second copy, with F0 and c factored as BridgeLaw does (per unit R_h, then scaled), so that
// the force is bit-identical to today's pair. Energy in closed form.
struct MaugisLaw {
  double f0, c;

  static MaugisLaw make(double gamma, double volume, double theta, double ri, double rj)
  {
    const double rh = harmonic_radius(ri, rj);
    return {capillary_f0(gamma, 1.0, std::cos(theta)) * rh, capillary_c(volume, 1.0) / rh};
  }
  double force(double d) const { return capillary_force(f0, c, d); }
  double energy(double d, double drupt) const { return capillary_energy(f0, c, d, drupt); }
};

/* ---------------- Willett et al. 2000, closed form with contact angle ---------------- */

// Willett, Adams, Johnson, Seville, Langmuir 16, 9396 (2000), their closed-form fit to the
// Laplace-Young solutions for equal spheres: F = 2 pi gamma R F*, ln F* = f1 - f2 exp(f3 ln S+ +
// f4 ln^2 S+), S+ = (S/2) sqrt(R/V) with S the full gap, f1..f4 polynomials in ln V* and theta (V* =
// V/R^3); cos(theta) is inside the fit. Unequal spheres: R = R_h (Derjaguin; the paper's own
// unequal-sphere form is not implemented). Fitted for V* up to about 0.1 and theta up to about 50
// degrees. There f4 < -0.005 (tested), so that F* tends to exp(f1) at contact: the force in
// overlap. S+ is floored at 1e-300 (ln = -691), which gives that limit without a branch (f4 ln^2 S+
// < -2e3 there).
struct WillettLaw {
  double pref;    // 2 pi gamma R_h
  double f1, f2, f3, f4;
  double k;    // S+ per unit gap: sqrt(R_h/V)/2

  static WillettLaw make(double gamma, double volume, double theta, double ri, double rj)
  {
    const double r = harmonic_radius(ri, rj);
    const double l = std::log(volume / (r * r * r));
    const double t = theta, t2 = theta * theta;
    WillettLaw w;
    w.pref = 2.0 * PI * gamma * r;
    w.f1 = (-0.44507 + 0.050832 * t - 1.1466 * t2) +
        l *
            ((-0.1119 - 0.000411 * t - 0.1490 * t2) +
             l *
                 ((-0.012101 - 0.0036456 * t - 0.01255 * t2) +
                  l * (-0.0005 - 0.0003505 * t - 0.00029076 * t2)));
    w.f2 = (1.9222 - 0.57473 * t - 1.2918 * t2) +
        l *
            ((-0.0668 - 0.1201 * t - 0.22574 * t2) +
             l * (-0.0013375 - 0.0068988 * t - 0.01137 * t2));
    w.f3 = (1.268 - 0.01396 * t - 0.23566 * t2) +
        l *
            ((0.198 + 0.092 * t - 0.06418 * t2) +
             l *
                 ((0.02232 + 0.02238 * t - 0.009853 * t2) +
                  l * (0.0008585 + 0.001318 * t - 0.00053 * t2)));
    w.f4 = (-0.010703 + 0.073776 * t - 0.34742 * t2) +
        l *
            ((0.03345 + 0.04543 * t - 0.09056 * t2) +
             l * (0.0018574 + 0.004456 * t - 0.006257 * t2));
    w.k = 0.5 * std::sqrt(r / volume);
    return w;
  }

  // F at ln S+ = t
  double force_ln(double t) const { return pref * std::exp(f1 - f2 * std::exp(t * (f3 + f4 * t))); }

  double force(double d) const
  {
    const double sp = d * k;
    return force_ln(std::log(sp > 1e-300 ? sp : 1e-300));
  }

  // No closed form: int F ds in the variable t = ln S+ (ds = s dt), where the integrand s F(s) is
  // smooth (F is a function of ln S+) and decays as e^t towards contact. 16-point Gauss-Legendre
  // panels of widths 3, 6, 12, 24 down from t(drupt), stopped at t(d) or 40 below t(drupt); what lies
  // below (a gap under e^-40 drupt) is F s at the stop, F being flat there. At most 64 force
  // evaluations; relative error below 1e-14 for V* in [1e-6, 0.1], theta in [0, 50] degrees (tested
  // against an independent adaptive quadrature, to 1e-10)
  double energy(double d, double drupt) const
  {
    const double dpos = d > 0.0 ? d : 0.0;
    const double thi = std::log(drupt * k);
    const double tlow = thi - 40.0;
    const double td = dpos * k > 0.0 ? std::log(dpos * k) : tlow;
    const double tstop = td > tlow ? td : tlow;
    const double s_per_exp = 1.0 / k;    // s = e^t / k
    auto integrand = [this, s_per_exp](double t) {
      return s_per_exp * std::exp(t) * force_ln(t);
    };
    double work = 0.0, top = thi, width = 3.0;
    while (top > tstop) {
      const double lo = top - width > tstop ? top - width : tstop;
      work += gauss16(integrand, lo, top);
      top = lo;
      width *= 2.0;
    }
    const double sstop = s_per_exp * std::exp(tstop);
    if (dpos < sstop) work += force_ln(tstop) * (sstop - dpos);
    return -work + (d < 0.0 ? force(0.0) * d : 0.0);
  }
};

/* ---------------- Rabinovich et al. 2005 ---------------- */

// Rabinovich, Esayanur, Moudgil, Langmuir 21, 11208 (2005), sphere-sphere at gap H:
// F = 2 pi gamma R cos(theta)/(1 + H/(2 d_sp)) + 2 pi gamma R sin(alpha) sin(theta + alpha), with the
// immersion height d_sp = (H/2)(-1 + sqrt(1 + 2V/(pi R H^2))) and the filling angle alpha^2 = 2 d_sp/R.
// The first term is Maugis's law exactly (1/(1 + H/(2 d_sp)) = 1 - H/sqrt(H^2 + 2V/(pi R))): it is
// MaugisLaw here; the second is the surface-tension force on the contact line. Unequal spheres: R =
// R_h (Derjaguin's rule). alpha^2 = (sqrt(H^2 + c) - H)/R = c/(R (sqrt(H^2 + c) + H)), c =
// 2V/(pi R), is written without the cancellation; at H = 0 it is sqrt(c)/R (the force in overlap)
struct RabinovichLaw {
  MaugisLaw first;
  double pref;    // 2 pi gamma R_h
  double theta;
  double cr;    // c/R_h: alpha^2 = cr/(sqrt(H^2 + c) + H)

  static RabinovichLaw make(double gamma, double volume, double theta, double ri, double rj)
  {
    const double rh = harmonic_radius(ri, rj);
    const MaugisLaw m = MaugisLaw::make(gamma, volume, theta, ri, rj);
    return {m, 2.0 * PI * gamma * rh, theta, m.c / rh};
  }

  double alpha(double d) const
  {
    const double h = d > 0.0 ? d : 0.0;
    return std::sqrt(cr / (std::sqrt(h * h + first.c) + h));
  }
  double second_term(double d) const
  {
    const double a = alpha(d);
    return pref * std::sin(a) * std::sin(theta + a);
  }
  double force(double d) const { return first.force(d) + second_term(d); }

  // first term: Maugis's closed form; second term: 16-point Gauss-Legendre in w, H = sqrt(c) sinh(w),
  // where sqrt(H^2 + c) - H = sqrt(c) e^-w makes alpha and the integrand entire in w (relative
  // error below 1e-14 for V* in [1e-6, 0.1], theta in [0, 50] degrees)
  double energy(double d, double drupt) const
  {
    const double sc = std::sqrt(first.c);
    const double dpos = d > 0.0 ? d : 0.0;
    auto integrand = [this, sc](double w) {
      const double a = std::sqrt(cr * std::exp(-w) / sc);
      return pref * std::sin(a) * std::sin(theta + a) * sc * std::cosh(w);
    };
    const double work2 = gauss16(integrand, std::asinh(dpos / sc), std::asinh(drupt / sc));
    return first.energy(d, drupt) - work2 + (d < 0.0 ? second_term(0.0) * d : 0.0);
  }
};

/* ---------------- Soulie et al. 2006, polydisperse fit ---------------- */

// Soulie, Cherblanc, El Youssoufi, Saix, Int. J. Numer. Anal. Meth. Geomech. 30, 213 (2006), a fit
// to Laplace-Young solutions for unequal spheres: F = pi gamma sqrt(Ri Rj) (c + exp(a D/R + b)),
// R = max(Ri, Rj), V* = V/R^3, a = -1.1 V*^-0.53, b = (-0.148 ln V* - 0.96) theta^2 - 0.0082 ln V* +
// 0.48, c = 0.0018 ln V* + 0.078 (theta in radians). In overlap: the value at D = 0. Energy in closed
// form: int F dD = pi gamma sqrt(Ri Rj) (c D + (R/a) exp(a D/R + b)).
struct SoulieLaw {
  double pref;    // pi gamma sqrt(Ri Rj)
  double a_r;     // a/R
  double b, c;

  static SoulieLaw make(double gamma, double volume, double theta, double ri, double rj)
  {
    const double r = larger_radius(ri, rj);
    const double vs = volume / (r * r * r);
    const double l = std::log(vs);
    SoulieLaw s;
    s.pref = PI * gamma * std::sqrt(ri * rj);
    s.a_r = -1.1 * std::pow(vs, -0.53) / r;
    s.b = (-0.148 * l - 0.96) * theta * theta - 0.0082 * l + 0.48;
    s.c = 0.0018 * l + 0.078;
    return s;
  }

  double force(double d) const
  {
    const double h = d > 0.0 ? d : 0.0;
    return pref * (c + std::exp(a_r * h + b));
  }
  double energy(double d, double drupt) const
  {
    const double h = d > 0.0 ? d : 0.0;
    // exp(b) (exp(a_r D) - exp(a_r h)) as exp(b + a_r h) expm1(a_r (D - h)): no cancellation near D
    const double work =
        pref * (c * (drupt - h) + std::exp(b + a_r * h) * std::expm1(a_r * (drupt - h)) / a_r);
    return -work + (d < 0.0 ? force(0.0) * d : 0.0);
  }
};

/* ---------------- one bridge of a pair, by the law chosen (the pair's per-contact kernels) ---------------- */

// the law of each CapillaryLawKind, for a kernel templated on the kind
template <int KIND> struct CapillaryLawOf;
template <> struct CapillaryLawOf<LAW_MAUGIS> {
  using type = MaugisLaw;
};
template <> struct CapillaryLawOf<LAW_WILLETT> {
  using type = WillettLaw;
};
template <> struct CapillaryLawOf<LAW_RABINOVICH> {
  using type = RabinovichLaw;
};
template <> struct CapillaryLawOf<LAW_SOULIE> {
  using type = SoulieLaw;
};
template <int KIND> using CapillaryLaw = typename CapillaryLawOf<KIND>::type;

// The one runtime choice among the laws: f called with std::integral_constant<int, kind> of the kind
// (a CapillaryLawKind; Maugis for any other value), so that the caller instantiates its code per law
template <class F> inline decltype(auto) with_capillary_law(int kind, F &&f)
{
  switch (kind) {
    case LAW_WILLETT:
      return f(std::integral_constant<int, LAW_WILLETT>{});
    case LAW_RABINOVICH:
      return f(std::integral_constant<int, LAW_RABINOVICH>{});
    case LAW_SOULIE:
      return f(std::integral_constant<int, LAW_SOULIE>{});
    default:
      return f(std::integral_constant<int, LAW_MAUGIS>{});
  }
}

// The force at contact (gap 0) of a bridge of volume V > 0 by the law kind (a CapillaryLawKind): the F0
// of a reduced pressure sigma a^2/F0. Maugis's is 2 pi gamma R_h cos(theta) whatever V; the others
// depend on V (and Willett's and Soulie's on theta through their fits)
inline double capillary_force_at_contact(int kind, double gamma, double volume, double theta,
                                         double ri, double rj)
{
  return with_capillary_law(kind, [&](auto k) {
    return CapillaryLaw<decltype(k)::value>::make(gamma, volume, theta, ri, rj).force(0.0);
  });
}

// the volume of a bridge: V as given, or with a ratio r (pair_coeff vratio) V = r a_h^3, a_h = 2 R_h
inline double bridge_volume(double volume, bool ratio, double rh)
{
  return ratio ? volume * 8.0 * rh * rh * rh : volume;
}

// A bridge of volume V between grains of radii ri, rj: the law's constants and (drupt) its rupture
// distance by the criterion rule
template <class Law>
inline Law bridge_of_volume(double gamma, double volume, double theta, int rule, double ri,
                            double rj, double &drupt)
{
  drupt = capillary_rupture_distance(rule, volume, theta, ri, rj);
  return Law::make(gamma, volume, theta, ri, rj);
}

// The pair's overlap choice (contact_law.h, OVERLAP_F0 or OVERLAP_ZERO) on top of any law: with
// OVERLAP_ZERO no force at d < 0 and a flat potential U(0) there
template <class Law> inline double bridge_force(const Law &law, double d, int overlap)
{
  return d < 0.0 && overlap == OVERLAP_ZERO ? 0.0 : law.force(d);
}

template <class Law>
inline double bridge_energy(const Law &law, double d, double drupt, int overlap)
{
  return law.energy(d < 0.0 && overlap == OVERLAP_ZERO ? 0.0 : d, drupt);
}

}    // namespace GranularWet

#endif
