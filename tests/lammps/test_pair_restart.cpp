// write_restart / read_restart with live bridges: the run after read_restart continues the uninterrupted one.
#include "lmp_session.h"
#include "scenes.h"

#include "atom.h"
#include "compute.h"
#include "force.h"
#include "modify.h"
#include "pair.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <gmock/gmock.h>
#include <map>
#include <sstream>
#include <unistd.h>

using namespace gwtest;

namespace {

struct Counts {
  int bridges = 0, open = 0;    // all bridges, and bridges between grains not in contact
};

// counted by the pair style over its own list and history flags, summed over ranks
Counts count_bridges(Session &s)
{
  s.cmd("run 0 post no");
  int dim = 0;
  auto *c = (double *) s.lmp->force->pair->extract("bridge_counts", dim);
  double all[3];
  MPI_Allreduce(c, all, 3, MPI_DOUBLE, MPI_SUM, s.lmp->world);
  Counts n;
  n.bridges = (int) std::lround(all[1]);
  n.open = (int) std::lround(all[2]);
  return n;
}

std::map<int, std::array<double, 6>> state(Session &s)
{
  std::map<int, std::array<double, 6>> m;
  auto *a = s.lmp->atom;
  for (int i = 0; i < a->nlocal; i++)
    m[a->tag[i]] = {a->x[i][0], a->x[i][1], a->x[i][2], a->f[i][0], a->f[i][1], a->f[i][2]};
  return m;
}

const char *RUN =
    "fix 1 all nve/sphere\nfix 2 all deform 1 xy erate 0.5 remap v flip yes\nthermo 1000000\n";

// a sheared wet packing of n^3 fcc cells, then shaken so that some contacts open and their
// bridges live on beyond contact
void sheared_and_shaken(Session &s, int n, int steps, const std::string &coeffs = wet_coeffs())
{
  s.cmds(dense_box(n, n, n) + coeffs + RUN);
  s.cmd(fmt::format("run {} post no", steps));
  s.cmd("velocity all scale 2.0");
  s.cmd("run 100 post no");
}

}    // namespace

static void run_after_read_restart_continues(const std::string &coeffs)
{
  const std::string file = fmt::format("/tmp/gw_restart_{}.bin", getpid());
  Session a;
  sheared_and_shaken(a, 5, 300, coeffs);
  const Counts at_write = count_bridges(a);
  ASSERT_GT(at_write.open, 0) << "no bridge beyond contact: the test would not check their restart";
  a.cmd("write_restart " + file);

  Session b;
  b.cmd("read_restart " + file);
  b.cmd("atom_modify sort 0 0");
  const Counts at_read = count_bridges(b);
  EXPECT_EQ(at_read.bridges, at_write.bridges);
  EXPECT_EQ(at_read.open, at_write.open);
  a.cmds(RUN);
  b.cmds(RUN);
  // the two runs step together: deviations stay at round-off (they would grow chaotically over
  // long runs from the different summation order of a rebuilt neighbour list)
  for (int chunk : {0, 1, 10, 40}) {
    a.cmd(fmt::format("run {} post no", chunk));
    b.cmd(fmt::format("run {} post no", chunk));
    const auto ref = state(a), got = state(b);
    ASSERT_EQ(got.size(), ref.size());
    double dx = 0.0, df = 0.0, fmax = 0.0;
    for (const auto &[tag, r] : ref) {
      const auto &g = got.at(tag);
      for (int k = 0; k < 3; k++) {
        dx = std::max(dx, std::fabs(g[k] - r[k]));
        df = std::max(df, std::fabs(g[3 + k] - r[3 + k]));
        fmax = std::max(fmax, std::fabs(r[3 + k]));
      }
    }
    EXPECT_LT(dx, 1e-12) << "after " << chunk << " more steps";
    EXPECT_LT(df / fmax, 1e-10) << "after " << chunk << " more steps";
  }
  std::remove(file.c_str());
}

TEST(PairRestart, RunAfterReadRestartContinues)
{
  run_after_read_restart_continues(wet_coeffs());
}

// viscosity, h_min and visc_t come back from the restart file (lost, the forces would differ at once)
TEST(PairRestart, RunAfterReadRestartContinuesWithViscosity)
{
  run_after_read_restart_continues(wet_coeffs("viscosity 0.05 hmin 2e-3 visc_t yes"));
}

// the rolling and twisting coefficients and histories come back from a restart file (format 5)
TEST(PairRestart, RunAfterReadRestartContinuesWithRolling)
{
  run_after_read_restart_continues(
      wet_coeffs("rolling sds 2e4 5.0 0.05 twisting sds 200 0.5 0.05 damp_t 0.5"));
  run_after_read_restart_continues(wet_coeffs("rolling sds 2e4 5.0 0.05 twisting marshall"));
}

