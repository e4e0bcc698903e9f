/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR_WET: wet frictional spheres for LAMMPS (GPL-2.0, as LAMMPS).

   The contact force of pair wet/hertz/mindlin for a batch of contacts held
   as structure of arrays, so that the compiler turns the loop over the
   batch into SIMD code (square roots and divisions of several contacts at
   once). The per-contact law is contact_lane(): branch-free (selects, not
   jumps), the same composition of the laws of contact_law.h that the unit
   tests check against them; single() of the pair calls it for one contact.
   No LAMMPS includes.
------------------------------------------------------------------------- */

#ifndef GRANULAR_WET_CONTACT_BATCH_H
#define GRANULAR_WET_CONTACT_BATCH_H

#include "compiler_support.h"
#include "contact_law.h"

#include <cmath>

namespace GranularWet {

constexpr int BATCH = 32;

// one contact given by plain values (for single() and the tests; the kernel fills its arrays)
struct ContactInput {
  double d[3];                        // xi - xj
  double radi, radj, mi, mj, mfix;    // mfix > 0: m* of a contact with a frozen grain
  double v[3];                        // vi - vj
  double w[3];                        // Ri wi + Rj wj
  double kn, kt, mu, zeta, xt, fcap, cvol, dvol, ratio;    // PairWetHertzMindlin::Param
  double visc, visct, hmin, hrel;                          // the meniscus viscosity (Param)
  double ctot, ozero;    // coulomb total, overlap_cap zero (Param, as 0 or 1)
  double u[3], aprev;    // history
};

// Unused lanes keep the values of an earlier contact (or of the benign one set by reset()),
// so that the whole batch can always be computed: no remainder loop, and a contact gets the
// same arithmetic whatever its place in the batch.
struct alignas(64) ContactBatch {
  // geometry: rij = xi - xj and its square, radii, masses (mfix > 0: m* of a contact with a
  // frozen grain, used instead of mi mj/(mi+mj))
  double dx[BATCH], dy[BATCH], dz[BATCH], rsq[BATCH];
  double radi[BATCH], radj[BATCH], mi[BATCH], mj[BATCH], mfix[BATCH];
  // vi - vj and Ri wi + Rj wj; wi + wj (with EVFLAG only: the dissipation's lever arms)
  double vx[BATCH], vy[BATCH], vz[BATCH], wx[BATCH], wy[BATCH], wz[BATCH];
  double ox[BATCH], oy[BATCH], oz[BATCH];
  // type-pair parameters (PairWetHertzMindlin::Param)
  double kn[BATCH], kt[BATCH], mu[BATCH], zeta[BATCH], xt[BATCH], fcap[BATCH];
  double cvol[BATCH], dvol[BATCH], ratio[BATCH];
  double visc[BATCH], visct[BATCH], hmin[BATCH], hrel[BATCH];
  // the model's choices (Param::coulomb, Param::overlap) as 0.0 or 1.0: selects, not branches
  double ctot[BATCH], ozero[BATCH];
  // in and out: tangential displacement and contact radius of the last step (the history)
  double ux[BATCH], uy[BATCH], uz[BATCH], ac[BATCH];
  // out: force on i, torques on i and j; with EVFLAG also the normal force (contact part, >= 0),
  // the bridge force acting in overlap (F0, or 0 with overlap_cap zero), the tangential force, the
  // conservative energy, and the lubrication forces of the bridge (normal, positive = repulsive,
  // and tangential); the energy dissipated in the step by the normal damping, the tangential
  // contact and the lubrication (contact_law.h; used by pair_style dissipation yes)
  double fx[BATCH], fy[BATCH], fz[BATCH];
  double tix[BATCH], tiy[BATCH], tiz[BATCH], tjx[BATCH], tjy[BATCH], tjz[BATCH];
  double fn[BATCH], f0[BATCH], ftx[BATCH], fty[BATCH], ftz[BATCH], eng[BATCH];
  double fvn[BATCH], fvx[BATCH], fvy[BATCH], fvz[BATCH];
  double dnorm[BATCH], dtan[BATCH], dlub[BATCH], ecap[BATCH];    // ecap: the bridge's potential

