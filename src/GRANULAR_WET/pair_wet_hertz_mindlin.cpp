/* ----------------------------------------------------------------------
   GRANULAR_WET: wet frictional spheres for LAMMPS (GPL-2.0, as LAMMPS).

   Hertz normal contact, Mindlin tangential spring with Coulomb friction,
   normal viscous damping, and Maugis capillary bridges that form at contact
   and break at D_rupt. The force laws live in contact_law.h, their batched
   SIMD form in contact_batch.h. This file: the style's set-up (settings,
   coefficients, mixing, init); the kernel is pair_wet_hertz_mindlin_kernel.cpp,
   single() pair_wet_hertz_mindlin_single.cpp, the time-step and input checks
   pair_wet_hertz_mindlin_checks.cpp, restart and data files
   pair_wet_hertz_mindlin_restart.cpp.
------------------------------------------------------------------------- */

#include "pair_wet_hertz_mindlin.h"

#include "pair_wet_hertz_mindlin_common.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "fix_dummy.h"
#include "fix_neigh_history_wet.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace GranularWet;

using namespace PairWetHertzMindlinCommon;

/* ---------------------------------------------------------------------- */

PairWetHertzMindlin::PairWetHertzMindlin(LAMMPS *lmp) : Pair(lmp)
{
  single_enable = 1;
  no_virial_fdotr_compute = 1;    // granular pair forces are not pairwise central
  centroidstressflag = CENTROID_NOTAVAIL;
  finitecutflag = 1;
  restartinfo = 1;
  writedata = 1;
  nondefault_history_transfer = 1;
  beyond_contact = 0;

  single_extra = NSV;
  svector = new double[NSV];

  each_coeff_array(
      [](double **&a, const char *) {
        a = nullptr;
      },
      [](int **&a, const char *) {
        a = nullptr;
      });
  param = nullptr;
  onerad = maxrad = nullptr;
  wet_level = friction = damping = law_kernel = 0;
  rolling = 0;
  migration = 0;
  film_index = -1;
  mig_vmin = 0.0;
  mig_draw = 1.0;
  mig_spread = 0.0;
  quantum = 0.0;
  nhist = NHIST;
  mig_comm = 0;
  mig_moved = 0.0;
  mig_total = -1;
  mig_outside = 0.0;
  restart_nhist = 0;
  for (double &l : liquid) l = 0.0;
  liquid_bridges = 0.0;
  dt = 0.0;
  dissipation = 0;
  for (double &d : dissip) d = 0.0;
  pvector = new double[NDISS];
  for (int k = 0; k < NDISS; k++) pvector[k] = 0.0;
  dt_fraction = 0.05;
  dt_warned = 0;
  dt_run_warned = 0;
  dt_next_check = 0;
  freeze_group_bit = 0;
  batch = new ContactBatch;
  batch->reset();
  simd = static_cast<int>(default_simd());
  neighprev = 0;

  // placeholder so that the history fix keeps its place in the fix list; replaced in init_style()
  // A fixed ID, so that read_restart finds the bridges whatever pair instance wrote them; a
  // suffix only when another instance (pair hybrid) already holds it
  history_id = "NEIGH_HISTORY_WHM";
  if (modify->get_fix_by_id(history_id) || modify->get_fix_by_id(history_id + "_DUMMY"))
    history_id += std::to_string(instance_me);
  fix_history = nullptr;
  fix_dummy = dynamic_cast<FixDummy *>(modify->add_fix(history_id + "_DUMMY all DUMMY"));
}

/* ---------------------------------------------------------------------- */

PairWetHertzMindlin::~PairWetHertzMindlin()
{
  if (copymode) return;
  delete[] svector;
  delete[] pvector;
  delete batch;
  if (!fix_history && modify->get_fix_by_id(history_id + "_DUMMY"))
    modify->delete_fix(history_id + "_DUMMY");
  else if (fix_history && modify->get_fix_by_id(history_id))
    modify->delete_fix(history_id);

  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    each_coeff_array(
        [&](double **&a, const char *) {
          memory->destroy(a);
        },
        [&](int **&a, const char *) {
          memory->destroy(a);
        });
    memory->destroy(param);
    delete[] onerad;
    delete[] maxrad;
  }
}

// the per type pair coefficients as given or mixed, one list for allocating, freeing and mirroring
// them: double(array, name) for each array of doubles, integer(array, name) for each of ints
template <class Double, class Integer>
void PairWetHertzMindlin::each_coeff_array(Double &&dbl, Integer &&integer)
{
  dbl(E, "E");
  dbl(nu, "nu");
  dbl(mu, "mu");
  dbl(zeta, "zeta");
  dbl(damp_t, "damp_t");
  dbl(gamma, "gamma");
  dbl(volume, "volume");
  dbl(theta, "theta");
  dbl(eta, "eta");
  dbl(hmin, "hmin");
  integer(vratio, "vratio");
  integer(visc_t, "visc_t");
  integer(coulomb, "coulomb");
  integer(overlap, "overlap");
  integer(caplaw, "law");
  integer(rupture_rule, "rupture");
  dbl(k_roll, "k_roll");
  dbl(gamma_roll, "gamma_roll");
  dbl(mu_roll, "mu_roll");
  dbl(k_twist, "k_twist");
  dbl(gamma_twist, "gamma_twist");
  dbl(mu_twist, "mu_twist");
  integer(roll_model, "roll_model");
  integer(twist_model, "twist_model");
}

/* ---------------------------------------------------------------------- */

