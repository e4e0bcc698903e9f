// Run on 4 ranks: the same scene on 1, 2 and 4 ranks (sub-communicators of MPI_COMM_WORLD) gives
// the same totals (forces, torques, virial, bridge counts), and a restart written on 4 ranks
// continues on 1 rank.
#include "lmp_session.h"
#include "scenes.h"

#include "atom.h"
#include "force.h"
#include "liquid_migration.h"
#include "pair.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <gmock/gmock.h>
#include <sstream>
#include <unistd.h>
#include <vector>

using namespace gwtest;

namespace {

constexpr int NQ = 9;
const char *NAMES[NQ] = {"sum f^2", "sum torque^2", "pxx",     "pyy",         "pxy",
                         "ke",      "contacts",     "bridges", "open bridges"};

const char *OBSERVE =
    "compute tq all property/atom tqx tqy tqz\n"
    "variable f2 atom fx^2+fy^2+fz^2\nvariable t2 atom c_tq[1]^2+c_tq[2]^2+c_tq[3]^2\n"
    "compute sf all reduce sum v_f2 v_t2\ncompute p all pressure NULL pair\n"
    "thermo_style custom step c_sf[1] c_sf[2] c_p[1] c_p[2] c_p[4] ke\nthermo_modify norm no\n";

std::array<double, NQ> totals(Session &s)
{
  std::array<double, NQ> q{};
  if (!s.lmp) return q;
  s.cmd("run 0 post no");
  const char *ex[6] = {"c_sf[1]", "c_sf[2]", "c_p[1]", "c_p[2]", "c_p[4]", "ke"};
  for (int k = 0; k < 6; k++) q[k] = s.eval(ex[k]);
  int dim;
  // (stock pair granular has no counts: zeros)
  double none[3] = {0.0, 0.0, 0.0};
  auto *c = (double *) s.lmp->force->pair->extract("bridge_counts", dim);
  MPI_Allreduce(c ? c : none, &q[6], 3, MPI_DOUBLE, MPI_SUM, s.lmp->world);
  return q;
}

// the bridges with lubrication, normal and tangential
const std::string VISCOUS = wet_coeffs("viscosity 0.05 visc_t yes");

std::array<double, NQ> run_on(int nranks, const std::string &newton, int steps,
                              const std::string &coeffs = wet_coeffs())
{
  MPI_Comm comm = first_ranks(nranks);
  std::array<double, NQ> q{};
  {
    Session s(comm);
    if (s.lmp) {
      s.cmds("newton " + newton + "\n" + dense_box(6, 6, 6) + coeffs +
             "fix 1 all nve/sphere\nfix 2 all deform 1 xy erate 0.5 remap v flip yes\n" + OBSERVE);
      s.cmd(fmt::format("run {} post no", steps));
      q = totals(s);
    }
  }
  if (comm != MPI_COMM_NULL) MPI_Comm_free(&comm);
  MPI_Bcast(q.data(), NQ, MPI_DOUBLE, 0, MPI_COMM_WORLD);    // world rank 0 is in every group
  return q;
}

void expect_same(const std::array<double, NQ> &a, const std::array<double, NQ> &b,
                 const std::string &what)
{
  for (int k = 0; k < NQ; k++) {
    if (k >= 6)
      EXPECT_EQ(a[k], b[k]) << what << ": " << NAMES[k];
    else
      EXPECT_NEAR(a[k], b[k], 1e-9 * std::fabs(a[k]) + 1e-12) << what << ": " << NAMES[k];
  }
}

}    // namespace

TEST(PairMPI, SameTotalsOn1_2_4RanksNewtonOnAndOff)
{
  const int nsteps = 150;
  const auto ref = run_on(1, "on", nsteps);
  EXPECT_GT(ref[7], 0.0);
  EXPECT_GT(ref[8], 0.0) << "no bridge beyond contact in the scene";
  for (int n : {2, 4})
    expect_same(ref, run_on(n, "on", nsteps), fmt::format("{} ranks, newton on", n));
  for (int n : {1, 2, 4})
    expect_same(ref, run_on(n, "off", nsteps), fmt::format("{} ranks, newton off", n));
}