  void set(int k, const ContactInput &c)
  {
    dx[k] = c.d[0];
    dy[k] = c.d[1];
    dz[k] = c.d[2];
    rsq[k] = c.d[0] * c.d[0] + c.d[1] * c.d[1] + c.d[2] * c.d[2];
    radi[k] = c.radi;
    radj[k] = c.radj;
    mi[k] = c.mi;
    mj[k] = c.mj;
    mfix[k] = c.mfix;
    vx[k] = c.v[0];
    vy[k] = c.v[1];
    vz[k] = c.v[2];
    wx[k] = c.w[0];
    wy[k] = c.w[1];
    wz[k] = c.w[2];
    ox[k] = oy[k] = oz[k] = 0.0;
    kn[k] = c.kn;
    kt[k] = c.kt;
    mu[k] = c.mu;
    zeta[k] = c.zeta;
    xt[k] = c.xt;
    fcap[k] = c.fcap;
    cvol[k] = c.cvol;
    dvol[k] = c.dvol;
    ratio[k] = c.ratio;
    visc[k] = c.visc;
    visct[k] = c.visct;
    hmin[k] = c.hmin;
    hrel[k] = c.hrel;
    ctot[k] = c.ctot;
    ozero[k] = c.ozero;
    ux[k] = c.u[0];
    uy[k] = c.u[1];
    uz[k] = c.u[2];
    ac[k] = c.aprev;
  }

