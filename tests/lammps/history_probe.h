// What a session holds of the contact and bridge history of pair wet/hertz/mindlin, gathered over its
// ranks: every flagged neighbour pair with its history values (seen from the lower atom ID), and every
// atom's position, force and torque. Shared by the restart tests on one and on four ranks.
#ifndef GRANULAR_WET_TEST_HISTORY_PROBE_H
#define GRANULAR_WET_TEST_HISTORY_PROBE_H

#include "lmp_session.h"
#include "scenes.h"

#include "atom.h"
#include "domain.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "neigh_list.h"
#include "pair.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <gmock/gmock.h>
#include <map>
#include <set>
#include <stdexcept>
#include <unistd.h>
#include <vector>

namespace gwtest {

// one flagged pair: IDs (lower first) and its history values as seen from the lower ID
struct PairHistory {
  double a, b;
  std::vector<double> v;
  bool operator<(const PairHistory &o) const
  {
    return a != o.a ? a < o.a : b != o.b ? b < o.b : v < o.v;
  }
  bool operator==(const PairHistory &o) const { return a == o.a && b == o.b && v == o.v; }
};

// all ranks' rows of n doubles each, on every rank
inline std::vector<double> gather_rows(const std::vector<double> &mine, MPI_Comm comm)
{
  int nranks;
  MPI_Comm_size(comm, &nranks);
  int count = (int) mine.size();
  std::vector<int> counts(nranks), displs(nranks, 0);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  for (int r = 1; r < nranks; r++) displs[r] = displs[r - 1] + counts[r - 1];
  std::vector<double> all(displs[nranks - 1] + counts[nranks - 1]);
  MPI_Allgatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), displs.data(),
                 MPI_DOUBLE, comm);
  return all;
}

// the flagged pairs of the history fix after a run 0 (whose set-up rebuilds the list from the per-atom
// history, as the next run would, and leaves the history as it is), sorted; newton off lists a pair of
// an owned and a ghost atom on both ranks, so it appears twice
inline std::vector<PairHistory> history_of(Session &s, const char *fix_id = "NEIGH_HISTORY_WHM")
{
  s.cmd("run 0 post no");
  auto *lmp = s.lmp;
  auto *fix = dynamic_cast<LAMMPS_NS::FixNeighHistory *>(lmp->modify->get_fix_by_id(fix_id));
  if (!fix) throw std::runtime_error("no history fix");
  LAMMPS_NS::Pair *pair = lmp->force->pair;
  LAMMPS_NS::NeighList *list = pair->list;
  const int dnum = fix->get_dnum();
  const auto *tag = lmp->atom->tag;
  const int *type = lmp->atom->type;
  std::vector<double> mine, flipped(dnum);
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      if (!fix->firstflag[i][jj]) continue;
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      double *v = &fix->firstvalue[i][dnum * jj];
      if (tag[i] < tag[j]) {
        mine.insert(mine.end(), {(double) tag[i], (double) tag[j]});
        mine.insert(mine.end(), v, v + dnum);
      } else {
        pair->transfer_history(v, flipped.data(), type[i], type[j]);
        mine.insert(mine.end(), {(double) tag[j], (double) tag[i]});
        mine.insert(mine.end(), flipped.begin(), flipped.end());
      }
    }
  }
  const auto all = gather_rows(mine, lmp->world);
  std::vector<PairHistory> h;
  for (size_t k = 0; k < all.size(); k += 2 + dnum)
    h.push_back(
        {all[k], all[k + 1], std::vector<double>(all.begin() + k + 2, all.begin() + k + 2 + dnum)});
  std::sort(h.begin(), h.end());
  return h;
}

// liquid migration: the films (per-atom vector d_film of a fix property/atom) of every atom by ID in
// quanta of q, on every rank
inline std::map<long, long long> films_of(Session &s, double q, const char *name = "film")
{
  auto *a = s.lmp->atom;
  int flag, cols;
  const int index = a->find_custom(name, flag, cols);
  if (index < 0) throw std::runtime_error("no film vector");
  std::vector<double> mine;
  for (int i = 0; i < a->nlocal; i++)
    mine.insert(mine.end(), {(double) a->tag[i], std::round(a->dvector[index][i] / q)});
  const auto all = gather_rows(mine, s.lmp->world);
  std::map<long, long long> m;
  for (size_t k = 0; k < all.size(); k += 2) m[(long) all[k]] = (long long) all[k + 1];
  return m;
}

