/* ----------------------------------------------------------------------
   GRANULAR_WET: wet frictional spheres for LAMMPS (GPL-2.0, as LAMMPS).

   Pair wet/hertz/mindlin: liquid migration (pair_style ... migration d_name).
   Each grain carries a liquid film (the per-atom vector of a fix
   property/atom, a volume), each bridge its own volume (history slot NHIST,
   in quanta). Once per step, before the forces: ruptured bridges return
   their liquid to the two films, forming bridges draw from them, by the
   rules of liquid_migration.h. Volumes are integers of a quantum, so that
   the result depends neither on the order of the pairs nor on the ranks,
   and film + bridge liquid is conserved exactly. With newton on each pair
   is visited once, on one rank, and its grains' sums reach their owners by
   reverse communication; with newton off a pair with a ghost is visited on
   the ranks of both grains, each copy takes the same decisions from the
   same bits (pair_rsq) and books only its own grain's part
   (doc/pair_wet_hertz_mindlin.rst).
------------------------------------------------------------------------- */

#include "pair_wet_hertz_mindlin.h"
#include "pair_wet_hertz_mindlin_common.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_neigh_history_wet.h"
#include "force.h"
#include "liquid_migration.h"
#include "math_const.h"
#include "neigh_list.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace GranularWet;
using namespace PairWetHertzMindlinCommon;

namespace {

// the per-atom fields of one migration step (PairWetHertzMindlin::mig, MIG_N per atom): what the
// grain gets back from ruptures, its bridges forming and surviving in the step (reverse
// communication), its offers to the bridges that spread liquid and to those that form (forward),
// what its bridges took (reverse), and its position as its owner holds it with the periodic image
// of a ghost (3 integers: box vectors a, b, c; forward)
enum {
  MIG_RETURN,
  MIG_NFORM,
  MIG_NOTHER,
  MIG_SPREAD,
  MIG_FORM,
  MIG_TAKEN,
  MIG_X,
  MIG_IMAGE = MIG_X + 3,
  MIG_N = MIG_IMAGE + 3
};
// what a communication carries: its first field and count (mig_comm)
enum { COMM_COUNTS, COMM_OFFERS, COMM_TAKEN, COMM_POSITIONS };
constexpr int COMM_FIRST[4] = {MIG_RETURN, MIG_SPREAD, MIG_TAKEN, MIG_X};
constexpr int COMM_SIZE[4] = {3, 2, 1, 6};

// a film of this many quanta or more would not come back exactly from its volume (n q rounds to
// within n 2^-52 of itself)
constexpr quanta_t FILM_MAX = quanta_t(1) << 50;

}    // namespace

/* ----------------------------------------------------------------------
   set-up at init_style: the film vector, the limits, the quantum, the films' range
------------------------------------------------------------------------- */

