/* ----------------------------------------------------------------------
   GRANULAR_WET: wet frictional spheres for LAMMPS (GPL-2.0, as LAMMPS).

   Hertz normal contact, Mindlin tangential spring with Coulomb friction,
   normal viscous damping, and Maugis capillary bridges that form at contact
   and break at D_rupt. The force laws live in contact_law.h, their batched
   SIMD form in contact_batch.h; this file is the LAMMPS glue and one kernel
   (neighbour scan, gather, scatter) templated on what a scene uses.
------------------------------------------------------------------------- */

#include "pair_wet_hertz_mindlin.h"

#include "contact_batch.h"
#include "contact_law.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "fix_deform.h"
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

static const char *const STYLE = "wet/hertz/mindlin";
static constexpr double BIG = 1.0e300;
// the in-run time-step check scans the neighbour list once per this many steps: one scan (about the
// cost of the kernel's own neighbour sort in one step) per 100 steps
static constexpr bigint DT_CHECK_EVERY = 100;

// the bridge law of a type pair (F0, c, D of a contact from its R_h)
static inline BridgeLaw bridge_of(const PairWetHertzMindlin::Param &p)
{
  return BridgeLaw{p.fcap, p.cvol, p.dvol, p.ratio != 0};
}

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

  E = nu = mu = zeta = xt = gamma = volume = theta = nullptr;
  vratio = nullptr;
  eta = hmin = nullptr;
  visc_t = nullptr;
  coulomb = overlap = nullptr;
  restart_version = 3;
  param = nullptr;
  onerad = maxrad = nullptr;
  wet = friction = damping = 0;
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
    memory->destroy(E);
    memory->destroy(nu);
    memory->destroy(mu);
    memory->destroy(zeta);
    memory->destroy(xt);
    memory->destroy(gamma);
    memory->destroy(volume);
    memory->destroy(theta);
    memory->destroy(vratio);
    memory->destroy(eta);
    memory->destroy(hmin);
    memory->destroy(visc_t);
    memory->destroy(coulomb);
    memory->destroy(overlap);
    memory->destroy(param);
    delete[] onerad;
    delete[] maxrad;
  }
}

/* ---------------------------------------------------------------------- */

void PairWetHertzMindlin::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  memory->create(cutsq, n, n, "pair:cutsq");
  memory->create(E, n, n, "pair:E");
  memory->create(nu, n, n, "pair:nu");
  memory->create(mu, n, n, "pair:mu");
  memory->create(zeta, n, n, "pair:zeta");
  memory->create(xt, n, n, "pair:xt");
  memory->create(gamma, n, n, "pair:gamma");
  memory->create(volume, n, n, "pair:volume");
  memory->create(theta, n, n, "pair:theta");
  memory->create(vratio, n, n, "pair:vratio");
  memory->create(eta, n, n, "pair:eta");
  memory->create(hmin, n, n, "pair:hmin");
  memory->create(visc_t, n, n, "pair:visc_t");
  memory->create(coulomb, n, n, "pair:coulomb");
  memory->create(overlap, n, n, "pair:overlap");
  memory->create(param, n, n, "pair:param");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      setflag[i][j] = 0;
      E[i][j] = nu[i][j] = mu[i][j] = zeta[i][j] = xt[i][j] = 0.0;
      gamma[i][j] = volume[i][j] = theta[i][j] = 0.0;
      vratio[i][j] = 0;
      eta[i][j] = hmin[i][j] = 0.0;
      visc_t[i][j] = 0;
      coulomb[i][j] = COULOMB_CONTACT;
      overlap[i][j] = OVERLAP_F0;
      param[i][j] = Param{};
    }
  onerad = new double[n];
  maxrad = new double[n];
}

/* ----------------------------------------------------------------------
   pair_style wet/hertz/mindlin [dt_fraction f] [simd yes|no|avx2|avx512] [dissipation yes|no]
------------------------------------------------------------------------- */

void PairWetHertzMindlin::settings(int narg, char **arg)
{
  // a repeated pair_style command starts from the defaults
  dt_fraction = 0.05;
  simd = static_cast<int>(default_simd());
  dissipation = 0;
  for (int k = 0; k < NDISS; k++) dissip[k] = pvector[k] = 0.0;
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
    } else
      error->all(FLERR, iarg + 1,
                 "Unknown pair_style {} keyword: {} (allowed: dt_fraction, simd, dissipation)",
                 STYLE, arg[iarg]);
  }
  // compute pair of this style has the dissipated energies as its vector only when they are tallied
  nextra = dissipation ? NDISS : 0;
}

/* ----------------------------------------------------------------------
   pair_coeff I J E nu mu zeta [damp_t x] [gamma G] [volume V | vratio r] [theta deg]
              [viscosity eta] [hmin h] [visc_t yes|no] [coulomb contact|total] [overlap_cap F0|zero]
------------------------------------------------------------------------- */

