// Run on 4 ranks: write_restart with atoms that crossed rank and periodic boundaries since the last
// neighbour list build. The writer, a session that never writes and the reader of the file (all on 4
// ranks, newton on and off) hold the same flagged pairs and history values, and step the next 1000
// steps alike (tests/lammps/test_write_restart_history.cpp on one rank).
#include "history_probe.h"
#include "scenes.h"

using namespace gwtest;

namespace {
const std::string VISCOUS = "viscosity 0.05 hmin 2e-3 visc_t yes";

// 500 grains on 4 ranks
Case dense(const std::string &newton, const std::string &coeffs)
{
  return dense_case(newton, coeffs, 5);
}
}    // namespace

TEST(WriteRestartHistoryMPI, DenseWet)
{
  for (const char *newton : {"on", "off"})
    expect_write_changes_nothing(dense(newton, wet_coeffs()),
                                 fmt::format("dense wet, newton {}", newton));
}

TEST(WriteRestartHistoryMPI, DenseWetWithViscosity)
{
  for (const char *newton : {"on", "off"})
    expect_write_changes_nothing(dense(newton, wet_coeffs(VISCOUS)),
                                 fmt::format("dense viscous, newton {}", newton));
}

TEST(WriteRestartHistoryMPI, DenseDry)
{
  for (const char *newton : {"on", "off"})
    expect_write_changes_nothing(dense(newton, dry_coeffs()),
                                 fmt::format("dense dry, newton {}", newton));
}

TEST(WriteRestartHistoryMPI, LooseWet)
{
  for (const char *newton : {"on", "off"})
    expect_write_changes_nothing(loose(newton, wet_coeffs()),
                                 fmt::format("loose wet, newton {}", newton));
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