void PairWetHertzMindlin::init_migration()
{
  film_index = -1;
  comm_forward = comm_reverse = 0;
  if (!migration) return;
  if (!wet_level)
    error->all(FLERR,
               "Pair {} migration needs capillary bridges: no type pair is wet (add gamma G > 0 "
               "and the largest bridge volume V to pair_coeff)",
               STYLE);
  if (wet_level >= WET_VISC)
    error->all(FLERR,
               "Pair {} migration with viscosity (lubricated bridges) is not implemented: the "
               "lubrication would not follow the bridges' own volumes",
               STYLE);
  int flag = -1, cols = -1;
  film_index = atom->find_custom(film_name.c_str(), flag, cols);
  if (film_index < 0 || flag != 1 || cols != 0)
    error->all(
        FLERR,
        "Pair {} migration needs the per-atom vector d_{} of a fix property/atom (fix ID all "
        "property/atom d_{}), not found",
        STYLE, film_name, film_name);

  // the largest bridge of each wet type pair is its pair_coeff volume, which sets the quantum (fixed
  // once set: restart files carry it, so that the films and bridges keep their counts)
  double vmax = 0.0;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (!setflag[i][j] || !(gamma[i][j] > 0.0)) continue;
      if (vratio[i][j])
        error->all(FLERR,
                   "Pair {} migration: type pair {} {} gives vratio; with migration the pair_coeff "
                   "volume is the largest bridge, give it as volume V",
                   STYLE, i, j);
      vmax = MAX(vmax, volume[i][j]);
    }
  if (quantum == 0.0) quantum = liquid_quantum(vmax);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (!setflag[i][j] || !(gamma[i][j] > 0.0)) continue;
      const MigrationParams mp{to_quanta(mig_vmin, quantum), to_quanta(volume[i][j], quantum),
                               mig_draw, mig_spread};
      const char *why = migration_params_error(mp);
      if (why)
        error->all(
            FLERR,
            "Pair {} migration: for type pair {} {} (vmin {}, largest bridge volume {}, with "
            "the liquid quantum {:.6g}) {}",
            STYLE, i, j, mig_vmin, volume[i][j], quantum, why);
    }

  // each film a volume >= 0 that its grain can hold, rounded to quanta
  double *film = atom->dvector[film_index];
  for (int i = 0; i < atom->nlocal; i++) {
    const double r = atom->radius[i];
    const double grain = 4.0 / 3.0 * MathConst::MY_PI * r * r * r;
    if (!(film[i] >= 0.0) || !std::isfinite(film[i]))
      error->one(FLERR, "Pair {} migration: the film d_{} of atom {} is {}, not a volume >= 0",
                 STYLE, film_name, atom->tag[i], film[i]);
    if (film[i] > grain || film[i] / quantum >= (double) FILM_MAX)
      error->one(FLERR,
                 "Pair {} migration: the film d_{} of atom {} is {:.6g}, more than its grain can "
                 "hold (its volume {:.6g}, and at most 2^8 of the largest bridge volume)",
                 STYLE, film_name, atom->tag[i], film[i], grain);
    film[i] = to_volume(to_quanta(film[i], quantum), quantum);
  }
  comm_forward = COMM_SIZE[COMM_POSITIONS];
  comm_reverse = COMM_SIZE[COMM_COUNTS];
}

/* ----------------------------------------------------------------------
   one migration step (compute, before the kernel): ruptures return, formations draw
------------------------------------------------------------------------- */

namespace {

// the square distance of a pair from its grains' fields mi, mj (from MIG_X): the owners' positions
// and the integer periodic images, the grain of the smaller ID first. With newton off the two copies
// of a pair with a ghost (on the ranks of i and of j) get the same bits, which the ghosts' positions
// would not give them (each has its periodic shift rounded in); for a pair without a periodic image
// it is the kernel's rsq, bit for bit
double pair_rsq(const double *mi, const double *mj, bool i_first, const Domain *domain)
{
  const double *a = i_first ? mi : mj, *b = i_first ? mj : mi;
  const double *ia = a + (MIG_IMAGE - MIG_X), *ib = b + (MIG_IMAGE - MIG_X);
  const double na = ia[0] - ib[0], nb = ia[1] - ib[1], nc = ia[2] - ib[2];    // exact integers
  const double dx = (a[0] - b[0]) + (na * domain->xprd + nb * domain->xy + nc * domain->xz);
  const double dy = (a[1] - b[1]) + (nb * domain->yprd + nc * domain->yz);
  const double dz = (a[2] - b[2]) + nc * domain->zprd;
  return dx * dx + dy * dy + dz * dz;
}

// every wet pair of the pair's list with its flag and bridge volume (quanta), whether its j is this
// rank's to book (newton on, or j owned), and its square distance (pair_rsq): the decisions of
// migrate() are taken from it alone, and migrate() sets the flags of the wet pairs (the migration
// kernel leaves them), so that both copies of a pair keep one state
template <class Param, class Visit>
void each_wet_pair(const NeighList *list, const Atom *atom, const Domain *domain,
                   const double *special_lj, bool newton, Param **param, const double *mig,
                   FixNeighHistory *history, int nhist, Visit &&visit)
{
  const double *const radius = atom->radius;
  const int *const type = atom->type;
  const tagint *const tag = atom->tag;
  const int nlocal = atom->nlocal;
  for_each_listed_pair(
      list, atom->x, special_lj, [&](int i, int j, int jj, double, double, double, double) {
        const Param &p = param[type[i]][type[j]];
        if (!(p.fcap > 0.0)) return;
        const double radsum = radius[i] + radius[j];
        const double rsq = pair_rsq(&mig[(std::size_t) MIG_N * i + MIG_X],
                                    &mig[(std::size_t) MIG_N * j + MIG_X], tag[i] < tag[j], domain);
        visit(i, j, newton || j < nlocal, p, history->firstflag[i][jj],
              history->firstvalue[i][nhist * jj + PairWetHertzMindlin::NHIST], rsq, radsum);
      });
}

}    // namespace

