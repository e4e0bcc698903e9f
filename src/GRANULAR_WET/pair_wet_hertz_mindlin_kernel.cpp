/* ----------------------------------------------------------------------
   GRANULAR_WET: wet frictional spheres for LAMMPS (GPL-2.0, as LAMMPS).

   The kernel of pair wet/hertz/mindlin: compute() picks one per scene (what
   the type pairs use: bridges, lubrication, friction, damping), templated so
   that a scene has no per-contact branch for what it does not use. Per atom:
   sort the neighbours (contacts, pairs apart), compute the bridges of the
   pairs apart at once, gather the contacts into a batch across atoms; a full
   batch is computed by one SIMD loop (contact_batch.h) and scattered back.
------------------------------------------------------------------------- */

#include "pair_wet_hertz_mindlin.h"
#include "pair_wet_hertz_mindlin_common.h"

#include "atom.h"
#include "fix_neigh_history_wet.h"
#include "force.h"
#include "neigh_list.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace GranularWet;
using namespace PairWetHertzMindlinCommon;

/* ---------------------------------------------------------------------- */

void PairWetHertzMindlin::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  // one kernel per scene: no per-contact branch or call for what the scene does not use
  // one row per WET level, as the index is built
  // clang-format off
  static constexpr Kernel table[64] = {
#define GW_K(w, f, d, e, n) &PairWetHertzMindlin::eval<w, f, d, e, n>
#define GW_K4(w, f, d) \
  GW_K(w, f, d, 0, 0), GW_K(w, f, d, 0, 1), GW_K(w, f, d, 1, 0), GW_K(w, f, d, 1, 1)
      GW_K4(0, 0, 0), GW_K4(0, 0, 1), GW_K4(0, 1, 0), GW_K4(0, 1, 1),
      GW_K4(1, 0, 0), GW_K4(1, 0, 1), GW_K4(1, 1, 0), GW_K4(1, 1, 1),
      GW_K4(2, 0, 0), GW_K4(2, 0, 1), GW_K4(2, 1, 0), GW_K4(2, 1, 1),
      // tangential lubrication always runs with the friction terms (init_style sets friction)
      GW_K4(3, 1, 0), GW_K4(3, 1, 1), GW_K4(3, 1, 0), GW_K4(3, 1, 1)
#undef GW_K4
#undef GW_K
  };
  // the laws made per contact (law_kernel 1-4: maugis with rupture willett, willett, rabinovich,
  // soulie), each its own kernels for the wet levels 1-3
#define GW_L(l, w, f, d, e, n) &PairWetHertzMindlin::eval<w, f, d, e, n, l>
#define GW_L4(l, w, f, d) \
  GW_L(l, w, f, d, 0, 0), GW_L(l, w, f, d, 0, 1), GW_L(l, w, f, d, 1, 0), GW_L(l, w, f, d, 1, 1)
#define GW_LAW(l) \
  { GW_L4(l, 1, 0, 0), GW_L4(l, 1, 0, 1), GW_L4(l, 1, 1, 0), GW_L4(l, 1, 1, 1), \
    GW_L4(l, 2, 0, 0), GW_L4(l, 2, 0, 1), GW_L4(l, 2, 1, 0), GW_L4(l, 2, 1, 1), \
    GW_L4(l, 3, 1, 0), GW_L4(l, 3, 1, 1), GW_L4(l, 3, 1, 0), GW_L4(l, 3, 1, 1) }
  // and the same with liquid migration (every bridge its own volume)
  static constexpr Kernel law_table[8][48] = {GW_LAW(1), GW_LAW(2), GW_LAW(3), GW_LAW(4),
                                              GW_LAW(5), GW_LAW(6), GW_LAW(7), GW_LAW(8)};
