/* ----------------------------------------------------------------------
   GRANULAR_WET: fix sigma22/ly (GPL-2.0, as LAMMPS)

   sigma22 = pyy (pair virial: contacts and bridges, plus fix virials, plus the kinetic part
   relative to the streaming profile of compute temp/deform) is held at a target by changing L_y
   symmetrically about the box centre. The y coordinates follow the box affinely through the
   streaming velocity: whenever the rate of L_y changes from r to r', every grain receives v_y +=
   (r' - r)(lambda_y - 1/2), and domain->h_rate[1] = dL_y/dt, h_ratelo[1] = -h_rate[1]/2 (distance
   per time). Then the velocity shifts that LAMMPS applies for fix deform ... remap v (atoms
   crossing the y boundary, ghost images across the y seam) and the streaming profile of compute
   temp/deform are all the affine ones. The control law is in stress_control.h.
------------------------------------------------------------------------- */

#include "fix_sigma22_ly.h"

#include "capillary_law.h"
#include "lees_edwards.h"

#include "atom.h"
#include "comm.h"
#include "compute.h"
#include "domain.h"
#include "error.h"
#include "fix_deform.h"
#include "force.h"
#include "input.h"
#include "math_const.h"
#include "modify.h"
#include "pair.h"
#include "update.h"
#include "variable.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using MathConst::MY_PI;
namespace SC = GranularWet::StressControl;
namespace LE = GranularWet::LeesEdwards;

static constexpr const char *STYLE = "sigma22/ly";
// values in the restart record after its count
static constexpr int NRESTART = 15;

namespace {
// the style of fix deform's xy setting, to warn when it fixes d(xy)/dt. FixDeform (4 Feb 2025 and
// 4 Jul 2026) has no public route to it: no extract(), no global output, its restart record is its
// raw Set array, and only remapflag and dimflag are public; the style is a protected member, which
// a derived class may name through a member pointer
struct DeformStyle : FixDeform {
  static int xy(FixDeform *def) { return (def->*(&DeformStyle::set))[5].style; }
};

const char *deform_style_name(int style)
{
  switch (style) {
    case FixDeform::FINAL:
      return "final";
    case FixDeform::DELTA:
      return "delta";
    case FixDeform::VEL:
      return "vel";
    case FixDeform::ERATE:
      return "erate";
    case FixDeform::TRATE:
      return "trate";
    case FixDeform::WIGGLE:
      return "wiggle";
    default:
      return "a non-variable style";
  }
}
}    // namespace

/* ---------------------------------------------------------------------- */

FixSigma22Ly::FixSigma22Ly(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), target_const(0.0), target_ivar(-1), ctrl_every(1), erate(-1.0),
    ly_rate(0.0), sigma_meas(0.0), sigma_target(0.0), pxy_meas(0.0), strain(0.0), dxy_run(0.0),
    gdot(0.0), xy_prev(0.0), xy_prev_set(false), mean_diam(0.0), grain_density(0.0),
    grain_volume(0.0), f0(0.0), temperature(nullptr), pressure(nullptr)
{
  if (narg < 4) utils::missing_cmd_args(FLERR, fmt::format("fix {} target", STYLE), error);
  check_scene(arg[1]);
  parse_target(arg[3]);
  parse_keywords(narg, arg);

  // another fix already changing L_y (those defined later: init())
  for (auto &ifix : modify->get_fix_list()) refuse_other_ly_fix(ifix);

  box_change |= BOX_CHANGE_Y;
  no_change_box = 1;
  vector_flag = 1;
  size_vector = NVEC;
  global_freq = 1;
  extvector = 0;
  restart_global = 1;
  nevery = 1;

  // the measurement: pressure with the kinetic part relative to the streaming profile
  id_temp = std::string(id) + "_temp";
  id_press = std::string(id) + "_press";
  modify->add_compute(id_temp + " all temp/deform");
  modify->add_compute(id_press + " all pressure " + id_temp);
}

/* ----------------------------------------------------------------------
   what the fix needs of the simulation at its definition
------------------------------------------------------------------------- */

void FixSigma22Ly::check_scene(const char *group_name)
{
  if (igroup != 0)
    error->all(FLERR, 1, "Fix {} must use group all (it moves the whole box), got group {}", STYLE,
               group_name);
  if (domain->dimension != 3) error->all(FLERR, "Fix {} requires a 3d simulation", STYLE);
  if (!domain->yperiodic)
    error->all(FLERR, "Fix {} requires a periodic y dimension (boundary p p p)", STYLE);
  if (!atom->radius_flag)
    error->all(FLERR, "Fix {} requires atom attribute radius (atom_style sphere)", STYLE);
}