void PairWetHertzMindlin::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  memory->create(cutsq, n, n, "pair:cutsq");
  // all zero: no liquid, and the choices' defaults (COULOMB_CONTACT, OVERLAP_F0)
  each_coeff_array(
      [&](double **&a, const char *name) {
        memory->create(a, n, n, fmt::format("pair:{}", name).c_str());
        for (int i = 0; i < n; i++)
          for (int j = 0; j < n; j++) a[i][j] = 0.0;
      },
      [&](int **&a, const char *name) {
        memory->create(a, n, n, fmt::format("pair:{}", name).c_str());
        for (int i = 0; i < n; i++)
          for (int j = 0; j < n; j++) a[i][j] = 0;
      });
  static_assert(COULOMB_CONTACT == 0 && OVERLAP_F0 == 0, "the defaults are zero");
  static_assert(LAW_MAUGIS == 0, "the default law is zero");
  memory->create(param, n, n, "pair:param");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      rupture_rule[i][j] = RUPTURE_LIAN;
      setflag[i][j] = 0;
      param[i][j] = Param{};
    }
  onerad = new double[n];
  maxrad = new double[n];
}

/* ----------------------------------------------------------------------
   pair_style wet/hertz/mindlin [dt_fraction f] [simd yes|no|avx2|avx512] [dissipation yes|no]
                                [migration d_name] [vmin V] [draw f] [spread b]
------------------------------------------------------------------------- */

void PairWetHertzMindlin::settings(int narg, char **arg)
{
  // a repeated pair_style command starts from the defaults
  dt_fraction = 0.05;
  simd = static_cast<int>(default_simd());
  dissipation = 0;
  for (int k = 0; k < NDISS; k++) dissip[k] = pvector[k] = 0.0;
  migration = 0;
  mig_vmin = 0.0;
  mig_draw = 1.0;
  mig_spread = 0.0;
  int at_migration_only = 0;    // a migration parameter given without migration
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "dt_fraction") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "pair_style wet/hertz/mindlin dt_fraction", error);
      dt_fraction = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(dt_fraction > 0.0) || !std::isfinite(dt_fraction))
        error->all(FLERR, iarg + 2, "Pair_style {} dt_fraction must be a positive number, got {}",
                   STYLE, arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "simd") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "pair_style wet/hertz/mindlin simd", error);
      // yes: AVX2 where the CPU has it (default); no: the portable loop; avx2, avx512: that one
      const std::string val = arg[iarg + 1];
      if (val == "avx2" || val == "avx512") {
        const Simd isa = val == "avx2" ? Simd::AVX2 : Simd::AVX512;
        if (!cpu_has(isa))
          error->all(FLERR, iarg + 2,
                     "Pair_style {} simd {}: this CPU (or build) has no {}; use simd yes or no",
                     STYLE, val, val == "avx2" ? "AVX2/FMA" : "AVX-512");
        simd = static_cast<int>(isa);
      } else if (val == "yes" || val == "no") {
        simd = static_cast<int>(val == "yes" ? default_simd() : Simd::PORTABLE);
      } else {
        error->all(FLERR, iarg + 2, "Pair_style {} simd must be yes, no, avx2 or avx512, got {}",
                   STYLE, val);
      }
      iarg += 2;
    } else if (strcmp(arg[iarg], "dissipation") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "pair_style wet/hertz/mindlin dissipation", error);
      dissipation = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "migration") == 0 || strcmp(arg[iarg], "vmin") == 0 ||
               strcmp(arg[iarg], "draw") == 0 || strcmp(arg[iarg], "spread") == 0) {
      if (strcmp(arg[iarg], "migration") != 0) at_migration_only = iarg + 1;
      iarg = parse_migration_setting(narg, arg, iarg);
    } else
      error->all(FLERR, iarg + 1,
                 "Unknown pair_style {} keyword: {} (allowed: dt_fraction, simd, dissipation, "
                 "migration, vmin, draw, spread)",
                 STYLE, arg[iarg]);
  }
  if (at_migration_only && !migration)
    error->all(FLERR, at_migration_only,
               "Pair_style {} {} is a parameter of liquid migration: add migration d_name", STYLE,
               arg[at_migration_only - 1]);
  // compute pair of this style has the dissipated energies as its vector only when they are tallied
  nextra = dissipation ? NDISS : 0;
}

// one of the liquid migration keywords of pair_style at arg[iarg]: returns the place after it
int PairWetHertzMindlin::parse_migration_setting(int narg, char **arg, int iarg)
{
  const std::string key = arg[iarg];
  if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style wet/hertz/mindlin " + key, error);
  if (key == "migration") {
    // the films: a per-atom double vector of fix property/atom, named as set and dump name it
    if (!utils::strmatch(arg[iarg + 1], "^d_\\w+$"))
      error->all(FLERR, iarg + 2,
                 "Pair_style {} migration needs the film vector of a fix property/atom, d_name "
                 "(e.g. fix liquid all property/atom d_film), got {}",
                 STYLE, arg[iarg + 1]);
    migration = 1;
    film_name = arg[iarg + 1] + 2;
    return iarg + 2;
  }
  const double val = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
  const bool ok = key == "vmin" ? val >= 0.0
      : key == "draw"           ? val > 0.0 && val <= 1.0
                                : val >= 0.0 && val <= 1.0;
  if (!ok || !std::isfinite(val))
    error->all(FLERR, iarg + 2, "Pair_style {} {} must be {}, got {}", STYLE, key,
               key == "vmin"       ? "a volume >= 0"
                   : key == "draw" ? "a fraction in (0, 1]"
                                   : "a fraction in [0, 1]",
               arg[iarg + 1]);
  (key == "vmin" ? mig_vmin : key == "draw" ? mig_draw : mig_spread) = val;
  return iarg + 2;
}

