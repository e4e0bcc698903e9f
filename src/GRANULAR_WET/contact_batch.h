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

// WET: 0 dry; 1 capillary bridges; 2 bridges with normal lubrication (viscosity); 3 with normal and
// tangential lubrication (needs FRICTION, which computes the tangential velocity and torques)
constexpr int WET_DRY = 0, WET_BRIDGE = 1, WET_VISC = 2, WET_VISC_T = 3;

// The derived parameters of a type pair (pair_wet_hertz_mindlin.cpp: set_param), the one list of
// them: ContactInput holds one, ContactBatch the same fields per lane, filled by set_lane_param
struct TypePairParam {
  double kn;        // (4/3) E*
  double kt;        // 8 G*
  double mu;        // Coulomb friction coefficient
  double zeta;      // normal damping, fraction of critical
  double damp_t;    // tangential damping, ratio to the normal one (pair_coeff damp_t)
  double fcap;      // 2 pi Gamma cos(theta): F0 = fcap R_h (0: dry)
  double cvol;      // c = 2V/(pi R_h): cvol/R_h (absolute V) or cvol R_h^2 (V/a_h^3 ratio)
  double dvol;      // D_rupt: dvol (absolute V) or dvol R_h (ratio)
  int ratio;        // 1: V given as V/a_h^3 with a_h = 2 R_h
  double visc;      // 6 pi eta of the meniscus (0: no lubrication)
  double visct;     // 6 pi eta for the tangential lubrication (0: off)
  double hmin;      // lubrication gap floor h_min = hmin + hrel R* (hmin given, or hrel = 0.01)
  double hrel;
  int coulomb;    // COULOMB_CONTACT or COULOMB_TOTAL: the N of |F_T| <= mu N
  int overlap;    // OVERLAP_F0 or OVERLAP_ZERO: the bridge force in overlap
  // the capillary law (capillary_law.h's CapillaryLawKind) and rupture criterion (RuptureRule), and
  // what the laws other than the type pair's Maugis constants make each bridge from: gamma, the
  // volume as given (V, or V/a_h^3 with ratio) and theta in radians
  int law, rupture;
  double gamma, volume, theta;
};

// one contact given by plain values (for single() and the tests; the kernel fills its arrays)
struct ContactInput {
  double d[3];                        // xi - xj
  double radi, radj, mi, mj, mfix;    // mfix > 0: m* of a contact with a frozen grain
  double v[3];                        // vi - vj
  double w[3];                        // Ri wi + Rj wj
  TypePairParam p;
  double u[3], aprev;    // history
};

// Structure of arrays, one field per lane, so that the loop over the lanes is SIMD code: the
// fields of ContactInput (the type pair's among them: TypePairParam) spread out, with the model's
// choices as 0.0/1.0 for selects. Unused lanes keep the values of an earlier contact (or of the
// benign one set by reset()), so that the whole batch can always be computed: no remainder loop,
// and a contact gets the same arithmetic whatever its place in the batch.
struct alignas(64) ContactBatch {
  // geometry: rij = xi - xj and its square, radii, masses (mfix > 0: m* of a contact with a
  // frozen grain, used instead of mi mj/(mi+mj))
  double dx[BATCH], dy[BATCH], dz[BATCH], rsq[BATCH];
  double radi[BATCH], radj[BATCH], mi[BATCH], mj[BATCH], mfix[BATCH];
  // vi - vj and Ri wi + Rj wj; wi + wj (with EVFLAG only: the dissipation's lever arms)
  double vx[BATCH], vy[BATCH], vz[BATCH], wx[BATCH], wy[BATCH], wz[BATCH];
  double wsumx[BATCH], wsumy[BATCH], wsumz[BATCH];
  // type-pair parameters (TypePairParam)
  double kn[BATCH], kt[BATCH], mu[BATCH], zeta[BATCH], damp_t[BATCH], fcap[BATCH];
  double cvol[BATCH], dvol[BATCH], ratio[BATCH];
  double visc[BATCH], visct[BATCH], hmin[BATCH], hrel[BATCH];
  // the model's choices: 1.0 for coulomb total, 1.0 for overlap_cap zero
  double coulomb_total[BATCH], overlap_zero[BATCH];
  // in and out: tangential displacement and contact radius a_c of the last step (the history)
  double ux[BATCH], uy[BATCH], uz[BATCH], a_last[BATCH];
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
  // in, with LANE_LAW (a law of capillary_law.h made per contact by the pair): the bridge force at
  // contact F(0) and, with EVFLAG, its potential U(0)
  double f0law[BATCH], e0law[BATCH];

