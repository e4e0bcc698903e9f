/* ----------------------------------------------------------------------
   GRANULAR_WET: wet frictional spheres for LAMMPS (GPL-2.0, as LAMMPS).

   compute flow/stress: see compute_flow_stress.h and doc/compute_flow_stress.rst.
------------------------------------------------------------------------- */

#include "compute_flow_stress.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "group.h"
#include "math_const.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "pair_wet_hertz_mindlin.h"
#include "pair_wet_hertz_mindlin_common.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using MathConst::MY_PI;

// the svector layout of single(): the pair's own enum (PairWetHertzMindlin::SV_*)
namespace {
using PWHM = PairWetHertzMindlin;
constexpr int NACC = 3 * 6 + 3;    // normal, tangential, capillary tensors; contacts, bridges, open
}    // namespace

/* ---------------------------------------------------------------------- */

ComputeFlowStress::ComputeFlowStress(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), temperature(nullptr), pair(nullptr), list(nullptr), stress(nullptr),
    nmax(0), counts(nullptr)
{
  if (narg != 4) {
    if (narg < 4) utils::missing_cmd_args(FLERR, "compute flow/stress", error);
    error->all(FLERR, 4,
               "Illegal compute flow/stress command: expected one argument (temp-ID or "
               "NULL) after the style, got {} arguments",
               narg - 3);
  }
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR, "Compute flow/stress requires atom style sphere (radius and rmass)");

  // the kinetic part relative to the streaming profile: a temperature compute with a bias
  // (compute temp/deform) supplies sum m (v - v_stream)(v - v_stream); NULL leaves it out
  if (strcmp(arg[3], "NULL") != 0) {
    id_temp = arg[3];
    auto *t = modify->get_compute_by_id(id_temp);
    if (!t)
      error->all(FLERR, 3,
                 "Illegal compute flow/stress command: temperature compute ID {} does "
                 "not exist",
                 id_temp);
    if (t->tempflag == 0 || t->vector_flag == 0)
      error->all(FLERR, 3,
                 "Illegal compute flow/stress command: compute {} does not compute a "
                 "temperature tensor",
                 id_temp);
  }

  vector_flag = 1;
  size_vector = NVEC;
  extvector = 0;
  array_flag = 1;
  size_array_rows = NROWS;
  size_array_cols = 6;
  extarray = 0;
  peratom_flag = 1;
  size_peratom_cols = NPERATOM;
  comm_reverse = NPERATOM;

  vector = new double[NVEC];
  for (int i = 0; i < NVEC; i++) vector[i] = 0.0;
  memory->create(stress, NROWS, 6, "flow/stress:stress");
  for (int r = 0; r < NROWS; r++)
    for (int k = 0; k < 6; k++) stress[r][k] = 0.0;
  array = stress;
}

/* ---------------------------------------------------------------------- */

ComputeFlowStress::~ComputeFlowStress()
{
  delete[] vector;
  memory->destroy(stress);
  memory->destroy(counts);
}

/* ---------------------------------------------------------------------- */

void ComputeFlowStress::init()
{
  // the style itself, or its one instance under pair hybrid (the stress of its pairs only)
  pair = PairWetHertzMindlinCommon::find_wet_pair(force, error, "Compute flow/stress");
  if (pair->single_enable == 0 || pair->single_extra < PWHM::NSV)
    error->all(FLERR,
               "Compute flow/stress: pair style {} does not provide the {} single() values "
               "it needs",
               force->pair_style, static_cast<int>(PWHM::NSV));

  temperature = nullptr;
  if (!id_temp.empty()) {
    temperature = modify->get_compute_by_id(id_temp);
    if (!temperature)
      error->all(FLERR, "Temperature compute ID {} for compute flow/stress does not exist",
                 id_temp);
    if (temperature->igroup != igroup && comm->me == 0)
      error->warning(FLERR,
                     "Compute flow/stress {} and its temperature compute {} use different "
                     "groups",
                     id, id_temp);
    // in a sheared box a temperature without a streaming-profile bias counts the mean shear flow
    // itself as kinetic stress (a term m (gamma_dot y)^2 in the yy and xy entries that grows with
    // the box): LAMMPS accepts it, but it is not the granular temperature
    if (!temperature->tempbias && comm->me == 0)
      for (const auto &ifix : modify->get_fix_list())
        if (ifix->box_change & Fix::BOX_CHANGE_SHAPE) {
          error->warning(
              FLERR,
              "Compute flow/stress {}: temperature compute {} (style {}) has no "
              "streaming-profile bias, but fix {} shears the box: the kinetic stress then "
              "includes the mean shear flow; use compute temp/deform",
              id, id_temp, temperature->style, ifix->id);
          break;
        }
  }
}