// write_data writes the rolling and twisting keywords; the data file read back runs
TEST(PairRestart, WriteDataKeepsRolling)
{
  const std::string file = fmt::format("/tmp/gw_data_rolling_{}.data", getpid());
  Session a;
  a.cmds(dense_box(3, 3, 3) + wet_coeffs("rolling sds 2e4 5 0.5 twisting marshall"));
  a.cmd("run 0 post no");
  a.cmd("write_data " + file);
  EXPECT_THAT(file_bytes(file),
              ::testing::HasSubstr("overlap_cap F0 rolling sds 20000 5 0.5 twisting marshall\n"));
  Session b;
  b.cmds("units lj\natom_style sphere\natom_modify map array sort 0 0\ncomm_modify vel yes\n"
         "pair_style wet/hertz/mindlin\nread_data " +
         file + "\ntimestep 1e-4\n");
  EXPECT_EQ(error_of(b, "run 0 post no"), "");
  std::remove(file.c_str());
}

// write_data writes the keywords `extra` as `expect` says; read back, the forces of a run 0 are those of the
// original, and the same data with the default coefficients instead give other forces (the test can fail)
void write_data_keeps(const std::string &extra, const std::string &expect)
{
  const std::string file =
      fmt::format("/tmp/gw_data_{}_{}.data", getpid(), std::hash<std::string>{}(extra));
  const std::string header =
      "units lj\natom_style sphere\natom_modify map array sort 0 0\ncomm_modify vel yes\n"
      "pair_style wet/hertz/mindlin\n";
  Session a;
  a.cmds(dense_box(3, 3, 3) + wet_coeffs(extra));
  a.cmd("run 0 post no");
  a.cmd("write_data " + file);
  EXPECT_THAT(file_bytes(file), ::testing::HasSubstr(expect));
  Session b, c;
  b.cmds(header + "read_data " + file + "\nrun 0 post no\n");
  c.cmds(header + "read_data " + file +
         "\npair_coeff * * 1e5 0.3 0.3 0.2 gamma 1.0 volume 1e-3\nrun 0 post no\n");
  const auto ref = state(a), got = state(b), dflt = state(c);
  double df = 0.0, ddefault = 0.0, fmax = 0.0;
  for (const auto &[tag, r] : ref)
    for (int k = 3; k < 6; k++) {
      df = std::max(df, std::fabs(got.at(tag)[k] - r[k]));
      ddefault = std::max(ddefault, std::fabs(dflt.at(tag)[k] - r[k]));
      fmax = std::max(fmax, std::fabs(r[k]));
    }
  EXPECT_LT(df / fmax, 1e-12);    // positions through the text of the data file
  EXPECT_GT(ddefault / fmax, 1e-6);
  std::remove(file.c_str());
}

TEST(PairRestart, WriteDataKeepsViscosity)
{
  write_data_keeps("viscosity 0.05 hmin 2e-3 visc_t yes",
                   "viscosity 0.050000000000000003 visc_t yes hmin 0.002");
}

// a restart without the bridges would differ: a fresh history (no bridges beyond contact) gives
// other forces at once, which shows the comparison above can fail
TEST(PairRestart, LosingBridgesWouldShow)
{
  const std::string file = fmt::format("/tmp/gw_restart2_{}.bin", getpid());
  Session a;
  sheared_and_shaken(a, 4, 200);
  a.cmd("write_data " + file + " nocoeff");
  const Counts with = count_bridges(a);
  Session b;
  b.cmds("units lj\natom_style sphere\natom_modify map array sort 0 0\ncomm_modify vel yes\n");
  b.cmd("read_data " + file);
  b.cmd("pair_style wet/hertz/mindlin");
  b.cmd("pair_coeff * * 1e5 0.3 0.3 0.2 gamma 1.0 volume 1e-3");
  b.cmd("timestep 1e-4");    // LJ's default 0.005 exceeds the contact time: an error
  const Counts without = count_bridges(b);
  EXPECT_GT(with.open, 0);
  EXPECT_EQ(without.open, 0);
  std::remove(file.c_str());
}

// the model's choices come back from a restart file and from write_data
TEST(PairRestart, RunAfterReadRestartContinuesWithChoices)
{
  run_after_read_restart_continues(wet_coeffs("coulomb total overlap_cap zero"));
}

TEST(PairRestart, WriteDataKeepsChoices)
{
  write_data_keeps("overlap_cap zero", "volume 0.001 theta 0 coulomb contact overlap_cap zero\n");
}

// the capillary law and rupture criterion come back from a restart file (format 5) and from
// write_data
TEST(PairRestart, RunAfterReadRestartContinuesWithLaw)
{
  run_after_read_restart_continues(wet_coeffs("theta 20 law willett rupture willett"));
}