  // the parameters of a type pair into lane k: only those the kernel of a scene (contact_lane with
  // the same WET, FRICTION, DAMP, EVFLAG) reads; by default all of them
  template <int WET = WET_VISC_T, int FRICTION = 1, int DAMP = 1, int EVFLAG = 1>
  GW_ALWAYS_INLINE void set_lane_param(int k, const TypePairParam &p)
  {
    kn[k] = p.kn;
    if (DAMP) zeta[k] = p.zeta;
    if (FRICTION) {
      kt[k] = p.kt;
      mu[k] = p.mu;
      if (DAMP) damp_t[k] = p.damp_t;
    }
    if (WET) {
      fcap[k] = p.fcap;
      overlap_zero[k] = p.overlap == OVERLAP_ZERO ? 1.0 : 0.0;
      if (FRICTION) coulomb_total[k] = p.coulomb == COULOMB_TOTAL ? 1.0 : 0.0;
      if (EVFLAG || WET >= WET_VISC) {
        cvol[k] = p.cvol;
        dvol[k] = p.dvol;
        ratio[k] = p.ratio;
      }
      if (WET >= WET_VISC) {
        visc[k] = p.visc;
        visct[k] = p.visct;
        hmin[k] = p.hmin;
        hrel[k] = p.hrel;
      }
    }
  }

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
    wsumx[k] = wsumy[k] = wsumz[k] = 0.0;
    set_lane_param(k, c.p);
    ux[k] = c.u[0];
    uy[k] = c.u[1];
    uz[k] = c.u[2];
    a_last[k] = c.aprev;
  }

  // every lane a benign dry contact at rest
  void reset()
  {
    ContactInput c{};
    c.d[0] = 0.9;
    c.radi = c.radj = 0.5;
    c.mi = c.mj = 1.0;
    c.p.kn = c.p.kt = 1.0;
    c.p.cvol = 1.0;
    c.p.hrel = 0.01;
    c.p.coulomb = COULOMB_CONTACT;
    c.p.overlap = OVERLAP_F0;
    for (int k = 0; k < BATCH; k++) set(k, c);
    for (int k = 0; k < BATCH; k++) f0law[k] = e0law[k] = 0.0;
  }
};

// the bridge law of lane k
GW_ALWAYS_INLINE BridgeLaw bridge_law(const ContactBatch &b, int k)
{
  return BridgeLaw{b.fcap[k], b.cvol[k], b.dvol[k], b.ratio[k] != 0.0};
}

// the steps of contact_lane; each reads lane k of the batch and the results of the steps before

// the geometry of a contact and its history, with one division for 1/r, R*, m*, 1/|u|^2 and
// 1/a_prev
struct LaneGeometry {
  double r, h, nx, ny, nz, rstar, a_c, rr, i1, i2;
  double mi, mj;                       // 1.0 without DAMP
  double ux, uy, uz, u2, aprev, ap;    // history u (u2: |u|^2, or 1 for u = 0), a_prev (ap: or 1)
};

template <int FRICTION, int DAMP>
GW_ALWAYS_INLINE LaneGeometry lane_geometry(const ContactBatch &b, int k)
{
  LaneGeometry g;
  const double radi = b.radi[k], radj = b.radj[k];
  const double radsum = radi + radj;
  g.r = std::sqrt(b.rsq[k]);
  g.h = radsum - g.r;
  g.mi = DAMP ? b.mi[k] : 1.0;
  g.mj = DAMP ? b.mj[k] : 1.0;
  const double msum = g.mi + g.mj;
  g.u2 = 1.0;
  g.ux = g.uy = g.uz = 0.0;
  g.aprev = 0.0;
  g.ap = 1.0;
  if (FRICTION) {
    g.ux = b.ux[k];
    g.uy = b.uy[k];
    g.uz = b.uz[k];
    const double w = g.ux * g.ux + g.uy * g.uy + g.uz * g.uz;
    g.u2 = w > 1e-150 ? w : 1.0;
    g.aprev = b.a_last[k];
    g.ap = g.aprev > 0.0 ? g.aprev : 1.0;
  }
  g.rr = g.r * radsum;
  const double p1 = g.rr * msum, p2 = g.u2 * g.ap;
  const double inv = 1.0 / (p1 * p2);
  g.i1 = p1 * inv;    // 1/(u2 ap)
  g.i2 = p2 * inv;    // 1/(rr msum)
  const double rinv = radsum * msum * g.i2;
  g.rstar = radi * radj * g.r * msum * g.i2;
  g.nx = b.dx[k] * rinv;
  g.ny = b.dy[k] * rinv;
  g.nz = b.dz[k] * rinv;
  g.a_c = std::sqrt(g.rstar * g.h);
  return g;
}

