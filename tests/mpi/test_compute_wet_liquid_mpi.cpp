// Run on 4 ranks: compute wet/liquid on 1, 2 and 4 ranks (sub-communicators of MPI_COMM_WORLD) of a
// sheared, shaken wet packing with liquid migration gives the same values: the liquid (exact sums of
// quanta) and the bridges holding liquid (each pair counted once) exactly; the films' mean and
// variance, the liquid moved and the moved per unit strain to round-off.
#include "lmp_session.h"
#include "scenes.h"

#include "compute.h"
#include "modify.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <gmock/gmock.h>
#include <unistd.h>

using namespace gwtest;

namespace {

constexpr int NV = 9;

}    // namespace

TEST(ComputeWetLiquidMPI, SameValuesOn1_2_4Ranks)
{
  // the scene from a data file, so that the atom IDs (films by ID) do not depend on the ranks
  const std::string data = data_file_of("wet_liquid_mpi", dense_box(6, 6, 6) + dry_coeffs());
  auto run = [&](int nranks) {
    MPI_Comm comm = first_ranks(nranks);
    std::array<double, NV> v{};
    {
      Session s(comm);
      if (s.lmp) {
        s.cmds("units lj\natom_style sphere\natom_modify map array sort 0 0\ncomm_modify vel yes\n"
               "read_data " +
               data + "\ntimestep 1e-4\n" + migration_coeffs() +
               "fix 1 all nve/sphere\nfix 2 all deform 1 xy erate 1.0 remap v flip yes\n"
               "variable strain equal step*dt\ncompute liq all wet/liquid strain v_strain\n"
               "thermo_style custom step c_liq[1]\nthermo 100\n");
        s.cmd("run 0 post no");
        s.cmd("velocity all scale 3.0");
        s.cmd("run 400 post no");
        const double *c = s.lmp->modify->get_compute_by_id("liq")->vector;
        for (int k = 0; k < NV; k++) v[k] = c[k];
      }
    }
    if (comm != MPI_COMM_NULL) MPI_Comm_free(&comm);
    MPI_Bcast(v.data(), NV, MPI_DOUBLE, 0, MPI_COMM_WORLD);    // world rank 0 is in every group
    return v;
  };
  const auto v1 = run(1), v2 = run(2), v4 = run(4);
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me != 0) return;
  EXPECT_GT(v1[5], 0.0) << "no bridges";
  EXPECT_GT(v1[8], 0.0) << "no liquid moved in the last interval: the test would not mean anything";
  for (const auto *v : {&v2, &v4})
    for (int k = 0; k < NV; k++) {
      // double sums in another order: over the grains (mean, variance), over the ranks' steps (moved)
      if (k == 3 || k == 4 || k == 6 || k == 8)
        EXPECT_NEAR((*v)[k], v1[k], 1e-12 * std::fabs(v1[k])) << "value " << k + 1;
      else
        EXPECT_EQ((*v)[k], v1[k]) << "value " << k + 1;
    }
  std::remove(data.c_str());
}