TEST(PairRestart, WriteDataKeepsLaw)
{
  write_data_keeps("law soulie rupture cbrt", "overlap_cap F0 law soulie rupture cbrt\n");
}

// Restart files of the layouts before format 3 (no released version wrote them): format 2 (tag -2,
// the viscosity, no choices), format 1 tagged (-1) and untagged (dt_fraction first; neither viscosity
// nor choices). Made here from a format-3 file by removing what the older layouts lack; reading one is
// an error naming the tag found and the one expected, not a misread
namespace {

// replace the one occurrence of `from` (it must occur exactly once) by `to`
bool replace_once(std::string &bytes, const std::string &from, const std::string &to)
{
  const auto at = bytes.find(from);
  if (at == std::string::npos || bytes.find(from, at + 1) != std::string::npos) return false;
  bytes.replace(at, from.size(), to);
  return true;
}

}    // namespace

TEST(PairRestart, RefusesOlderFormats)
{
  const std::string file = fmt::format("/tmp/gw_restart_old_{}.bin", getpid());
  Session a;
  a.cmds(dense_box(3, 3, 3) + wet_coeffs("") + "velocity all set 0 0 0\n");
  a.cmd("run 0 post no");
  a.cmd("write_restart " + file);
  const std::string v5 = file_bytes(file);
  const std::string lub = dbl(0.0) + dbl(0.0) + int_bytes(0);
  const std::string choices = int_bytes(0) + int_bytes(0);
  const std::string head = dbl(-3.0) + dbl(0.05);
  // formats 3 (no law and rupture, rolling, migration) and 4 (no law, rupture and migration) are read,
  // with the defaults: the same forces as format 5
  std::string v3 = v5, v4 = v5;
  const std::string coeffs = dbl(1e-3) + dbl(0.0) + int_bytes(0);    // volume theta vratio
  // format 5's migration record (none: off, vmin 0, draw 1, spread 0, quantum 0, 4 history values, no
  // film name) follows dt_fraction
  const std::string no_migration =
      dbl(0.0) + dbl(0.0) + dbl(1.0) + dbl(0.0) + dbl(0.0) + dbl(4.0) + int_bytes(0);
  ASSERT_TRUE(replace_once(v3, dbl(-5.0) + dbl(0.05) + no_migration, head));
  ASSERT_TRUE(replace_once(v4, dbl(-5.0) + dbl(0.05) + no_migration, dbl(-4.0) + dbl(0.05)));
  // and after the choices: law and rupture, the rolling and twisting models and coefficients
  std::string rolling = int_bytes(0) + int_bytes(0);
  for (int k = 0; k < 6; k++) rolling += dbl(0.0);
  ASSERT_TRUE(replace_once(v3, coeffs + lub + choices + int_bytes(0) + int_bytes(1) + rolling,
                           coeffs + lub + choices));
  ASSERT_TRUE(replace_once(v4, coeffs + lub + choices + int_bytes(0) + int_bytes(1) + rolling,
                           coeffs + lub + choices + rolling));
  for (const std::string *old : {&v3, &v4}) {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << *old;
    Session b, c;
    b.cmd("read_restart " + file);
    b.cmd("run 0 post no");
    std::ofstream(file, std::ios::binary | std::ios::trunc) << v5;
    c.cmd("read_restart " + file);
    c.cmd("run 0 post no");
    const auto got = state(b), ref = state(c);
    ASSERT_EQ(got.size(), ref.size());
    for (const auto &[tag, r] : ref)
      for (int k = 0; k < 6; k++) EXPECT_EQ(got.at(tag)[k], r[k]) << "atom " << tag;
  }
  std::vector<std::pair<std::string, std::string>> olds;
  std::string v2 = v3, v1 = v3;
  ASSERT_TRUE(replace_once(v2, head, dbl(-2.0) + dbl(0.05)));
  ASSERT_TRUE(replace_once(v2, coeffs + lub + choices, coeffs + lub));
  olds.emplace_back("-2", v2);
  ASSERT_TRUE(replace_once(v1, coeffs + lub + choices, coeffs));
  std::string v0 = v1;
  ASSERT_TRUE(replace_once(v1, head, dbl(-1.0) + dbl(0.05)));
  ASSERT_TRUE(replace_once(v0, head, dbl(0.05)));
  olds.emplace_back("-1", v1);
  olds.emplace_back("0.05", v0);
  for (const auto &[first, bytes] : olds) {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
    Session b;
    EXPECT_THAT(error_of(b, "read_restart " + file),
                ::testing::HasSubstr("Pair wet/hertz/mindlin: restart file starts with " + first +
                                     " where the format tag -5 (or -4, -3) belongs"))
        << "first value " << first;
  }
  std::remove(file.c_str());
}
