/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR_WET: wet frictional spheres for LAMMPS (GPL-2.0, as LAMMPS).
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(wet/hertz/mindlin,PairWetHertzMindlin);
// clang-format on
#else

#ifndef LMP_PAIR_WET_HERTZ_MINDLIN_H
#define LMP_PAIR_WET_HERTZ_MINDLIN_H

#include "pair.h"

#include "rolling_law.h"

#include <vector>

namespace GranularWet {
struct BridgeLubrication;
struct ContactBatch;
struct TypePairParam;
}    // namespace GranularWet

namespace LAMMPS_NS {

class FixDummy;
class FixNeighHistory;

class PairWetHertzMindlin : public Pair {
 public:
  PairWetHertzMindlin(class LAMMPS *);
  ~PairWetHertzMindlin() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
#if defined(GRANULAR_WET_LAMMPS_VERSION) && GRANULAR_WET_LAMMPS_VERSION <= 20250204
  // neighbor multi with collection/interval asks a finite-size style for its reach (LAMMPS 4 Jul 2026
  // sizes the stencils by contact plus skin itself: init_one checks the skin instead)
#define GW_PAIR_RADII2CUT 1
  double atom2cut(int) override;
  double radii2cut(double, double) override;
#endif
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void transfer_history(double *, double *, int, int) override;
  void *extract(const char *, int &) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;
  void reset_dt() override;

  // local sums over the pair's own neighbour list (see the .cpp); valid after a force computation
  void count_bridges(double &contacts, double &bridges, double &open) const;
  // liquid migration: a bridge of owned atom i (vq quanta) whose partner is gone goes to i's film
  void partner_lost(int i, double vq);
  bool migrating() const
  {
    return migration && film_index >= 0;
  }

  // per-contact history: tangential displacement (3), contact radius of the last step; with liquid
  // migration one more: the bridge's volume in quanta (slot NHIST)
  static constexpr int NHIST = 4;
  // with rolling or twisting resistance in the scene: theirs after it (rolling_law.h)
  static constexpr int NHIST_ROLL = NHIST + GranularWet::ROLL_NHIST;

  // single() extras (svector), see doc/pair_wet_hertz_mindlin.rst
  // the svector layout, one row as the doc lists it
  // clang-format off
  enum { SV_FN, SV_FCAP, SV_FT, SV_GAP, SV_BRIDGE, SV_FTX, SV_FTY, SV_FTZ, SV_CONTACT, SV_F0,
         SV_FVN, SV_FVX, SV_FVY, SV_FVZ,
         SV_MRX, SV_MRY, SV_MRZ, SV_MT, NSV };
  // clang-format on

  // the energy dissipated since the pair style was defined (pair_style dissipation yes), per kind;
  // compute pair's vector, summed over the ranks
  enum { DISS_NORMAL, DISS_TANGENTIAL, DISS_CAPILLARY, DISS_LUBRICATION, DISS_ROLLING, NDISS };

  // derived per type-pair parameters used in the kernel (contact_batch.h)
  using Param = GranularWet::TypePairParam;

 protected:
  // input coefficients per type pair (as given or mixed)
  double **E, **nu, **mu, **zeta, **damp_t, **gamma, **volume, **theta;
  int **vratio;
  double **eta, **hmin;            // meniscus viscosity; h_min as given (0: the default 0.01 R*)
  int **visc_t;                    // tangential lubrication on
  int **coulomb, **overlap;        // the model's choices (Param::coulomb, Param::overlap)
  int **caplaw, **rupture_rule;    // capillary law and rupture criterion (Param::law, ::rupture)
  Param **param;
  // rolling and twisting resistance (pair_wet_hertz_mindlin_rolling.cpp): as given or mixed, and
  // per type pair for the kernel (rparam[i * (ntypes + 1) + j])
  double **k_roll, **gamma_roll, **mu_roll, **k_twist, **gamma_twist, **mu_twist;
  int **roll_model, **twist_model;
  std::vector<GranularWet::RollingParam> rparam;
  int rolling;    // any type pair with rolling or twisting: the rolling kernel runs, history NHIST_ROLL

  int wet_level;    // the kernel's WET level (contact_batch.h) of the scene: 0 dry, 1 bridges, 2 and 3
                    // with lubrication of the bridges (normal, and normal + tangential)
  int friction;      // the friction terms run: any type pair with mu > 0, or with visc_t yes
  int damping;       // any type pair with zeta > 0
  int law_kernel;    // the kernel's LAW: 0 the type pairs' Maugis constants, or 1 + the law of every
                     // wet type pair made per contact, + 4 with migration (pair_..._common.h)