/* ----------------------------------------------------------------------
   one pass over the pairs: global tensors and counts, and per-atom counts when asked.
   The loop runs over the pair style's own neighbor list, not an occasional one: single() finds
   the contact history (tangential spring, bridge state) by searching that list for j under i, and
   a separately built list can store a pair across a periodic or processor boundary the other way
   round (i', j instead of i, j'), so that the history of such contacts would be missed.
   Each pair is taken once over all ranks (newton off: the tag rule of compute pair/local),
   the virial convention is LAMMPS's: W_ab = sum del_a F_b, del = x_i - x_j, F the force on i
------------------------------------------------------------------------- */

void ComputeFlowStress::pair_loop(bool peratom)
{
  if (peratom) reset_counts();
  list = pair ? pair->list : nullptr;
  if (!list || !list->ilist)
    error->all(FLERR,
               "Compute flow/stress {} was invoked before pair style {} built its neighbor "
               "list: do a run (run 0 is enough) first",
               id, force->pair_style);

  double acc[NACC];
  for (double &a : acc) a = 0.0;
  tally_pairs(acc, peratom);
  // ghost counts belong to their owners, whatever the newton setting (pairs were taken once)
  if (peratom) comm->reverse_comm(this);

  double all[NACC];
  MPI_Allreduce(acc, all, NACC, MPI_DOUBLE, MPI_SUM, world);
  set_stress(all);
  set_vector(all);
}

/* ----------------------------------------------------------------------
   per-atom counts, owned and ghost atoms, zeroed (grown with atom->nmax)
------------------------------------------------------------------------- */

void ComputeFlowStress::reset_counts()
{
  if (atom->nmax > nmax) {
    memory->destroy(counts);
    nmax = atom->nmax;
    memory->create(counts, nmax, NPERATOM, "flow/stress:counts");
    array_atom = counts;
  }
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < NPERATOM; k++) counts[i][k] = 0.0;
}

/* ----------------------------------------------------------------------
   with newton off a pair of an owned atom i and a ghost j is in the lists of two ranks: it is taken
   on one of them (the tag rule of compute pair/local)
------------------------------------------------------------------------- */

static bool taken_here(double **x, const tagint *tag, int i, int j)
{
  const tagint itag = tag[i], jtag = tag[j];
  if (itag > jtag) return (itag + jtag) % 2 != 0;
  if (itag < jtag) return (itag + jtag) % 2 != 1;
  if (x[j][2] < x[i][2]) return false;
  if (x[j][2] == x[i][2]) {
    if (x[j][1] < x[i][1]) return false;
    if (x[j][1] == x[i][1] && x[j][0] < x[i][0]) return false;
  }
  return true;
}

/* ----------------------------------------------------------------------
   the virials of the normal, tangential and bridge forces (acc[0..17], 6 each) and the contacts,
   bridges and bridges beyond contact (acc[18..20]) of this rank's pairs; per-atom counts when asked
------------------------------------------------------------------------- */

void ComputeFlowStress::tally_pairs(double *acc, bool peratom)
{
  double **x = atom->x;
  double *radius = atom->radius;
  tagint *tag = atom->tag;
  int *type = atom->type;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  double *wn = acc, *wt = acc + 6, *wc = acc + 12;

  auto visit = [&](int i, int j, int, double dx, double dy, double dz, double rsq) {
    if (!(mask[i] & groupbit) || !(mask[j] & groupbit)) return;
    if (newton_pair == 0 && j >= nlocal && !taken_here(x, tag, i, j)) return;
    // beyond any bridge: no force (the pair's own cutoff covers 2 R_max + D_rupt)
    const double reach = radius[i] + radius[j];
    if (rsq >= pair->cutsq[type[i]][type[j]] && rsq >= reach * reach) return;

    double fforce = 0.0;
    // factor_lj 1: the pair style allows special_lj 0 (excluded, not visited) or 1 only
    pair->single(i, j, type[i], type[j], rsq, 1.0, 1.0, fforce);
    const double *sv = pair->svector;
    const bool contact = sv[PWHM::SV_CONTACT] > 0.5;
    const bool bridge = sv[PWHM::SV_BRIDGE] > 0.5;
    if (!contact && !bridge) return;

    const double r = sqrt(rsq);
    const double nx = dx / r, ny = dy / r, nz = dz / r;
    const double del[3] = {dx, dy, dz};
    auto tally = [&del](double *w, double fx, double fy, double fz) {
      w[0] += del[0] * fx;
      w[1] += del[1] * fy;
      w[2] += del[2] * fz;
      w[3] += del[0] * fy;
      w[4] += del[0] * fz;
      w[5] += del[1] * fz;
    };
    if (contact) {
      tally(wn, sv[PWHM::SV_FN] * nx, sv[PWHM::SV_FN] * ny, sv[PWHM::SV_FN] * nz);
      tally(wt, sv[PWHM::SV_FTX], sv[PWHM::SV_FTY], sv[PWHM::SV_FTZ]);
    }
    // the bridge part: capillary attraction and the lubrication (viscous) forces of the meniscus
    if (bridge) {
      const double fb = sv[PWHM::SV_FVN] - sv[PWHM::SV_FCAP];
      tally(wc, fb * nx + sv[PWHM::SV_FVX], fb * ny + sv[PWHM::SV_FVY], fb * nz + sv[PWHM::SV_FVZ]);
    }

    const double c = contact ? 1.0 : 0.0, b = bridge ? 1.0 : 0.0;
    const double o = (bridge && !contact) ? 1.0 : 0.0;
    acc[18] += c;
    acc[19] += b;
    acc[20] += o;
    if (peratom) {
      counts[i][A_CONTACTS] += c;
      counts[i][A_BRIDGES] += b;
      counts[i][A_OPEN] += o;
      counts[j][A_CONTACTS] += c;
      counts[j][A_BRIDGES] += b;
      counts[j][A_OPEN] += o;
    }
  };
  // the pairs the pair style computes (special bonds excluded), walked as the pair walks them
  PairWetHertzMindlinCommon::for_each_listed_pair(list, x, force->special_lj, visit);
}