// the normal forces: Hertz with damping (fn >= 0), the bridge in overlap f0 and the lubrication fvn
struct LaneNormal {
  double vn, fel, fn, cdamp, f0, fvn, hlub, fntot;
};

template <int WET, int DAMP, int LANE_LAW = 0>
GW_ALWAYS_INLINE LaneNormal lane_normal(const ContactBatch &b, int k, const LaneGeometry &g)
{
  LaneNormal q;
  const double kn = b.kn[k];
  q.fel = hertz_force(kn, g.a_c, g.h);
  q.vn = b.vx[k] * g.nx + b.vy[k] * g.ny + b.vz[k] * g.nz;
  q.fn = q.fel;
  q.cdamp = 0.0;
  if (DAMP) {
    const double mfix = b.mfix[k];
    const double meff = mfix > 0.0 ? mfix : g.mi * g.mj * g.rr * g.i2;
    q.cdamp = damping_coefficient(b.zeta[k], meff, hertz_stiffness(kn, g.a_c));
    q.fn = normal_contact_force(q.fel, q.cdamp, q.vn);
  }
  q.fntot = q.fn;
  q.f0 = 0.0;
  q.fvn = 0.0;
  q.hlub = 1.0;
  if (WET) {
    // the bridge force in overlap: F0 = 2 pi Gamma cos(theta) R_h, or 0 (overlap_cap zero)
    const double f0 = LANE_LAW ? b.f0law[k] : bridge_law(b, k).f0(2.0 * g.rstar);
    q.f0 = capillary_overlap_force(f0, b.overlap_zero[k] != 0.0);
    q.fntot -= q.f0;
  }
  if (WET >= WET_VISC) {
    // a force of the liquid, not of the solid contact: outside the never-tensile rule and the
    // Coulomb bound. Overlapping grains are at the lubrication gap h_min
    const double c = bridge_law(b, k).c(2.0 * g.rstar);
    q.hlub = lubrication_floor(b.hmin[k], b.hrel[k], g.rstar);
    q.fvn = lubrication_normal_force(b.visc[k], g.rstar, c, q.hlub, -g.h, q.vn);
    q.fntot += q.fvn;
  }
  return q;
}