/* ----------------------------------------------------------------------
   pair_coeff I J E nu mu zeta [damp_t x] [gamma G] [volume V | vratio r] [theta deg]
              [viscosity eta] [hmin h] [visc_t yes|no] [coulomb contact|total] [overlap_cap F0|zero]
              [law maugis|willett|rabinovich|soulie] [rupture cbrt|lian|willett]
------------------------------------------------------------------------- */

// one pair_coeff line as given, with where each optional number stands on it (0: not given)
struct PairWetHertzMindlin::CoeffLine {
  int ilo, ihi, jlo, jhi;
  double E, nu, mu, zeta;
  double damp_t = 0.0, gamma = 0.0, volume = 0.0, theta = 0.0, eta = 0.0, hmin = 0.0;
  int vratio = 0, visc_t = 0, coulomb = COULOMB_CONTACT, overlap = OVERLAP_F0;
  int law = LAW_MAUGIS, rupture = RUPTURE_LIAN;
  int at_damp_t = 0, at_gamma = 0, at_volume = 0, at_theta = 0, at_eta = 0, at_hmin = 0;
  int at_law = 0, at_rupture = 0;
  GranularWet::RollingParam roll;    // rolling, twisting (pair_wet_hertz_mindlin_rolling.cpp)
  int at_roll = 0, at_twist = 0;
};

void PairWetHertzMindlin::coeff(int narg, char **arg)
{
  CoeffLine c;
  parse_coeff(narg, arg, c);
  check_coeff(c);
  if (!allocated) allocate();

  int count = 0;
  for (int i = c.ilo; i <= c.ihi; i++) {
    for (int j = MAX(c.jlo, i); j <= c.jhi; j++) {
      E[i][j] = c.E;
      nu[i][j] = c.nu;
      mu[i][j] = c.mu;
      zeta[i][j] = c.zeta;
      damp_t[i][j] = c.damp_t;
      gamma[i][j] = c.gamma;
      volume[i][j] = c.volume;
      theta[i][j] = c.theta;
      vratio[i][j] = c.vratio;
      eta[i][j] = c.eta;
      hmin[i][j] = c.hmin;
      visc_t[i][j] = c.visc_t;
      coulomb[i][j] = c.coulomb;
      overlap[i][j] = c.overlap;
      caplaw[i][j] = c.law;
      rupture_rule[i][j] = c.rupture;
      set_rolling(i, j, c.roll);
      setflag[i][j] = 1;
      count++;
    }
  }
  if (count == 0)
    error->all(FLERR, "Incorrect args for pair_coeff {}: no type pair selected", STYLE);
}

// the words of the line into c: numbers (finite), keywords and their choices
void PairWetHertzMindlin::parse_coeff(int narg, char **arg, CoeffLine &c)
{
  // a missing coefficient: the LAMMPS message, naming the first one missing
  if (narg < 6) {
    static const char *const names[6] = {"I", "J", "E", "nu", "mu", "zeta"};
    utils::missing_cmd_args(FLERR, fmt::format("pair_coeff {} {}", STYLE, names[narg]), error);
  }
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, c.ilo, c.ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, c.jlo, c.jhi, error);

  auto number = [&](int iarg, const char *name) {
    const double val = utils::numeric(FLERR, arg[iarg], false, lmp);
    if (!std::isfinite(val))
      error->all(FLERR, iarg, "Pair_coeff {}: {} must be finite, got {}", STYLE, name, arg[iarg]);
    return val;
  };
  // a keyword's value from a list of choices
  auto choice = [&](int iarg, const char *key, const char *a, const char *b) {
    const std::string val = arg[iarg];
    if (val != a && val != b)
      error->all(FLERR, iarg, "Pair_coeff {}: {} must be {} or {}, got {}", STYLE, key, a, b, val);
    return val == b;
  };
  // a keyword's value from a list of names (their index: the enum of capillary_law.h)
  auto named_choice = [&](int iarg, const char *key, const std::vector<std::string> &names) {
    for (std::size_t k = 0; k < names.size(); k++)
      if (names[k] == arg[iarg]) return static_cast<int>(k);
    error->all(FLERR, iarg, "Pair_coeff {}: {} must be one of {}, got {}", STYLE, key,
               utils::join_words(names, ", "), arg[iarg]);
    return 0;
  };
  c.E = number(2, "E");
  c.nu = number(3, "nu");
  c.mu = number(4, "mu");
  c.zeta = number(5, "zeta");

  for (int iarg = 6; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    // a number too many at the end is no keyword lacking its value: it falls to "Unknown
    // keyword" below
    if (iarg + 2 > narg && !utils::is_double(key))
      utils::missing_cmd_args(FLERR, fmt::format("pair_coeff {} {}", STYLE, key), error);
    const int at = iarg + 1;
    if (key == "damp_t") {
      c.damp_t = number(at, "damp_t");
      c.at_damp_t = at;
    } else if (key == "gamma") {
      c.gamma = number(at, "gamma");
      c.at_gamma = at;
    } else if (key == "volume" || key == "vratio") {
      if (c.at_volume)
        error->all(FLERR, iarg, "Pair_coeff {}: give one of volume or vratio, not both", STYLE);
      c.vratio = (key == "vratio");
      c.volume = number(at, key.c_str());
      c.at_volume = at;
    } else if (key == "theta") {
      c.theta = number(at, "theta");
      c.at_theta = at;
    } else if (key == "viscosity") {
      c.eta = number(at, "viscosity");
      c.at_eta = at;
    } else if (key == "hmin") {
      c.hmin = number(at, "hmin");
      c.at_hmin = at;
    } else if (key == "visc_t") {
      c.visc_t = utils::logical(FLERR, arg[at], false, lmp);
    } else if (key == "coulomb") {
      c.coulomb = choice(at, "coulomb", "contact", "total") ? COULOMB_TOTAL : COULOMB_CONTACT;
    } else if (key == "overlap_cap") {
      c.overlap = choice(at, "overlap_cap", "F0", "zero") ? OVERLAP_ZERO : OVERLAP_F0;
    } else if (key == "law") {
      c.law = named_choice(at, "law", LAW_NAMES);
      c.at_law = at;
    } else if (key == "rupture") {
      c.rupture = named_choice(at, "rupture", RUPTURE_NAMES);
      c.at_rupture = at;
    } else if (key == "rolling" || key == "twisting") {
      iarg = parse_rolling(narg, arg, iarg, c.roll, c.at_roll, c.at_twist) -
          2;    // the loop's step adds 2
    } else
      error->all(
          FLERR, iarg,
          "Unknown pair_coeff {} keyword: {} (allowed: damp_t, gamma, volume, vratio, "
          "theta, viscosity, hmin, visc_t, coulomb, overlap_cap, law, rupture, rolling, twisting)",
          STYLE, key);
  }
}