#undef GW_LAW
#undef GW_L4
#undef GW_L
  // clang-format on
  // the dissipation is tallied on the energy path, taken every step when asked for
  const int evpath = evflag || dissipation ? 1 : 0;
  // rolling and twisting resistance, its own kernel: before the contact kernel, which moves the
  // contact radius of the history on (twisting marshall's stiffness of the last step)
  if (rolling) {
    static constexpr Kernel rolling_table[4] = {
        &PairWetHertzMindlin::eval_rolling<0, 0>, &PairWetHertzMindlin::eval_rolling<0, 1>,
        &PairWetHertzMindlin::eval_rolling<1, 0>, &PairWetHertzMindlin::eval_rolling<1, 1>};
    (this->*rolling_table[(evpath << 1) | (force->newton_pair ? 1 : 0)])();
  }
  const int index = (wet_level << 4) | (friction << 3) | (damping << 2) | (evpath << 1) |
      (force->newton_pair ? 1 : 0);
  // liquid migration: formations and ruptures exchange liquid first, so that the forces of the step
  // see the bridges' volumes after it
  if (migration && wet_level) migrate();
  if (law_kernel && wet_level)
    (this->*law_table[law_kernel - 1][index - 16])();
  else
    (this->*table[index])();
  if (dissipation)
    for (int k = 0; k < NDISS; k++) pvector[k] = dissip[k];

  if (update->setupflag && !dt_warned) check_timestep();
  // during the run every DT_CHECK_EVERY steps (the same steps on every rank), for contacts formed
  // or loaded later (a loose packing compressed into stiff contacts); warned once per run. Not at
  // neighbour list rebuilds: a jammed packing under growing load stiffens without moving enough to
  // rebuild the list. Not in a minimization (whichflag 2), which has no time step
  if (!update->setupflag && update->whichflag == 1 && !dt_run_warned &&
      update->ntimestep >= dt_next_check)
    check_timestep_run();
}

/* ----------------------------------------------------------------------
   the kernel: for each atom i, sort its neighbours (contacts, pairs apart), compute the bridges of
   the pairs apart at once and gather the contacts into a batch (structure of arrays) across atoms;
   a full batch is computed by one SIMD loop and scattered back, so that the square roots and
   divisions of its contacts overlap
------------------------------------------------------------------------- */

// what the kernel reads and writes in one compute(), and the batch being filled
struct PairWetHertzMindlin::KernelState {
  // per-atom vectors are contiguous n x 3 blocks: one base pointer each, no row pointer loads
  const double *x, *v, *omega;
  double *f, *torque;
  const double *radius, *rmass;
  const int *type, *mask;
  int nlocal;
  int fbit;        // group bit of fix freeze (0: none)
  int excluded;    // bit s set: pairs of special level s get no force (special_lj[s] = 0)
  bool update;     // advance the contact history (not in the set-up of a run)
  bool dissip;     // tally the dissipated energy (pair_style dissipation, not in set-up)
  bool uniform;    // one atom type: the lanes' parameters are set once
  void (*run)(ContactBatch &, double);
  int nb;    // contacts in the batch, and their atoms and history
  int bi[BATCH], bj[BATCH];
  double *bhist[BATCH];
  bool bnew[BATCH];    // the contact is new: its bridge forms (with dissip)
};

// the atom i whose neighbours are scanned
struct PairWetHertzMindlin::KernelAtom {
  int i;
  double x, y, z, vx, vy, vz;
  double wx, wy, wz;    // R_i omega_i
  double rad, m;
  bool frozen;
  const Param *prow;    // param[type[i]]
};

template <int WET, int FRICTION, int DAMP, int EVFLAG, int NEWTON, int LAW>
void PairWetHertzMindlin::eval()
{
  if (list->inum == 0) return;
  KernelState s;
  s.x = atom->x[0];
  s.v = atom->v[0];
  s.omega = atom->omega[0];
  s.f = atom->f[0];
  s.torque = atom->torque[0];
  s.radius = atom->radius;
  s.rmass = atom->rmass;
  s.type = atom->type;
  s.mask = atom->mask;
  s.nlocal = atom->nlocal;
  s.fbit = freeze_group_bit;
  s.excluded = excluded_levels(force->special_lj);
  s.update = update->setupflag == 0;
  // not in a minimization (whichflag 2): its iterations have no time step
  s.dissip = EVFLAG && dissipation && s.update && update->whichflag == 1;
  s.uniform = atom->ntypes == 1;
  s.run = batch_loop<WET, FRICTION, DAMP, EVFLAG, LAW>(s.update);
  s.nb = 0;
  if (s.uniform) set_uniform_lanes();
  // contacts with frozen grains (fix freeze) take m* from the moving grain: a scene without them
  // runs the scan without that test (FROZEN false) and with mfix = 0 in every lane
  if (!s.fbit)
    for (int k = 0; k < BATCH; k++) batch->mfix[k] = 0.0;

  if (DAMP && s.fbit)
    for (int ii = 0; ii < list->inum; ii++)
      scan_atom<WET, FRICTION, DAMP, EVFLAG, NEWTON, true, LAW>(s, list->ilist[ii]);
  else
    for (int ii = 0; ii < list->inum; ii++)
      scan_atom<WET, FRICTION, DAMP, EVFLAG, NEWTON, false, LAW>(s, list->ilist[ii]);
  if (s.nb) flush_batch<WET, FRICTION, EVFLAG, NEWTON>(s);
}