TEST(PairMPI, SameTotalsOn1_2_4RanksNewtonOnAndOffWithViscosity)
{
  const int nsteps = 150;
  const auto ref = run_on(1, "on", nsteps, VISCOUS);
  EXPECT_GT(ref[8], 0.0) << "no bridge beyond contact in the scene";
  // the lubrication changes the totals: the comparison sees it
  EXPECT_GT(std::fabs(ref[2] - run_on(1, "on", nsteps)[2]), 1e-6 * std::fabs(ref[2]));
  for (int n : {2, 4})
    expect_same(ref, run_on(n, "on", nsteps, VISCOUS), fmt::format("{} ranks, newton on", n));
  for (int n : {1, 2, 4})
    expect_same(ref, run_on(n, "off", nsteps, VISCOUS), fmt::format("{} ranks, newton off", n));
}

// the dissipation tallies (pair_style dissipation yes, compute pair's vector: normal damping, tangential
// contact, capillary hysteresis, lubrication) summed over the ranks are the same on 1, 2 and 4 ranks,
// newton on and off: a pair with a ghost is booked half on each of its ranks without newton
TEST(PairMPI, SameDissipationOn1_2_4RanksNewtonOnAndOff)
{
  auto tallies = [](int nranks, const std::string &newton) {
    MPI_Comm comm = first_ranks(nranks);
    std::array<double, 4> d{};
    {
      Session s(comm);
      if (s.lmp) {
        s.cmds("newton " + newton + "\n" + dense_box(6, 6, 6) +
               "pair_style wet/hertz/mindlin dissipation yes\n"
               "pair_coeff * * 1e5 0.3 0.3 0.2 gamma 1.0 volume 1e-3 viscosity 0.05 visc_t yes "
               "damp_t 0.5\n"
               "fix 1 all nve/sphere\nfix 2 all deform 1 xy erate 0.5 remap v flip yes\n"
               "compute dis all pair wet/hertz/mindlin\nthermo_style custom step c_dis[1]\nrun 150 "
               "post no\n");
        for (int k = 0; k < 4; k++) d[k] = s.eval(fmt::format("c_dis[{}]", k + 1));
      }
    }
    if (comm != MPI_COMM_NULL) MPI_Comm_free(&comm);
    MPI_Bcast(d.data(), 4, MPI_DOUBLE, 0, MPI_COMM_WORLD);
    return d;
  };
  const auto ref = tallies(1, "on");
  for (int k = 0; k < 4; k++) EXPECT_GT(ref[k], 0.0) << "tally " << k + 1;
  for (const char *newton : {"on", "off"})
    for (int n : {1, 2, 4}) {
      const auto d = tallies(n, newton);
      for (int k = 0; k < 4; k++)
        EXPECT_NEAR(d[k], ref[k], 1e-9 * ref[k])
            << n << " ranks, newton " << newton << ", tally " << k + 1;
    }
}

// rolling sds and twisting marshall with the bridges: their histories move with the grains between
// ranks (migration, flips, newton on and off) as the tangential one
const std::string ROLLING = wet_coeffs("rolling sds 2e4 5.0 0.05 twisting marshall damp_t 0.5");

TEST(PairMPI, SameTotalsOn1_2_4RanksNewtonOnAndOffWithRolling)
{
  const int nsteps = 150;
  const auto ref = run_on(1, "on", nsteps, ROLLING);
  EXPECT_GT(ref[8], 0.0) << "no bridge beyond contact in the scene";
  // the rolling and twisting torques change the totals: the comparison sees them
  EXPECT_GT(std::fabs(ref[1] - run_on(1, "on", nsteps)[1]), 1e-3 * std::fabs(ref[1]));
  for (int n : {2, 4})
    expect_same(ref, run_on(n, "on", nsteps, ROLLING), fmt::format("{} ranks, newton on", n));
  for (int n : {1, 2, 4})
    expect_same(ref, run_on(n, "off", nsteps, ROLLING), fmt::format("{} ranks, newton off", n));
}