// what deleting the atoms of a group should do with liquid migration (history value `slot` the
// bridge's volume in quanta of q): the films of the atoms that stay, each with the bridges it had to
// atoms of the group added; the liquid that leaves (the group's films and the bridges within it); the
// number of bridges between the group and the rest
struct DeletionForecast {
  std::map<long, long long> films;
  long long gone = 0;
  int crossing = 0;
};
inline DeletionForecast forecast_deletion(Session &s, const std::string &group, int slot, double q)
{
  auto h = history_of(s);    // (its run 0 first: the films below are those of this history)
  // newton off: a pair with a ghost twice, one volume (its tangential values may differ in the last bit)
  h.erase(std::unique(h.begin(), h.end(),
                      [slot](const PairHistory &x, const PairHistory &y) {
                        return x.a == y.a && x.b == y.b && x.v[slot] == y.v[slot];
                      }),
          h.end());
  auto *a = s.lmp->atom;
  std::vector<double> mine;
  const int bit = 1 << s.lmp->group->find(group);
  for (int i = 0; i < a->nlocal; i++)
    if (a->mask[i] & bit) mine.push_back((double) a->tag[i]);
  const auto ids = gather_rows(mine, s.lmp->world);
  const std::set<long> in(ids.begin(), ids.end());
  DeletionForecast f;
  f.films = films_of(s, q);
  for (const auto &p : h) {
    const auto v = (long long) p.v[slot];
    const bool ga = in.count((long) p.a), gb = in.count((long) p.b);
    if (v <= 0) continue;
    if (ga && gb) f.gone += v;
    if (ga != gb) {
      f.films[(long) (ga ? p.b : p.a)] += v;
      f.crossing++;
    }
  }
  for (long t : in) {
    f.gone += f.films.at(t);
    f.films.erase(t);
  }
  return f;
}

// unwrapped position, force and torque of every atom by ID, on every rank
inline std::map<long, std::array<double, 9>> atoms_of(Session &s)
{
  auto *a = s.lmp->atom;
  std::vector<double> mine;
  for (int i = 0; i < a->nlocal; i++) {
    mine.push_back((double) a->tag[i]);
    double xu[3];
    s.lmp->domain->unmap(a->x[i], a->image[i], xu);
    for (double c : xu) mine.push_back(c);
    for (int k = 0; k < 3; k++) mine.push_back(a->f[i][k]);
    for (int k = 0; k < 3; k++) mine.push_back(a->torque[i][k]);
  }
  const auto all = gather_rows(mine, s.lmp->world);
  std::map<long, std::array<double, 9>> m;
  for (size_t k = 0; k < all.size(); k += 10) {
    std::array<double, 9> r;
    std::copy(all.begin() + k + 1, all.begin() + k + 10, r.begin());
    m[(long) all[k]] = r;
  }
  return m;
}

// largest difference of positions, and of forces and torques relative to the largest force and torque
struct AtomDiff {
  double dx = 0.0, df = 0.0, dt = 0.0;
};
inline AtomDiff diff_atoms(const std::map<long, std::array<double, 9>> &ref,
                           const std::map<long, std::array<double, 9>> &got)
{
  AtomDiff d;
  double fmax = 0.0, tmax = 0.0;
  for (const auto &[tag, r] : ref) {
    const auto it = got.find(tag);
    if (it == got.end()) return {HUGE_VAL, HUGE_VAL, HUGE_VAL};
    for (int k = 0; k < 3; k++) {
      d.dx = std::max(d.dx, std::fabs(it->second[k] - r[k]));
      d.df = std::max(d.df, std::fabs(it->second[3 + k] - r[3 + k]));
      d.dt = std::max(d.dt, std::fabs(it->second[6 + k] - r[6 + k]));
      fmax = std::max(fmax, std::fabs(r[3 + k]));
      tmax = std::max(tmax, std::fabs(r[6 + k]));
    }
  }
  if (got.size() != ref.size()) return {HUGE_VAL, HUGE_VAL, HUGE_VAL};
  d.df /= fmax > 0.0 ? fmax : 1.0;
  d.dt /= tmax > 0.0 ? tmax : 1.0;
  return d;
}

// ---------------- the comparison of a writer, a session that never writes, and a reader