void PairWetHertzMindlin::migrate()
{
  const int nlocal = atom->nlocal;
  mig.assign((std::size_t) MIG_N * (nlocal + atom->nghost), 0.0);
  double **const x = atom->x;
  for (int i = 0; i < nlocal; i++)
    for (int k = 0; k < 3; k++) mig_field(i, MIG_X + k) = x[i][k];
  mig_comm = COMM_POSITIONS;
  comm->forward_comm(this);
  if (update->setupflag) migration_outside();
  // with newton off each rank books only its own grains: nothing to bring back from the ghosts
  const bool newton = force->newton_pair;
  double moved = migration_ruptures();
  mig_comm = COMM_COUNTS;
  if (newton) comm->reverse_comm(this);
  migration_offers();
  mig_comm = COMM_OFFERS;
  comm->forward_comm(this);
  moved += migration_formations();
  mig_comm = COMM_TAKEN;
  if (newton) comm->reverse_comm(this);
  double *const film = atom->dvector[film_index];
  for (int i = 0; i < atom->nlocal; i++)
    film[i] = to_volume(to_quanta(film[i], quantum) - (quanta_t) mig_field(i, MIG_TAKEN), quantum);
  mig_moved += moved * quantum;
}

double &PairWetHertzMindlin::mig_field(int i, int k)
{
  return mig[(std::size_t) MIG_N * i + k];
}

// pass 1: ruptures give their halves back (the flag cleared), dry contacts that opened clear their
// flag; the bridges forming and surviving at each grain are counted. Returns the liquid returned
// (quanta; a pair visited on two ranks counts half on each)
double PairWetHertzMindlin::migration_ruptures()
{
  const double *const radius = atom->radius;
  const tagint *const tag = atom->tag;
  double moved = 0.0;
  each_wet_pair(list, atom, domain, force->special_lj, force->newton_pair, param, mig.data(),
                fix_history, nhist,
                [&](int i, int j, bool jown, const Param &p, int &touch, double &vq, double rsq,
                    double radsum) {
                  const bool contact = rsq < radsum * radsum;
                  if (touch == TOUCH_FORMED) touch = 1;
                  if (touch && vq > 0.0) {
                    if (!contact) {
                      const double d = sqrt(rsq) - radsum;
                      if (!(d < rupture_of_volume(p, radius[i], radius[j], vq * quantum))) {
                        const LiquidShares r = rupture_shares((quanta_t) vq, tag[i], tag[j]);
                        mig_field(i, MIG_RETURN) += (double) r.i;
                        if (jown) mig_field(j, MIG_RETURN) += (double) r.j;
                        moved += jown ? vq : 0.5 * vq;
                        vq = 0.0;
                        touch = 0;
                        return;
                      }
                    }
                    mig_field(i, MIG_NOTHER) += 1.0;
                    if (jown) mig_field(j, MIG_NOTHER) += 1.0;
                  } else if (!touch && contact) {
                    mig_field(i, MIG_NFORM) += 1.0;
                    if (jown) mig_field(j, MIG_NFORM) += 1.0;
                  } else if (touch && !contact) {
                    touch = 0;    // a dry contact opened: the next contact may form a bridge
                  }
                });
  return moved;
}

// each owned grain: its film with what came back, then its offers (the spread first, what is left of
// the film for the forming bridges)
void PairWetHertzMindlin::migration_offers()
{
  double *const film = atom->dvector[film_index];
  for (int i = 0; i < atom->nlocal; i++) {
    const quanta_t back = (quanta_t) mig_field(i, MIG_RETURN);
    const quanta_t f = to_quanta(film[i], quantum) + back;
    const quanta_t nother = (quanta_t) mig_field(i, MIG_NOTHER);
    const quanta_t nform = (quanta_t) mig_field(i, MIG_NFORM);
    const quanta_t so = spread_offer(spread_pool(back, mig_spread), nother);
    const quanta_t fo = nform > 0 ? formation_offer(f - so * nother, nform, mig_draw) : 0;
    film[i] = to_volume(f, quantum);
    mig_field(i, MIG_SPREAD) = (double) so;
    mig_field(i, MIG_FORM) = (double) fo;
  }
}

