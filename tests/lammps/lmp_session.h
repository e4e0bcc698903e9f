// Test harness: a LAMMPS instance with the GRANULAR_WET plugin loaded, driven through the C++ API.
#ifndef GRANULAR_WET_TEST_LMP_SESSION_H
#define GRANULAR_WET_TEST_LMP_SESSION_H

#include "lammps.h"
#include <mpi.h>

#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace gwtest {

std::string plugin_path();    // the built granularwetplugin.so
std::string source_dir();     // the repository

class Session {
 public:
  // comm: the communicator LAMMPS runs on (MPI_COMM_NULL: this rank takes no part)
  explicit Session(MPI_Comm comm = MPI_COMM_WORLD, bool load_plugin = true);
  ~Session();
  Session(const Session &) = delete;
  Session &operator=(const Session &) = delete;

  void cmd(const std::string &line);       // one command
  void cmds(const std::string &block);     // several lines
  double eval(const std::string &expr);    // value of an equal-style expression
  std::string last_log() const { return log_; }
  LAMMPS_NS::LAMMPS *lmp = nullptr;

 private:
  std::string log_;
};

// the message of the LAMMPS error raised by running block, or "" when none is raised
std::string error_of(Session &s, const std::string &block);

// a communicator of the first n ranks of world (MPI_COMM_NULL on the others): the MPI tests compare
// runs on 1, 2 and 4 of them
inline MPI_Comm first_ranks(int n)
{
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm c;
  MPI_Comm_split(MPI_COMM_WORLD, me < n ? 0 : MPI_UNDEFINED, me, &c);
  return c;
}

// the scene written on rank 0 as the data file /tmp/gw_<stem>_<rank 0's pid>.data (its path, on every
// rank): read back on any number of ranks, its atoms keep their IDs, which create_atoms would number
// by rank
std::string data_file_of(const std::string &stem, const std::string &scene);

}    // namespace gwtest

// EXPECT the LAMMPS commands to fail with a message matching regex
#define EXPECT_LMP_ERROR(session, block, regex) \
  EXPECT_THAT(gwtest::error_of(session, block), ::testing::ContainsRegex(regex))

#endif
