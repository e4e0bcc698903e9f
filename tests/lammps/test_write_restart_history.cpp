// write_restart at any moment: the file holds exactly the contact and bridge histories of the session that
// wrote it, and that session goes on as if it had written nothing. Each case runs the same input in a
// writer (A) and in a session that never writes (B), and reads A's file in a third (C): the flagged
// pairs and every history value of A and C equal B's, and so do the positions, forces and torques of
// the next 1000 steps.
#include "history_probe.h"
#include "scenes.h"

#include "update.h"

#include <cstdio>
#include <gmock/gmock.h>
#include <unistd.h>

using namespace gwtest;

TEST(WriteRestartHistory, DenseWet)
{
  expect_write_changes_nothing_newton_on_off("dense wet");
}

TEST(WriteRestartHistory, DenseWetWithViscosity)
{
  expect_write_changes_nothing_newton_on_off("dense viscous");
}

TEST(WriteRestartHistory, DenseDry)
{
  expect_write_changes_nothing_newton_on_off("dense dry");
}

TEST(WriteRestartHistory, LooseWet)
{
  expect_write_changes_nothing_newton_on_off("loose wet");
}

TEST(WriteRestartHistory, LooseDry)
{
  expect_write_changes_nothing(loose("on", dry_coeffs()), "loose dry");
}

// the last run without set-up and without its end (run ... pre no post no)
TEST(WriteRestartHistory, AfterRunPreNoPostNo)
{
  Case k = dense("on", wet_coeffs());
  k.before.push_back("run 150 pre no post no");
  expect_write_changes_nothing(k, "after run pre no post no");
}

// write_restart among the commands of run every, and twice in a row. Inside a run, write_restart wraps the
// atoms that crossed the sheared boundary with fix deform's rate of the run; the next run 0 of a session
// that did not write wraps them with a rate of 0 (fix deform sets no rate for a run of 0 steps), which
// changes their velocity: the writer then steps as its reader, not as that session
TEST(WriteRestartHistory, FromRunEveryAndTwice)
{
  Case k = dense("on", wet_coeffs());
  const std::string file = restart_file("every");
  k.before.back() = "run 100 post no every 50 NULL";
  expect_write_changes_nothing(k, "in run every",
                               "run 100 post no every 50 \"write_restart " + file + "\"",
                               "write_restart " + file + "\nwrite_restart " + file, file, false);
}

// a periodic restart inside a run (restart N): written between two neighbour list builds, the file holds
// the history of that step, which B has at the end of a run that stops there
TEST(WriteRestartHistory, PeriodicRestartInsideRun)
{
  const std::string base = restart_file("periodic");
  Session a, b;
  const Case k = dense("on", wet_coeffs());
  a.cmds(k.scene + k.fixes);
  b.cmds(k.scene + k.fixes);
  a.cmd("run 300 post no");
  b.cmd("run 300 post no");
  a.cmd("restart 33 " + base + ".*");
  a.cmd("run 100 post no");    // files at steps 330, 363, 396
  b.cmd("run 63 post no");
  Session c;
  c.cmd("read_restart " + base + ".363");
  const auto hb = history_of(b), hc = history_of(c);
  ASSERT_GT(hb.size(), 0u);
  EXPECT_EQ(hc.size(), hb.size());
  EXPECT_EQ(missing_from(hb, hc), 0);
  EXPECT_EQ(missing_from(hc, hb), 0);
  for (int step : {330, 363, 396}) std::remove(fmt::format("{}.{}", base, step).c_str());
}