// the batch loop of this scene for the instruction set chosen (pair_style simd); a per-contact law
// (LAW) gives each lane its bridge's F(0) and U(0)
template <int WET, int FRICTION, int DAMP, int EVFLAG, int LAW>
PairWetHertzMindlin::BatchLoop PairWetHertzMindlin::batch_loop(bool history_update) const
{
  constexpr int L = LAW != LAW_TYPEPAIR;
#ifdef GRANULAR_WET_X86_SIMD
  if (simd == static_cast<int>(Simd::AVX2))
    return history_update ? &contact_batch_avx2<WET, FRICTION, DAMP, EVFLAG, 1, L>
                          : &contact_batch_avx2<WET, FRICTION, DAMP, EVFLAG, 0, L>;
  if (simd == static_cast<int>(Simd::AVX512))
    return history_update ? &contact_batch_avx512<WET, FRICTION, DAMP, EVFLAG, 1, L>
                          : &contact_batch_avx512<WET, FRICTION, DAMP, EVFLAG, 0, L>;
#endif
  return history_update ? &contact_batch<WET, FRICTION, DAMP, EVFLAG, 1, L>
                        : &contact_batch<WET, FRICTION, DAMP, EVFLAG, 0, L>;
}

// one atom type (the usual scene: polydispersity through the diameters): the parameters are the
// same for all lanes, set once per compute() instead of per contact
void PairWetHertzMindlin::set_uniform_lanes()
{
  for (int k = 0; k < BATCH; k++) batch->set_lane_param(k, param[1][1]);
}

// the neighbours of atom i: sorted into contacts and pairs apart that were touching (or bridged);
// the bridges of the pairs apart are computed here, the contacts go into the batch
template <int WET, int FRICTION, int DAMP, int EVFLAG, int NEWTON, bool FROZEN, int LAW>
GW_ALWAYS_INLINE void PairWetHertzMindlin::scan_atom(KernelState &s, int i)
{
  KernelAtom a;
  load_atom<FROZEN>(s, i, a);
  int *touch = fix_history->firstflag[i];
  double *allhist = fix_history->firstvalue[i];
  const int *jlist = list->firstneigh[i];
  int na;
  const int nc = sort_neighbours(s, a, na);
  const int *const in_contact = scan.data();
  const int *const apart = scan.data() + list->numneigh[i];
  // history values per neighbour: with migration the bridge's volume too, with rolling theirs
  const int hstride = nhist;

  for (int m = 0; m < na; m++) {
    const int jj = apart[m];
    separate<FRICTION, WET, EVFLAG, NEWTON, LAW>(s, a, jlist[jj] & NEIGHMASK,
                                                 &allhist[hstride * jj], touch[jj]);
  }

  // in contact (a bridge forms, or stays, at contact): into the batch. With migration migrate() has
  // set the flags of the wet pairs (TOUCH_FORMED: the contact began in this step) from the distance
  // that both copies of a pair share with newton off: kept as they are
  for (int m = 0; m < nc; m++) {
    const int jj = in_contact[m];
    if (LAW > LAW_MIGRATION && a.prow[s.type[jlist[jj] & NEIGHMASK]].fcap > 0.0) {
      if (WET && EVFLAG) s.bnew[s.nb] = touch[jj] == TOUCH_FORMED;
      touch[jj] = touch[jj] != 0;
    } else {
      if (WET && EVFLAG) s.bnew[s.nb] = touch[jj] == 0;
      touch[jj] = 1;
    }
    gather_contact<WET, FRICTION, DAMP, EVFLAG, FROZEN, LAW>(s, a, jlist[jj] & NEIGHMASK,
                                                             &allhist[hstride * jj]);
    if (++s.nb == BATCH) flush_batch<WET, FRICTION, EVFLAG, NEWTON>(s);
  }
}

