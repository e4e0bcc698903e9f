/* ----------------------------------------------------------------------
   GRANULAR_WET: wet frictional spheres for LAMMPS (GPL-2.0, as LAMMPS).

   compute wet/liquid: see compute_wet_liquid.h and doc/compute_wet_liquid.rst.
   The values are the pair's (extract "liquid" and "liquid_bridges"), so that
   this compute and the pair's own conservation tests read the same sums.
------------------------------------------------------------------------- */

#include "compute_wet_liquid.h"

#include "error.h"
#include "force.h"
#include "input.h"
#include "pair.h"
#include "pair_wet_hertz_mindlin_common.h"
#include "update.h"
#include "variable.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

ComputeWetLiquid::ComputeWetLiquid(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr), strain_ivar(-1), have_prev(false), prev_step(-1),
    prev_moved(0.0), prev_strain(0.0), per_strain(0.0)
{
  // the films and bridges are the scene's: a bridge between a grain of the group and one outside
  // would have no share that the conservation of the total could check
  if (igroup != 0)
    error->all(FLERR,
               "Compute wet/liquid: the group must be all (the liquid of films and bridges is "
               "the whole scene's), got {}",
               arg[1]);
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "strain") == 0) {
      if (iarg + 1 >= narg)
        error->all(FLERR, "Compute wet/liquid: strain needs an equal-style variable v_name");
      if (!utils::strmatch(arg[iarg + 1], "^v_."))
        error->all(FLERR,
                   "Compute wet/liquid: strain takes an equal-style variable as v_name (e.g. "
                   "v_strain), got {}",
                   arg[iarg + 1]);
      strain_var = arg[iarg + 1] + 2;
      iarg += 2;
    } else
      error->all(FLERR, "Compute wet/liquid: unknown keyword {} (allowed: strain v_name)",
                 arg[iarg]);
  }

  vector_flag = 1;
  size_vector = strain_var.empty() ? V_PER_STRAIN : NVEC;
  extvector = 0;
  vector = new double[NVEC];
  for (int k = 0; k < NVEC; k++) vector[k] = 0.0;
}

ComputeWetLiquid::~ComputeWetLiquid()
{
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputeWetLiquid::init()
{
  pair = PairWetHertzMindlinCommon::find_wet_pair(force, error, "Compute wet/liquid");
  int dim = -1;
  const auto *mig = static_cast<const int *>(pair->extract("migration", dim));
  if (!mig || dim != 0 || !*mig)
    error->all(FLERR,
               "Compute wet/liquid needs liquid migration: pair style wet/hertz/mindlin "
               "migration d_name (the films of a fix property/atom)");
  if (!strain_var.empty()) {
    strain_ivar = input->variable->find(strain_var.c_str());
    if (strain_ivar < 0)
      error->all(FLERR, "Compute wet/liquid: strain variable {} does not exist", strain_var);
    if (!input->variable->equalstyle(strain_ivar))
      error->all(FLERR, "Compute wet/liquid: strain variable {} must be equal-style", strain_var);
  }
}

/* ----------------------------------------------------------------------
   the pair's sums (collective); the moved per strain over the interval since the last invocation
   on an earlier step
------------------------------------------------------------------------- */

void ComputeWetLiquid::compute_vector()
{
  invoked_vector = update->ntimestep;
  if (!pair) error->all(FLERR, "Compute wet/liquid {} was invoked before a run set it up", id);
  int dim = -1;
  const auto *l = static_cast<const double *>(pair->extract("liquid", dim));
  const auto *nb = static_cast<const double *>(pair->extract("liquid_bridges", dim));
  if (!l || !nb) error->all(FLERR, "Compute wet/liquid: the pair style gives no liquid totals");
  for (int k = 0; k < 5; k++) vector[k] = l[k];
  // the variance as <f^2> - <f>^2 can round below 0 when the films are all equal
  vector[V_VARIANCE] = std::max(0.0, l[4]);
  vector[V_NBRIDGE] = *nb;
  vector[V_MOVED] = l[5];
  vector[V_OUTSIDE] = l[6];
  if (strain_ivar < 0) return;

  const double strain = input->variable->compute_equal(strain_ivar);
  if (!std::isfinite(strain))
    error->all(FLERR, "Compute wet/liquid: strain variable {} is {} at step {}", strain_var, strain,
               update->ntimestep);
  if (have_prev && update->ntimestep == prev_step) {
    vector[V_PER_STRAIN] = per_strain;    // a second invocation in the same step
    return;
  }
  // per unit of the strain's magnitude; no interval yet, no strain over it, or a new pair style
  // (its liquid moved restarts at 0): 0
  per_strain = 0.0;
  if (have_prev && strain != prev_strain && vector[V_MOVED] >= prev_moved)
    per_strain = (vector[V_MOVED] - prev_moved) / std::fabs(strain - prev_strain);
  vector[V_PER_STRAIN] = per_strain;
  have_prev = true;
  prev_step = update->ntimestep;
  prev_moved = vector[V_MOVED];
  prev_strain = strain;
}