// the tangential spring of one step: u rescaled on unloading, (UPDATE) turned into the tangent
// plane and advanced by vt dt, then the Coulomb cap mu N with u put back on the cone; the force
// ft before the tangential lubrication. u is written back to the lane
template <int WET, int UPDATE, int EXACT, int TDAMP>
GW_ALWAYS_INLINE void lane_tangential(ContactBatch &b, int k, const LaneGeometry &g,
                                      const LaneNormal &q, const double *vtr, double dt, double *ft,
                                      double &cdt)
{
  double ux = g.ux, uy = g.uy, uz = g.uz;
  const double nx = g.nx, ny = g.ny, nz = g.nz;
  const double kt_eff = b.kt[k] * g.a_c;
  // the Coulomb bound mu N: N = F_N, or (coulomb total) the net normal force with the bridge
  const double fcrit =
      b.mu[k] * (WET ? coulomb_normal_force(q.fn, q.f0, b.coulomb_total[k] != 0.0) : q.fn);

  // (u.n)^2/|u|^2 before the rescale (which does not change it)
  const double un0 = ux * nx + uy * ny + uz * nz;
  const double x = un0 * un0 * (g.ap * g.i1);    // 1/|u|^2 from the shared division
  // shrink u when the contact unloads (a_c < a_prev), so that no energy is created
  const double srescale = g.a_c < g.aprev ? g.a_c * (g.u2 * g.i1) : 1.0;
  ux *= srescale;
  uy *= srescale;
  uz *= srescale;
  if (UPDATE) {
    // u into the new tangent plane at its old length (skipped when the normal part is negligible,
    // as LAMMPS does)
    const double un = ux * nx + uy * ny + uz * nz;
    const double srot = EXACT ? rotation_factor(x) : rotation_series(x);
    const bool turn = std::fabs(un) * kt_eff > 1e-10 * fcrit;
    // two selects per contact instead of one per component: u - 0 n and 1 u leave u as it is
    const double tun = turn ? un : 0.0, ts = turn ? srot : 1.0;
    ux = (ux - tun * nx) * ts + vtr[0] * dt;
    uy = (uy - tun * ny) * ts + vtr[1] * dt;
    uz = (uz - tun * nz) * ts + vtr[2] * dt;
  }
  // spring + tangential damping, capped at mu N with u put back on the cone
  cdt = TDAMP ? b.damp_t[k] * q.cdamp : 0.0;
  double ft0 = -kt_eff * ux - cdt * vtr[0];
  double ft1 = -kt_eff * uy - cdt * vtr[1];
  double ft2 = -kt_eff * uz - cdt * vtr[2];
  const double fsq = ft0 * ft0 + ft1 * ft1 + ft2 * ft2;
  const bool slide = fsq > fcrit * fcrit;
  const bool spring = ux * ux + uy * uy + uz * uz != 0.0;
  const double s = fcrit / std::sqrt(slide ? fsq : 1.0);
  const double sf = slide ? (spring ? s : 0.0) : 1.0;
  ft[0] = ft0 * sf;
  ft[1] = ft1 * sf;
  ft[2] = ft2 * sf;
  const bool cone = slide && spring;
  const double su = cone ? s : 1.0;
  if (TDAMP) {
    const double gd = cone && kt_eff > 0.0 ? (s - 1.0) * cdt / kt_eff : 0.0;
    ux = su * ux + gd * vtr[0];
    uy = su * uy + gd * vtr[1];
    uz = su * uz + gd * vtr[2];
  } else {
    ux *= su;
    uy *= su;
    uz *= su;
  }
  b.ux[k] = ux;
  b.uy[k] = uy;
  b.uz[k] = uz;
  b.a_last[k] = g.a_c;
}

// with EVFLAG: the parts of the force, the energy dissipated in the step (not the tangential part:
// lane_tangential_energy) and the conservative energy
template <int WET, int DAMP, int LANE_LAW = 0>
GW_ALWAYS_INLINE void lane_parts(ContactBatch &b, int k, const LaneGeometry &g, const LaneNormal &q,
                                 const double *ft, const double *fvt, double etan, double dtan,
                                 double dlub_t, double dt)
{
  b.fn[k] = q.fn;
  b.f0[k] = q.f0;
  b.ftx[k] = ft[0];
  b.fty[k] = ft[1];
  b.ftz[k] = ft[2];
  b.fvn[k] = q.fvn;
  b.fvx[k] = fvt[0];
  b.fvy[k] = fvt[1];
  b.fvz[k] = fvt[2];
  b.dnorm[k] = DAMP ? normal_damping_dissipation(q.fn, q.fel, q.vn, dt) : 0.0;
  b.dtan[k] = dtan;
  b.dlub[k] = normal_force_dissipation(q.fvn, q.vn, dt) + dlub_t;

  double e = hertz_energy(b.kn[k], g.a_c, g.h) + etan;
  if (WET) {
    // the bridge's potential inside overlap, with the bridge geometry of the pair (V or V/a_h^3)
    const BridgeLaw law = bridge_law(b, k);
    const double rh = 2.0 * g.rstar;
    // F0 itself (f0 is the force in overlap): the potential at d >= 0 is that of any
    // overlap_cap choice
    const int overlap = b.overlap_zero[k] != 0.0 ? OVERLAP_ZERO : OVERLAP_F0;
    // a law's own: U(0) + F(0) d in overlap (capillary_law.h), flat with overlap_cap zero
    const double ecap = LANE_LAW
        ? b.e0law[k] - capillary_overlap_force(b.f0law[k], overlap == OVERLAP_ZERO) * g.h
        : capillary_energy(law.f0(rh), law.c(rh), -g.h, law.drupt(rh), overlap);
    b.ecap[k] = ecap;
    e += ecap;
  }
  b.eng[k] = e;
}

// One contact (rsq < (Ri+Rj)^2) of the batch. UPDATE: advance the history by one step
// (rotation into the tangent plane, + vt dt); without it the history is only rescaled
// and capped, as for the force evaluations of a run's set-up and for single().
// EXACT = 0 may be used when no contact of the batch turns its spring by (u.n)^2/|u|^2 >= 1e-4
// in this step (then the series of the rotation is exact to round-off); TDAMP = 0 when no
// contact has tangential damping. Both save square roots and divisions of every lane. LANE_LAW = 1:
// the bridge's F(0) and U(0) are the lane's f0law, e0law (a law other than the type pair's Maugis)
template <int WET, int FRICTION, int DAMP, int EVFLAG, int UPDATE, int EXACT = 1, int TDAMP = 1,
          int LANE_LAW = 0>