// what the scan of atom i reads of it once
template <bool FROZEN>
GW_ALWAYS_INLINE void PairWetHertzMindlin::load_atom(const KernelState &s, int i,
                                                     KernelAtom &a) const
{
  a.i = i;
  a.x = s.x[3 * i];
  a.y = s.x[3 * i + 1];
  a.z = s.x[3 * i + 2];
  a.vx = s.v[3 * i];
  a.vy = s.v[3 * i + 1];
  a.vz = s.v[3 * i + 2];
  a.rad = s.radius[i];
  a.m = s.rmass[i];
  a.wx = a.rad * s.omega[3 * i];
  a.wy = a.rad * s.omega[3 * i + 1];
  a.wz = a.rad * s.omega[3 * i + 2];
  a.frozen = FROZEN && (s.mask[i] & s.fbit);
  a.prow = param[s.type[i]];
}

// the neighbours jj of atom a into scan: those in contact first (returned: their number), then, from
// place numneigh, those apart that were touching or bridged (na). Without branches (contact or not
// is random: a branch would mispredict); pairs excluded by special bonds are neither
GW_ALWAYS_INLINE int PairWetHertzMindlin::sort_neighbours(const KernelState &s, const KernelAtom &a,
                                                          int &na)
{
  const int *touch = fix_history->firstflag[a.i];
  const int *jlist = list->firstneigh[a.i];
  const int jnum = list->numneigh[a.i];
  if (2 * jnum > (int) scan.size()) scan.resize(2 * jnum);
  int *const in_contact = scan.data();
  int *const apart = scan.data() + jnum;
  const double *const x = s.x;
  const double *const radius = s.radius;
  const double xi = a.x, yi = a.y, zi = a.z, radi = a.rad;
  const int excluded = s.excluded;
  int nc = 0;
  na = 0;
  for (int jj = 0; jj < jnum; jj++) {
    const int jraw = jlist[jj];
    const int j = jraw & NEIGHMASK;
    const double delx = xi - x[3 * j];
    const double dely = yi - x[3 * j + 1];
    const double delz = zi - x[3 * j + 2];
    const double rsq = delx * delx + dely * dely + delz * delz;
    const double radsum = radi + radius[j];
    const int keep = is_excluded(jraw, excluded) ^ 1;
    const int c = (rsq < radsum * radsum) & keep;
    in_contact[nc] = jj;
    apart[na] = jj;
    na += (c ^ 1) & (touch[jj] != 0) & keep;
    nc += c;
  }
  return nc;
}

// neighbour j of atom a, apart now and touching or bridged before (its history and flag): its
// tangential spring is gone (and its energy with it); its bridge holds (force) or ruptures
template <int FRICTION, int WET, int EVFLAG, int NEWTON, int LAW>
GW_ALWAYS_INLINE void PairWetHertzMindlin::separate(KernelState &s, const KernelAtom &a, int j,
                                                    double *hist, int &touch)
{
  if (FRICTION && EVFLAG && s.dissip) {
    const double w = NEWTON || j < s.nlocal ? 1.0 : 0.5;
    dissip[DISS_TANGENTIAL] += w * mindlin_energy(a.prow[s.type[j]].kt * hist[3], hist);
  }
  hist[0] = hist[1] = hist[2] = hist[3] = 0.0;
  // bridge ruptured (or dry pair separated); with migration migrate() has cleared the flags of the
  // wet pairs
  if ((!WET || !bridge_apart<WET, EVFLAG, NEWTON, LAW>(s, a, j, hist)) &&
      !(LAW > LAW_MIGRATION && a.prow[s.type[j]].fcap > 0.0))
    touch = 0;
}