void PairWetHertzMindlin::coeff(int narg, char **arg)
{
  // a missing coefficient: the LAMMPS message, naming the first one missing
  if (narg < 6) {
    static const char *const names[6] = {"I", "J", "E", "nu", "mu", "zeta"};
    utils::missing_cmd_args(FLERR, fmt::format("pair_coeff {} {}", STYLE, names[narg]), error);
  }
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  auto number = [&](int iarg, const char *name) {
    const double val = utils::numeric(FLERR, arg[iarg], false, lmp);
    if (!std::isfinite(val))
      error->all(FLERR, iarg, "Pair_coeff {}: {} must be finite, got {}", STYLE, name, arg[iarg]);
    return val;
  };

  const double E_one = number(2, "E");
  const double nu_one = number(3, "nu");
  const double mu_one = number(4, "mu");
  const double zeta_one = number(5, "zeta");
  if (E_one <= 0.0)
    error->all(FLERR, 2, "Pair_coeff {}: Young's modulus E must be > 0, got {}", STYLE, E_one);
  if (nu_one <= -1.0 || nu_one >= 0.5)
    error->all(FLERR, 3, "Pair_coeff {}: Poisson ratio nu must be in (-1, 0.5), got {}", STYLE,
               nu_one);
  if (mu_one < 0.0)
    error->all(FLERR, 4, "Pair_coeff {}: friction mu must be >= 0, got {}", STYLE, mu_one);
  if (zeta_one < 0.0)
    error->all(FLERR, 5, "Pair_coeff {}: damping zeta (fraction of critical) must be >= 0, got {}",
               STYLE, zeta_one);

  double xt_one = 0.0, gamma_one = 0.0, vol_one = 0.0, theta_one = 0.0, eta_one = 0.0,
         hmin_one = 0.0;
  int ratio_one = 0, have_vol = 0, visct_one = 0;
  int coulomb_one = COULOMB_CONTACT, overlap_one = OVERLAP_F0;
  int iarg = 6;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    // a number too many at the end is no keyword lacking its value: it falls to "Unknown
    // keyword" below
    if (iarg + 2 > narg && !utils::is_double(key))
      utils::missing_cmd_args(FLERR, fmt::format("pair_coeff {} {}", STYLE, key), error);
    if (key == "damp_t") {
      xt_one = number(iarg + 1, "damp_t");
      if (xt_one < 0.0)
        error->all(FLERR, iarg + 1, "Pair_coeff {}: damp_t must be >= 0, got {}", STYLE, xt_one);
    } else if (key == "gamma") {
      gamma_one = number(iarg + 1, "gamma");
      if (gamma_one < 0.0)
        error->all(FLERR, iarg + 1, "Pair_coeff {}: surface tension gamma must be >= 0, got {}",
                   STYLE, gamma_one);
    } else if (key == "volume" || key == "vratio") {
      if (have_vol)
        error->all(FLERR, iarg, "Pair_coeff {}: give one of volume or vratio, not both", STYLE);
      have_vol = 1;
      ratio_one = (key == "vratio");
      vol_one = number(iarg + 1, key.c_str());
      if (vol_one <= 0.0)
        error->all(FLERR, iarg + 1, "Pair_coeff {}: {} must be > 0, got {}", STYLE, key, vol_one);
    } else if (key == "theta") {
      theta_one = number(iarg + 1, "theta");
      if (theta_one < 0.0 || theta_one >= 90.0)
        error->all(FLERR, iarg + 1,
                   "Pair_coeff {}: contact angle theta must be in [0, 90) degrees, got {}", STYLE,
                   theta_one);
    } else if (key == "viscosity") {
      eta_one = number(iarg + 1, "viscosity");
      if (eta_one < 0.0)
        error->all(FLERR, iarg + 1,
                   "Pair_coeff {}: liquid viscosity must be >= 0 (0: no lubrication), got {}",
                   STYLE, eta_one);
    } else if (key == "hmin") {
      hmin_one = number(iarg + 1, "hmin");
      if (hmin_one <= 0.0)
        error->all(FLERR, iarg + 1,
                   "Pair_coeff {}: lubrication cut-off hmin must be a length > 0, got {}", STYLE,
                   hmin_one);
    } else if (key == "visc_t") {
      const std::string val = arg[iarg + 1];
      if (val != "yes" && val != "no")
        error->all(FLERR, iarg + 1, "Pair_coeff {}: visc_t must be yes or no, got {}", STYLE, val);
      visct_one = val == "yes";
    } else if (key == "coulomb") {
      const std::string val = arg[iarg + 1];
      if (val != "contact" && val != "total")
        error->all(FLERR, iarg + 1, "Pair_coeff {}: coulomb must be contact or total, got {}",
                   STYLE, val);
      coulomb_one = val == "total" ? COULOMB_TOTAL : COULOMB_CONTACT;
    } else if (key == "overlap_cap") {
      const std::string val = arg[iarg + 1];
      if (val != "F0" && val != "zero")
        error->all(FLERR, iarg + 1, "Pair_coeff {}: overlap_cap must be F0 or zero, got {}", STYLE,
                   val);
      overlap_one = val == "zero" ? OVERLAP_ZERO : OVERLAP_F0;
    } else
      error->all(FLERR, iarg,
                 "Unknown pair_coeff {} keyword: {} (allowed: damp_t, gamma, volume, vratio, "
                 "theta, viscosity, "
                 "hmin, visc_t, coulomb, overlap_cap)",
                 STYLE, key);
    iarg += 2;
  }
  if (gamma_one > 0.0 && !have_vol)
    error->all(FLERR,
               "Pair_coeff {}: gamma > 0 needs the bridge volume: add volume V or vratio V/a^3",
               STYLE);
  if (have_vol && gamma_one == 0.0)
    error->all(FLERR,
               "Pair_coeff {}: a bridge volume was given without surface tension: add gamma G > 0",
               STYLE);
  // the lubrication acts through the bridges: without them the keywords would silently do nothing
  if (eta_one > 0.0 && gamma_one == 0.0)
    error->all(FLERR,
               "Pair_coeff {}: viscosity acts on liquid bridges only: add gamma G > 0 and volume V "
               "(or vratio r)",
               STYLE);
  if ((hmin_one > 0.0 || visct_one) && eta_one == 0.0)
    error->all(FLERR,
               "Pair_coeff {}: {} has no effect without a liquid viscosity: add viscosity eta > 0",
               STYLE, hmin_one > 0.0 ? "hmin" : "visc_t yes");
  // both choices concern the bridge: on a dry pair they would silently do nothing
  if ((coulomb_one != COULOMB_CONTACT || overlap_one != OVERLAP_F0) && gamma_one == 0.0)
    error->all(
        FLERR,
        "Pair_coeff {}: {} concerns the capillary bridge and has no effect on a dry pair: add "
        "gamma G > 0 and volume V (or vratio r)",
        STYLE, coulomb_one != COULOMB_CONTACT ? "coulomb total" : "overlap_cap zero");

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      E[i][j] = E_one;
      nu[i][j] = nu_one;
      mu[i][j] = mu_one;
      zeta[i][j] = zeta_one;
      xt[i][j] = xt_one;
      gamma[i][j] = gamma_one;
      volume[i][j] = vol_one;
      theta[i][j] = theta_one;
      vratio[i][j] = ratio_one;
      eta[i][j] = eta_one;
      hmin[i][j] = hmin_one;
      visc_t[i][j] = visct_one;
      coulomb[i][j] = coulomb_one;
      overlap[i][j] = overlap_one;
      setflag[i][j] = 1;
      count++;
    }
  }
  if (count == 0)
    error->all(FLERR, "Incorrect args for pair_coeff {}: no type pair selected", STYLE);
}

/* ---------------------------------------------------------------------- */