// each value in its range, and the keywords that only act together given together
void PairWetHertzMindlin::check_coeff(const CoeffLine &c)
{
  struct Range {
    bool ok;
    int iarg;
    const char *what, *rule;
    double value;
  };
  const Range ranges[] = {
      {c.E > 0.0, 2, "Young's modulus E", "> 0", c.E},
      {c.nu > -1.0 && c.nu < 0.5, 3, "Poisson ratio nu", "in (-1, 0.5)", c.nu},
      {c.mu >= 0.0, 4, "friction mu", ">= 0", c.mu},
      {c.zeta >= 0.0, 5, "damping zeta (fraction of critical)", ">= 0", c.zeta},
      {c.damp_t >= 0.0, c.at_damp_t, "damp_t", ">= 0", c.damp_t},
      {c.gamma >= 0.0, c.at_gamma, "surface tension gamma", ">= 0", c.gamma},
      {!c.at_volume || c.volume > 0.0, c.at_volume, c.vratio ? "vratio" : "volume", "> 0",
       c.volume},
      {c.theta >= 0.0 && c.theta < 90.0, c.at_theta, "contact angle theta", "in [0, 90) degrees",
       c.theta},
      {c.eta >= 0.0, c.at_eta, "liquid viscosity", ">= 0 (0: no lubrication)", c.eta},
      {!c.at_hmin || c.hmin > 0.0, c.at_hmin, "lubrication cut-off hmin", "a length > 0", c.hmin}};
  for (const Range &r : ranges)
    if (!r.ok)
      error->all(FLERR, r.iarg, "Pair_coeff {}: {} must be {}, got {}", STYLE, r.what, r.rule,
                 r.value);

  if (c.gamma > 0.0 && !c.at_volume)
    error->all(FLERR,
               "Pair_coeff {}: gamma > 0 needs the bridge volume: add volume V or vratio V/a^3",
               STYLE);
  if (c.at_volume && c.gamma == 0.0)
    error->all(FLERR,
               "Pair_coeff {}: a bridge volume was given without surface tension: add gamma G > 0",
               STYLE);
  // the lubrication acts through the bridges: without them the keywords would silently do nothing
  if (c.eta > 0.0 && c.gamma == 0.0)
    error->all(FLERR,
               "Pair_coeff {}: viscosity acts on liquid bridges only: add gamma G > 0 and volume V "
               "(or vratio r)",
               STYLE);
  if ((c.hmin > 0.0 || c.visc_t) && c.eta == 0.0)
    error->all(FLERR,
               "Pair_coeff {}: {} has no effect without a liquid viscosity: add viscosity eta > 0",
               STYLE, c.hmin > 0.0 ? "hmin" : "visc_t yes");
  // both choices concern the bridge: on a dry pair they would silently do nothing
  if ((c.coulomb != COULOMB_CONTACT || c.overlap != OVERLAP_F0) && c.gamma == 0.0)
    error->all(FLERR,
               "Pair_coeff {}: {} concerns the capillary bridge and has no effect on a dry pair: "
               "add gamma G > 0 and volume V (or vratio r)",
               STYLE, c.coulomb != COULOMB_CONTACT ? "coulomb total" : "overlap_cap zero");
  check_rolling(c.roll, c.at_roll, c.at_twist, c.mu);
  if ((c.at_law || c.at_rupture) && c.gamma == 0.0)
    error->all(FLERR, c.at_law ? c.at_law : c.at_rupture,
               "Pair_coeff {}: {} concerns the capillary bridge and has no effect on a dry pair: "
               "add gamma G > 0 and volume V (or vratio r)",
               STYLE, c.at_law ? "law" : "rupture");
  // Willett's fit holds (and has its limit at contact, the force in overlap) up to 50 degrees
  if (c.law == LAW_WILLETT && c.theta > 50.0)
    error->all(FLERR, c.at_theta,
               "Pair_coeff {}: law willett is fitted for contact angles up to 50 degrees, got "
               "theta {}: use another law",
               STYLE, c.theta);
}

/* ---------------------------------------------------------------------- */

