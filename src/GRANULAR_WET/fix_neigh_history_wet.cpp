/* ----------------------------------------------------------------------
   GRANULAR_WET: fix NEIGH_HISTORY/WET (GPL-2.0, as LAMMPS).

   FixNeighHistory keeps the history twice: per neighbour-list entry (what
   the pair updates every step) and per atom (partner IDs and values, what
   moves with the atoms and goes into restart files); pre_exchange() copies
   the first into the second, through the neighbour list of the last build.
   That list is valid until the next comm->exchange()/borders(). Its
   write_restart() repacks unconditionally, but the write_restart command
   wraps the atoms, exchanges them and rebuilds the ghosts first: between
   runs the repack reads the old list with the new ghost indices, drops the
   history of pairs whose partner crossed a periodic boundary (or another
   rank's boundary) since the last build, or hands it to another pair, in
   the file and in the session that goes on. Between runs the per-atom
   arrays are already exact (post_run packed them, read_restart filled
   them), so this fix repacks at write_restart only when the per-neighbour
   values have moved on since the last pack, which happens only inside a
   run (restart every N), where no exchange came between.
------------------------------------------------------------------------- */

#include "fix_neigh_history_wet.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"
#include "my_page.h"
#include "pair_wet_hertz_mindlin.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

FixNeighHistoryWet::FixNeighHistoryWet(LAMMPS *lmp, int narg, char **arg) :
    FixNeighHistory(lmp, narg, arg), is_packed(true), owner(nullptr)
{
  // read_restart matches per-atom fix data by ID and style: the stock style name keeps the files
  // of this fix and those of stock FixNeighHistory (the same layout) readable by either
  delete[] style;
  style = utils::strdup("NEIGH_HISTORY");
  stores_ids = 1;    // reset_atoms id refuses to renumber the atoms under it

  memory->grow(owner, atom->nmax, "neigh_history/wet:owner");
  for (int i = 0; i < atom->nlocal; i++) owner[i] = atom->tag[i];
}

/* ---------------------------------------------------------------------- */

FixNeighHistoryWet::~FixNeighHistoryWet()
{
  if (copymode) return;
  memory->destroy(owner);
}

/* ---------------------------------------------------------------------- */

void FixNeighHistoryWet::init()
{
  FixNeighHistory::init();
  check_ids();
}

/* ----------------------------------------------------------------------
   a run or minimisation starts: from its first force evaluation on, the
   per-neighbour values are ahead of the per-atom arrays (also with run pre
   no, which rebuilds no list)
------------------------------------------------------------------------- */

void FixNeighHistoryWet::setup(int)
{
  is_packed = false;
}

void FixNeighHistoryWet::min_setup(int)
{
  is_packed = false;
}

/* ---------------------------------------------------------------------- */

void FixNeighHistoryWet::pre_exchange()
{
  pack();
  is_packed = true;
}

/* ----------------------------------------------------------------------
   per-neighbour values refilled from the per-atom arrays: the next force
   evaluation moves them on
------------------------------------------------------------------------- */

void FixNeighHistoryWet::post_neighbor()
{
  give_back_lost_bridges();
  FixNeighHistory::post_neighbor();
  is_packed = false;
}

/* ----------------------------------------------------------------------
   with liquid migration: the bridges (history value NHIST > 0) whose partner
   is no longer among this rank's atoms and ghosts, now that the ghosts are
   rebuilt, were left by a deleted or lost atom (a bridge holds only within
   the pair's cutoff, inside the ghost shell): the base post_neighbor() would
   drop them, their liquid with them; it goes to the surviving grain's film
------------------------------------------------------------------------- */

void FixNeighHistoryWet::give_back_lost_bridges()
{
  auto *wet = dynamic_cast<PairWetHertzMindlin *>(pair);
  if (!wet || !wet->migrating() || npartner == nullptr) return;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < npartner[i]; m++) {
      const double vq = valuepartner[i][dnum * m + PairWetHertzMindlin::NHIST];
      if (vq > 0.0 && atom->map(partner[i][m]) < 0) {
        wet->partner_lost(i, vq);
        valuepartner[i][dnum * m + PairWetHertzMindlin::NHIST] = 0.0;
      }
    }
}

/* ---------------------------------------------------------------------- */

void FixNeighHistoryWet::pack()
{
  FixNeighHistory::pre_exchange();
  maxexchange += 1;    // the owner ID of each migrating atom
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) owner[i] = atom->tag[i];
}

/* ----------------------------------------------------------------------
   the history names partners by atom ID: renumbered atoms (delete_atoms
   compress yes, its default) would take over other atoms' contacts and
   bridges. Refused; created atoms (owner 0) carry no history yet.
------------------------------------------------------------------------- */