// the dry limit with rolling sds and twisting sds equals stock pair granular's on 4 ranks, newton
// on and off, within one neighbour list (test_pair_dense.cpp: at a rebuild stock flips the sign of
// a pair's rolling and twisting history when its storage moves to the other grain)
TEST(PairMPI, RollingTwistingMatchStockGranularOn4Ranks)
{
  const std::string rt = " rolling sds 2e4 5.0 0.05 twisting sds 200 0.5 0.05";
  const std::string once = "neighbor 0.4 bin\nneigh_modify delay 0 every 1000 check no\n";
  const std::string stock = "pair_style granular\npair_coeff * * hertz/material 1e5 0.5 0.3 "
                            "tangential mindlin_rescale NULL 0.5 0.3 damping tsuji limit_damping" +
      rt + "\n" + once;
  // tsuji damping of e = 0.5 is zeta = 0.2264 / sqrt(6) of ours (test_pair_dense.cpp)
  const double zeta = (1.2728 - 4.2783 * 0.5 + 11.087 * 0.25 - 22.348 * 0.125 + 27.467 * 0.0625 -
                       18.022 * 0.03125 + 4.8218 * 0.015625) /
      std::sqrt(6.0);
  const std::string ours =
      fmt::format("pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.3 {:.17g} damp_t 0.5{}\n",
                  zeta, rt) +
      once;
  // the totals at the run's last step (its thermo output), without the set-up of another run (a
  // rebuild)
  auto last_step = [](const std::string &newton, const std::string &coeffs) {
    std::array<double, 5> q{};
    Session s(MPI_COMM_WORLD);
    s.cmds("newton " + newton + "\n" + dense_box(6, 6, 6) + coeffs +
           "fix 1 all nve/sphere\nfix 2 all deform 1 xy erate 0.5 remap v\n" + OBSERVE);
    s.cmd("run 100 post no");
    const char *ex[5] = {"c_sf[1]", "c_sf[2]", "c_p[1]", "c_p[2]", "c_p[4]"};
    for (int k = 0; k < 5; k++) q[k] = s.eval(ex[k]);
    return q;
  };
  for (const char *newton : {"on", "off"}) {
    const auto a = last_step(newton, stock), b = last_step(newton, ours);
    EXPECT_GT(a[1], 0.0);
    for (int k = 0; k < 5; k++)
      EXPECT_NEAR(a[k], b[k], 1e-8 * std::fabs(a[k])) << "newton " << newton << ": " << NAMES[k];
  }
}

void restart_4_to_1(const std::string &coeffs);

// the rolling and twisting coefficients and histories are in the restart file
TEST(PairMPI, RestartWrittenOn4ContinuesOn1WithRolling)
{
  restart_4_to_1(ROLLING);
}

TEST(PairMPI, RestartWrittenOn4ContinuesOn1)
{
  restart_4_to_1(wet_coeffs());
}

// the viscosity keywords are in the restart file: read_restart alone continues the lubricated run
TEST(PairMPI, RestartWrittenOn4ContinuesOn1WithViscosity)
{
  restart_4_to_1(VISCOUS);
}

void restart_4_to_1(const std::string &coeffs)
{
  const std::string file = "/tmp/gw_mpi_restart.bin";
  std::array<double, NQ> ref{}, got{};
  {
    Session s(MPI_COMM_WORLD);
    s.cmds(dense_box(6, 6, 6) + coeffs +
           "fix 1 all nve/sphere\nfix 2 all deform 1 xy erate 0.5 remap v flip yes\n" + OBSERVE);
    s.cmd("run 100 post no");
    s.cmd("write_restart " + file);
    s.cmds("fix 1 all nve/sphere\nfix 2 all deform 1 xy erate 0.5 remap v flip yes\n");
    s.cmd("run 20 post no");
    ref = totals(s);
  }
  MPI_Comm one = first_ranks(1);
  {
    Session s(one);
    if (s.lmp) {
      s.cmd("read_restart " + file);
      s.cmds(
          std::string("fix 1 all nve/sphere\nfix 2 all deform 1 xy erate 0.5 remap v flip yes\n") +
          OBSERVE);
      s.cmd("run 20 post no");
      got = totals(s);
    }
  }
  if (one != MPI_COMM_NULL) MPI_Comm_free(&one);
  MPI_Bcast(got.data(), NQ, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  expect_same(ref, got, "restart 4 -> 1 ranks");
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me == 0) std::remove(file.c_str());
}

