/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR_WET: wet frictional spheres for LAMMPS (GPL-2.0, as LAMMPS).

   compute flow/stress: the pressure tensor of a wet granular packing split into contact-normal,
   contact-tangential, capillary and kinetic parts, with coordination number, bridges per grain,
   share of bridges between grains not in contact, solid fraction, and per-atom contact and bridge
   counts. Pair forces come from pair wet/hertz/mindlin's single() over the pair's own neighbor list
   (see compute_flow_stress.cpp for why not an occasional one). See doc/compute_flow_stress.rst.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(flow/stress,ComputeFlowStress);
// clang-format on
#else

#ifndef LMP_COMPUTE_FLOW_STRESS_H
#define LMP_COMPUTE_FLOW_STRESS_H

#include "compute.h"

#include <string>

namespace LAMMPS_NS {

class ComputeFlowStress : public Compute {
 public:
  ComputeFlowStress(class LAMMPS *, int, char **);
  ~ComputeFlowStress() override;

  void init() override;
  void compute_vector() override;
  void compute_array() override;
  void compute_peratom() override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // rows of the global array; columns are xx yy zz xy xz yz (as compute pressure)
  enum { R_NORMAL, R_TANGENTIAL, R_CAPILLARY, R_KINETIC, R_TOTAL, NROWS };
  // global vector entries, 0-based
  enum { V_Z, V_BRIDGES, V_OPEN_SHARE, V_PHI, V_NCONTACT, V_NBRIDGE, V_NGRAIN, V_MU, V_P22, NVEC };
  // per-atom columns
  enum { A_CONTACTS, A_BRIDGES, A_OPEN, NPERATOM };

 private:
  std::string id_temp;
  class Compute *temperature;
  class Pair *pair;         // pair wet/hertz/mindlin, or that sub-style of pair hybrid
  class NeighList *list;    // its neighbor list, taken at each invocation
  double **stress;          // NROWS x 6, backing the global array
  int nmax;
  double **counts;    // per-atom counts, nmax x NPERATOM (ghosts included for the reverse comm)

  void pair_loop(bool peratom);
  void reset_counts();
  void tally_pairs(double *acc, bool peratom);
  void set_stress(const double *all);
  void set_vector(const double *all);
};

}    // namespace LAMMPS_NS

#endif
#endif
