/* ----------------------------------------------------------------------
   GRANULAR_WET: wet frictional spheres for LAMMPS (GPL-2.0, as LAMMPS).

   Pair wet/hertz/mindlin: single(), the force of one pair with its parts
   (svector) for compute pair/local and compute flow/stress, from the
   kernel's own laws (contact_batch.h) and the history as stored.
------------------------------------------------------------------------- */

#include "pair_wet_hertz_mindlin.h"
#include "pair_wet_hertz_mindlin_common.h"

#include "atom.h"
#include "fix_neigh_history_wet.h"
#include "neigh_list.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace GranularWet;
using namespace PairWetHertzMindlinCommon;

/* ---------------------------------------------------------------------- */

double PairWetHertzMindlin::single(int i, int j, int itype, int jtype, double rsq,
                                   double /*factor_coul*/, double factor_lj, double &fforce)
{
  for (int m = 0; m < NSV; m++) svector[m] = 0.0;
  fforce = 0.0;
  // excluded by special bonds: no contact, no bridge (as in the kernel)
  if (factor_lj == 0.0) return 0.0;
  const Param &p = param[itype][jtype];
  const double radi = atom->radius[i], radj = atom->radius[j];
  const double radsum = radi + radj;
  const double r = sqrt(rsq);
  const double rstar = radi * radj / radsum;
  svector[SV_GAP] = r - radsum;
  // the history values of the longest layout (nhist of them are read)
  double hist[NHIST_ROLL] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const int flag = find_history(i, j, rsq, hist);
  // with migration the bridge's own volume (none: no bridge), otherwise the type pair's (-1)
  const double vol = migration ? hist[NHIST] * quantum : -1.0;
  svector[SV_F0] = law_kernel && p.fcap > 0.0 ? law_at_contact(p, radi, radj, vol, nullptr)
                                              : bridge_of(p).f0(2.0 * rstar);
  if (r < radsum) {
    const double e = single_contact(i, j, p, hist, r, fforce);
    return rolling ? e + single_rolling(i, j, itype, jtype, hist) : e;
  }
  if (wet_level && flag && p.fcap > 0.0 && vol != 0.0)
    return single_bridge_apart(i, j, p, r, vol, fforce);
  return 0.0;
}

// this pair's history (seen from i) and its touch flag: in i's list, or in j's list with the
// tangential sign flipped; none (zeros, 0) without a list
int PairWetHertzMindlin::find_history(int i, int j, double rsq, double *hist) const
{
  if (!fix_history || !list) return 0;
  int flag = 0;
  // copy one stored history, seen from i (sign -1 when stored from the partner's side)
  auto take = [&](int a, int jj, double sign) {
    const double *hv = &fix_history->firstvalue[a][nhist * jj];
    for (int k = 0; k < 3; k++) hist[k] = sign * hv[k];
    hist[3] = hv[3];
    // the bridge's volume, the rolling and twisting springs: the same from either side
    for (int k = NHIST; k < nhist; k++) hist[k] = hv[k];
    flag = fix_history->firstflag[a][jj];
  };
  auto lookup = [&](int a, int b, double sign) {
    const int jnum = list->numneigh[a];
    const int *jlist = list->firstneigh[a];
    for (int jj = 0; jj < jnum; jj++) {
      neighprev = (neighprev + 1 < jnum) ? neighprev + 1 : 0;
      if ((jlist[neighprev] & NEIGHMASK) == b) {
        take(a, neighprev, sign);
        return true;
      }
    }
    return false;
  };
  if (lookup(i, j, 1.0)) return flag;
  if (j < atom->nlocal) {
    lookup(j, i, -1.0);
    return flag;
  }
  // the pair may be held by the owned copy J of j, with an image of i as neighbour
  const int J = atom->map(atom->tag[j]);
  if (J < 0 || J >= atom->nlocal) return flag;
  const int jnum = list->numneigh[J];
  const int *jlist = list->firstneigh[J];
  double **x = atom->x;
  for (int jj = 0; jj < jnum; jj++) {
    const int k = jlist[jj] & NEIGHMASK;
    if (atom->tag[k] != atom->tag[i]) continue;
    const double ex = (x[J][0] - x[k][0]) + (x[i][0] - x[j][0]);
    const double ey = (x[J][1] - x[k][1]) + (x[i][1] - x[j][1]);
    const double ez = (x[J][2] - x[k][2]) + (x[i][2] - x[j][2]);
    if (ex * ex + ey * ey + ez * ez > 1e-20 * rsq) continue;
    take(J, jj, -1.0);
    break;
  }
  return flag;
}

