// Run on 4 ranks: liquid migration when grains leave. delete_atoms of grains whose bridges reach
// grains on other ranks: each bridge's liquid goes to the film of its surviving grain, newton on and
// off.
#include "history_probe.h"
#include "lmp_session.h"
#include "scenes.h"

#include "force.h"
#include "liquid_migration.h"
#include "pair.h"

#include <gmock/gmock.h>
#include <string>

using namespace gwtest;

// delete_atoms on 4 ranks, newton on and off, of the grains around the middle of the box (where the
// subdomains meet: bridges with partners on other ranks): the bridges' liquid goes to the films of the
// surviving grains, on whichever rank they are, so the total falls by the deleted grains' films (and
// the bridges between two of them) alone (extract("liquid")[6]), and stays there
TEST(PairMPI, LiquidMigrationDeletedGrainsOn4Ranks)
{
  const double q = GranularWet::liquid_quantum(1e-3);
  using GranularWet::to_quanta;
  for (const char *newton : {"on", "off"}) {
    MPI_Comm comm = first_ranks(4);
    {
      Session s(comm);
      if (s.lmp) {
        s.cmds(std::string("newton ") + newton + "\n" + dense_box(6, 6, 6) + migration_coeffs() +
               "fix 1 all nve/sphere\nfix 2 all deform 1 xy erate 1.0 remap v flip yes\n"
               "thermo 1000000\n");
        s.cmd("run 0 post no");
        s.cmd("velocity all scale 3.0");
        s.cmd("run 200 post no");
        auto liquid = [&](int k) {
          int dim;
          return ((const double *) s.lmp->force->pair->extract("liquid", dim))[k];
        };
        const long long total = to_quanta(liquid(0), q);
        s.cmds("variable cx equal 0.5*(xlo+xhi)\nvariable cy equal 0.5*(ylo+yhi)\n"
               "variable cz equal 0.5*(zlo+zhi)\n"
               "region mid sphere ${cx} ${cy} ${cz} 1.6\ngroup gone region mid\n");
        const DeletionForecast f = forecast_deletion(s, "gone", 4, q);
        EXPECT_GE(f.crossing, 10) << "newton " << newton << ": too few bridges to test";
        s.cmd("delete_atoms group gone compress no");
        s.cmd("run 0 post no");
        EXPECT_EQ(to_quanta(liquid(0), q), total - f.gone)
            << "newton " << newton << ": the bridges of the deleted grains lost";
        EXPECT_EQ(to_quanta(liquid(6), q), -f.gone) << "newton " << newton;
        const auto after = films_of(s, q);
        EXPECT_EQ(after.size(), f.films.size());
        int differ = 0;
        for (const auto &[tag, n] : f.films) differ += !after.count(tag) || after.at(tag) != n;
        EXPECT_EQ(differ, 0) << "newton " << newton << ": films of the grains that stay";
        s.cmd("run 200 post no");
        EXPECT_EQ(to_quanta(liquid(0), q), total - f.gone) << "newton " << newton;
      }
    }
    if (comm != MPI_COMM_NULL) MPI_Comm_free(&comm);
  }
}