GW_ALWAYS_INLINE void contact_lane(ContactBatch &b, int k, double dt)
{
  static_assert(WET < WET_VISC_T || FRICTION,
                "tangential lubrication is computed with the friction terms");
  const LaneGeometry g = lane_geometry<FRICTION, DAMP>(b, k);
  const LaneNormal q = lane_normal<WET, DAMP, LANE_LAW>(b, k, g);
  const double nx = g.nx, ny = g.ny, nz = g.nz;
  double fx = q.fntot * nx, fy = q.fntot * ny, fz = q.fntot * nz;
  double ft[3] = {0.0, 0.0, 0.0}, fvt[3] = {0.0, 0.0, 0.0};
  double etan = 0.0, dtan = 0.0, dlub_t = 0.0;

  if (FRICTION) {
    const double v[3] = {b.vx[k], b.vy[k], b.vz[k]}, w[3] = {b.wx[k], b.wy[k], b.wz[k]};
    const double n[3] = {nx, ny, nz};
    double vtr[3];
    contact_point_velocity(v, q.vn, n, w, vtr);
    double cdt;
    lane_tangential<WET, UPDATE, EXACT, TDAMP>(b, k, g, q, vtr, dt, ft, cdt);
    // tangential lubrication, after the Coulomb cap (a force of the liquid, not of friction)
    double fq[3] = {ft[0], ft[1], ft[2]};
    if (WET >= WET_VISC_T) {
      lubrication_tangential_force(b.visct[k], g.rstar, q.hlub, vtr, fvt);
      for (int m = 0; m < 3; m++) fq[m] += fvt[m];
    }
    fx += fq[0];
    fy += fq[1];
    fz += fq[2];
    // torque -(n x Ft) about each centre, lever arm to the contact plane
    const double tx = -(ny * fq[2] - nz * fq[1]);
    const double ty = -(nz * fq[0] - nx * fq[2]);
    const double tz = -(nx * fq[1] - ny * fq[0]);
    const double li = b.radi[k] - 0.5 * g.h, lj = b.radj[k] - 0.5 * g.h;
    b.tix[k] = tx * li;
    b.tiy[k] = ty * li;
    b.tiz[k] = tz * li;
    b.tjx[k] = tx * lj;
    b.tjy[k] = ty * lj;
    b.tjz[k] = tz * lj;
    if (EVFLAG) {
      // the work of the tangential forces on the grains, at the velocity of their lever arms li, lj
      const double ws[3] = {b.wsumx[k], b.wsumy[k], b.wsumz[k]};
      double vla[3];
      lever_arm_velocity(vtr, 0.5 * g.h, ws, n, vla);
      const double u[3] = {b.ux[k], b.uy[k], b.uz[k]}, u_old[3] = {g.ux, g.uy, g.uz};
      const double fd[3] = {-cdt * vtr[0], -cdt * vtr[1], -cdt * vtr[2]};
      const double kt_eff = b.kt[k] * g.a_c;
      etan = mindlin_energy(kt_eff, u);
      dtan = tangential_dissipation(u_old, b.kt[k] * g.aprev, ft, fd, vla, dt, etan);
      dlub_t = force_dissipation(fvt, vla, dt);
    }
  }
  b.fx[k] = fx;
  b.fy[k] = fy;
  b.fz[k] = fz;
  if (EVFLAG) lane_parts<WET, DAMP, LANE_LAW>(b, k, g, q, ft, fvt, etan, dtan, dlub_t, dt);
}

// The lubrication of a bridge between grains apart at gap d (rij = del, rinv = 1/r) for the relative
// velocity dv: the normal force fvn (positive = repulsive) and, with TANGENTIAL, the tangential one fvt
// on the contact-point velocity vt (w = Ri wi + Rj wj). The laws of contact_lane at the gap d; the
// kernel's bridges apart and single() take them from here
struct BridgeLubrication {
  double vn, hl, fvn, vt[3], fvt[3];
};