// pairs of `a` that `b` lacks: no pair of the same IDs there, or none whose values agree with it to `rel`
// of the largest magnitude of each value in `a` (the sessions compared step alike up to round-off: their
// boxes and wrapped positions differ in the last bits, which grows over a few hundred steps)
inline int missing_from(const std::vector<PairHistory> &a, const std::vector<PairHistory> &b,
                        double rel = 1e-9)
{
  if (a.empty()) return 0;
  std::vector<double> scale(a.front().v.size(), 0.0);
  for (const auto &p : a)
    for (size_t k = 0; k < p.v.size(); k++) scale[k] = std::max(scale[k], std::fabs(p.v[k]));
  int missing = 0;
  for (const auto &p : a) {
    auto lo = std::lower_bound(b.begin(), b.end(), PairHistory{p.a, p.b, {}});
    bool found = false;
    for (auto it = lo; it != b.end() && it->a == p.a && it->b == p.b && !found; ++it) {
      found = true;
      for (size_t k = 0; k < p.v.size(); k++)
        if (std::fabs(it->v[k] - p.v[k]) > rel * scale[k]) found = false;
    }
    if (!found) missing++;
  }
  return missing;
}

// pairs of distinct IDs
inline size_t distinct_pairs(const std::vector<PairHistory> &h)
{
  size_t n = 0;
  for (size_t k = 0; k < h.size(); k++)
    if (k == 0 || h[k].a != h[k - 1].a || h[k].b != h[k - 1].b) n++;
  return n;
}

inline const char *SHEAR =
    "fix 1 all nve/sphere\nfix 2 all deform 1 xy erate 0.5 remap v flip yes\nthermo 1000000\n";
// compression along y (by 12 % in 2000 steps) and shear, by fix deform (not fix sigma22/ly: the
// write_restart command wraps atoms with fix deform's rates of a 0-step run, which leaves out the rate
// of L_y that fix sigma22/ly sets for the next run's wrapping, so a writer's atoms that crossed the y
// boundary since the last list build would keep another v_y than those of a session that never writes)
inline const char *COMPRESS =
    "neighbor 0.2 bin\nfix def all deform 1 y erate -0.6 xy erate 0.2 remap v flip yes\n"
    "fix nve all nve/sphere\nthermo 1000000\n";

struct Case {
  std::string newton;    // on or off, also for the reader
  std::string scene;     // atoms, pair and coefficients
  std::string fixes;     // the run's fixes and neighbour skin (again after read_restart)
  std::vector<std::string> before;    // commands run in A and B before A writes
};

// a dense sheared packing of 500 grains (5^3 fcc cells), shaken so that bridges outlive their contacts
inline Case dense(const std::string &newton, const std::string &coeffs)
{
  const int n = 5;
  return {newton,
          "newton " + newton + "\n" + dense_box(n, n, n) + coeffs,
          SHEAR,
          {"run 300 post no", "velocity all scale 2.0", "run 100 post no"}};
}

// 1000 grains at rest at Phi 0.39, compressed under shear: a few contacts and bridges
inline Case loose(const std::string &newton, const std::string &coeffs)
{
  return {newton,
          "newton " + newton + "\n" + loose_scene() + "timestep 1e-4\n" + coeffs,
          COMPRESS,
          {"run 2000 post no"}};
}

struct Counts {
  double contacts, bridges, open;
};
inline Counts counts_of(Session &s)
{
  s.cmd("run 0 post no");
  int dim;
  auto *c = (double *) s.lmp->force->pair->extract("bridge_counts", dim);
  Counts n{};
  MPI_Allreduce(c, &n, 3, MPI_DOUBLE, MPI_SUM, s.lmp->world);
  return n;
}

inline std::string restart_file(const std::string &what)
{
  long pid = getpid();    // rank 0's, the same name on every rank
  MPI_Bcast(&pid, 1, MPI_LONG, 0, MPI_COMM_WORLD);
  return fmt::format("/tmp/gw_wrh_{}_{}.restart", what, pid);
}