void PairWetHertzMindlin::init_style()
{
  check_style_requirements();
  set_scene_flags();
  // alone, every type is this style's; under pair hybrid only those assigned to it (hybrid checks
  // that every pair is set in some sub-style)
  if (force->pair == this)
    for (int i = 1; i <= atom->ntypes; i++)
      if (!setflag[i][i])
        error->all(FLERR, "Pair {}: coefficients for type {} are not set", STYLE, i);

  // bridges live beyond contact: keep their history for any gap, and do not let a size-based
  // list drop pairs farther apart than the skin at a rebuild (the type cutoff covers D_rupt)
  beyond_contact = wet_level ? 1 : 0;
  if (wet_level)
    neighbor->add_request(this, NeighConst::REQ_HISTORY);
  else
    neighbor->add_request(this, NeighConst::REQ_SIZE | NeighConst::REQ_HISTORY);

  dt = update->dt;
  dt_warned = 0;
  dt_run_warned = 0;
  dt_next_check = 0;
  check_physics();
  // the history values per pair: the bridge's volume with migration, the rolling and twisting
  // springs with those (the two are not combined)
  if (rolling && migration)
    error->all(FLERR,
               "Pair {}: liquid migration (pair_style migration) and rolling or twisting "
               "resistance (pair_coeff rolling, twisting) cannot be used together: use one of them",
               STYLE);
  nhist = rolling ? NHIST_ROLL : migration ? NHIST + 1 : NHIST;
  // a history laid out with or without the bridges' volumes (an earlier run, a restart file)
  const int had = fix_history ? fix_history->get_dnum() : restart_nhist;
  if (had && (had == NHIST + 1) != (migration != 0))
    error->all(
        FLERR,
        "Pair {}: liquid migration cannot be switched {} between runs: its bridge volumes are "
        "part of the contact history; start a new pair_style (or read a restart file)",
        STYLE, migration ? "on" : "off");
  set_history_fix();

  auto fixlist = modify->get_fix_by_style("^freeze");
  if (fixlist.size() > 1)
    error->all(FLERR, "Pair {}: only one fix freeze at a time is allowed", STYLE);
  freeze_group_bit = fixlist.empty() ? 0 : fixlist.front()->groupbit;

  set_type_radii();
  init_migration();
  // cutsq < 0 until Pair::init (or pair hybrid) sets it from init_one's cutoff: a later init_one is
  // fix adapt's reinit during the run, with the neighbour lists of that cutoff (see init_one)
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = 1; j <= atom->ntypes; j++) cutsq[i][j] = -1.0;
}

// what the style needs of the atom style, communication, integrator and bonds
void PairWetHertzMindlin::check_style_requirements()
{
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag)
    error->all(FLERR,
               "Pair {} requires atom attributes radius, rmass, omega (use atom_style sphere)",
               STYLE);
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "Pair {} requires ghost atoms to store velocity: use comm_modify vel yes",
               STYLE);
  // clumps: the stock granular styles damp a contact with the bodies' masses (mass_rigid); this
  // style's damping and time-step checks use the grains' own masses, which for a clump is wrong
  for (const auto &ifix : modify->get_fix_list())
    if (ifix->rigid_flag)
      error->all(FLERR,
                 "Pair {} does not support rigid bodies (fix {} of style {}): contact damping "
                 "would use the mass of a grain, not of its body; use pair_style granular for "
                 "clumps",
                 STYLE, ifix->id, ifix->style);
  // the contact history and the bridges advance once per step with dt: the pair cannot be split
  // over rRESPA levels
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR,
               "Pair {} does not support run_style {}: its tangential springs and bridges advance "
               "with the outer time step; use run_style verlet",
               STYLE, update->integrate_style);
  // bonded grains: a special_lj factor 0 removes the pair (no contact, no bridge), 1 keeps it in
  // full; a fraction would scale a contact whose spring and bridge are history, not a potential
  for (int k = 1; k < 4; k++)
    if (force->special_lj[k] != 0.0 && force->special_lj[k] != 1.0)
      error->all(FLERR,
                 "Pair {} requires special_bonds lj factors of 0 (the pair is excluded) or 1 (full "
                 "force), got {} for 1-{} pairs: a fraction of a frictional contact with its "
                 "history and bridge has no meaning",
                 STYLE, force->special_lj[k], k + 1);
}

// which kernel the scene runs (compute): from the per-type and explicit coefficients (a mixed
// value vanishes when one side's does)
void PairWetHertzMindlin::set_scene_flags()
{
  int wet = 0, viscous = 0, viscous_t = 0;
  int wet_law = -1,
      percontact = 0;    // the law of the wet type pairs, and whether one needs it per contact
  friction = damping = rolling = 0;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (!setflag[i][j]) continue;
      if (gamma[i][j] > 0.0) {
        wet = 1;
        // one kernel per law: every wet type pair of the scene has the same one
        if (wet_law >= 0 && caplaw[i][j] != wet_law)
          error->all(FLERR,
                     "Pair {}: type pair {} {} has law {}, another wet type pair law {}: all wet "
                     "type pairs of a scene must use the same capillary law",
                     STYLE, i, j, LAW_NAMES[caplaw[i][j]], LAW_NAMES[wet_law]);
        wet_law = caplaw[i][j];
        if (kernel_law(caplaw[i][j], rupture_rule[i][j]) != LAW_TYPEPAIR) percontact = 1;
      }
      if (mu[i][j] > 0.0) friction = 1;
      if (zeta[i][j] > 0.0) damping = 1;
      if (roll_model[i][j] != ROLL_NONE || twist_model[i][j] != TWIST_NONE) rolling = 1;
      if (gamma[i][j] > 0.0 && eta[i][j] > 0.0) {
        viscous = 1;
        if (visc_t[i][j]) viscous_t = 1;
      }
    }
  // lubrication only in the scenes that have it
  wet_level = viscous_t ? WET_VISC_T : viscous ? WET_VISC : wet ? WET_BRIDGE : WET_DRY;
  law_kernel = percontact ? 1 + wet_law : LAW_TYPEPAIR;
  // migration: every bridge its own volume, so every law is made per contact
  if (migration && wet) law_kernel = 1 + wet_law + LAW_MIGRATION;
  // the tangential lubrication is computed with the friction terms (tangential velocity, torques):
  // visc_t switches them on, also when mu = 0
  if (viscous_t) friction = 1;
}

