// Input blocks shared by the LAMMPS tests: small scenes built from nothing, in LJ units.
#ifndef GRANULAR_WET_TEST_SCENES_H
#define GRANULAR_WET_TEST_SCENES_H

#include <fstream>
#include <sstream>
#include <string>

#include "fmt/format.h"

namespace gwtest {

// two grains of diameter 1 on the x axis, grain 1 at the origin, grain 2 at x = sep
inline std::string two_grains(double sep)
{
  return fmt::format(R"(units lj
atom_style sphere
atom_modify map array sort 0 0
boundary p p p
comm_modify vel yes
region box block -4 4 -4 4 -4 4
create_box 1 box
create_atoms 1 single 0 0 0
create_atoms 1 single {} 0 0
set atom * diameter 1.0 density 1.0
timestep 1e-5
)",
                     sep);
}

// a dense polydisperse (d in [0.95, 1.05]) fcc packing in a triclinic periodic box,
// nx*ny*nz*4 grains, overlaps of a few percent, random velocities, ready to be sheared
// (diameters from the positions, not random() or IDs: the same packing on any number of ranks)
// by `fix deform ... xy erate ... remap v`; with ntypes = 2 about half the grains (again by
// position) are of type 2
inline std::string dense_box(int nx, int ny, int nz, int seed = 4128, int ntypes = 1)
{
  std::string types;
  if (ntypes == 2)
    types = "variable t atom 1+(floor(1000*x)*13+floor(1000*y)*7+floor(1000*z)*3)%2\nset atom * "
            "type v_t\n";
  return fmt::format(R"(units lj
atom_style sphere
atom_modify map array sort 0 0
boundary p p p
comm_modify vel yes
lattice fcc 1.39
region box prism 0 {} 0 {} 0 {} 0 0 0 units lattice
create_box {} box
create_atoms 1 box
{}variable d atom 0.95+0.1*((floor(1000*x)*{}+floor(1000*y)*31+floor(1000*z)*17)%997)/997
set atom * diameter v_d
set atom * density 1.0
velocity all create 0.5 {} loop geom
timestep 1e-4
)",
                     nx, ny, nz, ntypes, types, seed, seed + 1);
}

// 1000 grains (d in [0.9, 1.1]) on a perturbed simple cubic lattice of spacing 1.1 in a triclinic
// periodic box: solid fraction 0.39, no contacts (the fix sigma22/ly tests compress it)
inline std::string loose_scene()
{
  return R"(units lj
atom_style sphere
atom_modify map array
dimension 3
boundary p p p
comm_modify vel yes
lattice sc 0.7513148
region box prism 0 10 0 10 0 10 0 0 0 units lattice
create_box 1 box
create_atoms 1 box
displace_atoms all random 0.04 0.04 0.04 8713 units box
variable d atom 0.9+0.2*((id*7919)%1000)/1000
set group all diameter v_d
set group all density 1.0
neighbor 0.2 bin
timestep 2e-4
)";
}

// wet and dry coefficient lines (E = 1e5, nu = 0.3, mu = 0.3, zeta = 0.2, Gamma = 1, V = 1e-3)
inline std::string wet_coeffs(const std::string &extra = "")
{
  return "pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.3 0.2 gamma 1.0 volume 1e-3 " +
      extra + "\n";
}
// liquid migration on a packing (dense_box): films of 2.5e-4 to 7.5e-4 by atom ID in a fix
// property/atom, bridges up to V = 1e-3 drawing half of the films, spreading half of what a rupture
// gives back
inline std::string migration_coeffs(const std::string &extra = "draw 0.5 spread 0.5")
{
  return "fix liquid all property/atom d_film\nvariable film atom 5e-4*(1+0.5*sin(id))\n"
         "set atom * d_film v_film\npair_style wet/hertz/mindlin migration d_film " +
      extra + "\npair_coeff * * 1e5 0.3 0.3 0.2 gamma 1.0 volume 1e-3\n";
}

inline std::string dry_coeffs(const std::string &extra = "")
{
  return "pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.3 0.2 " + extra + "\n";
}

// raw bytes of a (restart) file, and the bytes of a double or an int, to make restart files of other layouts
inline std::string file_bytes(const std::string &path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}
inline std::string dbl(double v)
{
  return std::string(reinterpret_cast<const char *>(&v), sizeof v);
}
inline std::string int_bytes(int v)
{
  return std::string(reinterpret_cast<const char *>(&v), sizeof v);
}

}    // namespace gwtest

#endif