// the volume of the box (the area in 2d)
static double box_volume(const Domain *domain)
{
  return (domain->dimension == 3) ? domain->xprd * domain->yprd * domain->zprd
                                  : domain->xprd * domain->yprd;
}

/* ----------------------------------------------------------------------
   the rows of the global array from the summed virials (all) and the temperature compute
------------------------------------------------------------------------- */

void ComputeFlowStress::set_stress(const double *all)
{
  const int dim = domain->dimension;
  const double volume = box_volume(domain);
  const double scale = force->nktv2p / volume;
  for (int k = 0; k < 6; k++) {
    stress[R_NORMAL][k] = all[k] * scale;
    stress[R_TANGENTIAL][k] = all[6 + k] * scale;
    stress[R_CAPILLARY][k] = all[12 + k] * scale;
    stress[R_KINETIC][k] = 0.0;
  }
  if (temperature) {
    if (temperature->invoked_vector != update->ntimestep) temperature->compute_vector();
    for (int k = 0; k < 6; k++) stress[R_KINETIC][k] = temperature->vector[k] * scale;
  }
  if (dim == 2) {
    // as compute pressure: no z components in 2d
    for (int r = 0; r < R_TOTAL; r++) stress[r][2] = stress[r][4] = stress[r][5] = 0.0;
  }
  for (int k = 0; k < 6; k++)
    stress[R_TOTAL][k] = stress[R_NORMAL][k] + stress[R_TANGENTIAL][k] + stress[R_CAPILLARY][k] +
        stress[R_KINETIC][k];
}

/* ----------------------------------------------------------------------
   the global vector: coordination, bridges, solid fraction, mu and p22
------------------------------------------------------------------------- */

void ComputeFlowStress::set_vector(const double *all)
{
  const int dim = domain->dimension;
  const double volume = box_volume(domain);
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  // solid fraction of the group's grains (overlaps of order 1/kappa are not subtracted)
  double vsolid = 0.0;
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) {
      const double rad = radius[i];
      vsolid += (dim == 3) ? 4.0 / 3.0 * MY_PI * rad * rad * rad : MY_PI * rad * rad;
    }
  double vsolid_all = 0.0;
  MPI_Allreduce(&vsolid, &vsolid_all, 1, MPI_DOUBLE, MPI_SUM, world);

  const double ngrain = static_cast<double>(group->count(igroup));
  vector[V_NCONTACT] = all[18];
  vector[V_NBRIDGE] = all[19];
  vector[V_NGRAIN] = ngrain;
  vector[V_Z] = (ngrain > 0.0) ? 2.0 * all[18] / ngrain : 0.0;
  vector[V_BRIDGES] = (ngrain > 0.0) ? 2.0 * all[19] / ngrain : 0.0;
  vector[V_OPEN_SHARE] = (all[19] > 0.0) ? all[20] / all[19] : 0.0;
  vector[V_PHI] = vsolid_all / volume;
  const double p22 = stress[R_TOTAL][1];
  vector[V_P22] = p22;
  vector[V_MU] = (p22 != 0.0) ? -stress[R_TOTAL][3] / p22 : 0.0;
}

/* ---------------------------------------------------------------------- */

void ComputeFlowStress::compute_vector()
{
  invoked_vector = update->ntimestep;
  pair_loop(false);
}

void ComputeFlowStress::compute_array()
{
  invoked_array = update->ntimestep;
  pair_loop(false);
}

void ComputeFlowStress::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  pair_loop(true);
}

/* ---------------------------------------------------------------------- */

int ComputeFlowStress::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < NPERATOM; k++) buf[m++] = counts[i][k];
  return m;
}

void ComputeFlowStress::unpack_reverse_comm(int n, int *list_, double *buf)
{
  int m = 0;
  for (int i = 0; i < n; i++) {
    const int j = list_[i];
    for (int k = 0; k < NPERATOM; k++) counts[j][k] += buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

double ComputeFlowStress::memory_usage()
{
  return static_cast<double>(nmax) * NPERATOM * sizeof(double);
}