// The in-run time-step check (a collective scan every 100 steps) and fix flow/stats's start-of-run check of
// its output file (a broadcast) on 4 ranks: no rank waits for another, the warning and the error reach rank 0.
// A dense packing, 300 steps at its dt (no warning), then dt = 1e-3 without init (run pre no): the in-run
// check at the first step of that run warns.
TEST(PairMPI, InRunTimestepCheckAndOutputCheckOnFourRanks)
{
  Session s;
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  // rank 0 writes the log; the name is rank 0's (its pid)
  std::string name = fmt::format("/tmp/gw_mpi_dtcheck_{}.log", getpid());
  MPI_Bcast(&name[0], (int) name.size(), MPI_CHAR, 0, MPI_COMM_WORLD);
  auto log_text = [&]() {
    std::ifstream in(name);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  };
  s.cmds(dense_box(4, 4, 4) + wet_coeffs() + "fix 1 all nve/sphere\n");
  s.cmd("log " + name);
  s.cmd("run 300 post no");
  s.cmd("log none");
  if (me == 0) EXPECT_THAT(log_text(), ::testing::Not(::testing::HasSubstr("exceeds")));
  s.cmd("timestep 1e-3");
  s.cmd("log " + name);
  s.cmd("run 20 pre no post no");
  s.cmd("log none");
  if (me == 0) {
    EXPECT_THAT(
        log_text(),
        ::testing::ContainsRegex("at step 301, timestep 0.001 exceeds 0.05 of the shortest"));
    std::remove(name.c_str());
  }
  s.cmd("variable x equal step");
  s.cmd("fix st all flow/stats 1 10 v_x file /tmp/gw_no_such_dir_mpi/est.txt");
  EXPECT_LMP_ERROR(s, "run 10", "cannot write /tmp/gw_no_such_dir_mpi/est.txt.tmp");
}