// the package's history fix, in the place of the placeholder the constructor made: write_restart
// between runs keeps the history post_run packed (fix_neigh_history_wet.h); restart files name it
// NEIGH_HISTORY
void PairWetHertzMindlin::set_history_fix()
{
  if (!fix_history) {
    fix_history = dynamic_cast<FixNeighHistoryWet *>(modify->replace_fix(
        history_id + "_DUMMY", fmt::format("{} all NEIGH_HISTORY/WET {}", history_id, nhist), 0));
    fix_history->pair = this;
  } else {
    fix_history = dynamic_cast<FixNeighHistoryWet *>(modify->get_fix_by_id(history_id));
    if (!fix_history)
      error->all(FLERR, "Pair {} could not find its history fix {}", STYLE, history_id);
    // its per-contact values were laid out for the scene of its first run (or restart file)
    if (fix_history->get_dnum() != nhist)
      error->all(FLERR,
                 "Pair {}: rolling or twisting resistance was {} after the contact history was "
                 "created (by an earlier run or a restart file), whose contacts have no room "
                 "for it: give the rolling and twisting keywords before the first run",
                 STYLE, nhist > fix_history->get_dnum() ? "added" : "removed");
  }
}

// the largest radius per type, which sets the cutoffs: of the grains present, and of those fix pour
// or fix deposit will insert during the run (their largest radius per type, as the stock granular
// styles ask them), so that a bridge or contact among inserted grains is within the neighbour cutoff
void PairWetHertzMindlin::set_type_radii()
{
  const int ntypes = atom->ntypes;
  auto inserters = modify->get_fix_by_style("^pour");
  for (auto *ifix : modify->get_fix_by_style("^deposit")) inserters.push_back(ifix);
  for (int i = 1; i <= ntypes; i++) {
    onerad[i] = 0.0;
    for (auto *ifix : inserters) {
      int itype = i;
      const auto *rad = static_cast<const double *>(ifix->extract("radius", itype));
      if (rad) onerad[i] = MAX(onerad[i], *rad);
    }
  }
  for (int i = 0; i < atom->nlocal; i++)
    onerad[atom->type[i]] = MAX(onerad[atom->type[i]], atom->radius[i]);
  MPI_Allreduce(&onerad[1], &maxrad[1], ntypes, MPI_DOUBLE, MPI_MAX, world);
  double rmax = 0.0;
  for (int i = 1; i <= ntypes; i++) rmax = MAX(rmax, maxrad[i]);
  if (atom->natoms == 0 && inserters.empty())
    error->all(FLERR,
               "Pair {} has no atoms to run with (all lost? an unstable run loses them: check the "
               "timestep against the contact time)",
               STYLE);
  if (rmax <= 0.0)
    error->all(FLERR, "Pair {} needs atoms with a positive radius before a run", STYLE);
  for (int i = 1; i <= ntypes; i++)
    if (maxrad[i] <= 0.0) maxrad[i] = rmax;    // types with no atoms yet: do not shrink the bins
}

/* ---------------------------------------------------------------------- */

// the kernel's parameters of type pair i j: of its own pair_coeff line, or mixed from types i and j
void PairWetHertzMindlin::set_param(int i, int j)
{
  if (!setflag[i][j]) mix_coeff(i, j);
  const Param p = derive_param(i, j);
  if (p.fcap > 0.0 && !wet_level && allocated && fix_history)
    error->all(FLERR,
               "Pair {}: type pair {} {} became wet during a dry run (fix adapt?): give gamma > 0 "
               "before the run so that bridges are tracked",
               STYLE, i, j);
  param[i][j] = param[j][i] = p;
  set_rolling_param(i, j);
}

// the coefficients of an unlike pair without its own line from those of its two types: geometric
// means (arithmetic for theta); E*, G* are mixed exactly in derive_param. The choices that cannot be
// averaged must agree
void PairWetHertzMindlin::mix_coeff(int i, int j)
{
  auto explicitly = [&](const char *what) {
    error->all(FLERR, "Pair {}: types {} and {} {}: set pair_coeff {} {} explicitly", STYLE, i, j,
               what, i, j);
  };
  const bool both_wet = gamma[i][i] > 0.0 && gamma[j][j] > 0.0;
  if (both_wet && vratio[i][i] != vratio[j][j])
    explicitly("give the bridge volume in different ways (volume vs vratio)");
  E[i][j] = nu[i][j] = 0.0;    // not used for a mixed pair
  mu[i][j] = sqrt(mu[i][i] * mu[j][j]);
  zeta[i][j] = sqrt(zeta[i][i] * zeta[j][j]);
  damp_t[i][j] = sqrt(damp_t[i][i] * damp_t[j][j]);
  gamma[i][j] = sqrt(gamma[i][i] * gamma[j][j]);
  volume[i][j] = sqrt(volume[i][i] * volume[j][j]);
  theta[i][j] = 0.5 * (theta[i][i] + theta[j][j]);
  vratio[i][j] = vratio[i][i] | vratio[j][j];
  eta[i][j] = sqrt(eta[i][i] * eta[j][j]);
  if (eta[i][j] > 0.0 && (hmin[i][i] > 0.0) != (hmin[j][j] > 0.0))
    explicitly("give the lubrication cut-off in different ways (hmin h vs the default 0.01 R*)");
  hmin[i][j] = sqrt(hmin[i][i] * hmin[j][j]);
  visc_t[i][j] = visc_t[i][i] & visc_t[j][j];
  // the model's choices are not material properties: two wet types that make different choices
  // need the pair's own line (a dry type has the defaults and no bridge)
  if (both_wet && coulomb[i][i] != coulomb[j][j])
    explicitly("bound friction by different normal forces (coulomb contact vs total)");
  if (both_wet && overlap[i][i] != overlap[j][j])
    explicitly("give different bridge forces in overlap (overlap_cap F0 vs zero)");
  if (both_wet && caplaw[i][i] != caplaw[j][j]) explicitly("use different capillary laws");
  if (both_wet && rupture_rule[i][i] != rupture_rule[j][j])
    explicitly("use different rupture criteria");
  coulomb[i][j] = gamma[i][j] > 0.0 ? coulomb[i][i] : COULOMB_CONTACT;
  overlap[i][j] = gamma[i][j] > 0.0 ? overlap[i][i] : OVERLAP_F0;
  caplaw[i][j] = gamma[i][j] > 0.0 ? caplaw[i][i] : LAW_MAUGIS;
  rupture_rule[i][j] = gamma[i][j] > 0.0 ? rupture_rule[i][i] : RUPTURE_LIAN;
  mix_rolling(i, j);
}