/* ----------------------------------------------------------------------
   target sigma22: a number > 0 or v_name of an equal-style variable (checked in init())
------------------------------------------------------------------------- */

void FixSigma22Ly::parse_target(const char *word)
{
  if (utils::strmatch(word, "^v_")) {
    target_var = word + 2;
    if (target_var.empty())
      error->all(
          FLERR, 3,
          "Illegal fix {} command: target v_ without a variable name (give a number or v_name)",
          STYLE);
  } else {
    target_const = utils::numeric(FLERR, word, false, lmp);
    if (target_const <= 0.0)
      error->all(FLERR, 3, "Fix {} target sigma22 must be > 0 (a number or v_name), got {}", STYLE,
                 word);
  }
}

/* ----------------------------------------------------------------------
   keyword value pairs after the target: each value read, then checked against its bound
------------------------------------------------------------------------- */

void FixSigma22Ly::parse_keywords(int narg, char **arg)
{
  for (int iarg = 4; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    // an unknown keyword is named as such even when it ends the command
    auto value = [&]() -> const char * {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, fmt::format("fix {} {}", STYLE, key), error);
      return arg[iarg + 1];
    };
    if (key == "tau") {
      law.tau = utils::numeric(FLERR, value(), false, lmp);
      check_bound(iarg, arg, law.tau, "response time in units of tau0", false);
    } else if (key == "maxrate") {
      law.maxrate = utils::numeric(FLERR, value(), false, lmp);
      check_bound(iarg, arg, law.maxrate, "bound on |dlnL_y/dt| tau0", false);
    } else if (key == "tavg") {
      law.tavg = utils::numeric(FLERR, value(), false, lmp);
      check_bound(iarg, arg, law.tavg, "smoothing time in units of tau0", true);
    } else if (key == "nsmooth") {
      law.nsmooth = utils::numeric(FLERR, value(), false, lmp);
      check_bound(iarg, arg, law.nsmooth, "smoothing in time steps", true);
    } else if (key == "every") {
      ctrl_every = utils::inumeric(FLERR, value(), false, lmp);
      check_bound(iarg, arg, ctrl_every, "control interval in steps", false);
    } else if (key == "erate") {
      erate = utils::numeric(FLERR, value(), false, lmp);
      check_bound(iarg, arg, erate, "true shear rate", true);
    } else {
      error->all(FLERR, iarg,
                 "Unknown fix {} keyword: {} (allowed: tau, maxrate, tavg, nsmooth, every, erate)",
                 STYLE, key);
    }
  }
}

// the value of keyword arg[iarg] must be > 0, or >= 0 where zero is allowed
void FixSigma22Ly::check_bound(int iarg, char **arg, double value, const char *meaning,
                               bool zero_allowed)
{
  if (zero_allowed ? value < 0.0 : value <= 0.0)
    error->all(FLERR, iarg + 1, "Fix {} {} ({}) must be {} 0, got {}", STYLE, arg[iarg], meaning,
               zero_allowed ? ">=" : ">", arg[iarg + 1]);
}

/* ---------------------------------------------------------------------- */

FixSigma22Ly::~FixSigma22Ly()
{
  if (modify) {
    if (modify->get_compute_by_id(id_press)) modify->delete_compute(id_press);
    if (modify->get_compute_by_id(id_temp)) modify->delete_compute(id_temp);
  }
}

/* ---------------------------------------------------------------------- */

int FixSigma22Ly::setmask()
{
  int mask = 0;
  mask |= PRE_EXCHANGE;
  mask |= END_OF_STEP;
  return mask;
}

/* ----------------------------------------------------------------------
   one fix only may move L_y: the others' y/pressure or barostat settings would fight this one
------------------------------------------------------------------------- */

void FixSigma22Ly::refuse_other_ly_fix(Fix *ifix)
{
  if (ifix != this && (ifix->box_change & BOX_CHANGE_Y))
    error->all(FLERR,
               "Fix {} changes L_y, but fix {} (style {}) also changes L_y: remove its y/pressure "
               "setting or use fix {} alone",
               STYLE, ifix->id, ifix->style, STYLE);
}

/* ---------------------------------------------------------------------- */

