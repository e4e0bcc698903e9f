// write_restart / read_restart with live bridges: the run after read_restart continues the uninterrupted one.
#include "lmp_session.h"
#include "scenes.h"

#include "atom.h"
#include "compute.h"
#include "modify.h"
#include "force.h"
#include "pair.h"

#include <gmock/gmock.h>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <map>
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

const char *RUN = "fix 1 all nve/sphere\nfix 2 all deform 1 xy erate 0.5 remap v flip yes\nthermo 1000000\n";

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

TEST(PairRestart, RunAfterReadRestartContinues) { run_after_read_restart_continues(wet_coeffs()); }

// viscosity, h_min and visc_t come back from the restart file (lost, the forces would differ at once)
TEST(PairRestart, RunAfterReadRestartContinuesWithViscosity)
{
  run_after_read_restart_continues(wet_coeffs("viscosity 0.05 hmin 2e-3 visc_t yes"));
}

// write_data writes the viscosity keywords; read back, the forces of a run 0 are those of the original
TEST(PairRestart, WriteDataKeepsViscosity)
{
  const std::string file = fmt::format("/tmp/gw_data_{}.data", getpid());
  const std::string header = "units lj\natom_style sphere\natom_modify map array sort 0 0\ncomm_modify vel yes\n"
                             "pair_style wet/hertz/mindlin\n";
  Session a;
  a.cmds(dense_box(3, 3, 3) + wet_coeffs("viscosity 0.05 hmin 2e-3 visc_t yes"));
  a.cmd("run 0 post no");
  a.cmd("write_data " + file);
  {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_THAT(text.str(), ::testing::HasSubstr("viscosity 0.050000000000000003 visc_t yes hmin 0.002"));
  }
  Session b, c;
  b.cmds(header + "read_data " + file + "\nrun 0 post no\n");
  // the same data without the viscosity keywords must give other forces (the comparison can fail)
  c.cmds(header + "read_data " + file + "\npair_coeff * * 1e5 0.3 0.3 0.2 gamma 1.0 volume 1e-3\nrun 0 post no\n");
  const auto ref = state(a), got = state(b), dry = state(c);
  double df = 0.0, ddry = 0.0, fmax = 0.0;
  for (const auto &[tag, r] : ref)
    for (int k = 3; k < 6; k++) {
      df = std::max(df, std::fabs(got.at(tag)[k] - r[k]));
      ddry = std::max(ddry, std::fabs(dry.at(tag)[k] - r[k]));
      fmax = std::max(fmax, std::fabs(r[k]));
    }
  EXPECT_LT(df / fmax, 1e-12);
  EXPECT_GT(ddry / fmax, 1e-6);
  std::remove(file.c_str());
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
  const Counts without = count_bridges(b);
  EXPECT_GT(with.open, 0);
  EXPECT_EQ(without.open, 0);
  std::remove(file.c_str());
}
