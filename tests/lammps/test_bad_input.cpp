// Bad input across every style of the package: each malformed command gives a LAMMPS error that names the
// command, the argument and what is allowed (never a crash, a hang, a NaN or silent acceptance). The
// cases here add to the error tests in test_pair_errors, test_fix_sigma22_ly, test_flow_stats_fix,
// test_flow_linearity and test_flow_stress; doc/stability.rst counts them.
#include "lmp_session.h"
#include "scenes.h"

#include <gmock/gmock.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace gwtest;

namespace {

struct Case {
  const char *scene;    // key of the scene the commands run in
  std::string block;    // the malformed input
  std::string regex;    // what the error must say
};

const char *SIGMA_SCENE = "units lj\natom_style sphere\nboundary p p p\ncomm_modify vel yes\n"
                          "region box prism 0 4 0 4 0 4 0 0 0\ncreate_box 1 box\n"
                          "create_atoms 1 single 1 1 1\ncreate_atoms 1 single 3 3 3\n"
                          "set group all diameter 1.0 density 1.0\n"
                          "pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.3 0.2\n";
const char *STATS_SCENE =
    "units lj\natom_style atomic\nregion b block 0 5 0 5 0 5\ncreate_box 1 b\n"
    "create_atoms 1 single 1 1 1\nmass 1 1.0\nvariable x equal sin(step)\n"
    "compute t all temp\n";
const char *LIN_SCENE =
    "units lj\natom_style atomic\nregion b prism 0 5 0 5 0 5 0 0 0\ncreate_box 1 b\n"
    "create_atoms 1 single 1 1 1\nmass 1 1.0\n"
    "compute cc all chunk/atom bin/1d y lower 0.2 units reduced\n"
    "fix prof all ave/chunk 1 1 1 cc vx\n";

std::string scene_of(const std::string &key)
{
  if (key == "two") return two_grains(0.999);
  if (key == "pair") return two_grains(0.999) + "pair_style wet/hertz/mindlin\n";
  if (key == "sigma") return SIGMA_SCENE;
  if (key == "stats") return STATS_SCENE;
  if (key == "lin") return LIN_SCENE;
  if (key == "dense") return dense_box(2, 2, 2) + wet_coeffs();
  if (key == "atomic")
    return "units lj\natom_style atomic\nboundary p p p\ncomm_modify vel yes\nregion b prism 0 4 0 "
           "4 0 4 0 0 0\n"
           "create_box 1 b\ncreate_atoms 1 single 1 1 1\nmass 1 1.0\n";
  return "";
}

const std::vector<Case> &cases()
{
  // clang-format off
  static const std::vector<Case> c = {
      // ---------------- pair_style / pair_coeff wet/hertz/mindlin
      {"two", "pair_style wet/hertz/mindlin dt_fraction", "Illegal pair_style wet/hertz/mindlin dt_fraction command: missing argument"},
      {"two", "pair_style wet/hertz/mindlin dt_fraction abc", "Expected floating point parameter instead of 'abc'"},
      {"two", "pair_style wet/hertz/mindlin dt_fraction nan", "Expected floating point parameter instead of 'nan'"},
      {"two", "pair_style wet/hertz/mindlin dt_fraction 0", "dt_fraction must be a positive number, got 0"},
      {"two", "pair_style wet/hertz/mindlin dt_fraction 1e400", "Floating point number 1e400 in input script or data file is out of range"},
      {"two", "pair_style wet/hertz/mindlin dt_fraction 0.1 extra", "Unknown pair_style wet/hertz/mindlin keyword: extra \\(allowed: dt_fraction, simd, dissipation, migration, vmin, draw, spread\\)"},
      {"two", "pair_style wet/hertz/mindlin dissipation", "Illegal pair_style wet/hertz/mindlin dissipation command: missing argument"},
      {"two", "pair_style wet/hertz/mindlin dissipation maybe", "Expected boolean parameter instead of 'maybe'"},
      {"pair", "pair_coeff * * 1e5 0.3 0.3 0.1 0.2", "Unknown pair_coeff wet/hertz/mindlin keyword: 0.2 \\(allowed: damp_t"},
      {"pair", "pair_coeff * * 1e5 0.3 0.3 0.1 damp_t", "Illegal pair_coeff wet/hertz/mindlin damp_t command: missing argument"},
      {"pair", "pair_coeff * * 1e5 0.3", "Illegal pair_coeff wet/hertz/mindlin mu command: missing argument"},
      {"pair", "pair_coeff * * 1e400 0.3 0.3 0.1", "Floating point number 1e400 in input script or data file is out of range"},
      {"pair", "pair_coeff * * 0 0.3 0.3 0.1", "Young's modulus E must be > 0, got 0"},
      {"pair", "pair_coeff * * 1e5 -1 0.3 0.1", "Poisson ratio nu must be in \\(-1, 0.5\\), got -1"},
      {"pair", "pair_coeff * * 1e5 0.3 0.3 0.1 gamma 1 volume 1e-3 theta nan", "Expected floating point parameter instead of 'nan'"},
      {"pair", "pair_coeff * * 1e5 0.3 0.3 0.1 gamma 1 vratio -1", "vratio must be > 0, got -1"},
      {"pair", "pair_coeff * * 1e5 0.3 0.3 0.1 gamma 1e400 volume 1e-3", "Floating point number 1e400 .* is out of range"},
      {"pair", "pair_coeff 1 2 1e5 0.3 0.3 0.1", "Numeric index 2 is out of bounds \\(1-1\\)"},
      {"pair", "pair_coeff * * 1e5 0.3 0.3 0.1 gamma 1 volume 1e30\nrun 0",
       "the bridge of types 1 1 ruptures at D = .*, beyond the largest grain diameter 1: its volume is outside the "
       "pendular regime"},
      {"pair", "pair_coeff * * 1e5 0.3 0.3 0.1 gamma 1 vratio 8\nrun 0", "ruptures at D = .*, beyond the largest grain diameter"},
      {"pair", "pair_coeff * * 1e5 0.3 0.3 0.1\nfix f1 all freeze\ngroup g id 1\nfix f2 g freeze\nrun 0",
       "only one fix freeze at a time is allowed"},
      // ---------------- fix sigma22/ly
      {"sigma", "fix s all sigma22/ly 1e400", "Floating point number 1e400 .* is out of range"},
      {"sigma", "fix s all sigma22/ly nan", "Expected floating point parameter instead of 'nan'"},
      {"sigma", "fix s all sigma22/ly 1.0 tau 1e400", "Floating point number 1e400 .* is out of range"},
      {"sigma", "fix s all sigma22/ly 1.0 maxrate abc", "Expected floating point parameter instead of 'abc'"},
      {"sigma", "fix s all sigma22/ly 1.0 nsmooth -1", "nsmooth \\(smoothing in time steps\\) must be >= 0, got -1"},
      {"sigma", "fix s all sigma22/ly 1.0 every 2.5", "Expected integer parameter instead of '2.5'"},
      {"sigma", "fix s all sigma22/ly 1.0 every 1e20", "Expected integer parameter instead of '1e20'"},
      {"sigma", "fix s all sigma22/ly 1.0 erate", "Illegal fix sigma22/ly erate command: missing argument"},
      {"sigma", "fix s all sigma22/ly 1.0 tau 1 extra", "Unknown fix sigma22/ly keyword: extra \\(allowed: tau, maxrate"},
      {"sigma", "fix s all sigma22/ly 1.0\nfix s2 all sigma22/ly 2.0",
       "Fix sigma22/ly changes L_y, but fix s \\(style sigma22/ly\\) also changes L_y"},
      {"sigma", "fix s all sigma22/ly v_\nfix d all deform 1 xy erate 0.1 remap v\nrun 0",
       "target v_ without a variable name \\(give a number or v_name\\)"},
      {"atomic", "pair_style zero 1.0\npair_coeff * *\nfix s all sigma22/ly 1.0", "requires atom attribute radius \\(atom_style sphere\\)"},
      // ---------------- fix flow/stats
      {"stats", "fix st all flow/stats 1 10 v_x file", "Illegal fix flow/stats file command: missing argument"},
      {"stats", "fix st all flow/stats 1 10 v_x series", "Illegal fix flow/stats series command: missing argument"},
      {"stats", "fix st all flow/stats 1 10 v_x discard", "Illegal fix flow/stats discard command: missing argument"},
      {"stats", "fix st all flow/stats 1 10 v_x discard steps", "Illegal fix flow/stats discard steps command: missing argument"},
      {"stats", "fix st all flow/stats 1 10 v_x discard steps 2.5", "Expected integer parameter instead of '2.5'"},
      {"stats", "fix st all flow/stats 1 10 v_x discard strain 1e400", "Floating point number 1e400 .* is out of range"},
      {"stats", "fix st all flow/stats 1 10 v_x window 1e400", "Floating point number 1e400 .* is out of range"},
      {"stats", "fix st all flow/stats 1 10 v_x window nan", "Expected floating point parameter instead of 'nan'"},
      {"stats", "fix st all flow/stats a 10 v_x", "Expected integer parameter instead of 'a'"},
      {"stats", "fix st all flow/stats 1 -10 v_x", "Nfreq must be a positive multiple of Nevery \\(1\\), got -10"},
      {"stats", "fix st all flow/stats 1 10 v_x minblocks 1e10", "Expected integer parameter instead of '1e10'"},
      {"stats", "fix st all flow/stats 1 10 v_x file a.txt series a.txt", "file and series must be different files, both are a.txt"},
      {"stats", "fix st all flow/stats 1 10 c_t[1][2]", "value c_t\\[1\\]\\[2\\] is not c_ID, c_ID\\[n\\], f_ID, f_ID\\[n\\] or v_name"},
      // wrong order: the fix sampled must be defined first
      {"stats", "fix st all flow/stats 1 10 f_later\nfix later all ave/time 1 1 1 v_x", "fix ID later does not exist"},
      // ---------------- compute flow/linearity
      {"lin", "compute lin all flow/linearity f_prof 1 3 rate 1e400", "Floating point number 1e400 .* is out of range"},
      {"lin", "compute lin all flow/linearity f_prof 1 3 rate abc", "Expected floating point parameter instead of 'abc'"},
      {"lin", "compute lin all flow/linearity f_prof 1 3 count 0", "count column must be >= 1 or none, got 0"},
      {"lin", "compute lin all flow/linearity f_prof 1 3 units", "Illegal compute flow/linearity units command: missing argument"},
      {"lin", "compute lin all flow/linearity f_prof[1] 1 3", "expected f_ID of a fix ave/chunk \\(without index\\), got f_prof\\[1\\]"},
      {"lin", "compute lin all flow/linearity f_prof a 3", "Expected integer parameter instead of 'a'"},
      {"lin", "compute lin all flow/linearity f_prof 1 3 tolerance 1e400", "Floating point number 1e400 .* is out of range"},
      // ---------------- compute flow/stress
      {"dense", "compute fs all flow/stress NULL NULL", "expected one argument \\(temp-ID or NULL\\) after the style, got 2"},
      {"atomic", "pair_style zero 1.0\npair_coeff * *\ncompute fs all flow/stress NULL", "requires atom style sphere"},
      {"dense", "compute fs all flow/stress 1.0", "temperature compute ID 1.0 does not exist"},
  };
  // clang-format on
  return c;
}

}    // namespace