void FixSigma22Ly::init()
{
  temperature = modify->get_compute_by_id(id_temp);
  pressure = modify->get_compute_by_id(id_press);
  if (!temperature || !pressure)
    error->all(FLERR, "Fix {} lost its computes {} / {}", STYLE, id_temp, id_press);

  if (!target_var.empty()) {
    target_ivar = input->variable->find(target_var.c_str());
    if (target_ivar < 0)
      error->all(FLERR, "Variable {} for fix {} target does not exist", target_var, STYLE);
    if (!input->variable->equalstyle(target_ivar))
      error->all(FLERR, "Variable {} for fix {} target must be equal-style", target_var, STYLE);
  }

  for (auto &ifix : modify->get_fix_list()) {
    refuse_other_ly_fix(ifix);
    check_box_fix(ifix);
  }
  if (!domain->deform_vremap)
    error->all(FLERR,
               "Fix {} requires a fix deform with remap v (e.g. fix ID all deform 1 xy variable "
               "... remap v) "
               "so that LAMMPS shifts velocities across the y boundary",
               STYLE);
  if (domain->triclinic && domain->yz != 0.0)
    error->all(FLERR, "Fix {} requires a yz tilt of 0 (shear in the xy plane only), got yz = {}",
               STYLE, domain->yz);
  if (!comm->ghost_velocity)
    error->all(FLERR, "Fix {} requires ghost velocities: use comm_modify vel yes", STYLE);
  if (!force->pair) error->all(FLERR, "Fix {} requires a pair style", STYLE);

  // fix deform (xy variable) takes its tilt_start in its init(): the xy displacement
  // restarts with it
  dxy_run = 0.0;
  // the tilt of the last step: kept across runs (and in the restart file), so no step of strain
  // is lost
  if (!xy_prev_set) {
    xy_prev = domain->xy;
    xy_prev_set = true;
  }
}

/* ----------------------------------------------------------------------
   the other fixes that change the box: no yz tilt, and fix deform as the Lees-Edwards recipe needs
------------------------------------------------------------------------- */

void FixSigma22Ly::check_box_fix(Fix *ifix)
{
  // a yz tilt would tie the z box vector to L_y: the affine y motion would shear z as well
  if (ifix->box_change & BOX_CHANGE_YZ)
    error->all(FLERR, "Fix {} requires the yz tilt to stay 0, but fix {} (style {}) changes yz",
               STYLE, ifix->id, ifix->style);
  if (utils::strmatch(ifix->style, "^deform")) {
    auto *def = dynamic_cast<FixDeform *>(ifix);
    if (def && def->remapflag != Domain::V_REMAP)
      error->all(FLERR,
                 "Fix {} requires fix deform {} to use remap v (the Lees-Edwards velocity shifts)",
                 STYLE, ifix->id);
    if (ifix->igroup != 0)
      error->all(FLERR, "Fix {} requires fix deform {} to use group all", STYLE, ifix->id);
    // any xy style but variable fixes d(xy)/dt (or xy(t)) whatever L_y does: the true shear rate
    // (d xy/dt)/L_y then drifts as this fix changes L_y
    if (def && (ifix->box_change & BOX_CHANGE_XY) && comm->me == 0) {
      const int xystyle = DeformStyle::xy(def);
      if (xystyle != FixDeform::NONE && xystyle != FixDeform::VARIABLE)
        error->warning(FLERR,
                       "Fix {} {}: fix deform {} sets xy by {}, which fixes d(xy)/dt, so the "
                       "true shear rate "
                       "(d xy/dt)/L_y drifts as L_y changes; for a constant shear rate give fix "
                       "{} the erate "
                       "keyword and use fix deform xy variable v_dxy v_vxy with dxy = f_{}[12], "
                       "vxy = f_{}[13]",
                       STYLE, id, ifix->id, deform_style_name(xystyle), STYLE, id, id);
    }
  }
}

/* ----------------------------------------------------------------------
   grain statistics: mean diameter a, density rho, grain volume, F0 from the pair style
------------------------------------------------------------------------- */

