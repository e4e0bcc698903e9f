// Run on 4 ranks: an example's initial state and first 1000 steps are the same on 1 rank and on 4
// ranks split in x, in y and in z; neighbor multi and fix pour give on 4 ranks what they give on 1.
#include "lmp_session.h"
#include "scenes.h"

#include "atom.h"
#include "force.h"
#include "library.h"
#include "pair.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <gmock/gmock.h>
#include <sstream>
#include <unistd.h>
#include <vector>

using namespace gwtest;

namespace {

// an example script as the test runs it: without its `plugin load` (the session has loaded the plugin
// built here), and, when `stop` is given, up to the first line starting with it, which is replaced
// by `run steps`
std::string example(const std::string &path, const std::string &stop = "", int steps = 0)
{
  std::ifstream in(source_dir() + "/examples/" + path);
  std::string line, out;
  while (std::getline(in, line)) {
    if (line.rfind("plugin load", 0) == 0) continue;
    if (!stop.empty() && line.rfind(stop, 0) == 0)
      return out + fmt::format("run {} post no\n", steps);
    out += line + "\n";
  }
  return stop.empty() ? out : "";    // "": the script has changed, `stop` was not found
}

// per-grain state by atom ID (1..N): x, v, omega (3 each) and radius, on world rank 0
struct State {
  std::vector<double> x, v, w, r;
};

// the script run on the first nranks ranks with `processors grid`, after the variables `vars`
State run_example(int nranks, const std::string &grid, const std::string &vars,
                  const std::string &script)
{
  MPI_Comm comm = first_ranks(nranks);
  State st;
  {
    Session s(comm);
    if (s.lmp) {
      const std::string file = fmt::format("/tmp/gw_wf_mpi_{}.in", getppid());
      int me;
      MPI_Comm_rank(comm, &me);
      if (me == 0) std::ofstream(file) << script;
      MPI_Barrier(comm);
      s.cmds("processors " + grid + "\n" + vars);
      s.cmd("include " + file);
      const int natoms = (int) s.lmp->atom->natoms;
      st.x.resize(3 * natoms);
      st.v.resize(3 * natoms);
      st.w.resize(3 * natoms);
      st.r.resize(natoms);
      lammps_gather_atoms(s.lmp, "x", 1, 3, st.x.data());
      lammps_gather_atoms(s.lmp, "v", 1, 3, st.v.data());
      lammps_gather_atoms(s.lmp, "omega", 1, 3, st.w.data());
      lammps_gather_atoms(s.lmp, "radius", 1, 1, st.r.data());
      MPI_Barrier(comm);
      if (me == 0) std::remove(file.c_str());
    }
  }
  if (comm != MPI_COMM_NULL) MPI_Comm_free(&comm);
  return st;    // world rank 0 is in every group
}

double max_diff(const std::vector<double> &a, const std::vector<double> &b)
{
  if (a.size() != b.size() || a.empty()) return HUGE_VAL;
  double d = 0.0;
  for (size_t k = 0; k < a.size(); k++) d = std::max(d, std::fabs(a[k] - b[k]));
  return d;
}

double largest(const std::vector<double> &a)
{
  double m = 0.0;
  for (double v : a) m = std::max(m, std::fabs(v));
  return m;
}

int world_rank()
{
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  return me;
}

}    // namespace

// the flow-curve point's packing (create_atoms random, diameters) and its first 1000 steps of
// preparation (fix sigma22/ly compresses the loose packing under shear): the same on any grid
TEST(WorkflowsMPI, FlowPointIsTheSameOnAnyProcessorGrid)
{
  const std::string script = example("flow_curves/in.flow_point", "run ${nprep}", 1000);
  ASSERT_FALSE(script.empty());
  const std::string vars =
      "variable N index 1000\nvariable Pstar index 2.0\nvariable I index 0.01\n";
  const State ref = run_example(1, "1 1 1", vars, script);
  for (const char *grid : {"4 1 1", "1 4 1", "1 1 4"}) {
    const State s = run_example(4, grid, vars, script);
    if (world_rank() != 0) continue;
    ASSERT_EQ(s.r.size(), 1000u) << grid;
    EXPECT_EQ(max_diff(ref.r, s.r), 0.0) << grid;    // the same diameters, grain by grain
    EXPECT_LT(max_diff(ref.x, s.x), 1e-10) << grid;
    EXPECT_LT(max_diff(ref.v, s.v), 1e-10 * largest(ref.v)) << grid;
    EXPECT_GT(largest(ref.v), 0.0);
    std::printf("[ flow_point %s ] max |dx| %.3g, max |dv| %.3g after 1000 steps\n", grid,
                max_diff(ref.x, s.x), max_diff(ref.v, s.v));
  }
}

// the sheared wet box (dense, contacts and bridges from the start): its first 1000 steps
TEST(WorkflowsMPI, WetShearBoxIsTheSameOnAnyProcessorGrid)
{
  const std::string script = example("wet_shear_box/in.wet_shear_box");
  const std::string vars = "variable nrun index 1000\n";
  const State ref = run_example(1, "1 1 1", vars, script);
  for (const char *grid : {"4 1 1", "1 4 1", "1 1 4"}) {
    const State s = run_example(4, grid, vars, script);
    if (world_rank() != 0) continue;
    ASSERT_EQ(s.r.size(), 1372u) << grid;
    EXPECT_EQ(max_diff(ref.r, s.r), 0.0) << grid;
    // to round-off: the sums of forces run in another order on another grid
    EXPECT_LT(max_diff(ref.x, s.x), 1e-10) << grid;
    EXPECT_LT(max_diff(ref.v, s.v), 1e-9 * largest(ref.v)) << grid;
    EXPECT_LT(max_diff(ref.w, s.w), 1e-9 * largest(ref.w)) << grid;
    EXPECT_GT(largest(ref.w), 0.0);    // friction made the grains roll
    std::printf(
        "[ wet_shear_box %s ] max |dx| %.3g, max |dv| %.3g, max |domega| %.3g after 1000 steps\n",
        grid, max_diff(ref.x, s.x), max_diff(ref.v, s.v), max_diff(ref.w, s.w));
  }
}
