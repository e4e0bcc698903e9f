#include "lmp_session.h"

#include "exceptions.h"
#include "force.h"
#include "input.h"
#include "lammpsplugin.h"
#include "modify.h"
#include "variable.h"

#include <cstdio>
#include <cstdlib>
#include <dlfcn.h>
#include <gmock/gmock.h>
#include <unistd.h>

namespace gwtest {

std::string plugin_path()
{
  const char *env = std::getenv("GRANULAR_WET_PLUGIN");
  return env ? env : GRANULAR_WET_PLUGIN;
}

std::string source_dir()
{
  return GRANULAR_WET_SOURCE_DIR;
}

// LAMMPS keeps one process-wide list of loaded plugins and ignores a second `plugin load`, so a
// second LAMMPS instance alive at the same time gets the styles registered here directly
static void register_here(lammpsplugin_t *p, void *ptr)
{
  auto *lmp = static_cast<LAMMPS_NS::LAMMPS *>(ptr);
  const std::string style = p->style;
  if (style == "pair")
    (*lmp->force->pair_map)[p->name] = (LAMMPS_NS::Force::PairCreator) p->creator.v1;
  else if (style == "fix")
    (*lmp->modify->fix_map)[p->name] = (LAMMPS_NS::Modify::FixCreator) p->creator.v2;
  else if (style == "compute")
    (*lmp->modify->compute_map)[p->name] = (LAMMPS_NS::Modify::ComputeCreator) p->creator.v2;
}

static void register_directly(LAMMPS_NS::LAMMPS *lmp)
{
  void *dso = dlopen(plugin_path().c_str(), RTLD_NOW | RTLD_GLOBAL);    // kept open for the process
  if (!dso) throw std::runtime_error(std::string("cannot dlopen the plugin: ") + dlerror());
  auto init = (lammpsplugin_initfunc) dlsym(dso, "lammpsplugin_init");
  if (!init) throw std::runtime_error("plugin has no lammpsplugin_init");
  (*init)(lmp, dso, (void *) &register_here);
}

Session::Session(MPI_Comm comm, bool load_plugin)
{
  if (comm == MPI_COMM_NULL) return;
  const bool verbose = std::getenv("GW_TEST_VERBOSE") != nullptr;
  std::vector<const char *> args = {"gwtest", "-nocite"};
  if (!verbose) {
    args.push_back("-screen");
    args.push_back("none");
    args.push_back("-log");
    args.push_back("none");
  }
  lmp = new LAMMPS_NS::LAMMPS((int) args.size(), (char **) args.data(), comm);
  if (load_plugin) {
    cmd("plugin load " + plugin_path());
    if (lmp->force->pair_map->count("wet/hertz/mindlin") == 0) register_directly(lmp);
  }
}

Session::~Session()
{
  delete lmp;
}

void Session::cmd(const std::string &line)
{
  if (lmp) lmp->input->one(line);
}

// line by line through Input::one, so that errors reach the caller as exceptions
void Session::cmds(const std::string &block)
{
  size_t start = 0;
  while (start < block.size()) {
    size_t end = block.find('\n', start);
    if (end == std::string::npos) end = block.size();
    const std::string line = block.substr(start, end - start);
    if (line.find_first_not_of(" \t") != std::string::npos) cmd(line);
    start = end + 1;
  }
}

double Session::eval(const std::string &expr)
{
  if (!lmp) return 0.0;
  cmd("variable gwtest_eval equal " + expr);
  return lmp->input->variable->compute_equal("v_gwtest_eval");
}

std::string error_of(Session &s, const std::string &block)
{
  try {
    s.cmds(block);
  } catch (LAMMPS_NS::LAMMPSException &e) {
    return e.what();
  }
  return "";
}

std::string data_file_of(const std::string &stem, const std::string &scene)
{
  int pid = getpid();    // rank 0's: the one file name on every rank
  MPI_Bcast(&pid, 1, MPI_INT, 0, MPI_COMM_WORLD);
  const std::string data = "/tmp/gw_" + stem + "_" + std::to_string(pid) + ".data";
  MPI_Comm comm = first_ranks(1);
  {
    Session s(comm);
    if (s.lmp) {
      s.cmds(scene);
      s.cmd("write_data " + data + " nocoeff");
    }
  }
  if (comm != MPI_COMM_NULL) MPI_Comm_free(&comm);
  MPI_Barrier(MPI_COMM_WORLD);
  return data;
}

}    // namespace gwtest

// MPI-aware test main: every LAMMPS test executable shares it
int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleMock(&argc, argv);
  int rank;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
#ifdef GW_TEST_RANKS
  // the MPI tests compare 1, 2 and GW_TEST_RANKS ranks inside: on another world size they would
  // compare less than they claim
  int nranks;
  MPI_Comm_size(MPI_COMM_WORLD, &nranks);
  if (nranks != GW_TEST_RANKS) {
    if (rank == 0)
      fprintf(stderr, "%s: run with mpirun -np %d (not %d)\n", argv[0], GW_TEST_RANKS, nranks);
    MPI_Finalize();
    return 1;
  }
#endif
  // only rank 0 reports, the others still run every test
  if (rank != 0) {
    auto &listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  const int rc = RUN_ALL_TESTS();
  int allrc = 0;
  MPI_Allreduce(&rc, &allrc, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return allrc;
}