void PairWetHertzMindlin::init_style()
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

  // scene flags from the per-type and explicit coefficients (a mixed value vanishes when one
  // side's does)
  wet = friction = damping = 0;
  int viscous = 0, viscous_t = 0;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (!setflag[i][j]) continue;
      if (gamma[i][j] > 0.0) wet = 1;
      if (mu[i][j] > 0.0) friction = 1;
      if (zeta[i][j] > 0.0) damping = 1;
      if (gamma[i][j] > 0.0 && eta[i][j] > 0.0) {
        viscous = 1;
        if (visc_t[i][j]) viscous_t = 1;
      }
    }
  // lubrication only in the scenes that have it; the tangential one runs with the friction terms
  // (tangential velocity, torques), also when mu = 0
  if (viscous) wet = viscous_t ? WET_VISC_T : WET_VISC;
  if (viscous_t) friction = 1;
  // alone, every type is this style's; under pair hybrid only those assigned to it (hybrid checks
  // that every pair is set in some sub-style)
  if (force->pair == this)
    for (int i = 1; i <= atom->ntypes; i++)
      if (!setflag[i][i])
        error->all(FLERR, "Pair {}: coefficients for type {} are not set", STYLE, i);

  // bridges live beyond contact: keep their history for any gap, and do not let a size-based
  // list drop pairs farther apart than the skin at a rebuild (the type cutoff covers D_rupt)
  beyond_contact = wet ? 1 : 0;
  if (wet)
    neighbor->add_request(this, NeighConst::REQ_HISTORY);
  else
    neighbor->add_request(this, NeighConst::REQ_SIZE | NeighConst::REQ_HISTORY);

  dt = update->dt;
  dt_warned = 0;
  dt_run_warned = 0;
  dt_next_check = 0;
  check_physics();

  // the package's history fix: write_restart between runs keeps the history post_run packed
  // (fix_neigh_history_wet.h); restart files name it NEIGH_HISTORY, as before
  if (!fix_history) {
    fix_history = dynamic_cast<FixNeighHistoryWet *>(modify->replace_fix(
        history_id + "_DUMMY", fmt::format("{} all NEIGH_HISTORY/WET {}", history_id, NHIST), 0));
    fix_history->pair = this;
  } else {
    fix_history = dynamic_cast<FixNeighHistoryWet *>(modify->get_fix_by_id(history_id));
    if (!fix_history)
      error->all(FLERR, "Pair {} could not find its history fix {}", STYLE, history_id);
  }

  auto fixlist = modify->get_fix_by_style("^freeze");
  if (fixlist.size() > 1)
    error->all(FLERR, "Pair {}: only one fix freeze at a time is allowed", STYLE);
  freeze_group_bit = fixlist.empty() ? 0 : fixlist.front()->groupbit;

  // largest radius per type sets the cutoffs: of the grains present, and of those fix pour or fix
  // deposit will insert during the run (their largest radius per type, as the stock granular styles
  // ask them), so that a bridge or contact among inserted grains is within the neighbour cutoff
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
  // cutsq < 0 until Pair::init (or pair hybrid) sets it from init_one's cutoff: a later init_one is
  // fix adapt's reinit during the run, with the neighbour lists of that cutoff (see init_one)
  for (int i = 1; i <= ntypes; i++)
    for (int j = 1; j <= ntypes; j++) cutsq[i][j] = -1.0;
}

/* ---------------------------------------------------------------------- */