// the kernel's values from the coefficients of type pair i j (as given or mixed)
PairWetHertzMindlin::Param PairWetHertzMindlin::derive_param(int i, int j) const
{
  // one material (its own line) or two: exact Hertz and Mindlin mixing of E*, G*
  Param p{};
  if (setflag[i][j]) {
    p.kn = 4.0 / 3.0 * effective_youngs(E[i][j], nu[i][j], E[i][j], nu[i][j]);
    p.kt = 8.0 * effective_shear(E[i][j], nu[i][j], E[i][j], nu[i][j]);
  } else {
    p.kn = 4.0 / 3.0 * effective_youngs(E[i][i], nu[i][i], E[j][j], nu[j][j]);
    p.kt = 8.0 * effective_shear(E[i][i], nu[i][i], E[j][j], nu[j][j]);
  }
  p.mu = mu[i][j];
  p.zeta = zeta[i][j];
  p.damp_t = damp_t[i][j];
  p.ratio = vratio[i][j];
  if (gamma[i][j] > 0.0 && volume[i][j] > 0.0) {
    const BridgeLaw law = bridge_law(gamma[i][j], volume[i][j], p.ratio, theta[i][j]);
    p.fcap = law.fcap;
    p.cvol = law.cvol;
    p.dvol = law.dvol;
    // bridge_law's D is Lian's (the default); rupture cbrt drops its (1 + theta/2)
    if (rupture_rule[i][j] == RUPTURE_CBRT)
      p.dvol = (p.ratio ? 2.0 : 1.0) * std::cbrt(volume[i][j]);
  } else {
    p.fcap = 0.0;
    p.cvol = 1.0;
    p.dvol = 0.0;    // no liquid: any bridge flag breaks at once
  }
  // lubrication of bridged pairs: 6 pi eta, and h_min = hmin (given) or 0.01 R*
  p.visc = p.fcap > 0.0 ? 6.0 * PI * eta[i][j] : 0.0;
  p.visct = visc_t[i][j] ? p.visc : 0.0;
  p.hmin = hmin[i][j];
  p.hrel = hmin[i][j] > 0.0 ? 0.0 : 0.01;
  p.coulomb = p.fcap > 0.0 ? coulomb[i][j] : COULOMB_CONTACT;
  p.overlap = p.fcap > 0.0 ? overlap[i][j] : OVERLAP_F0;
  p.law = p.fcap > 0.0 ? caplaw[i][j] : LAW_MAUGIS;
  p.rupture = p.fcap > 0.0 ? rupture_rule[i][j] : RUPTURE_LIAN;
  p.gamma = p.fcap > 0.0 ? gamma[i][j] : 0.0;
  p.volume = p.fcap > 0.0 ? volume[i][j] : 0.0;
  p.theta = contact_angle(theta[i][j]);
  return p;
}

// largest rupture distance of a type pair, by its criterion: that of its largest grains (R_h grows
// with both radii; with Willett's criterion and a volume V, D shrinks as R_h grows, but contact plus D
// still grows with either radius for grains above 0.05 (1 + theta/2) V^(2/3)/R_max)
double PairWetHertzMindlin::max_rupture(int i, int j) const
{
  if (!(param[i][j].fcap > 0.0)) return 0.0;
  double vol;
  return contact_rupture(param[i][j], maxrad[i], maxrad[j], vol);
}

/* ---------------------------------------------------------------------- */

