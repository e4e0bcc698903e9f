/* ----------------------------------------------------------------------
   GRANULAR_WET: wet frictional spheres for LAMMPS (GPL-2.0, as LAMMPS).

   Pair wet/hertz/mindlin: rolling and twisting resistance (pair_coeff
   rolling sds, twisting sds | marshall, as stock pair granular names them).
   Their input, mixing, the kernel that adds their torques (its own
   instance, run only in scenes that use them, so that the contact kernel
   of the others is unchanged) and their part of single(). The laws are in
   rolling_law.h. They are contact laws: a bridge between grains apart has
   none.
------------------------------------------------------------------------- */

#include "pair_wet_hertz_mindlin.h"
#include "pair_wet_hertz_mindlin_common.h"

#include "atom.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "neigh_list.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace GranularWet;
using namespace PairWetHertzMindlinCommon;

// the keyword at arg[iarg] (rolling or twisting) and its model's words into c; returns the place
// after them
int PairWetHertzMindlin::parse_rolling(int narg, char **arg, int iarg, RollingParam &r,
                                       int &at_roll, int &at_twist)
{
  const std::string key = arg[iarg];
  const std::string model = arg[iarg + 1];
  auto number = [&](int at, const char *name) {
    if (at >= narg)
      utils::missing_cmd_args(FLERR, fmt::format("pair_coeff {} {} {} {}", STYLE, key, model, name),
                              error);
    const double val = utils::numeric(FLERR, arg[at], false, lmp);
    if (!std::isfinite(val))
      error->all(FLERR, at, "Pair_coeff {}: {} {} {} must be finite, got {}", STYLE, key, model,
                 name, arg[at]);
    return val;
  };
  if (key == "rolling") {
    at_roll = iarg + 1;
    if (model == "none") {
      r.roll = ROLL_NONE;
      return iarg + 2;
    }
    if (model != "sds")
      error->all(FLERR, iarg + 1, "Pair_coeff {}: rolling must be sds or none, got {}", STYLE,
                 model);
    r.roll = ROLL_SDS;
    r.k_roll = number(iarg + 2, "k_roll");
    r.gamma_roll = number(iarg + 3, "gamma_roll");
    r.mu_roll = number(iarg + 4, "mu_roll");
    return iarg + 5;
  }
  at_twist = iarg + 1;
  if (model == "none" || model == "marshall") {
    r.twist = model == "none" ? TWIST_NONE : TWIST_MARSHALL;
    return iarg + 2;
  }
  if (model != "sds")
    error->all(FLERR, iarg + 1, "Pair_coeff {}: twisting must be sds, marshall or none, got {}",
               STYLE, model);
  r.twist = TWIST_SDS;
  r.k_twist = number(iarg + 2, "k_twist");
  r.gamma_twist = number(iarg + 3, "gamma_twist");
  r.mu_twist = number(iarg + 4, "mu_twist");
  return iarg + 5;
}

// the ranges of the rolling and twisting coefficients, and the friction they need
void PairWetHertzMindlin::check_rolling(const RollingParam &r, int at_roll, int at_twist, double mu)
{
  struct Range {
    bool on, ok;
    int iarg;
    const char *what, *rule;
    double value;
  };
  // a spring of zero stiffness would divide by zero at the slider (stock's too)
  const Range ranges[] = {
      {r.roll == ROLL_SDS, r.k_roll > 0.0, at_roll + 1, "rolling sds k_roll", "> 0", r.k_roll},
      {r.roll == ROLL_SDS, r.gamma_roll >= 0.0, at_roll + 2, "rolling sds gamma_roll", ">= 0",
       r.gamma_roll},
      {r.roll == ROLL_SDS, r.mu_roll >= 0.0, at_roll + 3, "rolling sds mu_roll", ">= 0", r.mu_roll},
      {r.twist == TWIST_SDS, r.k_twist > 0.0, at_twist + 1, "twisting sds k_twist", "> 0",
       r.k_twist},
      {r.twist == TWIST_SDS, r.gamma_twist >= 0.0, at_twist + 2, "twisting sds gamma_twist", ">= 0",
       r.gamma_twist},
      {r.twist == TWIST_SDS, r.mu_twist >= 0.0, at_twist + 3, "twisting sds mu_twist", ">= 0",
       r.mu_twist}};
  for (const Range &g : ranges)
    if (g.on && !g.ok)
      error->all(FLERR, g.iarg, "Pair_coeff {}: {} must be {}, got {}", STYLE, g.what, g.rule,
                 g.value);
  // resistance to rolling or twisting of grains that slide freely has no meaning, and twisting
  // marshall takes its slider from the Coulomb friction
  if ((r.roll != ROLL_NONE || r.twist != TWIST_NONE) && !(mu > 0.0))
    error->all(FLERR, r.roll != ROLL_NONE ? at_roll : at_twist,
               "Pair_coeff {}: {} resistance needs Coulomb friction: mu must be > 0, got {}", STYLE,
               r.roll != ROLL_NONE ? "rolling" : "twisting", mu);
}