// pass 2: the surviving bridges take their spread, the forming ones their share of both offers;
// what each grain gave is summed. Returns the liquid drawn (quanta)
double PairWetHertzMindlin::migration_formations()
{
  const quanta_t vminq = to_quanta(mig_vmin, quantum);
  auto limits = [&](const Param &p) {
    return MigrationParams{vminq, to_quanta(p.volume, quantum), mig_draw, mig_spread};
  };
  double moved = 0.0;
  each_wet_pair(list, atom, domain, force->special_lj, force->newton_pair, param, mig.data(),
                fix_history, nhist,
                [&](int i, int j, bool jown, const Param &p, int &touch, double &vq, double rsq,
                    double radsum) {
                  LiquidShares s{0, 0};
                  if (touch && vq > 0.0) {
                    if (!(mig_spread > 0.0)) return;
                    s = spread_shares((quanta_t) vq, (quanta_t) mig_field(i, MIG_SPREAD),
                                      (quanta_t) mig_field(j, MIG_SPREAD), limits(p));
                    vq += (double) (s.i + s.j);
                  } else if (!touch && rsq < radsum * radsum) {
                    s = formation_shares((quanta_t) mig_field(i, MIG_FORM),
                                         (quanta_t) mig_field(j, MIG_FORM), limits(p));
                    vq = (double) (s.i + s.j);
                    touch = TOUCH_FORMED;    // with or without a bridge: a contact now
                  }
                  mig_field(i, MIG_TAKEN) += (double) s.i;
                  if (jown) mig_field(j, MIG_TAKEN) += (double) s.j;
                  moved += (jown ? 1.0 : 0.5) * (double) (s.i + s.j);
                });
  return moved;
}

/* ----------------------------------------------------------------------
   the step's per-atom fields to and from the ghosts
------------------------------------------------------------------------- */

int PairWetHertzMindlin::pack_forward_comm(int n, int *list_, double *buf, int pbc_flag, int *pbc)
{
  const int first = COMM_FIRST[mig_comm], size = COMM_SIZE[mig_comm];
  // the positions go unshifted, the periodic image of the copy sent as integers (a triclinic box's
  // tilts follow the images of b and c: pbc[5] = pbc[1], pbc[4] = pbc[3] = pbc[2])
  const bool image = mig_comm == COMM_POSITIONS && pbc_flag;
  int m = 0;
  for (int k = 0; k < n; k++) {
    for (int c = 0; c < size; c++) buf[m++] = mig[(std::size_t) MIG_N * list_[k] + first + c];
    if (image)
      for (int c = 0; c < 3; c++) buf[m - 3 + c] += pbc[c];
  }
  return m;
}

void PairWetHertzMindlin::unpack_forward_comm(int n, int first_atom, double *buf)
{
  const int first = COMM_FIRST[mig_comm], size = COMM_SIZE[mig_comm];
  int m = 0;
  for (int i = first_atom; i < first_atom + n; i++)
    for (int c = 0; c < size; c++) mig[(std::size_t) MIG_N * i + first + c] = buf[m++];
}

int PairWetHertzMindlin::pack_reverse_comm(int n, int first_atom, double *buf)
{
  const int first = COMM_FIRST[mig_comm], size = COMM_SIZE[mig_comm];
  int m = 0;
  for (int i = first_atom; i < first_atom + n; i++)
    for (int c = 0; c < size; c++) buf[m++] = mig[(std::size_t) MIG_N * i + first + c];
  return m;
}

void PairWetHertzMindlin::unpack_reverse_comm(int n, int *list_, double *buf)
{
  const int first = COMM_FIRST[mig_comm], size = COMM_SIZE[mig_comm];
  int m = 0;
  for (int k = 0; k < n; k++)
    for (int c = 0; c < size; c++) mig[(std::size_t) MIG_N * list_[k] + first + c] += buf[m++];
}