// A and B run `before` (A its last command as `a_last` if given), A writes `file` (by write_restart, or by
// the commands `write`), C reads it. Then A, B and C hold the same flagged pairs and history values and
// the same contacts and bridges, and step the next 1000 steps alike: C as A, and A as B unless
// `a_steps_as_b` is false (when A's write came inside a run, see FromRunEveryAndTwice)
inline void expect_write_changes_nothing(const Case &k, const std::string &what,
                                         const std::string &a_last = "",
                                         const std::string &write = "", std::string file = "",
                                         bool a_steps_as_b = true)
{
  if (file.empty()) file = restart_file("case");
  Session a, b;
  a.cmds(k.scene + k.fixes);
  b.cmds(k.scene + k.fixes);
  for (size_t n = 0; n < k.before.size(); n++) {
    a.cmds(n + 1 == k.before.size() && !a_last.empty() ? a_last : k.before[n]);
    b.cmds(k.before[n]);
  }
  if (write.empty())
    a.cmd("write_restart " + file);
  else
    a.cmds(write);
  Session c;
  c.cmd("newton " + k.newton);
  c.cmd("read_restart " + file);
  c.cmds("atom_modify sort 0 0\n" + k.fixes);

  const auto hb = history_of(b), ha = history_of(a), hc = history_of(c);
  const Counts nb = counts_of(b), na = counts_of(a), nc = counts_of(c);
  ASSERT_GT(nb.contacts, 20.0) << what << ": nothing to compare";
  if (getenv("GW_TEST_VERBOSE"))
    fprintf(stderr, "%s: %zu flagged pairs, %g contacts, %g bridges, %g open\n", what.c_str(),
            hb.size(), nb.contacts, nb.bridges, nb.open);
  EXPECT_EQ(na.contacts, nb.contacts) << what;
  EXPECT_EQ(na.bridges, nb.bridges) << what << ": the writer's own bridges";
  EXPECT_EQ(na.open, nb.open) << what;
  EXPECT_EQ(nc.bridges, nb.bridges) << what << ": the bridges in the file";
  EXPECT_EQ(nc.open, nb.open) << what;
  // (newton off: a pair of atoms on two ranks is listed on both, and the reader's ranks may split the
  // box another way, so the reader's pairs are counted once each)
  EXPECT_EQ(ha.size(), hb.size()) << what << ": the writer's flagged pairs";
  EXPECT_EQ(distinct_pairs(hc), distinct_pairs(hb)) << what << ": the flagged pairs in the file";
  EXPECT_EQ(missing_from(hb, ha), 0)
      << what << ": pairs of " << hb.size() << " lost or changed by the writer";
  EXPECT_EQ(missing_from(ha, hb), 0) << what << ": pairs the writer made up";
  EXPECT_EQ(missing_from(hb, hc), 0)
      << what << ": pairs of " << hb.size() << " lost or changed in the file";
  EXPECT_EQ(missing_from(hc, hb), 0) << what << ": pairs the file made up";

  // the next 1000 steps
  for (int chunk : {10, 990}) {
    for (Session *s : {&a, &b, &c}) s->cmd(fmt::format("run {} post no", chunk));
    const auto ra = atoms_of(a);
    const AtomDiff dab = diff_atoms(atoms_of(b), ra), dca = diff_atoms(ra, atoms_of(c));
    if (a_steps_as_b) {
      EXPECT_LT(dab.dx, 1e-10) << what << ", the writer after " << chunk;
      EXPECT_LT(dab.df, 1e-8) << what << ", the writer after " << chunk;
      EXPECT_LT(dab.dt, 1e-8) << what << ", the writer after " << chunk;
    }
    EXPECT_LT(dca.dx, 1e-10) << what << ", the reader after " << chunk;
    EXPECT_LT(dca.df, 1e-8) << what << ", the reader after " << chunk;
    EXPECT_LT(dca.dt, 1e-8) << what << ", the reader after " << chunk;
  }
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Barrier(MPI_COMM_WORLD);
  if (me == 0) std::remove(file.c_str());
}

// the scenes both the one- and the four-rank tests check, newton on and off
inline const char *const VISCOUS = "viscosity 0.05 hmin 2e-3 visc_t yes";
inline void expect_write_changes_nothing_newton_on_off(const std::string &scene)
{
  for (const std::string newton : {"on", "off"}) {
    const Case k = scene == "dense wet" ? dense(newton, wet_coeffs())
        : scene == "dense viscous"      ? dense(newton, wet_coeffs(VISCOUS))
        : scene == "dense dry"          ? dense(newton, dry_coeffs())
                                        : loose(newton, wet_coeffs());
    expect_write_changes_nothing(k, scene + ", newton " + newton);
  }
}

}    // namespace gwtest

#endif