void PairWetHertzMindlin::set_rolling(int i, int j, const RollingParam &r)
{
  roll_model[i][j] = r.roll;
  k_roll[i][j] = r.k_roll;
  gamma_roll[i][j] = r.gamma_roll;
  mu_roll[i][j] = r.mu_roll;
  twist_model[i][j] = r.twist;
  k_twist[i][j] = r.k_twist;
  gamma_twist[i][j] = r.gamma_twist;
  mu_twist[i][j] = r.mu_twist;
}

// an unlike pair without its own line: the models of both types must agree (as stock pair
// granular requires), their coefficients are mixed as geometric means (as stock's)
void PairWetHertzMindlin::mix_rolling(int i, int j)
{
  if (roll_model[i][i] != roll_model[j][j] || twist_model[i][i] != twist_model[j][j])
    error->all(FLERR,
               "Pair {}: types {} and {} have different rolling or twisting models: set "
               "pair_coeff {} {} explicitly",
               STYLE, i, j, i, j);
  roll_model[i][j] = roll_model[i][i];
  twist_model[i][j] = twist_model[i][i];
  k_roll[i][j] = sqrt(k_roll[i][i] * k_roll[j][j]);
  gamma_roll[i][j] = sqrt(gamma_roll[i][i] * gamma_roll[j][j]);
  mu_roll[i][j] = sqrt(mu_roll[i][i] * mu_roll[j][j]);
  k_twist[i][j] = sqrt(k_twist[i][i] * k_twist[j][j]);
  gamma_twist[i][j] = sqrt(gamma_twist[i][i] * gamma_twist[j][j]);
  mu_twist[i][j] = sqrt(mu_twist[i][i] * mu_twist[j][j]);
}

void PairWetHertzMindlin::set_rolling_param(int i, int j)
{
  const int n = atom->ntypes + 1;
  if ((int) rparam.size() != n * n) rparam.assign(n * n, RollingParam{});
  RollingParam r;
  r.roll = roll_model[i][j];
  r.k_roll = k_roll[i][j];
  r.gamma_roll = gamma_roll[i][j];
  r.mu_roll = mu_roll[i][j];
  r.twist = twist_model[i][j];
  r.k_twist = k_twist[i][j];
  r.gamma_twist = gamma_twist[i][j];
  r.mu_twist = mu_twist[i][j];
  rparam[i * n + j] = rparam[j * n + i] = r;
}

// the rolling and twisting keywords of type pair i j for a data file (empty without them)
std::string PairWetHertzMindlin::rolling_words(int i, int j) const
{
  std::string w;
  if (roll_model[i][j] == ROLL_SDS)
    w += fmt::format(" rolling sds {:.17g} {:.17g} {:.17g}", k_roll[i][j], gamma_roll[i][j],
                     mu_roll[i][j]);
  if (twist_model[i][j] == TWIST_MARSHALL) w += " twisting marshall";
  if (twist_model[i][j] == TWIST_SDS)
    w += fmt::format(" twisting sds {:.17g} {:.17g} {:.17g}", k_twist[i][j], gamma_twist[i][j],
                     mu_twist[i][j]);
  return w;
}

/* ----------------------------------------------------------------------
   the contact i j (rij = del) as the rolling and twisting laws see it: false when the grains do
   not touch. The normal force and damping are those of the contact law (contact_law.h) with the
   same Coulomb bound as the tangential spring
------------------------------------------------------------------------- */