void PairWetHertzMindlin::set_param(int i, int j)
{
  double kn, kt;
  if (setflag[i][j]) {
    kn = 4.0 / 3.0 * effective_youngs(E[i][j], nu[i][j], E[i][j], nu[i][j]);
    kt = 8.0 * effective_shear(E[i][j], nu[i][j], E[i][j], nu[i][j]);
  } else {
    // two materials: exact Hertz and Mindlin mixing; the rest geometric (arithmetic for theta)
    kn = 4.0 / 3.0 * effective_youngs(E[i][i], nu[i][i], E[j][j], nu[j][j]);
    kt = 8.0 * effective_shear(E[i][i], nu[i][i], E[j][j], nu[j][j]);
    if ((gamma[i][i] > 0.0 && gamma[j][j] > 0.0) && vratio[i][i] != vratio[j][j])
      error->all(
          FLERR,
          "Pair {}: types {} and {} give the bridge volume in different ways (volume vs vratio): "
          "set pair_coeff {} {} explicitly",
          STYLE, i, j, i, j);
    E[i][j] = nu[i][j] = 0.0;    // not used for a mixed pair
    mu[i][j] = sqrt(mu[i][i] * mu[j][j]);
    zeta[i][j] = sqrt(zeta[i][i] * zeta[j][j]);
    xt[i][j] = sqrt(xt[i][i] * xt[j][j]);
    gamma[i][j] = sqrt(gamma[i][i] * gamma[j][j]);
    volume[i][j] = sqrt(volume[i][i] * volume[j][j]);
    theta[i][j] = 0.5 * (theta[i][i] + theta[j][j]);
    vratio[i][j] = vratio[i][i] | vratio[j][j];
    eta[i][j] = sqrt(eta[i][i] * eta[j][j]);
    if (eta[i][j] > 0.0 && (hmin[i][i] > 0.0) != (hmin[j][j] > 0.0))
      error->all(
          FLERR,
          "Pair {}: types {} and {} give the lubrication cut-off in different ways (hmin h vs the "
          "default 0.01 R*): set pair_coeff {} {} explicitly",
          STYLE, i, j, i, j);
    hmin[i][j] = sqrt(hmin[i][i] * hmin[j][j]);
    visc_t[i][j] = visc_t[i][i] & visc_t[j][j];
    // the model's choices are not material properties that can be averaged: two wet types that
    // make different choices need the pair's own line (a dry type has the defaults and no bridge)
    if (gamma[i][i] > 0.0 && gamma[j][j] > 0.0) {
      if (coulomb[i][i] != coulomb[j][j])
        error->all(FLERR,
                   "Pair {}: types {} and {} bound friction by different normal forces (coulomb "
                   "contact vs "
                   "total): set pair_coeff {} {} explicitly",
                   STYLE, i, j, i, j);
      if (overlap[i][i] != overlap[j][j])
        error->all(
            FLERR,
            "Pair {}: types {} and {} give different bridge forces in overlap (overlap_cap F0 vs "
            "zero): set pair_coeff {} {} explicitly",
            STYLE, i, j, i, j);
    }
    coulomb[i][j] = gamma[i][j] > 0.0 ? coulomb[i][i] : COULOMB_CONTACT;
    overlap[i][j] = gamma[i][j] > 0.0 ? overlap[i][i] : OVERLAP_F0;
  }

  Param p{};
  p.kn = kn;
  p.kt = kt;
  p.mu = mu[i][j];
  p.zeta = zeta[i][j];
  p.xt = xt[i][j];
  p.ratio = vratio[i][j];
  if (gamma[i][j] > 0.0 && volume[i][j] > 0.0) {
    const BridgeLaw law = bridge_law(gamma[i][j], volume[i][j], p.ratio, theta[i][j]);
    p.fcap = law.fcap;
    p.cvol = law.cvol;
    p.dvol = law.dvol;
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
  if (p.fcap > 0.0 && !wet && allocated && fix_history)
    error->all(FLERR,
               "Pair {}: type pair {} {} became wet during a dry run (fix adapt?): give gamma > 0 "
               "before the run so that bridges are tracked",
               STYLE, i, j);
  param[i][j] = param[j][i] = p;
}

// largest rupture distance of a type pair (largest grains: R_h grows with both radii)
double PairWetHertzMindlin::max_rupture(int i, int j) const
{
  const double rh = 2.0 * maxrad[i] * maxrad[j] / (maxrad[i] + maxrad[j]);
  return bridge_of(param[i][j]).drupt(rh);
}

/* ---------------------------------------------------------------------- */

double PairWetHertzMindlin::init_one(int i, int j)
{
  set_param(i, j);
  if (i != j) {
    E[j][i] = E[i][j];
    nu[j][i] = nu[i][j];
    mu[j][i] = mu[i][j];
    zeta[j][i] = zeta[i][j];
    xt[j][i] = xt[i][j];
    gamma[j][i] = gamma[i][j];
    volume[j][i] = volume[i][j];
    theta[j][i] = theta[i][j];
    vratio[j][i] = vratio[i][j];
    eta[j][i] = eta[i][j];
    hmin[j][i] = hmin[i][j];
    visc_t[j][i] = visc_t[i][j];
    coulomb[j][i] = coulomb[i][j];
    overlap[j][i] = overlap[i][j];
  }
  double cut = maxrad[i] + maxrad[j];
  if (wet) {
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
      error->all(FLERR,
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
  double drupt = 0.0;
  if (wet && r1 > 0.0 && r2 > 0.0) {
    const double rh = 2.0 * r1 * r2 / (r1 + r2);
    for (int i = 1; i <= atom->ntypes; i++)
      for (int j = i; j <= atom->ntypes; j++)
        if (param[i][j].fcap > 0.0) drupt = MAX(drupt, bridge_of(param[i][j]).drupt(rh));
  }
  return r1 + r2 + drupt;
}
#endif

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
  // clang-format on
  // the dissipation is tallied on the energy path, taken every step when asked for
  const int evpath = evflag || dissipation ? 1 : 0;
  const int index = (wet << 4) | (friction << 3) | (damping << 2) | (evpath << 1) |
      (force->newton_pair ? 1 : 0);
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
   fix dt/reset or the timestep command between runs without init (run N pre no): the tangential
   spring advances by v_t dt with the dt of this step, not the one read at init
------------------------------------------------------------------------- */

void PairWetHertzMindlin::reset_dt()
{
  dt = update->dt;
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

// the special-bond levels (1-2, 1-3, 1-4) with special_lj = 0 as bits: their pairs get no force,
// as in the stock granular styles. A bit test per neighbour, no load
static inline int excluded_levels(const double *special_lj)
{
  int m = 0;
  for (int s = 1; s < 4; s++)
    if (special_lj[s] == 0.0) m |= 1 << s;
  return m;
}

static inline int is_excluded(int jraw, int excluded)
{
  return (excluded >> ((jraw >> SBBITS) & 3)) & 1;
}

template <int WET, int FRICTION, int DAMP, int EVFLAG, int NEWTON> void PairWetHertzMindlin::eval()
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
  s.run = batch_loop<WET, FRICTION, DAMP, EVFLAG>(s.update);
  s.nb = 0;
  if (s.uniform) set_uniform_lanes();
  // contacts with frozen grains (fix freeze) take m* from the moving grain: a scene without them
  // runs the scan without that test (FROZEN false) and with mfix = 0 in every lane
  if (!s.fbit)
    for (int k = 0; k < BATCH; k++) batch->mfix[k] = 0.0;

  if (DAMP && s.fbit)
    for (int ii = 0; ii < list->inum; ii++)
      scan_atom<WET, FRICTION, DAMP, EVFLAG, NEWTON, true>(s, list->ilist[ii]);
  else
    for (int ii = 0; ii < list->inum; ii++)
      scan_atom<WET, FRICTION, DAMP, EVFLAG, NEWTON, false>(s, list->ilist[ii]);
  if (s.nb) flush_batch<WET, FRICTION, EVFLAG, NEWTON>(s);
}

// the batch loop of this scene for the instruction set chosen (pair_style simd)
template <int WET, int FRICTION, int DAMP, int EVFLAG>
PairWetHertzMindlin::BatchLoop PairWetHertzMindlin::batch_loop(bool history_update) const
{
#ifdef GRANULAR_WET_X86_SIMD
  if (simd == static_cast<int>(Simd::AVX2))
    return history_update ? &contact_batch_avx2<WET, FRICTION, DAMP, EVFLAG, 1>
                          : &contact_batch_avx2<WET, FRICTION, DAMP, EVFLAG, 0>;
  if (simd == static_cast<int>(Simd::AVX512))
    return history_update ? &contact_batch_avx512<WET, FRICTION, DAMP, EVFLAG, 1>
                          : &contact_batch_avx512<WET, FRICTION, DAMP, EVFLAG, 0>;
#endif
  return history_update ? &contact_batch<WET, FRICTION, DAMP, EVFLAG, 1>
                        : &contact_batch<WET, FRICTION, DAMP, EVFLAG, 0>;
}

// one atom type (the usual scene: polydispersity through the diameters): the parameters are the
// same for all lanes, set once per compute() instead of per contact
void PairWetHertzMindlin::set_uniform_lanes()
{
  ContactBatch &b = *batch;
  const Param &p = param[1][1];
  for (int k = 0; k < BATCH; k++) {
    b.kn[k] = p.kn;
    b.kt[k] = p.kt;
    b.mu[k] = p.mu;
    b.zeta[k] = p.zeta;
    b.xt[k] = p.xt;
    b.fcap[k] = p.fcap;
    b.cvol[k] = p.cvol;
    b.dvol[k] = p.dvol;
    b.ratio[k] = p.ratio;
    b.visc[k] = p.visc;
    b.visct[k] = p.visct;
    b.hmin[k] = p.hmin;
    b.hrel[k] = p.hrel;
    b.ctot[k] = p.coulomb == COULOMB_TOTAL ? 1.0 : 0.0;
    b.ozero[k] = p.overlap == OVERLAP_ZERO ? 1.0 : 0.0;
  }
}

// the neighbours of atom i: sorted into contacts and pairs apart that were touching (or bridged);
// the bridges of the pairs apart are computed here, the contacts go into the batch
template <int WET, int FRICTION, int DAMP, int EVFLAG, int NEWTON, bool FROZEN>
GW_ALWAYS_INLINE void PairWetHertzMindlin::scan_atom(KernelState &s, int i)
{
  const double *const x = s.x;
  KernelAtom a;
  a.i = i;
  a.x = x[3 * i];
  a.y = x[3 * i + 1];
  a.z = x[3 * i + 2];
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
  int *touch = fix_history->firstflag[i];
  double *allhist = fix_history->firstvalue[i];
  const int *jlist = list->firstneigh[i];
  const int jnum = list->numneigh[i];
  if (2 * jnum > (int) scan.size()) scan.resize(2 * jnum);
  int *const in_contact = scan.data();
  int *const apart = scan.data() + jnum;

  // sort without branches (contact or not is random: a branch would mispredict); pairs excluded by
  // special bonds are neither
  const double *const radius = s.radius;
  const double xi = a.x, yi = a.y, zi = a.z, radi = a.rad;
  const int excluded = s.excluded;
  int nc = 0, na = 0;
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

  for (int m = 0; m < na; m++) {
    const int jj = apart[m];
    double *hist = &allhist[NHIST * jj];
    // the tangential spring is gone once the grains separate, and its energy with it
    if (FRICTION && EVFLAG && s.dissip) {
      const int j = jlist[jj] & NEIGHMASK;
      const double w = NEWTON || j < s.nlocal ? 1.0 : 0.5;
      dissip[DISS_TANGENTIAL] += w * mindlin_energy(a.prow[s.type[j]].kt * hist[3], hist);
    }
    hist[0] = hist[1] = hist[2] = hist[3] = 0.0;
    if (!WET || !bridge_apart<WET, EVFLAG, NEWTON>(s, a, jlist[jj] & NEIGHMASK))
      touch[jj] = 0;    // bridge ruptured (or dry pair separated)
  }

  // in contact (a bridge forms, or stays, at contact): into the batch
  for (int m = 0; m < nc; m++) {
    const int jj = in_contact[m];
    if (WET && EVFLAG) s.bnew[s.nb] = touch[jj] == 0;
    touch[jj] = 1;
    gather_contact<WET, FRICTION, DAMP, EVFLAG, FROZEN>(s, a, jlist[jj] & NEIGHMASK,
                                                        &allhist[NHIST * jj]);
    if (++s.nb == BATCH) flush_batch<WET, FRICTION, EVFLAG, NEWTON>(s);
  }
}

// the bridge of a pair apart (not in contact) that was bridged: its force if it holds (true), or
// false when it ruptures
template <int WET, int EVFLAG, int NEWTON>
GW_ALWAYS_INLINE bool PairWetHertzMindlin::bridge_apart(KernelState &s, const KernelAtom &a, int j)
{
  const double *const x = s.x, *const v = s.v, *const omega = s.omega;
  double *const f = s.f, *const torque = s.torque;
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
  const double drupt = law.drupt(rh);
  if (!(d < drupt)) return false;
  const double f0 = law.f0(rh), c = law.c(rh);
  // d may round to just below 0 here (rsq >= radsum^2): the overlap choice applies then too
  double fpair = -capillary_force(f0, c, d, p.overlap) / r;
  const bool jown = NEWTON || j < s.nlocal;
  double fxp = 0.0, fyp = 0.0, fzp = 0.0;    // the non-central part (tangential lubrication)
  if (WET >= WET_VISC) {
    // lubrication of the bridge at gap d (the same laws as in contact_lane)
    const double rstar = 0.5 * rh;
    const double dvx = a.vx - v[3 * j], dvy = a.vy - v[3 * j + 1], dvz = a.vz - v[3 * j + 2];
    const double rinv = 1.0 / r;
    const double vn = (dvx * delx + dvy * dely + dvz * delz) * rinv;
    const double hl = lubrication_gap(d, p.hmin + p.hrel * rstar);
    const double fvn = -lubrication_coefficient(p.visc, rstar, c, hl) * vn;
    fpair += fvn * rinv;
    double lost = normal_force_dissipation(fvn, vn, dt);    // used with s.dissip
    if (WET >= WET_VISC_T) {
      const double nx = delx * rinv, ny = dely * rinv, nz = delz * rinv;
      const double wr0 = a.wx + radj * omega[3 * j], wr1 = a.wy + radj * omega[3 * j + 1],
                   wr2 = a.wz + radj * omega[3 * j + 2];
      const double ct = lubrication_tangential_coefficient(p.visct, rstar, hl);
      const double vt[3] = {dvx - vn * nx - (wr1 * nz - wr2 * ny),
                            dvy - vn * ny - (wr2 * nx - wr0 * nz),
                            dvz - vn * nz - (wr0 * ny - wr1 * nx)};
      fxp = -ct * vt[0];
      fyp = -ct * vt[1];
      fzp = -ct * vt[2];
      if (EVFLAG && s.dissip) {
        // its work on the grains, at the velocity of the lever arms li, lj of the torques below
        const double ws[3] = {omega[3 * i] + omega[3 * j], omega[3 * i + 1] + omega[3 * j + 1],
                              omega[3 * i + 2] + omega[3 * j + 2]};
        const double nv[3] = {nx, ny, nz}, fv[3] = {fxp, fyp, fzp};
        double vw[3];
        lever_arm_velocity(vt, -0.5 * d, ws, nv, vw);
        lost += force_dissipation(fv, vw, dt);
      }
      // torque -(n x F_t), lever arm to the middle of the gap
      const double tx = -(ny * fzp - nz * fyp);
      const double ty = -(nz * fxp - nx * fzp);
      const double tz = -(nx * fyp - ny * fxp);
      const double li = a.rad + 0.5 * d, lj = radj + 0.5 * d;
      torque[3 * i] += tx * li;
      torque[3 * i + 1] += ty * li;
      torque[3 * i + 2] += tz * li;
      if (jown) {
        torque[3 * j] += tx * lj;
        torque[3 * j + 1] += ty * lj;
        torque[3 * j + 2] += tz * lj;
      }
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
    const double e = eflag_either ? capillary_energy(f0, c, d, drupt, p.overlap) : 0.0;
    if (WET >= WET_VISC_T)
      ev_tally_xyz(i, j, s.nlocal, NEWTON, e, 0.0, fxp, fyp, fzp, delx, dely, delz);
    else
      ev_tally(i, j, s.nlocal, NEWTON, e, 0.0, fpair, delx, dely, delz);
  }
  return true;
}

// a contact into lane s.nb of the batch. rij is computed again here rather than stored for every
// neighbour by the sort (most are not contacts)
template <int WET, int FRICTION, int DAMP, int EVFLAG, bool FROZEN>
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
      b.ox[k] = omega[3 * a.i] + omega[3 * j];
      b.oy[k] = omega[3 * a.i + 1] + omega[3 * j + 1];
      b.oz[k] = omega[3 * a.i + 2] + omega[3 * j + 2];
    }
    b.ux[k] = hist[0];
    b.uy[k] = hist[1];
    b.uz[k] = hist[2];
    b.ac[k] = hist[3];
  }
  if (!s.uniform) {
    const Param &p = a.prow[s.type[j]];
    b.kn[k] = p.kn;
    if (DAMP) b.zeta[k] = p.zeta;
    if (FRICTION) {
      b.kt[k] = p.kt;
      b.mu[k] = p.mu;
      if (DAMP) b.xt[k] = p.xt;
    }
    if (WET) {
      b.fcap[k] = p.fcap;
      b.ozero[k] = p.overlap == OVERLAP_ZERO ? 1.0 : 0.0;
      if (FRICTION) b.ctot[k] = p.coulomb == COULOMB_TOTAL ? 1.0 : 0.0;
      if (EVFLAG || WET >= WET_VISC) {
        b.cvol[k] = p.cvol;
        b.dvol[k] = p.dvol;
        b.ratio[k] = p.ratio;
      }
      if (WET >= WET_VISC) {
        b.visc[k] = p.visc;
        b.visct[k] = p.visct;
        b.hmin[k] = p.hmin;
        b.hrel[k] = p.hrel;
      }
    }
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
        hist[3] = b.ac[k];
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

/* ----------------------------------------------------------------------
   the shortest contact time sqrt(m_eff / K_N) of the contacts present (their overlaps reflect the
   current load) and the shortest viscous time m_eff / c_v of the lubricated bridges present (c_v at
   h_min, its largest value: overlap or nearly), over all ranks (BIG: none). One scan for the set-up
   check and the in-run check, so that both judge dt by the same times. Collective
------------------------------------------------------------------------- */

void PairWetHertzMindlin::shortest_times(double &tcontact, double &tvisc) const
{
  double tmin[2] = {BIG, BIG};
  int **touch = fix_history ? fix_history->firstflag : nullptr;
  const bool viscous = wet >= WET_VISC;
  double **x = atom->x;
  const double *radius = atom->radius;
  const double *rmass = atom->rmass;
  const int *type = atom->type;
  const int excluded = excluded_levels(force->special_lj);
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      if (is_excluded(list->firstneigh[i][jj], excluded)) continue;
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double radsum = radius[i] + radius[j];
      const bool contact = rsq < radsum * radsum;
      // most neighbours are neither in contact nor bridged: no square root for them
      if (!contact && !(viscous && touch && touch[i][jj])) continue;
      const Param &p = param[type[i]][type[j]];
      const double rstar = radius[i] * radius[j] / radsum;
      const double meff = rmass[i] * rmass[j] / (rmass[i] + rmass[j]);
      if (viscous && p.visc > 0.0) {
        const double c = bridge_of(p).c(2.0 * rstar);
        const double cv = lubrication_coefficient(p.visc, rstar, c, p.hmin + p.hrel * rstar);
        tmin[1] = MIN(tmin[1], meff / cv);
      }
      if (contact) {
        const double kN = hertz_stiffness(p.kn, sqrt(rstar * (radsum - sqrt(rsq))));
        tmin[0] = MIN(tmin[0], sqrt(meff / kN));
      }
    }
  }
  double tall[2];
  MPI_Allreduce(tmin, tall, 2, MPI_DOUBLE, MPI_MIN, world);
  tcontact = tall[0];
  tvisc = tall[1];
}

/* ----------------------------------------------------------------------
   once per run, in setup: compare dt with the shortest contact time and viscous time
------------------------------------------------------------------------- */

void PairWetHertzMindlin::check_timestep()
{
  double tall, tvall;
  shortest_times(tall, tvall);
  dt_warned = 1;
  check_timestep_unstable(tall, tvall);
  if (tall < BIG && update->dt > dt_fraction * tall && comm->me == 0)
    error->warning(
        FLERR,
        "Pair {}: timestep {:.6g} exceeds {} of the shortest contact time sqrt(m*/K_N) = {:.6g} "
        "of the current contacts: use dt <= {:.6g}",
        STYLE, update->dt, dt_fraction, tall, dt_fraction * tall);
  if (tvall < BIG && update->dt > dt_fraction * tvall && comm->me == 0)
    error->warning(
        FLERR,
        "Pair {}: timestep {:.6g} exceeds {} of the shortest viscous time m*/c_v = {:.6g} of the "
        "lubricated bridges (c_v = 6 pi eta R*^2/h_min [bracket]^2; unstable above 2 m*/c_v = "
        "{:.6g}): "
        "use dt <= {:.6g}",
        STYLE, update->dt, dt_fraction, tvall, lubrication_stable_dt(1.0, 1.0 / tvall),
        dt_fraction * tvall);
}

/* ----------------------------------------------------------------------
   a timestep beyond the integration's stability: an error, not a warning. Sheared packings lose
   atoms from about one contact time (the stability matrix of doc/stability.rst: first unstable
   time step 1.09 t_c over kappa 1e3-1e6, P* 0.1-10, V 1e-4-5e-2, size ratios up to 3), and the
   lubrication's explicit update is unstable above twice the viscous time. Collective: tall, tvall are
   global
------------------------------------------------------------------------- */

void PairWetHertzMindlin::check_timestep_unstable(double tall, double tvall)
{
  if (tall < BIG && update->dt > tall)
    error->all(FLERR,
               "Pair {}: timestep {:.6g} exceeds the shortest contact time sqrt(m*/K_N) = {:.6g} "
               "of the contacts at step {}: the integration is unstable from about one contact "
               "time; use dt <= {:.6g} ({} of it)",
               STYLE, update->dt, tall, update->ntimestep, dt_fraction * tall, dt_fraction);
  const double tv_stable = tvall < BIG ? lubrication_stable_dt(1.0, 1.0 / tvall) : BIG;
  if (update->dt > tv_stable)
    error->all(FLERR,
               "Pair {}: timestep {:.6g} exceeds the stability limit 2 m*/c_v = {:.6g} of the "
               "lubricated bridges at step {}: the viscous force would grow without bound; use dt <= "
               "{:.6g} ({} of m*/c_v)",
               STYLE, update->dt, tv_stable, update->ntimestep, dt_fraction * tvall, dt_fraction);
}

/* ----------------------------------------------------------------------
   during the run, every DT_CHECK_EVERY steps: the same comparison for the contacts and lubricated
   bridges present then (formed or loaded after the start). Collective: every rank calls it on the
   same step. Warns once per run, for whichever time is exceeded first
------------------------------------------------------------------------- */

void PairWetHertzMindlin::check_timestep_run()
{
  dt_next_check = update->ntimestep + DT_CHECK_EVERY;
  double tall, tvall;
  shortest_times(tall, tvall);
  check_timestep_unstable(tall, tvall);
  const bool contact = tall < BIG && update->dt > dt_fraction * tall;
  const bool viscous = tvall < BIG && update->dt > dt_fraction * tvall;
  if (!contact && !viscous) return;
  dt_run_warned = 1;
  if (comm->me != 0) return;
  if (contact)
    error->warning(
        FLERR,
        "Pair {}: at step {}, timestep {:.6g} exceeds {} of the shortest contact time sqrt(m*/K_N) "
        "= {:.6g} of the contacts at this step of the run: use dt <= {:.6g}",
        STYLE, update->ntimestep, update->dt, dt_fraction, tall, dt_fraction * tall);
  if (viscous)
    error->warning(
        FLERR,
        "Pair {}: at step {}, timestep {:.6g} exceeds {} of the shortest viscous time m*/c_v = "
        "{:.6g} "
        "of the lubricated bridges at this step of the run (unstable above 2 m*/c_v = {:.6g}): use "
        "dt <= {:.6g}",
        STYLE, update->ntimestep, update->dt, dt_fraction, tvall,
        lubrication_stable_dt(1.0, 1.0 / tvall), dt_fraction * tvall);
}

/* ----------------------------------------------------------------------
   input that LAMMPS accepts but that gives other physics than meant: a warning that says so
------------------------------------------------------------------------- */

void PairWetHertzMindlin::check_physics()
{
  if (comm->me != 0) return;
  bool rotates = false, translates_only = false;
  for (const auto &ifix : modify->get_fix_list()) {
    // a sheared box without remap v: a ghost image across the sheared boundary carries the velocity
    // of its owner without the jump gamma_dot L of the streaming profile, so damping and the
    // tangential spring of contacts across that boundary see a wrong relative velocity
    if ((friction || damping) && utils::strmatch(ifix->style, "^deform") &&
        (ifix->box_change & Fix::BOX_CHANGE_SHAPE)) {
      auto *def = dynamic_cast<FixDeform *>(ifix);
      if (def && def->remapflag != Domain::V_REMAP)
        error->warning(FLERR,
                       "Pair {}: fix deform {} tilts the box without remap v: the relative "
                       "velocity of contacts "
                       "across the sheared boundary misses the shear velocity jump, so their "
                       "damping and friction "
                       "are wrong; use fix deform ... remap v",
                       STYLE, ifix->id);
    }
    if (!ifix->time_integrate) continue;
    const std::string style = ifix->style;
    if (style.find("sphere") != std::string::npos) rotates = true;
    for (const char *t :
         {"nve", "nvt", "npt", "nph", "nve/limit", "nve/noforce", "nve/omp", "nvt/omp"})
      if (style == t) translates_only = true;
  }
  // friction makes torques; an integrator of positions only leaves the grains without rotation
  if (friction && translates_only && !rotates)
    error->warning(
        FLERR,
        "Pair {}: friction (mu > 0) makes torques, but no fix integrates the rotation of the "
        "grains "
        "(fix nve and the like move positions only): the grains cannot roll; use fix nve/sphere",
        STYLE);
}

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
  const double rh = 2.0 * rstar;
  const BridgeLaw law = bridge_of(p);
  const double f0 = law.f0(rh), c = law.c(rh), drupt = law.drupt(rh);
  svector[SV_GAP] = r - radsum;
  svector[SV_F0] = f0;

  // this pair's history: in i's list, or in j's list with the tangential sign flipped
  double hist[NHIST] = {0.0, 0.0, 0.0, 0.0};
  int flag = 0;
  if (fix_history && list) {
    // copy one stored history, seen from i (sign -1 when stored from the partner's side)
    auto take = [&](int a, int jj, double sign) {
      const double *hv = &fix_history->firstvalue[a][NHIST * jj];
      for (int k = 0; k < 3; k++) hist[k] = sign * hv[k];
      hist[3] = hv[3];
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
    if (!lookup(i, j, 1.0)) {
      if (j < atom->nlocal) {
        lookup(j, i, -1.0);
      } else {
        // the pair may be held by the owned copy J of j, with an image of i as neighbour
        const int J = atom->map(atom->tag[j]);
        if (J >= 0 && J < atom->nlocal) {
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
        }
      }
    }
  }

  const double dx = atom->x[i][0] - atom->x[j][0];
  const double dy = atom->x[i][1] - atom->x[j][1];
  const double dz = atom->x[i][2] - atom->x[j][2];

  if (r >= radsum) {
    if (wet && flag && r - radsum < drupt && p.fcap > 0.0) {
      const double d = r - radsum;
      svector[SV_BRIDGE] = 1.0;
      svector[SV_FCAP] = capillary_force(f0, c, d, p.overlap);
      if (p.visc > 0.0) {
        // the kernel's lubrication of a bridge beyond contact, with the current velocities
        double **v = atom->v, **omega = atom->omega;
        const double n[3] = {dx / r, dy / r, dz / r};
        double dv[3], w[3];
        for (int k = 0; k < 3; k++) {
          dv[k] = v[i][k] - v[j][k];
          w[k] = radi * omega[i][k] + radj * omega[j][k];
        }
        const double vn = dv[0] * n[0] + dv[1] * n[1] + dv[2] * n[2];
        const double hl = lubrication_gap(d, p.hmin + p.hrel * rstar);
        svector[SV_FVN] =
            lubrication_normal_force(p.visc, rstar, c, p.hmin + p.hrel * rstar, d, vn);
        const double ct = lubrication_tangential_coefficient(p.visct, rstar, hl);
        svector[SV_FVX] = -ct * (dv[0] - vn * n[0] - (w[1] * n[2] - w[2] * n[1]));
        svector[SV_FVY] = -ct * (dv[1] - vn * n[1] - (w[2] * n[0] - w[0] * n[2]));
        svector[SV_FVZ] = -ct * (dv[2] - vn * n[2] - (w[0] * n[1] - w[1] * n[0]));
      }
      fforce = (svector[SV_FVN] - svector[SV_FCAP]) / r;
      return capillary_energy(f0, c, d, drupt, p.overlap);
    }
    return 0.0;
  }

  // the kernel's own contact law, for one contact, with the history as stored (rescaled and capped,
  // not advanced)
  ContactBatch &cb = *batch;
  double **v = atom->v;
  double **omega = atom->omega;
  const double *rmass = atom->rmass;
  ContactInput in{};
  in.d[0] = dx;
  in.d[1] = dy;
  in.d[2] = dz;
  in.radi = radi;
  in.radj = radj;
  in.mi = rmass[i];
  in.mj = rmass[j];
  if (freeze_group_bit) {
    if (atom->mask[i] & freeze_group_bit) in.mfix = rmass[j];
    if (atom->mask[j] & freeze_group_bit) in.mfix = rmass[i];
  }
  for (int k = 0; k < 3; k++) {
    in.v[k] = v[i][k] - v[j][k];
    in.w[k] = radi * omega[i][k] + radj * omega[j][k];
    in.u[k] = hist[k];
  }
  in.aprev = hist[3];
  in.kn = p.kn;
  in.kt = p.kt;
  in.mu = p.mu;
  in.zeta = p.zeta;
  in.xt = p.xt;
  in.fcap = p.fcap;
  in.cvol = p.cvol;
  in.dvol = p.dvol;
  in.ratio = p.ratio;
  in.visc = p.visc;
  in.visct = p.visct;
  in.hmin = p.hmin;
  in.hrel = p.hrel;
  in.ctot = p.coulomb == COULOMB_TOTAL ? 1.0 : 0.0;
  in.ozero = p.overlap == OVERLAP_ZERO ? 1.0 : 0.0;
  cb.set(0, in);
  contact_lane<WET_VISC_T, 1, 1, 1, 0>(cb, 0, 0.0);

  svector[SV_CONTACT] = 1.0;
  svector[SV_FN] = cb.fn[0];
  if (p.fcap > 0.0) {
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

/* ----------------------------------------------------------------------
   contacts, bridges and bridges between grains not in contact, over the pair's own list
   and history flags (each pair once across ranks: half weight for owned-ghost pairs
   with newton off); local sums, the caller reduces
------------------------------------------------------------------------- */

void PairWetHertzMindlin::count_bridges(double &contacts, double &bridges, double &open) const
{
  contacts = bridges = open = 0.0;
  if (!list || !fix_history) return;
  double **x = atom->x;
  const double *radius = atom->radius;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton = force->newton_pair;
  const int excluded = excluded_levels(force->special_lj);
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      if (is_excluded(list->firstneigh[i][jj], excluded)) continue;
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      const double w = (newton || j < nlocal) ? 1.0 : 0.5;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double radsum = radius[i] + radius[j];
      const bool touching = dx * dx + dy * dy + dz * dz < radsum * radsum;
      const bool wetpair = param[type[i]][type[j]].fcap > 0.0;
      if (touching) {
        contacts += w;
        if (wetpair) bridges += w;
      } else if (wet && wetpair && fix_history->firstflag[i][jj]) {
        bridges += w;
        open += w;
      }
    }
  }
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
  return nullptr;
}

/* ---------------------------------------------------------------------- */

void PairWetHertzMindlin::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        const double vals[8] = {E[i][j],  nu[i][j],    mu[i][j],     zeta[i][j],
                                xt[i][j], gamma[i][j], volume[i][j], theta[i][j]};
        fwrite(vals, sizeof(double), 8, fp);
        fwrite(&vratio[i][j], sizeof(int), 1, fp);
        const double lub[2] = {eta[i][j], hmin[i][j]};
        fwrite(lub, sizeof(double), 2, fp);
        fwrite(&visc_t[i][j], sizeof(int), 1, fp);
        const int choice[2] = {coulomb[i][j], overlap[i][j]};
        fwrite(choice, sizeof(int), 2, fp);
      }
    }
}