void FixSigma22Ly::measure_grains()
{
  double loc[3] = {0.0, 0.0, 0.0}, all[3];
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) {
    const double d = 2.0 * atom->radius[i];
    loc[0] += d;
    const double vol = MY_PI / 6.0 * d * d * d;
    loc[1] += vol;
    loc[2] += atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
  }
  MPI_Allreduce(loc, all, 3, MPI_DOUBLE, MPI_SUM, world);
  if (atom->natoms <= 0 || all[1] <= 0.0)
    error->all(FLERR, "Fix {} needs grains with positive radius", STYLE);
  mean_diam = all[0] / (double) atom->natoms;
  grain_volume = all[1];
  grain_density = all[2] / all[1];

  // F0: the force at contact of a type 1-1 bridge between grains of the mean diameter (R_h = a/2),
  // by the pair's law, when the pair style has capillary bridges. Maugis's (the default law) is
  // 2 pi Gamma R_h cos(theta) = pi Gamma a cos(theta), whatever V; the other laws' depend on the
  // pair_coeff V (with liquid migration: the largest bridge)
  f0 = 0.0;
  int dim = 0;
  auto **gam = (double **) force->pair->extract("gamma", dim);
  if (gam && dim == 2 && atom->ntypes >= 1) {
    double th = 0.0;
    int dim2 = 0;
    auto **theta = (double **) force->pair->extract("theta", dim2);
    if (theta && dim2 == 2) th = theta[1][1];
    auto **law = (int **) force->pair->extract("law", dim2);
    const int kind = law && dim2 == 2 ? law[1][1] : GranularWet::LAW_MAUGIS;
    const double r = 0.5 * mean_diam;
    if (kind == GranularWet::LAW_MAUGIS || !(gam[1][1] > 0.0)) {
      f0 = GranularWet::bridge_law(gam[1][1], 0.0, false, th).f0(r);
    } else {
      auto **vol = (double **) force->pair->extract("volume", dim2);
      auto **ratio = (int **) force->pair->extract("vratio", dim2);
      if (!vol || !ratio)
        error->all(FLERR, "Fix {}: pair style {} gives a capillary law but not its volumes", STYLE,
                   force->pair_style);
      const double v = GranularWet::bridge_volume(vol[1][1], ratio[1][1] != 0, r);
      f0 = GranularWet::capillary_force_at_contact(kind, gam[1][1], v,
                                                   GranularWet::contact_angle(th), r, r);
    }
  }
}

/* ---------------------------------------------------------------------- */

double FixSigma22Ly::eval_target()
{
  double t = target_const;
  if (target_ivar >= 0) {
    modify->clearstep_compute();
    t = input->variable->compute_equal(target_ivar);
    modify->addstep_compute(update->ntimestep + ctrl_every);
    if (!(t > 0.0))
      error->all(FLERR, "Fix {} target variable {} must stay > 0, got {} at step {}", STYLE,
                 target_var, t, update->ntimestep);
  }
  return t;
}

/* ---------------------------------------------------------------------- */

bigint FixSigma22Ly::next_control(bigint step) const
{
  return (step / ctrl_every + 1) * ctrl_every;
}

void FixSigma22Ly::set_h_rate()
{
  domain->h_rate[1] = ly_rate;
  domain->h_ratelo[1] = -0.5 * ly_rate;
}

/* ---------------------------------------------------------------------- */

void FixSigma22Ly::setup(int /*vflag*/)
{
  measure_grains();
  sigma_target = eval_target();
  set_h_rate();
  pressure->addstep(next_control(update->ntimestep));
}

// fix deform's init() zeroes h_rate[1]: restore it before the setup communication of
// ghost velocities
void FixSigma22Ly::setup_pre_exchange()
{
  set_h_rate();
}
void FixSigma22Ly::pre_exchange()
{
  set_h_rate();
}

/* ----------------------------------------------------------------------
   affine velocity change when the rate of L_y changes by drate
------------------------------------------------------------------------- */

void FixSigma22Ly::kick(double drate)
{
  if (drate == 0.0) return;
  double **x = atom->x;
  double **v = atom->v;
  const int nlocal = atom->nlocal;
  const double *h_inv = domain->h_inv;
  const double ylo = domain->boxlo[1], zlo = domain->boxlo[2];
  const bool triclinic = domain->triclinic;
  for (int i = 0; i < nlocal; i++) {
    const double lam = LE::reduced_y(h_inv[1], h_inv[3], x[i][1] - ylo, x[i][2] - zlo, triclinic);
    v[i][1] += LE::ly_rate_kick(drate, lam);
  }
}

/* ---------------------------------------------------------------------- */