// the torques of the tangential lubrication l of a bridge apart at gap d (rij = del); returns the
// energy it dissipates in the step (with EVFLAG and s.dissip)
template <int EVFLAG>
GW_ALWAYS_INLINE double
PairWetHertzMindlin::bridge_apart_torques(KernelState &s, const KernelAtom &a, int j,
                                          const BridgeLubrication &l, const double *del,
                                          double rinv, double d, bool jown)
{
  const double *const omega = s.omega;
  double *const torque = s.torque;
  const int i = a.i;
  const double nx = del[0] * rinv, ny = del[1] * rinv, nz = del[2] * rinv;
  const double fxp = l.fvt[0], fyp = l.fvt[1], fzp = l.fvt[2];
  double lost = 0.0;
  if (EVFLAG && s.dissip) {
    // its work on the grains, at the velocity of the lever arms li, lj of the torques below
    const double ws[3] = {omega[3 * i] + omega[3 * j], omega[3 * i + 1] + omega[3 * j + 1],
                          omega[3 * i + 2] + omega[3 * j + 2]};
    const double nv[3] = {nx, ny, nz};
    double vw[3];
    lever_arm_velocity(l.vt, -0.5 * d, ws, nv, vw);
    lost = force_dissipation(l.fvt, vw, dt);
  }
  // torque -(n x F_t), lever arm to the middle of the gap
  const double tx = -(ny * fzp - nz * fyp);
  const double ty = -(nz * fxp - nx * fzp);
  const double tz = -(nx * fyp - ny * fxp);
  const double li = a.rad + 0.5 * d, lj = s.radius[j] + 0.5 * d;
  torque[3 * i] += tx * li;
  torque[3 * i + 1] += ty * li;
  torque[3 * i + 2] += tz * li;
  if (jown) {
    torque[3 * j] += tx * lj;
    torque[3 * j + 1] += ty * lj;
    torque[3 * j + 2] += tz * lj;
  }
  return lost;
}

// the bridge of a pair apart (not in contact) that was bridged: its force if it holds (true), or
// false when it ruptures. A per-contact law (LAW) gives the force, energy and rupture distance; the
// lubrication is the meniscus's of the same volume (c of the type pair)
template <int WET, int EVFLAG, int NEWTON, int LAW>
GW_ALWAYS_INLINE bool PairWetHertzMindlin::bridge_apart(KernelState &s, const KernelAtom &a, int j,
                                                        const double *hist)
{
  const double *const x = s.x, *const v = s.v, *const omega = s.omega;
  double *const f = s.f;
  const int i = a.i;
  const double delx = a.x - x[3 * j];
  const double dely = a.y - x[3 * j + 1];
  const double delz = a.z - x[3 * j + 2];
  const double rsq = delx * delx + dely * dely + delz * delz;
  const double radj = s.radius[j];
  const double radsum = a.rad + radj;
  const Param &p = a.prow[s.type[j]];
  const double r = sqrt(rsq);
  const double d = r - radsum;
  const double rh = 2.0 * a.rad * radj / radsum;
  const BridgeLaw law = bridge_of(p);
  double vol = 0.0;
  double drupt = LAW ? contact_rupture(p, a.rad, radj, vol) : law.drupt(rh);
  if (LAW > LAW_MIGRATION) {
    // the bridge's own volume (none: no bridge, ruptured by migrate() or never formed)
    vol = hist[NHIST] * quantum;
    drupt = vol > 0.0 ? rupture_of_volume(p, a.rad, radj, vol) : 0.0;
  }
  // (a per-contact law has no bridge of a dry pair to compute)
  if (!(d < drupt) || (LAW && !(p.fcap > 0.0)) || (LAW > LAW_MIGRATION && !(vol > 0.0)))
    return false;
  const double f0 = law.f0(rh), c = law.c(rh);
  const KernelCapillaryLaw<LAW> claw = contact_capillary_law<LAW>(p, vol, a.rad, radj);
  // d may round to just below 0 here (rsq >= radsum^2): the overlap choice applies then too
  double fpair =
      -(LAW ? bridge_force(claw, d, p.overlap) : capillary_force(f0, c, d, p.overlap)) / r;
  const bool jown = NEWTON || j < s.nlocal;
  double fxp = 0.0, fyp = 0.0, fzp = 0.0;    // the non-central part (tangential lubrication)
  if (WET >= WET_VISC) {
    const double rstar = 0.5 * rh;
    const double dv[3] = {a.vx - v[3 * j], a.vy - v[3 * j + 1], a.vz - v[3 * j + 2]};
    const double del[3] = {delx, dely, delz};
    // R_i w_i + R_j w_j, for the tangential lubrication only
    const double w[3] = {WET >= WET_VISC_T ? a.wx + radj * omega[3 * j] : 0.0,
                         WET >= WET_VISC_T ? a.wy + radj * omega[3 * j + 1] : 0.0,
                         WET >= WET_VISC_T ? a.wz + radj * omega[3 * j + 2] : 0.0};
    const double rinv = 1.0 / r;
    const BridgeLubrication l =
        bridge_lubrication<WET >= WET_VISC_T>(p, rstar, c, d, del, rinv, dv, w);
    fpair += l.fvn * rinv;
    double lost = normal_force_dissipation(l.fvn, l.vn, dt);    // used with s.dissip
    if (WET >= WET_VISC_T) {
      fxp = l.fvt[0];
      fyp = l.fvt[1];
      fzp = l.fvt[2];
      lost += bridge_apart_torques<EVFLAG>(s, a, j, l, del, rinv, d, jown);
    }
    if (EVFLAG && s.dissip) dissip[DISS_LUBRICATION] += (jown ? 1.0 : 0.5) * lost;
  }
  // the tangential lubrication adds to the central force; without it the pair force is central
  if (WET >= WET_VISC_T) {
    fxp += delx * fpair;
    fyp += dely * fpair;
    fzp += delz * fpair;
  } else {
    fxp = delx * fpair;
    fyp = dely * fpair;
    fzp = delz * fpair;
  }
  f[3 * i] += fxp;
  f[3 * i + 1] += fyp;
  f[3 * i + 2] += fzp;
  if (jown) {
    f[3 * j] -= fxp;
    f[3 * j + 1] -= fyp;
    f[3 * j + 2] -= fzp;
  }
  if (EVFLAG) {
    // the energy is the conservative bridge potential: the lubrication only dissipates
    const double e = !eflag_either ? 0.0
        : LAW                      ? bridge_energy(claw, d, drupt, p.overlap)
                                   : capillary_energy(f0, c, d, drupt, p.overlap);
    if (WET >= WET_VISC_T)
      ev_tally_xyz(i, j, s.nlocal, NEWTON, e, 0.0, fxp, fyp, fzp, delx, dely, delz);
    else
      ev_tally(i, j, s.nlocal, NEWTON, e, 0.0, fpair, delx, dely, delz);
  }
  return true;
}