void PairWetHertzMindlin::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (!setflag[i][j]) continue;
      double vals[8], lub[2] = {0.0, 0.0};
      // files before format 3 have the defaults of the model's choices
      int choice[2] = {COULOMB_CONTACT, OVERLAP_F0};
      if (me == 0) {
        utils::sfread(FLERR, vals, sizeof(double), 8, fp, nullptr, error);
        utils::sfread(FLERR, &vratio[i][j], sizeof(int), 1, fp, nullptr, error);
        if (restart_version >= 2) {
          utils::sfread(FLERR, lub, sizeof(double), 2, fp, nullptr, error);
          utils::sfread(FLERR, &visc_t[i][j], sizeof(int), 1, fp, nullptr, error);
        }
        if (restart_version >= 3) utils::sfread(FLERR, choice, sizeof(int), 2, fp, nullptr, error);
      }
      MPI_Bcast(vals, 8, MPI_DOUBLE, 0, world);
      MPI_Bcast(&vratio[i][j], 1, MPI_INT, 0, world);
      MPI_Bcast(lub, 2, MPI_DOUBLE, 0, world);
      MPI_Bcast(&visc_t[i][j], 1, MPI_INT, 0, world);
      MPI_Bcast(choice, 2, MPI_INT, 0, world);
      if ((choice[0] != COULOMB_CONTACT && choice[0] != COULOMB_TOTAL) ||
          (choice[1] != OVERLAP_F0 && choice[1] != OVERLAP_ZERO))
        error->all(
            FLERR,
            "Pair {}: restart file has unknown coulomb/overlap_cap values {} {} for types {} {}: "
            "the file is corrupt",
            STYLE, choice[0], choice[1], i, j);
      coulomb[i][j] = choice[0];
      overlap[i][j] = choice[1];
      eta[i][j] = lub[0];
      hmin[i][j] = lub[1];
      E[i][j] = vals[0];
      nu[i][j] = vals[1];
      mu[i][j] = vals[2];
      zeta[i][j] = vals[3];
      xt[i][j] = vals[4];
      gamma[i][j] = vals[5];
      volume[i][j] = vals[6];
      theta[i][j] = vals[7];
    }
}

