/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR_WET: fix NEIGH_HISTORY/WET (GPL-2.0, as LAMMPS), the contact and
   bridge history of pair wet/hertz/mindlin (created by the pair, not by users).
   FixNeighHistory with a write_restart that packs the history from the
   neighbour list only when that list holds newer values than the per-atom
   arrays: write_restart between runs (after pbc, exchange and borders of the
   command) writes the arrays post_run packed, instead of repacking them from
   a list whose ghost indices no longer name the same atoms. It also refuses
   a run or restart after the atom IDs were renumbered (delete_atoms compress
   yes), since the history names its partners by ID.
   See doc/pair_wet_hertz_mindlin.rst (Restart).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(NEIGH_HISTORY/WET,FixNeighHistoryWet);
// clang-format on
#else

#ifndef LMP_FIX_NEIGH_HISTORY_WET_H
#define LMP_FIX_NEIGH_HISTORY_WET_H

#include "fix_neigh_history.h"

namespace LAMMPS_NS {

class FixNeighHistoryWet : public FixNeighHistory {
 public:
  FixNeighHistoryWet(class LAMMPS *, int, char **);
  ~FixNeighHistoryWet() override;
  void init() override;
  void setup(int) override;
  void min_setup(int) override;
  void pre_exchange() override;
  void post_neighbor() override;
  void write_restart(FILE *) override;
  void unpack_restart(int, int) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  double memory_usage() override;

  // the per-atom arrays hold the history as it is now (the per-neighbour copy has not moved on)
  bool packed() const { return is_packed; }

 private:
  bool is_packed;
  tagint *owner;    // each atom's ID when its history was packed (0: not packed yet)

  void pack();
  void check_ids();
  void give_back_lost_bridges();
};

}    // namespace LAMMPS_NS

#endif
#endif
