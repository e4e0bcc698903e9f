// Run on 4 ranks: write_restart with atoms that crossed rank and periodic boundaries since the last
// neighbour list build. The writer, a session that never writes and the reader of the file (all on 4
// ranks, newton on and off) hold the same flagged pairs and history values, and step the next 1000
// steps alike (tests/lammps/test_write_restart_history.cpp on one rank).
#include "history_probe.h"
#include "scenes.h"

using namespace gwtest;

TEST(WriteRestartHistoryMPI, DenseWet)
{
  expect_write_changes_nothing_newton_on_off("dense wet");
}

TEST(WriteRestartHistoryMPI, DenseWetWithViscosity)
{
  expect_write_changes_nothing_newton_on_off("dense viscous");
}

TEST(WriteRestartHistoryMPI, DenseDry)
{
  expect_write_changes_nothing_newton_on_off("dense dry");
}

TEST(WriteRestartHistoryMPI, LooseWet)
{
  expect_write_changes_nothing_newton_on_off("loose wet");
}

// the last run without set-up and end, then two files in a row
TEST(WriteRestartHistoryMPI, AfterRunPreNoPostNoTwice)
{
  Case k = dense("off", wet_coeffs());
  k.before.push_back("run 150 pre no post no");
  const std::string file = restart_file("twice");
  expect_write_changes_nothing(k, "after run pre no post no", "",
                               "write_restart " + file + "\nwrite_restart " + file, file);
}