// a contact into lane s.nb of the batch. rij is computed again here rather than stored for every
// neighbour by the sort (most are not contacts)
template <int WET, int FRICTION, int DAMP, int EVFLAG, bool FROZEN, int LAW>
GW_ALWAYS_INLINE void PairWetHertzMindlin::gather_contact(KernelState &s, const KernelAtom &a,
                                                          int j, double *hist)
{
  ContactBatch &b = *batch;
  const double *const x = s.x, *const v = s.v, *const omega = s.omega;
  const int k = s.nb;
  s.bi[k] = a.i;
  s.bj[k] = j;
  const double delx = a.x - x[3 * j];
  const double dely = a.y - x[3 * j + 1];
  const double delz = a.z - x[3 * j + 2];
  b.dx[k] = delx;
  b.dy[k] = dely;
  b.dz[k] = delz;
  b.rsq[k] = delx * delx + dely * dely + delz * delz;
  const double radj = s.radius[j];
  b.radi[k] = a.rad;
  b.radj[k] = radj;
  b.vx[k] = a.vx - v[3 * j];
  b.vy[k] = a.vy - v[3 * j + 1];
  b.vz[k] = a.vz - v[3 * j + 2];
  if (DAMP) {
    b.mi[k] = a.m;
    b.mj[k] = s.rmass[j];
    if (FROZEN) {
      double mfix = 0.0;
      if (a.frozen) mfix = s.rmass[j];
      if (s.mask[j] & s.fbit) mfix = a.m;
      b.mfix[k] = mfix;
    }
  }
  if (FRICTION) {
    s.bhist[k] = hist;
    b.wx[k] = a.wx + radj * omega[3 * j];
    b.wy[k] = a.wy + radj * omega[3 * j + 1];
    b.wz[k] = a.wz + radj * omega[3 * j + 2];
    if (EVFLAG) {
      b.wsumx[k] = omega[3 * a.i] + omega[3 * j];
      b.wsumy[k] = omega[3 * a.i + 1] + omega[3 * j + 1];
      b.wsumz[k] = omega[3 * a.i + 2] + omega[3 * j + 2];
    }
    b.ux[k] = hist[0];
    b.uy[k] = hist[1];
    b.uz[k] = hist[2];
    b.a_last[k] = hist[3];
  }
  if (!s.uniform) b.set_lane_param<WET, FRICTION, DAMP, EVFLAG>(k, a.prow[s.type[j]]);
  if (WET && LAW) {
    // the law's force at contact, and its potential there when the energy is tallied (or the
    // bridge forms with the dissipation tallied: its cost, flush_batch); none for a dry pair
    const Param &p = a.prow[s.type[j]];
    double f0 = 0.0, e0 = 0.0;
    double vol = LAW > LAW_MIGRATION ? hist[NHIST] * quantum : 1.0;
    if (p.fcap > 0.0 && vol > 0.0) {
      double drupt = contact_rupture(p, a.rad, radj, vol);
      if (LAW > LAW_MIGRATION) {
        vol = hist[NHIST] * quantum;
        drupt = rupture_of_volume(p, a.rad, radj, vol);
      }
      const KernelCapillaryLaw<LAW> claw = contact_capillary_law<LAW>(p, vol, a.rad, radj);
      f0 = claw.force(0.0);
      if (EVFLAG && (eflag_either || (s.dissip && s.bnew[k]))) e0 = claw.energy(0.0, drupt);
    }
    b.f0law[k] = f0;
    b.e0law[k] = e0;
  }
}