double PairWetHertzMindlin::init_one(int i, int j)
{
  set_param(i, j);
  if (i != j)
    each_coeff_array(
        [&](double **a, const char *) {
          a[j][i] = a[i][j];
        },
        [&](int **a, const char *) {
          a[j][i] = a[i][j];
        });
  double cut = maxrad[i] + maxrad[j];
  if (wet_level) {
    // a bridge that reaches beyond a grain diameter is not a pendular bridge (it would merge with
    // its neighbours: the funicular regime), and its reach would swell the neighbour lists
    // without bound
    const double drupt = max_rupture(i, j), dmax = 2.0 * MAX(maxrad[i], maxrad[j]);
    if (drupt > dmax)
      error->all(FLERR,
                 "Pair {}: the bridge of types {} {} ruptures at D = {:.6g}, beyond the largest "
                 "grain diameter "
                 "{:.6g}: its volume is outside the pendular regime the capillary law describes; "
                 "use V << a^3 "
                 "(volume V with V^(1/3) below the diameter, or vratio below 1)",
                 STYLE, i, j, drupt, dmax);
#ifndef GW_PAIR_RADII2CUT
    // this LAMMPS sizes the collection/interval stencils by contact plus skin: a bridged pair whose gap
    // exceeds the skin at a rebuild would not be found again
    if (neighbor->style == Neighbor::MULTI && neighbor->interval_collection_flag &&
        drupt > neighbor->skin)
      error->all(
          FLERR,
          "Pair {}: neighbor multi with neigh_modify collection/interval finds pairs up to "
          "contact plus the skin {:.6g} in this LAMMPS version, but the bridges of types {} {} "
          "reach D_rupt = {:.6g} beyond contact and would be lost: use a skin of at least "
          "{:.6g}, collection/type, or neighbor bin",
          STYLE, neighbor->skin, i, j, drupt, drupt);
#endif
    cut += drupt;
  }
  // fix adapt changes gamma, volume or theta during a run and calls init_one again (Pair::reinit):
  // the neighbour lists keep the cutoff of the run's start, so a bridge reaching beyond it would be
  // dropped at a rebuild, silently. Shorter reaches are fine
  if (cutsq[i][j] >= 0.0 && cut * cut > cutsq[i][j] * (1.0 + 1e-12))
    error->all(FLERR,
               "Pair {}: fix adapt makes the bridges of types {} {} reach {:.6g} (contact plus "
               "rupture distance), beyond the neighbour cutoff {:.6g} set at the start of the run: "
               "bridges would be lost at neighbour list rebuilds; start the run with the largest "
               "volume (or theta) and decrease it",
               STYLE, i, j, cut, sqrt(cutsq[i][j]));
  return cut;
}

/* ----------------------------------------------------------------------
   neighbor multi with collection/interval (finitecutflag): an atom's collection is set by its
   diameter, and the stencils between two collections by the reach of grains up to their radii:
   contact plus the largest rupture distance of any wet type pair (D_rupt grows with R_h, which grows
   with both radii), so that no bridge is lost at a rebuild
------------------------------------------------------------------------- */

#ifdef GW_PAIR_RADII2CUT
double PairWetHertzMindlin::atom2cut(int i)
{
  return 2.0 * atom->radius[i];
}

double PairWetHertzMindlin::radii2cut(double r1, double r2)
{
  double drupt = 0.0, vol;
  if (wet_level && r1 > 0.0 && r2 > 0.0) {
    for (int i = 1; i <= atom->ntypes; i++)
      for (int j = i; j <= atom->ntypes; j++)
        if (param[i][j].fcap > 0.0) drupt = MAX(drupt, contact_rupture(param[i][j], r1, r2, vol));
  }
  return r1 + r2 + drupt;
}
#endif

/* ----------------------------------------------------------------------
   fix dt/reset or the timestep command between runs without init (run N pre no): the tangential
   spring advances by v_t dt with the dt of this step, not the one read at init
------------------------------------------------------------------------- */

void PairWetHertzMindlin::reset_dt()
{
  dt = update->dt;
}

/* ----------------------------------------------------------------------
   history seen from j: tangential displacement flips, contact radius does not
------------------------------------------------------------------------- */

void PairWetHertzMindlin::transfer_history(double *source, double *target, int, int)
{
  target[0] = -source[0];
  target[1] = -source[1];
  target[2] = -source[2];
  target[3] = source[3];
  // the bridge's volume, or the rolling displacement and twist angle: the same seen from j
  // (rolling_law.h)
  for (int k = NHIST; k < nhist; k++) target[k] = source[k];
}

/* ---------------------------------------------------------------------- */

void *PairWetHertzMindlin::extract(const char *str, int &dim)
{
  dim = 2;
  if (strcmp(str, "mu") == 0) return (void *) mu;
  if (strcmp(str, "gamma") == 0) return (void *) gamma;
  if (strcmp(str, "volume") == 0) return (void *) volume;
  if (strcmp(str, "theta") == 0) return (void *) theta;
  if (strcmp(str, "zeta") == 0) return (void *) zeta;
  // local (this rank) contacts, bridges, bridges beyond contact, counted now
  if (strcmp(str, "bridge_counts") == 0) {
    count_bridges(bridge_counts[0], bridge_counts[1], bridge_counts[2]);
    dim = 1;
    return (void *) bridge_counts;
  }
  // liquid migration, over all ranks (collective): total, film, bridge liquid, the films' mean and
  // variance, the liquid moved
  if (strcmp(str, "liquid") == 0) {
    migration_totals();
    dim = 1;
    return (void *) liquid;
  }
  // the capillary law and rupture criterion of each type pair (capillary_law.h's kinds), and whether
  // its volume is a ratio V/a_h^3 (fix sigma22/ly's F0 by the pair's law)
  if (strcmp(str, "law") == 0) return (void *) caplaw;
  if (strcmp(str, "rupture") == 0) return (void *) rupture_rule;
  if (strcmp(str, "vratio") == 0) return (void *) vratio;
  // liquid migration on (compute wet/liquid)
  if (strcmp(str, "migration") == 0) {
    dim = 0;
    return (void *) &migration;
  }
  // liquid migration, over all ranks (collective): the bridges holding liquid (a wet contact below
  // vmin holds none), each pair once (newton off: half from each of two ranks)
  if (strcmp(str, "liquid_bridges") == 0) {
    liquid_bridges = 0.0;
    if (migration && film_index >= 0 && list && fix_history) {
      bigint all[3];
      liquid_quanta(all);
      liquid_bridges = (double) all[2];
    }
    dim = 0;
    return (void *) &liquid_bridges;
  }
  return nullptr;
}

/* ---------------------------------------------------------------------- */

double PairWetHertzMindlin::memory_usage()
{
  const double n = atom->ntypes + 1;
  return n * n * (11.0 * sizeof(double) + 7.0 * sizeof(int) + sizeof(Param));
}