bool PairWetHertzMindlin::rolling_contact(int i, int j, const double *del, RollingContact &c) const
{
  const double radi = atom->radius[i], radj = atom->radius[j];
  const double radsum = radi + radj;
  const double rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
  if (!(rsq < radsum * radsum)) return false;
  const Param &p = param[atom->type[i]][atom->type[j]];
  const double r = sqrt(rsq);
  const double h = radsum - r;
  double **v = atom->v, **omega = atom->omega;
  const double *rmass = atom->rmass;
  c.rstar = radi * radj / radsum;
  c.a = sqrt(c.rstar * h);
  double vn = 0.0;
  for (int k = 0; k < 3; k++) {
    c.n[k] = del[k] / r;
    c.wrel[k] = omega[i][k] - omega[j][k];
    vn += (v[i][k] - v[j][k]) * c.n[k];
  }
  double meff = rmass[i] * rmass[j] / (rmass[i] + rmass[j]);
  if (freeze_group_bit) {
    if (atom->mask[i] & freeze_group_bit) meff = rmass[j];
    if (atom->mask[j] & freeze_group_bit) meff = rmass[i];
  }
  const double fel = hertz_force(p.kn, c.a, h);
  const double cdamp = p.zeta > 0.0 ? damping_coefficient(p.zeta, meff, hertz_stiffness(p.kn, c.a))
                                    : 0.0;
  const double fn = normal_contact_force(fel, cdamp, vn);
  const double f0 = p.fcap > 0.0
      ? capillary_overlap_force(bridge_of(p).f0(2.0 * c.rstar), p.overlap == OVERLAP_ZERO)
      : 0.0;
  c.fn = coulomb_normal_force(fn, f0, p.coulomb == COULOMB_TOTAL);
  c.kt8g = p.kt;
  c.ct = p.damp_t * cdamp;
  c.mu = p.mu;
  return true;
}

/* ----------------------------------------------------------------------
   the kernel of the rolling and twisting torques: every contact of the neighbour list with
   rolling or twisting gets them; a pair apart (also when bridged) none, and its rolling history
   is cleared, as the tangential one
------------------------------------------------------------------------- */

template <int EVFLAG, int NEWTON> void PairWetHertzMindlin::eval_rolling()
{
  double **x = atom->x, **torque = atom->torque;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int n = atom->ntypes + 1;
  const bool update_hist = update->setupflag == 0;
  const bool dissip_on = EVFLAG && dissipation && update_hist && update->whichflag == 1;
  const int excluded = excluded_levels(force->special_lj);
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];
    double *allhist = fix_history->firstvalue[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int jraw = jlist[jj];
      if (is_excluded(jraw, excluded)) continue;
      const int j = jraw & NEIGHMASK;
      double *h = &allhist[nhist * jj + NHIST];
      const RollingParam &rp = rparam[type[i] * n + type[j]];
      const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      RollingContact c;
      if ((rp.roll == ROLL_NONE && rp.twist == TWIST_NONE) || !rolling_contact(i, j, del, c)) {
        // apart: the springs are cleared and their energy is lost (as the tangential spring's)
        if (dissip_on && (h[0] != 0.0 || h[1] != 0.0 || h[2] != 0.0 || h[3] != 0.0)) {
          const double a_last = allhist[nhist * jj + 3];
          dissip[DISS_ROLLING] += (NEWTON || j < nlocal ? 1.0 : 0.5) *
              rolling_spring_energy(rp, h, param[type[i]][type[j]].kt, a_last);
        }
        for (int k = 0; k < ROLL_NHIST; k++) h[k] = 0.0;
        continue;
      }
      c.a_prev = allhist[nhist * jj + 3];
      const RollingOut o = rolling_twisting(rp, c, h, dt, update_hist);
      const bool jown = NEWTON || j < nlocal;
      for (int k = 0; k < 3; k++) {
        torque[i][k] += o.torque[k];
        if (jown) torque[j][k] -= o.torque[k];
      }
      if (EVFLAG)
        ev_tally(i, j, nlocal, NEWTON, eflag_either ? o.energy : 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
      if (dissip_on) dissip[DISS_ROLLING] += (jown ? 1.0 : 0.5) * o.dissipated;
    }
  }
}

template void PairWetHertzMindlin::eval_rolling<0, 0>();
template void PairWetHertzMindlin::eval_rolling<0, 1>();
template void PairWetHertzMindlin::eval_rolling<1, 0>();
template void PairWetHertzMindlin::eval_rolling<1, 1>();

// single(): the rolling and twisting torques of the contact i j with its stored history (not
// advanced), into the svector; returns the energy of their springs
double PairWetHertzMindlin::single_rolling(int i, int j, int itype, int jtype, double *hist)
{
  const RollingParam &rp = rparam[itype * (atom->ntypes + 1) + jtype];
  if (rp.roll == ROLL_NONE && rp.twist == TWIST_NONE) return 0.0;
  double **x = atom->x;
  const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
  RollingContact c;
  if (!rolling_contact(i, j, del, c)) return 0.0;
  c.a_prev = hist[3];
  const RollingOut o = rolling_twisting(rp, c, hist + NHIST, dt, false);
  svector[SV_MRX] = o.torque[0] - o.mt * c.n[0];
  svector[SV_MRY] = o.torque[1] - o.mt * c.n[1];
  svector[SV_MRZ] = o.torque[2] - o.mt * c.n[2];
  svector[SV_MT] = o.mt;
  return o.energy;
}