  // liquid migration (pair_style migration; pair_wet_hertz_mindlin_migration.cpp): the films are the
  // per-atom vector film_name of a fix property/atom (volumes); the bridges' volumes in quanta are
  // history slot NHIST; the type pair's volume is its largest bridge
  int migration;
  std::string film_name;
  int film_index;
  double mig_vmin, mig_draw, mig_spread;
  double quantum;    // the liquid quantum, fixed once set (restart files carry it)
  // history values per pair: NHIST, NHIST + 1 with migration, NHIST_ROLL with rolling or twisting
  // (the two are not combined: init_style refuses it)
  int nhist;
  int mig_comm;               // what the next forward/reverse communication carries
  std::vector<double> mig;    // per atom (local + ghost): MIG_* fields
  double mig_moved;           // the liquid this rank moved (formations, ruptures, spread)
  bigint mig_total;           // film + bridge quanta at the last set-up of a run (-1: none yet)
  double mig_outside;    // liquid come in (> 0) or gone (< 0) other than by migration since the
                         // first set-up: films set, atoms deleted or lost (migration_outside)
  double liquid[7];    // extract("liquid"): total, film, bridge liquid, film mean, variance, moved,
                       // liquid come in or gone other than by migration (mig_outside)
  double liquid_bridges;    // extract("liquid_bridges"): the bridges holding liquid, all ranks
  int restart_nhist;        // history values per pair of the restart file read (0: none)
  double dt;
  int dissipation;         // tally the energy dissipated, every step (pair_style dissipation)
  double dissip[NDISS];    // this rank's part of it
  double dt_fraction;      // warn when dt exceeds this fraction of the contact time
  int dt_warned;
  int dt_run_warned;       // the in-run check warned (once per run)
  bigint dt_next_check;    // first step of the next in-run check (at a neighbour list rebuild)
  int freeze_group_bit;
  double *onerad, *maxrad;    // per type: largest radius, local and global

  FixDummy *fix_dummy;
  FixNeighHistory *fix_history;
  std::string history_id;
  mutable int neighprev;    // where single() last found a pair in a neighbour list
  double bridge_counts[3];
  GranularWet::ContactBatch *batch;    // the kernel's gather/compute/scatter buffer
  std::vector<int> scan;               // per-atom neighbour sorting of the kernel
  int simd;                            // GranularWet::Simd of the batch loop

  // the kernel (one per scene) and its steps, pair_wet_hertz_mindlin_kernel.cpp
  using Kernel = void (PairWetHertzMindlin::*)();
  using BatchLoop = void (*)(GranularWet::ContactBatch &, double);
  struct KernelState;
  struct KernelAtom;
  template <int WET, int FRICTION, int DAMP, int EVFLAG, int NEWTON, int LAW = 0> void eval();
  template <int WET, int FRICTION, int DAMP, int EVFLAG, int LAW = 0>
  BatchLoop batch_loop(bool) const;
  void set_uniform_lanes();
  template <int WET, int FRICTION, int DAMP, int EVFLAG, int NEWTON, bool FROZEN, int LAW = 0>
  void scan_atom(KernelState &, int);
  template <bool FROZEN> void load_atom(const KernelState &, int, KernelAtom &) const;
  int sort_neighbours(const KernelState &, const KernelAtom &, int &);
  template <int FRICTION, int WET, int EVFLAG, int NEWTON, int LAW = 0>
  void separate(KernelState &, const KernelAtom &, int, double *, int &);
  template <int WET, int EVFLAG, int NEWTON, int LAW = 0>
  bool bridge_apart(KernelState &, const KernelAtom &, int, const double *);
  template <int EVFLAG>
  double bridge_apart_torques(KernelState &, const KernelAtom &, int,
                              const GranularWet::BridgeLubrication &, const double *, double,
                              double, bool);
  template <int WET, int FRICTION, int DAMP, int EVFLAG, bool FROZEN, int LAW = 0>
  void gather_contact(KernelState &, const KernelAtom &, int, double *);
  template <int WET, int FRICTION, int EVFLAG, int NEWTON> void flush_batch(KernelState &);

  // the set-up and in-run checks, pair_wet_hertz_mindlin_checks.cpp
  void check_timestep();
  void check_timestep_run();
  void check_timestep_unstable(double tall, double tvall);
  void shortest_times(double &tcontact, double &tvisc) const;
  void check_physics();

  // the steps of coeff(), init_style(), set_param() and single()
  struct CoeffLine;
  void parse_coeff(int, char **, CoeffLine &);
  void check_coeff(const CoeffLine &);
  void check_style_requirements();
  void set_scene_flags();
  void set_history_fix();
  void set_type_radii();
  void mix_coeff(int, int);
  Param derive_param(int, int) const;
  int find_history(int, int, double, double *) const;
  double single_bridge_apart(int, int, const Param &, double, double, double &);
  double single_contact(int, int, const Param &, const double *, double, double &);
  double law_at_contact(const Param &, double, double, double, double *) const;
  double law_force_energy(const Param &, double, double, double, double, double &) const;

  // rolling and twisting resistance, pair_wet_hertz_mindlin_rolling.cpp
  int parse_rolling(int, char **, int, GranularWet::RollingParam &, int &, int &);
  void check_rolling(const GranularWet::RollingParam &, int, int, double);
  void set_rolling(int, int, const GranularWet::RollingParam &);
  void mix_rolling(int, int);
  void set_rolling_param(int, int);
  std::string rolling_words(int, int) const;
  template <int EVFLAG, int NEWTON> void eval_rolling();
  bool rolling_contact(int, int, const double *, GranularWet::RollingContact &) const;
  double single_rolling(int, int, int, int, double *);

  int read_restart_format(FILE *);
  int parse_migration_setting(int, char **, int);
  void init_migration();
  void migrate();
  double &mig_field(int, int);
  double migration_ruptures();
  void migration_offers();
  double migration_formations();
  void migration_totals();
  void liquid_quanta(bigint *);
  void migration_outside();
  void allocate();
  template <class Double, class Integer> void each_coeff_array(Double &&, Integer &&);
  void set_param(int, int);
  double max_rupture(int, int) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
