/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR_WET: wet frictional spheres for LAMMPS (GPL-2.0, as LAMMPS).

   What the files of pair wet/hertz/mindlin (pair_wet_hertz_mindlin*.cpp)
   and its computes share: the style's name, the bridge law of a type
   pair, the pairs that special bonds exclude, the one walk over the pairs
   of a neighbour list, and how a compute finds the pair style.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_WET_HERTZ_MINDLIN_COMMON_H
#define LMP_PAIR_WET_HERTZ_MINDLIN_COMMON_H

#include "capillary_law.h"
#include "contact_batch.h"
#include "contact_law.h"

#include "error.h"
#include "force.h"
#include "lmptype.h"
#include "neigh_list.h"
#include "pair.h"
#include "utils.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {
namespace PairWetHertzMindlinCommon {

  static const char *const STYLE = "wet/hertz/mindlin";

  // the names of pair_coeff law and rupture, in the order of capillary_law.h's CapillaryLawKind and
  // RuptureRule
  static const std::vector<std::string> LAW_NAMES = {"maugis", "willett", "rabinovich", "soulie"};
  static const std::vector<std::string> RUPTURE_NAMES = {"cbrt", "lian", "willett"};

  // the bridge law of a type pair (F0, c, D of a contact from its R_h)
  inline GranularWet::BridgeLaw bridge_of(const GranularWet::TypePairParam &p)
  {
    return GranularWet::BridgeLaw{p.fcap, p.cvol, p.dvol, p.ratio != 0};
  }

  // The kernel's LAW (its template parameter): LAW_TYPEPAIR runs today's Maugis law from the type
  // pair's constants scaled by R_h (bridge_of); 1 + a CapillaryLawKind makes that law of
  // capillary_law.h for each contact, as do Maugis's with Willett's rupture distance, which does not
  // scale with R_h
  constexpr int LAW_TYPEPAIR = 0;
  // with liquid migration (every bridge its own volume, history slot NHIST): 1 + law + LAW_MIGRATION
  constexpr int LAW_MIGRATION = 4;
  // with liquid migration, the flag of a wet pair whose contact began in this step (set by migrate(),
  // which keeps the flags of the wet pairs; the kernel books the bridge's formation and sets it to 1)
  constexpr int TOUCH_FORMED = 2;

  inline int kernel_law(int law, int rupture)
  {
    return law == GranularWet::LAW_MAUGIS && rupture != GranularWet::RUPTURE_WILLETT ? LAW_TYPEPAIR
                                                                                     : 1 + law;
  }

  // the law struct of a kernel's LAW (Maugis's for LAW_TYPEPAIR, where it is not used)
  template <int LAW>
  using KernelCapillaryLaw =
      GranularWet::CapillaryLaw<LAW == LAW_TYPEPAIR ? 0 : (LAW - 1) % LAW_MIGRATION>;

  // the rupture distance of a bridge of type pair p between grains of radii ri, rj in the kernel
  // of its law, and (v) the bridge's volume
  inline double contact_rupture(const GranularWet::TypePairParam &p, double ri, double rj,
                                double &v)
  {
    const double rh = GranularWet::harmonic_radius(ri, rj);
    v = GranularWet::bridge_volume(p.volume, p.ratio != 0, rh);
    if (kernel_law(p.law, p.rupture) == LAW_TYPEPAIR) return bridge_of(p).drupt(rh);
    return GranularWet::capillary_rupture_distance(p.rupture, v, p.theta, ri, rj);
  }

  // the rupture distance of a bridge of volume v (liquid migration: its own) of type pair p
  inline double rupture_of_volume(const GranularWet::TypePairParam &p, double ri, double rj,
                                  double v)
  {
    return GranularWet::capillary_rupture_distance(p.rupture, v, p.theta, ri, rj);
  }

  // the law of a per-contact kernel for a bridge of volume v (LAW_TYPEPAIR: unused, empty)
  template <int LAW>
  inline KernelCapillaryLaw<LAW> contact_capillary_law(const GranularWet::TypePairParam &p,
                                                       double v, double ri, double rj)
  {
    return LAW == LAW_TYPEPAIR ? KernelCapillaryLaw<LAW>{}
                               : KernelCapillaryLaw<LAW>::make(p.gamma, v, p.theta, ri, rj);
  }

  // the special-bond levels (1-2, 1-3, 1-4) with special_lj = 0 as bits: their pairs get no force,
  // as in the stock granular styles. A bit test per neighbour, no load
  inline int excluded_levels(const double *special_lj)
  {
    int m = 0;
    for (int s = 1; s < 4; s++)
      if (special_lj[s] == 0.0) m |= 1 << s;
    return m;
  }

  inline int is_excluded(int jraw, int excluded)
  {
    return (excluded >> ((jraw >> SBBITS) & 3)) & 1;
  }

  // every pair (i, j) of the neighbour list that special bonds do not exclude, with jj its place
  // in i's list and rij = xi - xj: visit(i, j, jj, dx, dy, dz, rsq). The kernel has its own sort
  // (branch-free, per batch); the checks, the counts and compute flow/stress walk the list here
  template <class Visit>
  void for_each_listed_pair(const NeighList *list, double **x, const double *special_lj,
                            Visit &&visit)
  {
    const int excluded = excluded_levels(special_lj);
    for (int ii = 0; ii < list->inum; ii++) {
      const int i = list->ilist[ii];
      const int *jlist = list->firstneigh[i];
      const int jnum = list->numneigh[i];
      for (int jj = 0; jj < jnum; jj++) {
        if (is_excluded(jlist[jj], excluded)) continue;
        const int j = jlist[jj] & NEIGHMASK;
        const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
        visit(i, j, jj, dx, dy, dz, dx * dx + dy * dy + dz * dz);
      }
    }
  }

  // the pair style wet/hertz/mindlin that command who (e.g. "Compute flow/stress") works on: the
  // style itself or its one instance under pair hybrid; an error otherwise
  inline Pair *find_wet_pair(Force *force, Error *error, const std::string &who)
  {
    Pair *pair = force->pair ? force->pair_match("^wet/hertz/mindlin", 0) : nullptr;
    if (pair) return pair;
    if (force->pair && utils::strmatch(force->pair_style, "^hybrid") &&
        force->pair_match("^wet/hertz/mindlin", 0, 1))
      error->all(FLERR,
                 "{}: pair style {} has more than one wet/hertz/mindlin sub-style; it needs "
                 "exactly one",
                 who, force->pair_style);
    error->all(FLERR,
               "{} requires pair style wet/hertz/mindlin (alone or as one sub-style of pair "
               "hybrid), got {}",
               who, force->pair ? force->pair_style : "none");
    return nullptr;
  }

}    // namespace PairWetHertzMindlinCommon
}    // namespace LAMMPS_NS

#endif