void FixSigma22Ly::end_of_step()
{
  const bigint step = update->ntimestep;
  const double dt = update->dt;

  if (step % ctrl_every == 0) {
    sigma_target = eval_target();
    pressure->compute_vector();
    sigma_meas = pressure->vector[1];
    pxy_meas = pressure->vector[3];
    const double tau0_now = SC::tau0(mean_diam, grain_density, sigma_target);
    law.dt = dt;
    const double lnly_rate =
        SC::step(law, loop, sigma_meas, sigma_target, tau0_now, ctrl_every * dt);
    const double new_rate = lnly_rate * domain->yprd;
    kick(new_rate - ly_rate);
    ly_rate = new_rate;
    pressure->addstep(step + ctrl_every);
  }

  // move the box symmetrically about its centre
  const double dl = ly_rate * dt;
  const double ly_mid = domain->yprd + 0.5 * dl;
  domain->boxlo[1] -= 0.5 * dl;
  domain->boxhi[1] += 0.5 * dl;
  domain->set_global_box();
  domain->set_local_box();
  set_h_rate();

  // shear bookkeeping: the tilt change since the last step (unwrapped across flips)
  if (domain->triclinic) {
    const double dxy = LE::tilt_increment(domain->xy - xy_prev, domain->xprd);
    gdot = dxy / (dt * domain->yprd);
    xy_prev = domain->xy;
  } else
    gdot = 0.0;
  strain += gdot * dt;
  if (erate >= 0.0) dxy_run += erate * ly_mid * dt;
}

/* ---------------------------------------------------------------------- */

double FixSigma22Ly::compute_vector(int n)
{
  const double vol = domain->xprd * domain->yprd * domain->zprd;
  switch (n) {
    case V_SIGMA:
      return sigma_meas;
    case V_SIGMA_F:
      return loop.sigma_f;
    case V_TARGET:
      return sigma_target;
    case V_LY:
      return domain->yprd;
    case V_LYRATE:
      return ly_rate;
    case V_GDOT:
      return gdot;
    case V_STRAIN:
      return strain;
    case V_INERTIAL:
      return sigma_target > 0.0 ? gdot * mean_diam * sqrt(grain_density / sigma_target) : 0.0;
    case V_PSTAR:
      return f0 > 0.0 ? sigma_target * mean_diam * mean_diam / f0 : 0.0;
    case V_PHI:
      return vol > 0.0 ? grain_volume / vol : 0.0;
    case V_MU:
      return sigma_meas != 0.0 ? -pxy_meas / sigma_meas : 0.0;
    case V_DXY:
      return dxy_run;
    case V_VXY:
      return erate >= 0.0 ? erate * domain->yprd : 0.0;
    case V_ETAB: {
      const double tau0_now = (sigma_target > 0.0 && grain_density > 0.0)
          ? SC::tau0(mean_diam, grain_density, sigma_target)
          : 0.0;
      return tau0_now > 0.0 ? loop.eta_b / tau0_now : 0.0;
    }
    default:
      return 0.0;
  }
}

/* ---------------------------------------------------------------------- */

void FixSigma22Ly::write_restart(FILE *fp)
{
  const int n = NRESTART;
  double list[n + 1];
  list[0] = n;
  list[1] = ly_rate;
  list[2] = loop.sigma_f;
  list[3] = loop.primed ? 1.0 : 0.0;
  list[4] = loop.rate;
  list[5] = strain;
  list[6] = sigma_meas;
  list[7] = pxy_meas;
  list[8] = gdot;
  list[9] = loop.sigma_prev;
  list[10] = loop.drate;
  list[11] = loop.sxy;
  list[12] = loop.sxx;
  list[13] = loop.eta_b;
  list[14] = loop.nsteps;
  list[15] = xy_prev;
  if (comm->me == 0) {
    int size = (n + 1) * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), n + 1, fp);
  }
}

void FixSigma22Ly::restart(char *buf)
{
  auto *list = (double *) buf;
  // the value count comes first: a record of another version of the fix would be misread
  if (list[0] != NRESTART)
    error->all(FLERR,
               "Fix {} {}: restart data has {} values where this version of fix {} writes and "
               "reads {}",
               STYLE, id, list[0], STYLE, NRESTART);
  ly_rate = list[1];
  loop.sigma_f = list[2];
  loop.primed = list[3] != 0.0;
  loop.rate = list[4];
  strain = list[5];
  sigma_meas = list[6];
  pxy_meas = list[7];
  gdot = list[8];
  loop.sigma_prev = list[9];
  loop.drate = list[10];
  loop.sxy = list[11];
  loop.sxx = list[12];
  loop.eta_b = list[13];
  loop.nsteps = list[14];
  xy_prev = list[15];
  xy_prev_set = true;
}