TEST(BadInput, EveryCaseGivesItsError)
{
  int n = 0;
  for (const auto &c : cases()) {
    Session s;
    s.cmds(scene_of(c.scene));
    const std::string err = error_of(s, c.block);
    EXPECT_THAT(err, ::testing::ContainsRegex(c.regex)) << "input:\n" << c.block;
    n++;
  }
  RecordProperty("cases", n);
  EXPECT_GE(n, 50);
}

// ----------------------------------------------------------------------------------------------------------
// restart files written by another version of the styles: refused with a message saying so, not misread.
// The files are made here by writing a restart and changing the layout marks in it.
namespace {

// replace the first occurrence of the byte sequence `from` in the file by `to` (same length)
bool patch(const std::string &path, const std::string &from, const std::string &to)
{
  std::string bytes = file_bytes(path);
  const auto at = bytes.find(from);
  if (at == std::string::npos || from.size() != to.size()) return false;
  bytes.replace(at, from.size(), to);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  return true;
}

std::string restart_of(const std::string &block, const std::string &tag)
{
  const std::string path = "/tmp/gw_badrestart_" + std::to_string(getpid()) + "_" + tag;
  Session s;
  s.cmds(block);
  s.cmd("write_restart " + path);
  return path;
}

std::string error_reading(const std::string &path, const std::string &after = "")
{
  Session s;
  return error_of(s, "read_restart " + path + "\n" + after);
}

}    // namespace