// The settings start with the negative number -format; files written before the tag (format 1)
// started with dt_fraction (> 0), so that they still read. Format 2 added the viscosity (eta, hmin,
// visc_t), format 3 the model's choices (coulomb, overlap_cap) per type pair
static constexpr double RESTART_FORMAT = 3.0;

void PairWetHertzMindlin::write_restart_settings(FILE *fp)
{
  const double tag = -RESTART_FORMAT;
  fwrite(&tag, sizeof(double), 1, fp);
  fwrite(&dt_fraction, sizeof(double), 1, fp);
}

void PairWetHertzMindlin::read_restart_settings(FILE *fp)
{
  double first = 0.0;
  if (comm->me == 0) {
    utils::sfread(FLERR, &first, sizeof(double), 1, fp, nullptr, error);
    if (first < 0.0)
      utils::sfread(FLERR, &dt_fraction, sizeof(double), 1, fp, nullptr, error);
    else
      dt_fraction = first;
  }
  MPI_Bcast(&first, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&dt_fraction, 1, MPI_DOUBLE, 0, world);
  // the first value is a tag -N (N a whole number) or an untagged file's dt_fraction (> 0);
  // anything else (NaN, an infinity, zero, a fraction below zero) is no layout this style wrote:
  // not read as dt_fraction
  if (!std::isfinite(first) || first == 0.0 || (first < 0.0 && first != std::floor(first)))
    error->all(
        FLERR,
        "Pair {}: restart file starts with {} where a format tag (a negative whole number) or "
        "dt_fraction (> 0) belongs: the file is corrupt or was not written by this pair style",
        STYLE, first);
  if (!(dt_fraction > 0.0) || !std::isfinite(dt_fraction))
    error->all(
        FLERR,
        "Pair {}: restart file has dt_fraction {}, not a positive number: the file is corrupt",
        STYLE, dt_fraction);
  // -first is a whole number here; compared as a double so that a huge tag cannot overflow the int
  if (first < 0.0 && -first > RESTART_FORMAT)
    error->all(FLERR, "Pair {}: restart file has coefficient format {}, this build reads up to {}",
               STYLE, -first, (int) RESTART_FORMAT);
  restart_version = first < 0.0 ? (int) std::lround(-first) : 1;
}

