/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR_WET: wet frictional spheres for LAMMPS (GPL-2.0, as LAMMPS).

   compute wet/liquid: the liquid of pair wet/hertz/mindlin with liquid
   migration as a global vector for thermo, variables and fix ave/time:
   total, film and bridge liquid, the films' mean and variance, the bridges
   holding liquid, the liquid moved, and (keyword strain) the liquid moved
   per unit shear strain. See doc/compute_wet_liquid.rst.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(wet/liquid,ComputeWetLiquid);
// clang-format on
#else

#ifndef LMP_COMPUTE_WET_LIQUID_H
#define LMP_COMPUTE_WET_LIQUID_H

#include "compute.h"

#include <string>

namespace LAMMPS_NS {

class ComputeWetLiquid : public Compute {
 public:
  ComputeWetLiquid(class LAMMPS *, int, char **);
  ~ComputeWetLiquid() override;

  void init() override;
  void compute_vector() override;

  // vector entries, 0-based (V_PER_STRAIN with the strain keyword only)
  enum {
    V_TOTAL,
    V_FILM,
    V_BRIDGE,
    V_MEAN,
    V_VARIANCE,
    V_NBRIDGE,
    V_MOVED,
    V_OUTSIDE,
    V_PER_STRAIN,
    NVEC
  };

 private:
  class Pair *pair;
  std::string strain_var;    // equal-style variable of the shear strain (empty: none)
  int strain_ivar;
  // the liquid moved and the strain at the last invocation on an earlier step (have_prev: there was
  // one; kept across runs, so that no interval is lost between them)
  bool have_prev;
  bigint prev_step;
  double prev_moved, prev_strain, per_strain;
};

}    // namespace LAMMPS_NS

#endif
#endif