TEST(BadInput, RestartFromAnotherVersion)
{
  // pair style: the format tag -5 (or the older -4, -3) before dt_fraction; any other first value (another
  // format, or none) is refused
  {
    const std::string f = restart_of(two_grains(0.99) + wet_coeffs() + "run 0\n", "pair");
    const std::string good = file_bytes(f);
    EXPECT_EQ(error_reading(f), "");    // as written: read
    ASSERT_TRUE(patch(f, dbl(-5.0) + dbl(0.05), dbl(-7.0) + dbl(0.05)));
    EXPECT_THAT(error_reading(f),
                ::testing::ContainsRegex("Pair wet/hertz/mindlin: restart file starts with -7 "
                                         "where the format tag -5 \\(or -4, -3\\) belongs"));
    for (double bad : {std::nan(""), -2.5, 0.0, -HUGE_VAL}) {
      std::ofstream(f, std::ios::binary | std::ios::trunc) << good;
      ASSERT_TRUE(patch(f, dbl(-5.0) + dbl(0.05), dbl(bad) + dbl(0.05)));
      EXPECT_THAT(error_reading(f),
                  ::testing::ContainsRegex("Pair wet/hertz/mindlin: restart file starts with "
                                           "\\S+ where the format tag -5 \\(or -4, -3\\) belongs"))
          << "first value " << bad;
    }
    // a tagged file whose dt_fraction is not a positive number
    std::ofstream(f, std::ios::binary | std::ios::trunc) << good;
    ASSERT_TRUE(patch(f, dbl(-5.0) + dbl(0.05), dbl(-5.0) + dbl(std::nan(""))));
    EXPECT_THAT(
        error_reading(f),
        ::testing::ContainsRegex("restart file has dt_fraction nan, not a positive number"));
    // unknown values of the model's choices
    std::ofstream(f, std::ios::binary | std::ios::trunc) << good;
    // volume theta vratio eta hmin visc_t coulomb overlap_cap of the 1 1 pair
    const std::string tail =
        dbl(1e-3) + dbl(0.0) + int_bytes(0) + dbl(0.0) + dbl(0.0) + int_bytes(0) + int_bytes(0);
    ASSERT_TRUE(patch(f, tail + int_bytes(0), tail + int_bytes(5)));
    EXPECT_THAT(error_reading(f),
                ::testing::ContainsRegex("unknown coulomb/overlap_cap values 0 5 for types 1 1"));
    // and of the law and rupture criterion
    std::ofstream(f, std::ios::binary | std::ios::trunc) << good;
    const std::string choices = tail + int_bytes(0) + int_bytes(0) + int_bytes(1);
    ASSERT_TRUE(patch(f, choices, tail + int_bytes(0) + int_bytes(7) + int_bytes(1)));
    EXPECT_THAT(error_reading(f),
                ::testing::ContainsRegex("unknown law/rupture values 7 1 for types 1 1"));
    // unknown rolling or twisting models (after the choices)
    std::ofstream(f, std::ios::binary | std::ios::trunc) << good;
    ASSERT_TRUE(
        patch(f, choices + int_bytes(0) + int_bytes(0), choices + int_bytes(0) + int_bytes(7)));
    EXPECT_THAT(error_reading(f),
                ::testing::ContainsRegex("unknown rolling/twisting models 0 7 for types 1 1"));
    std::remove(f.c_str());
  }
  // fix sigma22/ly: the value count (15) after the record size (16 doubles)
  {
    const std::string block = std::string(SIGMA_SCENE) +
        "fix s all sigma22/ly 1.0\nfix d all deform 1 xy variable "
        "v_z v_z remap v\nvariable z equal 0.0\nrun 0\n";
    const std::string f = restart_of(block, "s22");
    const std::string after =
        "pair_style wet/hertz/mindlin\npair_coeff * * 1e5 0.3 0.3 0.2\nfix s all sigma22/ly 1.0\n";
    EXPECT_EQ(error_reading(f, after), "");
    const int size = 16 * sizeof(double);
    ASSERT_TRUE(patch(f, int_bytes(size) + dbl(15.0), int_bytes(size) + dbl(21.0)));
    EXPECT_THAT(error_reading(f, after),
                ::testing::ContainsRegex(
                    "Fix sigma22/ly s: restart data has 21 values where this version of fix "
                    "sigma22/ly writes and reads 15"));
    // the layout without xy_prev (14 values), which no released version wrote: refused, not read
    // with the last value ignored
    ASSERT_TRUE(patch(f, int_bytes(size) + dbl(21.0), int_bytes(size) + dbl(14.0)));
    EXPECT_THAT(error_reading(f, after),
                ::testing::ContainsRegex("Fix sigma22/ly s: restart data has 14 values where"));
    std::remove(f.c_str());
  }
  // fix flow/stats: the layout magic
  {
    const std::string block = std::string(STATS_SCENE) + "fix st all flow/stats 1 10 v_x\nrun 20\n";
    const std::string f = restart_of(block, "stats");
    const std::string after = "variable x equal sin(step)\nfix st all flow/stats 1 10 v_x\n";
    EXPECT_EQ(error_reading(f, after), "");
    ASSERT_TRUE(patch(f, dbl(20260520.0), dbl(20240101.0)));
    EXPECT_THAT(error_reading(f, after),
                ::testing::ContainsRegex("Fix flow/stats st: restart data has an unknown layout"));
    std::remove(f.c_str());
  }
}