// delete_atoms renumbers the atoms by default (compress yes): a history naming the old IDs would go to
// other atoms, so the next run and write_restart refuse; with compress no the history of the remaining
// atoms is kept and written exactly
TEST(WriteRestartHistory, AfterDeleteAtoms)
{
  const Case k = dense("on", wet_coeffs());
  const std::string del = "region gone block INF INF INF 2.0 INF INF\ndelete_atoms region gone";
  {
    Session a;
    a.cmds(k.scene + k.fixes);
    for (const auto &c : k.before) a.cmd(c);
    a.cmds(del + " compress yes");
    EXPECT_LMP_ERROR(
        a, "write_restart " + restart_file("deleted"),
        "atom IDs changed .* a run or write_restart would hand them to other atoms: delete "
        "atoms with delete_atoms ... compress no");
    EXPECT_LMP_ERROR(a, "run 10", "atom IDs changed .* a run or write_restart would hand them");
    std::remove(restart_file("deleted").c_str());
  }
  Case kept = k;
  kept.before.push_back(del + " compress no");
  expect_write_changes_nothing(kept, "after delete_atoms compress no");
}

// reset_atoms id refuses to renumber atoms under the history
TEST(WriteRestartHistory, ResetAtomsIdRefused)
{
  Session a;
  const Case k = dense("on", wet_coeffs());
  a.cmds(k.scene + k.fixes + "run 10 post no\n");
  EXPECT_LMP_ERROR(a, "reset_atoms id",
                   "Cannot use reset_atoms id with a fix NEIGH_HISTORY storing atom IDs");
}

namespace {
// the per-atom partner counts of the stock history fix, read through a member pointer
struct PartnerCount : LAMMPS_NS::FixNeighHistory {
  static long total(LAMMPS_NS::Fix *f, int nlocal)
  {
    int *LAMMPS_NS::FixNeighHistory::*np = &PartnerCount::npartner;
    auto *h = dynamic_cast<LAMMPS_NS::FixNeighHistory *>(f);
    long n = 0;
    for (int i = 0; i < nlocal; i++) n += (h->*np)[i];
    return n;
  }
};
}    // namespace

// restart files written before this fix (history fix NEIGH_HISTORY_WHM of style NEIGH_HISTORY) restore
// their bridges: a committed campaign point, whose stored partners come back as flagged pairs (those
// the old write_restart attached to atoms out of reach excepted)
TEST(WriteRestartHistory, ReadsCommittedRestartFile)
{
  Session c;
  c.cmd("read_restart " + source_dir() +
        "/examples/flow_curves/results/campaign/I0.03_P2/point.restart");
  c.cmd("comm_modify vel yes");
  c.lmp->init();    // the pair creates its history fix, which takes the file's per-atom data
  auto *fix = c.lmp->modify->get_fix_by_id("NEIGH_HISTORY_WHM");
  ASSERT_NE(fix, nullptr);
  EXPECT_STREQ(fix->style, "NEIGH_HISTORY");
  // newton on: each stored pair is a partner of both its atoms
  const long stored = PartnerCount::total(fix, c.lmp->atom->nlocal);
  const auto h = history_of(c);
  const Counts n = counts_of(c);
  EXPECT_GT(stored, 4000);
  EXPECT_GT((double) h.size() * 2, 0.97 * stored);
  EXPECT_LE((long) h.size() * 2, stored);
  EXPECT_GT(n.open, 100.0) << "bridges beyond contact restored";
}

// write_restart right after read_restart, before any run (the pair creates its history fix in the
// write_restart's init, from the file's per-atom data, and no neighbour list exists yet)
TEST(WriteRestartHistory, RightAfterReadRestart)
{
  const std::string first = restart_file("first"), second = restart_file("second");
  const Case k = dense("on", wet_coeffs());
  {
    Session a;
    a.cmds(k.scene + k.fixes);
    for (const auto &c : k.before) a.cmd(c);
    a.cmd("write_restart " + first);
  }
  Session b, c;
  b.cmd("read_restart " + first);
  b.cmd("write_restart " + second);
  c.cmd("read_restart " + second);
  Session ref;
  ref.cmd("read_restart " + first);
  const auto href = history_of(ref);
  ASSERT_GT(href.size(), 0u);
  EXPECT_TRUE(history_of(b) == href) << "the writer's history";
  EXPECT_TRUE(history_of(c) == href) << "the history in the second file";
  std::remove(first.c_str());
  std::remove(second.c_str());
}