  void reset()
  {
    for (int k = 0; k < BATCH; k++) {
      dx[k] = 0.9;
      dy[k] = dz[k] = 0.0;
      rsq[k] = 0.81;
      radi[k] = radj[k] = 0.5;
      mi[k] = mj[k] = 1.0;
      mfix[k] = 0.0;
      vx[k] = vy[k] = vz[k] = wx[k] = wy[k] = wz[k] = 0.0;
      ox[k] = oy[k] = oz[k] = 0.0;
      kn[k] = kt[k] = 1.0;
      mu[k] = zeta[k] = xt[k] = fcap[k] = 0.0;
      cvol[k] = 1.0;
      dvol[k] = ratio[k] = 0.0;
      visc[k] = visct[k] = hmin[k] = 0.0;
      hrel[k] = 0.01;
      ctot[k] = ozero[k] = 0.0;
      ux[k] = uy[k] = uz[k] = ac[k] = 0.0;
    }
  }
};

// the bridge law of lane k
GW_ALWAYS_INLINE BridgeLaw bridge_law(const ContactBatch &b, int k)
{
  return BridgeLaw{b.fcap[k], b.cvol[k], b.dvol[k], b.ratio[k] != 0.0};
}

// WET: 0 dry; 1 capillary bridges; 2 bridges with normal lubrication (viscosity); 3 with normal and
// tangential lubrication (needs FRICTION, which computes the tangential velocity and torques)
constexpr int WET_DRY = 0, WET_BRIDGE = 1, WET_VISC = 2, WET_VISC_T = 3;

// One contact (rsq < (Ri+Rj)^2) of the batch. UPDATE: advance the history by one step
// (rotation into the tangent plane, + vt dt); without it the history is only rescaled
// and capped, as for the force evaluations of a run's set-up and for single().
// EXACT = 0 may be used when no contact of the batch turns its spring by (u.n)^2/|u|^2 >= 1e-4
// in this step (then the series of the rotation is exact to round-off); TDAMP = 0 when no
// contact has tangential damping. Both save square roots and divisions of every lane.
template <int WET, int FRICTION, int DAMP, int EVFLAG, int UPDATE, int EXACT = 1, int TDAMP = 1>
GW_ALWAYS_INLINE void contact_lane(ContactBatch &b, int k, double dt)
{
  static_assert(WET < WET_VISC_T || FRICTION,
                "tangential lubrication is computed with the friction terms");
  const double radi = b.radi[k], radj = b.radj[k];
  const double radsum = radi + radj;
  const double r = std::sqrt(b.rsq[k]);
  const double h = radsum - r;

  // one division for 1/r, R*, m*, 1/|u|^2 and 1/a_prev
  const double mi = DAMP ? b.mi[k] : 1.0, mj = DAMP ? b.mj[k] : 1.0;
  const double msum = mi + mj;
  double u2 = 1.0, ux = 0.0, uy = 0.0, uz = 0.0, aprev = 0.0, ap = 1.0;
  if (FRICTION) {
    ux = b.ux[k];
    uy = b.uy[k];
    uz = b.uz[k];
    const double w = ux * ux + uy * uy + uz * uz;
    u2 = w > 1e-150 ? w : 1.0;
    aprev = b.ac[k];
    ap = aprev > 0.0 ? aprev : 1.0;
  }
  const double rr = r * radsum;
  const double p1 = rr * msum, p2 = u2 * ap;
  const double inv = 1.0 / (p1 * p2);
  const double i1 = p1 * inv, i2 = p2 * inv;    // 1/(u2 ap), 1/(rr msum)
  const double rinv = radsum * msum * i2;
  const double rstar = radi * radj * r * msum * i2;
  const double nx = b.dx[k] * rinv, ny = b.dy[k] * rinv, nz = b.dz[k] * rinv;
  const double a_c = std::sqrt(rstar * h);
  const double kn = b.kn[k];
  const double fel = hertz_force(kn, a_c, h);

  const double vr0 = b.vx[k], vr1 = b.vy[k], vr2 = b.vz[k];
  const double vnnr = vr0 * nx + vr1 * ny + vr2 * nz;
  double fn = fel, cdamp = 0.0;
  if (DAMP) {
    const double mfix = b.mfix[k];
    const double meff = mfix > 0.0 ? mfix : mi * mj * rr * i2;
    cdamp = damping_coefficient(b.zeta[k], meff, hertz_stiffness(kn, a_c));
    fn = normal_contact_force(fel, cdamp, vnnr);
  }
  double fntot = fn, f0 = 0.0, fvn = 0.0, hlub = 1.0;
  if (WET) {
    // the bridge force in overlap: F0 = 2 pi Gamma cos(theta) R_h, or 0 (overlap_cap zero)
    f0 = capillary_overlap_force(bridge_law(b, k).f0(2.0 * rstar), b.ozero[k] != 0.0);
    fntot -= f0;
  }
  if (WET >= WET_VISC) {
    // a force of the liquid, not of the solid contact: outside the never-tensile rule and the
    // Coulomb bound. Overlapping grains are at the lubrication gap h_min
    const double c = bridge_law(b, k).c(2.0 * rstar);
    hlub = b.hmin[k] + b.hrel[k] * rstar;
    fvn = -lubrication_coefficient(b.visc[k], rstar, c, hlub) * vnnr;
    fntot += fvn;
  }
  double fx = fntot * nx, fy = fntot * ny, fz = fntot * nz;
  double ft0 = 0.0, ft1 = 0.0, ft2 = 0.0, etan = 0.0, fvt0 = 0.0, fvt1 = 0.0, fvt2 = 0.0;
  double dtan = 0.0, dlub_t = 0.0;

  if (FRICTION) {
    const double vt0 = vr0 - vnnr * nx, vt1 = vr1 - vnnr * ny, vt2 = vr2 - vnnr * nz;
    const double wr0 = b.wx[k], wr1 = b.wy[k], wr2 = b.wz[k];
    const double vtr0 = vt0 - (wr1 * nz - wr2 * ny);
    const double vtr1 = vt1 - (wr2 * nx - wr0 * nz);
    const double vtr2 = vt2 - (wr0 * ny - wr1 * nx);
    const double kt_eff = b.kt[k] * a_c;
    const double u_old[3] = {ux, uy, uz};
    // the Coulomb bound mu N: N = F_N, or (coulomb total) the net normal force with the bridge
    const double fcrit = b.mu[k] * (WET ? coulomb_normal_force(fn, f0, b.ctot[k] != 0.0) : fn);

    // (u.n)^2/|u|^2 before the rescale (which does not change it)
    const double un0 = ux * nx + uy * ny + uz * nz;
    const double x = un0 * un0 * (ap * i1);    // 1/|u|^2 from the shared division
    // mindlin_rescale_displacement: shrink u when the contact unloads
    const double srescale = a_c < aprev ? a_c * (u2 * i1) : 1.0;
    ux *= srescale;
    uy *= srescale;
    uz *= srescale;
    if (UPDATE) {
      // rotate_into_plane: u into the new tangent plane at its old length (skipped when the
      // normal part is negligible, as LAMMPS does)
      const double un = ux * nx + uy * ny + uz * nz;
      const double srot = EXACT ? rotation_factor(x) : rotation_series(x);
      const bool turn = std::fabs(un) * kt_eff > 1e-10 * fcrit;
      // two selects per contact instead of one per component: u - 0 n and 1 u leave u as it is
      const double tun = turn ? un : 0.0, ts = turn ? srot : 1.0;
      ux = (ux - tun * nx) * ts + vtr0 * dt;
      uy = (uy - tun * ny) * ts + vtr1 * dt;
      uz = (uz - tun * nz) * ts + vtr2 * dt;
    }
    // coulomb_tangential: spring + tangential damping, capped at mu Fn with u put back on the cone
    const double cdt = TDAMP ? b.xt[k] * cdamp : 0.0;
    ft0 = -kt_eff * ux - cdt * vtr0;
    ft1 = -kt_eff * uy - cdt * vtr1;
    ft2 = -kt_eff * uz - cdt * vtr2;
    const double fsq = ft0 * ft0 + ft1 * ft1 + ft2 * ft2;
    const bool slide = fsq > fcrit * fcrit;
    const bool spring = ux * ux + uy * uy + uz * uz != 0.0;
    const double s = fcrit / std::sqrt(slide ? fsq : 1.0);
    const double sf = slide ? (spring ? s : 0.0) : 1.0;
    ft0 *= sf;
    ft1 *= sf;
    ft2 *= sf;
    const bool cone = slide && spring;
    const double su = cone ? s : 1.0;
    if (TDAMP) {
      const double g = cone && kt_eff > 0.0 ? (s - 1.0) * cdt / kt_eff : 0.0;
      ux = su * ux + g * vtr0;
      uy = su * uy + g * vtr1;
      uz = su * uz + g * vtr2;
    } else {
      ux *= su;
      uy *= su;
      uz *= su;
    }
    b.ux[k] = ux;
    b.uy[k] = uy;
    b.uz[k] = uz;
    b.ac[k] = a_c;
    // tangential lubrication, after the Coulomb cap (a force of the liquid, not of friction)
    double fq0 = ft0, fq1 = ft1, fq2 = ft2;
    if (WET >= WET_VISC_T) {
      const double ct = lubrication_tangential_coefficient(b.visct[k], rstar, hlub);
      fvt0 = -ct * vtr0;
      fvt1 = -ct * vtr1;
      fvt2 = -ct * vtr2;
      fq0 += fvt0;
      fq1 += fvt1;
      fq2 += fvt2;
    }
    fx += fq0;
    fy += fq1;
    fz += fq2;
    // torque -(n x Ft) about each centre, lever arm to the contact plane
    const double tx = -(ny * fq2 - nz * fq1);
    const double ty = -(nz * fq0 - nx * fq2);
    const double tz = -(nx * fq1 - ny * fq0);
    const double li = radi - 0.5 * h, lj = radj - 0.5 * h;
    b.tix[k] = tx * li;
    b.tiy[k] = ty * li;
    b.tiz[k] = tz * li;
    b.tjx[k] = tx * lj;
    b.tjy[k] = ty * lj;
    b.tjz[k] = tz * lj;
    if (EVFLAG) {
      // the work of the tangential forces on the grains, at the velocity of their lever arms li, lj
      const double vk[3] = {vtr0, vtr1, vtr2}, ws[3] = {b.ox[k], b.oy[k], b.oz[k]};
      const double nv[3] = {nx, ny, nz};
      double vtr[3];
      lever_arm_velocity(vk, 0.5 * h, ws, nv, vtr);
      const double u[3] = {ux, uy, uz}, ft[3] = {ft0, ft1, ft2};
      const double fd[3] = {-cdt * vtr0, -cdt * vtr1, -cdt * vtr2};
      const double fvt[3] = {fvt0, fvt1, fvt2};
      etan = mindlin_energy(kt_eff, u);
      dtan = tangential_dissipation(u_old, b.kt[k] * aprev, ft, fd, vtr, dt, etan);
      dlub_t = force_dissipation(fvt, vtr, dt);
    }
  }
  b.fx[k] = fx;
  b.fy[k] = fy;
  b.fz[k] = fz;
  if (EVFLAG) {    // the parts, for single(), and the dissipation of the step
    b.fn[k] = fn;
    b.f0[k] = f0;
    b.ftx[k] = ft0;
    b.fty[k] = ft1;
    b.ftz[k] = ft2;
    b.fvn[k] = fvn;
    b.fvx[k] = fvt0;
    b.fvy[k] = fvt1;
    b.fvz[k] = fvt2;
    b.dnorm[k] = DAMP ? normal_damping_dissipation(fn, fel, vnnr, dt) : 0.0;
    b.dtan[k] = dtan;
    b.dlub[k] = normal_force_dissipation(fvn, vnnr, dt) + dlub_t;
  }

  if (EVFLAG) {
    double e = hertz_energy(kn, a_c, h) + etan;
    if (WET) {
      // the bridge's potential inside overlap, with the bridge geometry of the pair (V or V/a_h^3)
      const BridgeLaw law = bridge_law(b, k);
      const double rh = 2.0 * rstar;
      // F0 itself (f0 is the force in overlap): the potential at d >= 0 is that of any
      // overlap_cap choice
      const double ecap = capillary_energy(law.f0(rh), law.c(rh), -h, law.drupt(rh),
                                           b.ozero[k] != 0.0 ? OVERLAP_ZERO : OVERLAP_F0);
      b.ecap[k] = ecap;
      e += ecap;
    }
    b.eng[k] = e;
  }
}

template <int WET, int FRICTION, int DAMP, int EVFLAG, int UPDATE, int EXACT, int TDAMP>
GW_ALWAYS_INLINE void contact_loop(ContactBatch &b, double dt)
{
  for (int k = 0; k < BATCH; k++)
    contact_lane<WET, FRICTION, DAMP, EVFLAG, UPDATE, EXACT, TDAMP>(b, k, dt);
}

// the whole batch (all BATCH lanes) in one SIMD loop, the one without exact rotation or tangential
// damping when no lane needs them (checked first: a few multiplications per lane)
template <int WET, int FRICTION, int DAMP, int EVFLAG, int UPDATE>
GW_ALWAYS_INLINE void contact_batch_body(ContactBatch &b, double dt)
{
  if (!(FRICTION && UPDATE && DAMP)) {
    contact_loop<WET, FRICTION, DAMP, EVFLAG, UPDATE, 1, 1>(b, dt);
    return;
  }
  int exact = 0, tdamp = 0;
  for (int k = 0; k < BATCH; k++) {
    // (u.n)^2/|u|^2 >= 1e-4 without the square root and division (with a margin against rounding)
    const double ud = b.ux[k] * b.dx[k] + b.uy[k] * b.dy[k] + b.uz[k] * b.dz[k];
    const double uu = b.ux[k] * b.ux[k] + b.uy[k] * b.uy[k] + b.uz[k] * b.uz[k];
    exact |= ud * ud > 0.5e-4 * uu * b.rsq[k];
    tdamp |= b.xt[k] != 0.0;
  }
  if (exact) {
    if (tdamp)
      contact_loop<WET, FRICTION, DAMP, EVFLAG, UPDATE, 1, 1>(b, dt);
    else
      contact_loop<WET, FRICTION, DAMP, EVFLAG, UPDATE, 1, 0>(b, dt);
  } else {
    if (tdamp)
      contact_loop<WET, FRICTION, DAMP, EVFLAG, UPDATE, 0, 1>(b, dt);
    else
      contact_loop<WET, FRICTION, DAMP, EVFLAG, UPDATE, 0, 0>(b, dt);
  }
}

template <int WET, int FRICTION, int DAMP, int EVFLAG, int UPDATE>
void contact_batch(ContactBatch &b, double dt)
{
  contact_batch_body<WET, FRICTION, DAMP, EVFLAG, UPDATE>(b, dt);
}

#ifdef GRANULAR_WET_X86_SIMD
// the same loop compiled for AVX2 + FMA (4 contacts per instruction) and for AVX-512 (8, with mask
// registers for the selects); the pair picks one at run time (cpu_has), so that the plugin itself
// stays generic x86-64
template <int WET, int FRICTION, int DAMP, int EVFLAG, int UPDATE>
GW_TARGET_AVX2 void contact_batch_avx2(ContactBatch &b, double dt)
{
  contact_batch_body<WET, FRICTION, DAMP, EVFLAG, UPDATE>(b, dt);
}

template <int WET, int FRICTION, int DAMP, int EVFLAG, int UPDATE>
GW_TARGET_AVX512 void contact_batch_avx512(ContactBatch &b, double dt)
{
  contact_batch_body<WET, FRICTION, DAMP, EVFLAG, UPDATE>(b, dt);
}
#endif

// instruction sets of the batch loop
enum class Simd { PORTABLE = 0, AVX2 = 1, AVX512 = 2 };

inline bool cpu_has(Simd isa)
{
  if (isa == Simd::AVX2) return cpu_avx2();
  if (isa == Simd::AVX512) return cpu_avx512();
  return isa == Simd::PORTABLE;
}

// the default: AVX2 where the CPU has it. AVX-512 is only taken when asked for (some CPUs lower
// their clock for it; doc/performance.rst has its measured speed here)
inline Simd default_simd()
{
  return cpu_has(Simd::AVX2) ? Simd::AVX2 : Simd::PORTABLE;
}

}    // namespace GranularWet

#endif