template <bool TANGENTIAL>
GW_ALWAYS_INLINE BridgeLubrication bridge_lubrication(const TypePairParam &p, double rstar,
                                                      double c, double d, const double *del,
                                                      double rinv, const double *dv,
                                                      const double *w)
{
  BridgeLubrication l;
  l.vn = (dv[0] * del[0] + dv[1] * del[1] + dv[2] * del[2]) * rinv;
  const double hmin = lubrication_floor(p.hmin, p.hrel, rstar);
  l.hl = lubrication_gap(d, hmin);
  l.fvn = lubrication_normal_force(p.visc, rstar, c, hmin, d, l.vn);
  if (TANGENTIAL) {
    const double n[3] = {del[0] * rinv, del[1] * rinv, del[2] * rinv};
    contact_point_velocity(dv, l.vn, n, w, l.vt);
    lubrication_tangential_force(p.visct, rstar, l.hl, l.vt, l.fvt);
  }
  return l;
}

template <int WET, int FRICTION, int DAMP, int EVFLAG, int UPDATE, int EXACT, int TDAMP,
          int LANE_LAW>
GW_ALWAYS_INLINE void contact_loop(ContactBatch &b, double dt)
{
  for (int k = 0; k < BATCH; k++)
    contact_lane<WET, FRICTION, DAMP, EVFLAG, UPDATE, EXACT, TDAMP, LANE_LAW>(b, k, dt);
}

// the whole batch (all BATCH lanes) in one SIMD loop, the one without exact rotation or tangential
// damping when no lane needs them (checked first: a few multiplications per lane)
template <int WET, int FRICTION, int DAMP, int EVFLAG, int UPDATE, int LANE_LAW>
GW_ALWAYS_INLINE void contact_batch_body(ContactBatch &b, double dt)
{
  if (!(FRICTION && UPDATE && DAMP)) {
    contact_loop<WET, FRICTION, DAMP, EVFLAG, UPDATE, 1, 1, LANE_LAW>(b, dt);
    return;
  }
  int exact = 0, tdamp = 0;
  for (int k = 0; k < BATCH; k++) {
    // (u.n)^2/|u|^2 >= 1e-4 without the square root and division (with a margin against rounding)
    const double ud = b.ux[k] * b.dx[k] + b.uy[k] * b.dy[k] + b.uz[k] * b.dz[k];
    const double uu = b.ux[k] * b.ux[k] + b.uy[k] * b.uy[k] + b.uz[k] * b.uz[k];
    exact |= ud * ud > 0.5e-4 * uu * b.rsq[k];
    tdamp |= b.damp_t[k] != 0.0;
  }
  if (exact) {
    if (tdamp)
      contact_loop<WET, FRICTION, DAMP, EVFLAG, UPDATE, 1, 1, LANE_LAW>(b, dt);
    else
      contact_loop<WET, FRICTION, DAMP, EVFLAG, UPDATE, 1, 0, LANE_LAW>(b, dt);
  } else {
    if (tdamp)
      contact_loop<WET, FRICTION, DAMP, EVFLAG, UPDATE, 0, 1, LANE_LAW>(b, dt);
    else
      contact_loop<WET, FRICTION, DAMP, EVFLAG, UPDATE, 0, 0, LANE_LAW>(b, dt);
  }
}

template <int WET, int FRICTION, int DAMP, int EVFLAG, int UPDATE, int LANE_LAW = 0>
void contact_batch(ContactBatch &b, double dt)
{
  contact_batch_body<WET, FRICTION, DAMP, EVFLAG, UPDATE, LANE_LAW>(b, dt);
}

#ifdef GRANULAR_WET_X86_SIMD
// the same loop compiled for AVX2 + FMA (4 contacts per instruction) and for AVX-512 (8, with mask
// registers for the selects); the pair picks one at run time (cpu_has), so that the plugin itself
// stays generic x86-64
template <int WET, int FRICTION, int DAMP, int EVFLAG, int UPDATE, int LANE_LAW = 0>
GW_TARGET_AVX2 void contact_batch_avx2(ContactBatch &b, double dt)
{
  contact_batch_body<WET, FRICTION, DAMP, EVFLAG, UPDATE, LANE_LAW>(b, dt);
}

template <int WET, int FRICTION, int DAMP, int EVFLAG, int UPDATE, int LANE_LAW = 0>
GW_TARGET_AVX512 void contact_batch_avx512(ContactBatch &b, double dt)
{
  contact_batch_body<WET, FRICTION, DAMP, EVFLAG, UPDATE, LANE_LAW>(b, dt);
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