/* ----------------------------------------------------------------------
   extract("liquid"), collective: total, film and bridge liquid (exact integer sums of quanta), the
   mean and variance of the films over the grains, and the liquid moved since the pair was set up
------------------------------------------------------------------------- */

void PairWetHertzMindlin::migration_totals()
{
  for (double &l : liquid) l = 0.0;
  MPI_Allreduce(&mig_moved, &liquid[5], 1, MPI_DOUBLE, MPI_SUM, world);
  if (!migration || film_index < 0 || !fix_history || !list) return;
  const double *film = atom->dvector[film_index];
  bigint all[3] = {0, 0, 0};    // film and bridge quanta, bridges
  double mom[2] = {0.0, 0.0}, momall[2] = {0.0, 0.0};
  for (int i = 0; i < atom->nlocal; i++) {
    mom[0] += film[i];
    mom[1] += film[i] * film[i];
  }
  liquid_quanta(all);
  MPI_Allreduce(mom, momall, 2, MPI_DOUBLE, MPI_SUM, world);
  const double n = (double) atom->natoms;
  liquid[1] = to_volume(all[0], quantum);
  liquid[2] = to_volume(all[1], quantum);
  liquid[0] = to_volume(all[0] + all[1], quantum);
  liquid[3] = n > 0.0 ? momall[0] / n : 0.0;
  liquid[4] = n > 0.0 ? momall[1] / n - liquid[3] * liquid[3] : 0.0;
  liquid[6] = mig_outside;
}

// the film and bridge liquid of all ranks, in quanta, and the bridges holding liquid (collective;
// the pair's list is current): all[0..2]. With newton off a pair with a ghost is listed on two
// ranks, with the same volume: counted half on each (in doubled counts, exact)
void PairWetHertzMindlin::liquid_quanta(bigint *all)
{
  const double *film = atom->dvector[film_index];
  const int nlocal = atom->nlocal;
  const bool newton = force->newton_pair;
  bigint local[3] = {0, 0, 0};
  for (int i = 0; i < nlocal; i++) local[0] += to_quanta(film[i], quantum);
  for_each_listed_pair(list, atom->x, force->special_lj,
                       [&](int i, int j, int jj, double, double, double, double) {
                         const auto v = (bigint) fix_history->firstvalue[i][nhist * jj + NHIST];
                         const bigint twice = newton || j < nlocal ? 2 : 1;
                         local[1] += twice * v;
                         if (v > 0) local[2] += twice;
                       });
  MPI_Allreduce(local, all, 3, MPI_LMP_BIGINT, MPI_SUM, world);
  all[1] /= 2;
  all[2] /= 2;
}

/* ----------------------------------------------------------------------
   liquid that left or came in other than by migration, at the set-up of each run (before its first
   migration step): the films of atoms deleted (delete_atoms) or lost since the last set-up, films
   set between runs. Counted from the total of the last set-up (film + bridge liquid is conserved
   exactly in between); the first set-up of the pair only takes its total
------------------------------------------------------------------------- */

void PairWetHertzMindlin::migration_outside()
{
  bigint all[3];
  liquid_quanta(all);
  const bigint total = all[0] + all[1];
  if (mig_total >= 0) mig_outside += to_volume(total - mig_total, quantum);
  mig_total = total;
}

/* ----------------------------------------------------------------------
   a bridge of owned atom i whose partner is gone (deleted or lost: the history fix finds it at a
   neighbour list build, FixNeighHistoryWet::post_neighbor): its liquid vq (quanta) goes to i's film,
   not out of the scene with the history. Each copy of the bridge is on the rank of its grain (newton
   on: both grains keep every pair's history; off: each its own copy), so only the survivor books it
------------------------------------------------------------------------- */

void PairWetHertzMindlin::partner_lost(int i, double vq)
{
  if (!migration || film_index < 0 || !(vq > 0.0)) return;
  double *film = atom->dvector[film_index];
  film[i] = to_volume(to_quanta(film[i], quantum) + (quanta_t) vq, quantum);
}