/* ---------------------------------------------------------------------- */

static void write_coeff_line(FILE *fp, double E, double nu, double mu, double zeta, double xt,
                             double gamma, double volume, double theta, int ratio, double eta,
                             double hmin, int visc_t, int coulomb, int overlap)
{
  fmt::print(fp, " {:.17g} {:.17g} {:.17g} {:.17g} damp_t {:.17g}", E, nu, mu, zeta, xt);
  if (gamma > 0.0)
    fmt::print(fp, " gamma {:.17g} {} {:.17g} theta {:.17g}", gamma, ratio ? "vratio" : "volume",
               volume, theta);
  if (gamma > 0.0 && eta > 0.0) {
    fmt::print(fp, " viscosity {:.17g} visc_t {}", eta, visc_t ? "yes" : "no");
    if (hmin > 0.0) fmt::print(fp, " hmin {:.17g}", hmin);
  }
  if (gamma > 0.0)
    fmt::print(fp, " coulomb {} overlap_cap {}", coulomb == COULOMB_TOTAL ? "total" : "contact",
               overlap == OVERLAP_ZERO ? "zero" : "F0");
  fputc('\n', fp);
}

void PairWetHertzMindlin::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++) {
    fmt::print(fp, "{}", i);
    write_coeff_line(fp, E[i][i], nu[i][i], mu[i][i], zeta[i][i], xt[i][i], gamma[i][i],
                     volume[i][i], theta[i][i], vratio[i][i], eta[i][i], hmin[i][i], visc_t[i][i],
                     coulomb[i][i], overlap[i][i]);
  }
}

void PairWetHertzMindlin::write_data_all(FILE *fp)
{
  // every pair I <= J, as read_data's PairIJ Coeffs needs. A mixed pair is written as an explicit
  // one: its E*, G* as the one material that gives them (equivalent_material), the mixed values of
  // the rest (init_one has set them)
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      double Ej = E[i][j], nuj = nu[i][j];
      if (!setflag[i][j])
        equivalent_material(effective_youngs(E[i][i], nu[i][i], E[j][j], nu[j][j]),
                            effective_shear(E[i][i], nu[i][i], E[j][j], nu[j][j]), Ej, nuj);
      fmt::print(fp, "{} {}", i, j);
      write_coeff_line(fp, Ej, nuj, mu[i][j], zeta[i][j], xt[i][j], gamma[i][j], volume[i][j],
                       theta[i][j], vratio[i][j], eta[i][j], hmin[i][j], visc_t[i][j],
                       coulomb[i][j], overlap[i][j]);
    }
}

/* ---------------------------------------------------------------------- */

double PairWetHertzMindlin::memory_usage()
{
  const double n = atom->ntypes + 1;
  return n * n * (11.0 * sizeof(double) + 5.0 * sizeof(int) + sizeof(Param));
}