void FixNeighHistoryWet::check_ids()
{
  int mine[2] = {0, 0}, all[2];
  const tagint *tag = atom->tag;
  for (int i = 0; i < atom->nlocal; i++) {
    if (npartner[i] > 0) mine[0] = 1;
    if (owner[i] != 0 && owner[i] != tag[i]) mine[1] = 1;
  }
  MPI_Allreduce(mine, all, 2, MPI_INT, MPI_MAX, world);
  if (all[0] && all[1])
    error->all(FLERR,
               "Pair wet/hertz/mindlin: atom IDs changed (delete_atoms compress yes?) since the "
               "contact and bridge histories, which name partners by ID, were stored, so a run or "
               "write_restart would hand them to other atoms: delete atoms with delete_atoms ... "
               "compress no");
}

/* ----------------------------------------------------------------------
   between runs the per-atom arrays are the history (the write_restart
   command has exchanged them with the atoms): write them as they are;
   within a run repack them from the list, which is current there
------------------------------------------------------------------------- */

void FixNeighHistoryWet::write_restart(FILE *fp)
{
  check_ids();
  if (is_packed) {
    if (comm->me == 0) {
      int size = 0;
      fwrite(&size, sizeof(int), 1, fp);
    }
  } else {
    FixNeighHistory::write_restart(fp);
    is_packed = false;    // the run goes on moving the per-neighbour values
  }
}

/* ---------------------------------------------------------------------- */

void FixNeighHistoryWet::unpack_restart(int nlocal, int nth)
{
  // the record: its size, the partner count, per partner its ID and its values. A file written
  // without rolling or twisting has NHIST (4) values per contact; a scene with them (pair_coeff
  // rolling/twisting given after read_restart) reads those and starts the rolling and twisting
  // springs of the contacts from zero (their values follow the tangential ones). Fewer values of
  // this scene than of the file: refused, not misread
  const double *extra = atom->extra[nlocal];
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[m]);
  const int size = static_cast<int>(extra[m]), np = static_cast<int>(extra[m + 1]);
  const int dfile = np > 0 ? (size - 2) / np - 1 : dnum;
  if (np < 0 || (np > 0 && (size - 2) % np != 0) || dfile > dnum || dfile < 1)
    error->one(FLERR,
               "Fix {}: the restart file's contact histories have {} values per contact, this "
               "scene {}: the pair's rolling or twisting keywords were removed after the file was "
               "written, or the file is corrupt",
               style, dfile, dnum);
  if (dfile == dnum) {
    FixNeighHistory::unpack_restart(nlocal, nth);
  } else {
    if (ipage_atom == nullptr) allocate_pages();
    m += 2;
    npartner[nlocal] = np;
    maxpartner = MAX(maxpartner, np);
    partner[nlocal] = ipage_atom->get(np);
    valuepartner[nlocal] = dpage_atom->get(dnum * np);
    for (int n = 0; n < np; n++) {
      partner[nlocal][n] = static_cast<tagint>(ubuf(extra[m++]).i);
      double *v = &valuepartner[nlocal][dnum * n];
      for (int k = 0; k < dnum; k++) v[k] = k < dfile ? extra[m + k] : 0.0;
      m += dfile;
    }
  }
  owner[nlocal] = atom->tag[nlocal];
  is_packed = true;
}

/* ---------------------------------------------------------------------- */

void FixNeighHistoryWet::grow_arrays(int nmax)
{
  FixNeighHistory::grow_arrays(nmax);
  memory->grow(owner, nmax, "neigh_history/wet:owner");
}

void FixNeighHistoryWet::copy_arrays(int i, int j, int delflag)
{
  FixNeighHistory::copy_arrays(i, j, delflag);
  owner[j] = owner[i];
}

void FixNeighHistoryWet::set_arrays(int i)
{
  FixNeighHistory::set_arrays(i);
  owner[i] = 0;
}

int FixNeighHistoryWet::pack_exchange(int i, double *buf)
{
  int m = FixNeighHistory::pack_exchange(i, buf);
  buf[m++] = ubuf(owner[i]).d;
  return m;
}

int FixNeighHistoryWet::unpack_exchange(int nlocal, double *buf)
{
  int m = FixNeighHistory::unpack_exchange(nlocal, buf);
  owner[nlocal] = (tagint) ubuf(buf[m++]).i;
  return m;
}

double FixNeighHistoryWet::memory_usage()
{
  return FixNeighHistory::memory_usage() + (double) atom->nmax * sizeof(tagint);
}