// liquid migration on 1, 2 and 4 ranks, newton on and off: a sheared, shaken wet packing whose
// bridges form and break, grains migrating between ranks, the box flipped; film + bridge liquid the
// same to the quantum at every check on every rank count, and the films, atom by atom, the same on
// all rank counts and with either newton (a checksum of the integer counts: the rules do not depend
// on the order of the pairs or on the ranks, and with newton off the two copies of a pair across
// ranks decide alike). Each run writes a restart file in its middle (restart every 200 steps): the
// files of 4 ranks (newton on and off), read on 1 and 2 ranks with the other newton setting too and
// continued, give the same films. The scene is read from a data file so that its atom IDs (films are
// set by ID, and an odd quantum goes to the smaller ID) do not depend on the number of ranks, as
// create_atoms's do
TEST(PairMPI, LiquidMigrationConservedAndTheSameOn1_2_4RanksNewtonOnAndOff)
{
  const double q = GranularWet::liquid_quantum(1e-3);
  const std::string data = data_file_of("migration_mpi", dense_box(6, 6, 6) + dry_coeffs());
  int pid = getpid();    // rank 0's: the restart files' names on every rank
  MPI_Bcast(&pid, 1, MPI_INT, 0, MPI_COMM_WORLD);
  const std::string shear = "fix 1 all nve/sphere\n"
                            "fix 2 all deform 1 xy erate 1.0 remap v flip yes\nthermo 1000000\n";
  auto restart_of = [&](int nranks, const std::string &newton) {
    return fmt::format("/tmp/gw_migration_mpi_{}_{}_{}.restart", pid, nranks, newton);
  };
  // the run on nranks (from the data file, or continued from the restart file `from`): totals at
  // each check; returns the checksum of the films, the moved liquid, the bridge liquid
  auto run = [&](int nranks, const std::string &newton, std::vector<double> &totals,
                 const std::string &from = "") {
    MPI_Comm comm = first_ranks(nranks);
    double out[3] = {0.0, 0.0, 0.0};
    {
      Session s(comm);
      if (s.lmp) {
        auto check = [&]() {
          int dim;
          const auto *l = (const double *) s.lmp->force->pair->extract("liquid", dim);
          totals.push_back(l[0]);
          out[1] = l[5];
          out[2] = l[2];
        };
        if (from.empty()) {
          s.cmds("newton " + newton +
                 "\nunits lj\natom_style sphere\natom_modify map array sort 0 0\n"
                 "comm_modify vel yes\nread_data " +
                 data + "\ntimestep 1e-4\n" + migration_coeffs() + shear);
          s.cmd("run 0 post no");
          s.cmd("velocity all scale 3.0");
          s.cmd("restart 200 " + restart_of(nranks, newton));
          for (int chunk = 0; chunk < 4; chunk++) {
            check();
            s.cmd("run 100 post no");
          }
        } else {
          s.cmds("newton " + newton + "\nread_restart " + from +
                 "\npair_style wet/hertz/mindlin migration d_film draw 0.5 spread 0.5\n"
                 "fix liquid all property/atom d_film\n" +
                 shear);
          s.cmd("run 0 post no");    // the pair's list and history set up
          for (int chunk = 0; chunk < 2; chunk++) {
            check();
            s.cmd("run 100 post no");
          }
        }
        check();
        int flag, cols;
        const int index = s.lmp->atom->find_custom("film", flag, cols);
        // sum of n (2 tag + 1) modulo 2^64: independent of the order of the atoms
        std::uint64_t sum = 0, all = 0;
        for (int i = 0; i < s.lmp->atom->nlocal; i++)
          sum += (std::uint64_t) GranularWet::to_quanta(s.lmp->atom->dvector[index][i], q) *
              (2 * (std::uint64_t) s.lmp->atom->tag[i] + 1);
        MPI_Allreduce(&sum, &all, 1, MPI_UINT64_T, MPI_SUM, comm);
        out[0] = (double) (all % (std::uint64_t(1) << 52));
      }
    }
    if (comm != MPI_COMM_NULL) MPI_Comm_free(&comm);
    MPI_Bcast(out, 3, MPI_DOUBLE, 0, MPI_COMM_WORLD);
    return std::array<double, 3>{out[0], out[1], out[2]};
  };
  std::vector<double> t1;
  const auto r1 = run(1, "on", t1);
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  auto expect_same = [&](const std::array<double, 3> &r, const std::vector<double> &t,
                         const std::string &what) {
    if (me != 0) return;    // the totals were read on world rank 0, which takes part in each run
    for (double v : t) EXPECT_EQ(v, t1.front()) << what;
    EXPECT_EQ(r[0], r1[0]) << "films on " << what;
    EXPECT_EQ(r[2], r1[2]) << "bridge liquid on " << what;
  };
  if (me == 0) {
    for (double v : t1) EXPECT_EQ(v, t1.front());
    EXPECT_GT(r1[1], r1[2]) << "less liquid moved than the bridges hold: too few ruptures to test";
  }
  for (int n : {1, 2, 4})
    for (const char *newton : {"on", "off"}) {
      if (n == 1 && std::string(newton) == "on") continue;
      std::vector<double> t;
      expect_same(run(n, newton, t), t, fmt::format("{} ranks, newton {}", n, newton));
    }
  for (const char *written : {"on", "off"})
    for (int n : {1, 2})
      for (const char *newton : {"on", "off"}) {
        std::vector<double> t;
        const auto r = run(n, newton, t, restart_of(4, written) + ".200");
        expect_same(r, t,
                    fmt::format("{} ranks, newton {}, from the restart of 4 ranks, newton {}", n,
                                newton, written));
      }
  MPI_Barrier(MPI_COMM_WORLD);
  if (me == 0) {
    std::remove(data.c_str());
    for (int n : {1, 2, 4})
      for (const char *newton : {"on", "off"})
        for (const char *step : {".200", ".400"})
          std::remove((restart_of(n, newton) + step).c_str());
  }
}