// compute the batch and add its forces, torques (and energy, virial) to the atoms
template <int WET, int FRICTION, int EVFLAG, int NEWTON>
void PairWetHertzMindlin::flush_batch(KernelState &s)
{
  ContactBatch &b = *batch;
  double *const f = s.f, *const torque = s.torque;
  s.run(b, dt);
  for (int k = 0; k < s.nb; k++) {
    const int i = s.bi[k], j = s.bj[k];
    const bool jown = NEWTON || j < s.nlocal;
    f[3 * i] += b.fx[k];
    f[3 * i + 1] += b.fy[k];
    f[3 * i + 2] += b.fz[k];
    if (jown) {
      f[3 * j] -= b.fx[k];
      f[3 * j + 1] -= b.fy[k];
      f[3 * j + 2] -= b.fz[k];
    }
    if (FRICTION) {
      torque[3 * i] += b.tix[k];
      torque[3 * i + 1] += b.tiy[k];
      torque[3 * i + 2] += b.tiz[k];
      if (jown) {
        torque[3 * j] += b.tjx[k];
        torque[3 * j + 1] += b.tjy[k];
        torque[3 * j + 2] += b.tjz[k];
      }
      // force evaluations in set-up (start of every run) leave the history as it is, so that
      // splitting a run or restarting it does not change the trajectory
      if (s.update) {
        double *hist = s.bhist[k];
        hist[0] = b.ux[k];
        hist[1] = b.uy[k];
        hist[2] = b.uz[k];
        hist[3] = b.a_last[k];
      }
    }
    if (EVFLAG)
      ev_tally_xyz(i, j, s.nlocal, NEWTON, eflag_either ? b.eng[k] : 0.0, 0.0, b.fx[k], b.fy[k],
                   b.fz[k], b.dx[k], b.dy[k], b.dz[k]);
    if (EVFLAG && s.dissip) {
      // a pair with a ghost is computed on both of its ranks without newton: half on each
      const double w = jown ? 1.0 : 0.5;
      dissip[DISS_NORMAL] += w * b.dnorm[k];
      dissip[DISS_TANGENTIAL] += w * b.dtan[k];
      dissip[DISS_LUBRICATION] += w * b.dlub[k];
      // a bridge forms at contact with the potential U(d) < 0 of its gap (zero at rupture): the
      // work -U(d) its rupture will cost is the capillary hysteresis of the cycle, booked here
      if (WET && s.bnew[k]) dissip[DISS_CAPILLARY] -= w * b.ecap[k];
    }
  }
  s.nb = 0;
}