// fix flow/stats reads as many samples as its record says it holds: a corrupt sample count is refused
// against the record length stored after the magic, and a record of the layout without the length
// word (magic 20251213), which no released version wrote, is refused as unknown
TEST(BadInput, FlowStatsRestartSampleCount)
{
  const std::string block = std::string(STATS_SCENE) + "fix st all flow/stats 1 10 v_x\nrun 20\n";
  const std::string after = "variable x equal sin(step)\nfix st all flow/stats 1 10 v_x\n";
  const std::string f = restart_of(block, "stats_count");
  const std::string good = file_bytes(f);
  EXPECT_EQ(error_reading(f, after), "");
  const auto at = good.find(dbl(20260520.0));
  ASSERT_NE(at, std::string::npos);
  auto value = [&](int k) {
    double v;
    std::memcpy(&v, good.data() + at + k * sizeof(double), sizeof v);
    return v;
  };
  const double length = value(1), n = value(3);
  ASSERT_EQ(value(2), 1.0);    // one quantity
  ASSERT_GT(n, 10.0);
  ASSERT_EQ(length, 8 + 3 * n);
  int size;
  std::memcpy(&size, good.data() + at - sizeof(int), sizeof size);
  ASSERT_EQ(size, (int) (length * sizeof(double)));
  for (double bad : {n + 1.0, n + 1e6, n - 1.0, -1.0, 2.5, std::nan(""), 1e300}) {
    std::string bytes = good;
    bytes.replace(at + 3 * sizeof(double), sizeof(double), dbl(bad));
    std::ofstream(f, std::ios::binary | std::ios::trunc) << bytes;
    EXPECT_THAT(error_reading(f, after),
                ::testing::ContainsRegex("Fix flow/stats st: restart (record holds .* values, "
                                         "but its .* samples of 1 quantities need|data has a "
                                         "sample count of .*, not a whole number)"))
        << "sample count " << bad;
  }
  // a sample count beyond any record this fix writes
  {
    std::string bytes = good;
    bytes.replace(at + 3 * sizeof(double), sizeof(double), dbl(1e12));
    std::ofstream(f, std::ios::binary | std::ios::trunc) << bytes;
    EXPECT_THAT(error_reading(f, after),
                ::testing::ContainsRegex(
                    "restart data has a sample count of 1000000000000, not a whole number"));
  }
  // the layout without the length word: the same record one double shorter (and its size 8 bytes less)
  std::string old = good;
  old.replace(at - sizeof(int), sizeof(int) + 2 * sizeof(double),
              int_bytes(size - (int) sizeof(double)) + dbl(20251213.0));
  std::ofstream(f, std::ios::binary | std::ios::trunc) << old;
  EXPECT_THAT(error_reading(f, after),
              ::testing::ContainsRegex("Fix flow/stats st: restart data has an unknown layout"));
  std::remove(f.c_str());
}