// a bridge between grains apart (gap below D_rupt): the kernel's capillary force and lubrication
// (bridge_apart) with the current velocities
double PairWetHertzMindlin::single_bridge_apart(int i, int j, const Param &p, double r, double vol,
                                                double &fforce)
{
  const double radi = atom->radius[i], radj = atom->radius[j];
  const double radsum = radi + radj;
  const double rstar = radi * radj / radsum;
  const BridgeLaw law = bridge_of(p);
  const double rh = 2.0 * rstar;
  const double f0 = law.f0(rh), c = law.c(rh);
  double v, energy;
  double drupt = law_kernel ? contact_rupture(p, radi, radj, v) : law.drupt(rh);
  if (vol >= 0.0) drupt = rupture_of_volume(p, radi, radj, vol);
  const double d = r - radsum;
  if (!(d < drupt)) return 0.0;
  svector[SV_BRIDGE] = 1.0;
  if (law_kernel) {
    svector[SV_FCAP] = law_force_energy(p, radi, radj, vol, d, energy);
  } else {
    svector[SV_FCAP] = capillary_force(f0, c, d, p.overlap);
    energy = capillary_energy(f0, c, d, drupt, p.overlap);
  }
  if (p.visc > 0.0) {
    double **x = atom->x, **v = atom->v, **omega = atom->omega;
    double del[3], dv[3], w[3];
    for (int k = 0; k < 3; k++) {
      del[k] = x[i][k] - x[j][k];
      dv[k] = v[i][k] - v[j][k];
      w[k] = radi * omega[i][k] + radj * omega[j][k];
    }
    const BridgeLubrication l = bridge_lubrication<true>(p, rstar, c, d, del, 1.0 / r, dv, w);
    svector[SV_FVN] = l.fvn;
    svector[SV_FVX] = l.fvt[0];
    svector[SV_FVY] = l.fvt[1];
    svector[SV_FVZ] = l.fvt[2];
  }
  fforce = (svector[SV_FVN] - svector[SV_FCAP]) / r;
  return energy;
}

// the scene's per-contact law (law_kernel) for a bridge of type pair p: its force F(0) at contact and
// (e0, unless null) its potential U(0) there
double PairWetHertzMindlin::law_at_contact(const Param &p, double radi, double radj, double vol,
                                           double *e0) const
{
  double energy = 0.0;
  const double f0 = vol == 0.0 ? 0.0 : law_force_energy(p, radi, radj, vol, 0.0, energy);
  if (e0) *e0 = energy;
  return f0;
}

// the scene's per-contact law for a bridge of type pair p at gap d: its force (returned) and energy,
// with the overlap choice; its volume vol (migration), or the type pair's (vol < 0)
double PairWetHertzMindlin::law_force_energy(const Param &p, double radi, double radj, double vol,
                                             double d, double &energy) const
{
  double v;
  double drupt = contact_rupture(p, radi, radj, v);
  if (vol >= 0.0) {
    v = vol;
    drupt = rupture_of_volume(p, radi, radj, vol);
  }
  auto eval = [&](auto law) {
    energy = bridge_energy(law, d, drupt, p.overlap);
    return bridge_force(law, d, p.overlap);
  };
  return with_capillary_law((law_kernel - 1) % LAW_MIGRATION, [&](auto k) {
    return eval(contact_capillary_law<1 + decltype(k)::value>(p, v, radi, radj));
  });
}

// a contact: the kernel's own contact law (contact_lane), with the history as stored (rescaled and
// capped, not advanced)
double PairWetHertzMindlin::single_contact(int i, int j, const Param &p, const double *hist,
                                           double r, double &fforce)
{
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const double *rmass = atom->rmass;
  const double radi = atom->radius[i], radj = atom->radius[j];
  ContactInput in{};
  for (int k = 0; k < 3; k++) {
    in.d[k] = x[i][k] - x[j][k];
    in.v[k] = v[i][k] - v[j][k];
    in.w[k] = radi * omega[i][k] + radj * omega[j][k];
    in.u[k] = hist[k];
  }
  in.radi = radi;
  in.radj = radj;
  in.mi = rmass[i];
  in.mj = rmass[j];
  if (freeze_group_bit) {
    if (atom->mask[i] & freeze_group_bit) in.mfix = rmass[j];
    if (atom->mask[j] & freeze_group_bit) in.mfix = rmass[i];
  }
  in.aprev = hist[3];
  in.p = p;
  ContactBatch &cb = *batch;
  cb.set(0, in);
  if (law_kernel) {
    // the bridge's F(0) and U(0) by its law, as the kernel gathers them
    cb.f0law[0] = cb.e0law[0] = 0.0;
    const double vol = migration ? hist[NHIST] * quantum : -1.0;
    if (p.fcap > 0.0) cb.f0law[0] = law_at_contact(p, radi, radj, vol, &cb.e0law[0]);
    contact_lane<WET_VISC_T, 1, 1, 1, 0, 1, 1, 1>(cb, 0, 0.0);
  } else
    contact_lane<WET_VISC_T, 1, 1, 1, 0>(cb, 0, 0.0);

  svector[SV_CONTACT] = 1.0;
  svector[SV_FN] = cb.fn[0];
  if (p.fcap > 0.0 && !(migration && hist[NHIST] == 0.0)) {
    svector[SV_BRIDGE] = 1.0;
    svector[SV_FCAP] = cb.f0[0];
  }
  svector[SV_FTX] = cb.ftx[0];
  svector[SV_FTY] = cb.fty[0];
  svector[SV_FTZ] = cb.ftz[0];
  svector[SV_FT] = sqrt(cb.ftx[0] * cb.ftx[0] + cb.fty[0] * cb.fty[0] + cb.ftz[0] * cb.ftz[0]);
  svector[SV_FVN] = cb.fvn[0];
  svector[SV_FVX] = cb.fvx[0];
  svector[SV_FVY] = cb.fvy[0];
  svector[SV_FVZ] = cb.fvz[0];
  fforce = (cb.fn[0] - cb.f0[0] + cb.fvn[0]) / r;
  return cb.eng[0];
}
