// Bad input to pair wet/hertz/mindlin: a clear LAMMPS error naming the command and what is allowed.
#include "lmp_session.h"
#include "scenes.h"

#include "atom.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <gmock/gmock.h>
#include <sstream>
#include <unistd.h>

using namespace gwtest;

namespace {

const char *PS = "pair_style wet/hertz/mindlin\n";

// two grains of types 1 and 2, their centres x apart, for the mixing rules of two types
std::string two_types(double x = 1.0)
{
  return fmt::format("units lj\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
                     "region b block -3 3 -3 3 -3 3\ncreate_box 2 b\ncreate_atoms 1 single 0 0 0\n"
                     "create_atoms 2 single {} 0 0\nset atom * diameter 1 density 1\n",
                     x);
}

// a wet type's coefficients
const char *WET_COEFFS = "1e5 0.3 0.3 0.1 gamma 1 volume 1e-3";

std::string error_for_coeff(const std::string &coeff)
{
  Session s;
  s.cmds(two_grains(0.999));
  s.cmd("pair_style wet/hertz/mindlin");
  return error_of(s, coeff);
}

}    // namespace

TEST(PairErrors, WrongAtomStyle)
{
  Session s;
  s.cmds("units lj\natom_style atomic\nregion b block 0 2 0 2 0 2\ncreate_box 1 b\ncreate_atoms 1 "
         "single 1 1 1\n"
         "mass 1 1.0\ncomm_modify vel yes\n");
  s.cmds(std::string(PS) + "pair_coeff * * 1e5 0.3 0.3 0.1\n");
  EXPECT_LMP_ERROR(s, "run 0",
                   "Pair wet/hertz/mindlin requires atom attributes radius, rmass, omega");
}

TEST(PairErrors, GhostVelocitiesOff)
{
  Session s;
  s.cmds(two_grains(0.999));
  s.cmd("comm_modify vel no");
  s.cmds(std::string(PS) + "pair_coeff * * 1e5 0.3 0.3 0.1\n");
  EXPECT_LMP_ERROR(s, "run 0", "requires ghost atoms to store velocity: use comm_modify vel yes");
}

TEST(PairErrors, MissingCoefficients)
{
  Session s;
  s.cmds(two_grains(0.999));
  s.cmd("pair_style wet/hertz/mindlin");
  EXPECT_LMP_ERROR(s, "run 0",
                   "[Aa]ll pair coeffs are not set|coefficients for type 1 are not set");
  EXPECT_THAT(error_for_coeff("pair_coeff * * 1e5 0.3 0.3"),
              ::testing::ContainsRegex(
                  "Illegal pair_coeff wet/hertz/mindlin zeta command: missing argument"));
}

TEST(PairErrors, BadValues)
{
  EXPECT_THAT(error_for_coeff("pair_coeff * * -1 0.3 0.3 0.1"),
              ::testing::ContainsRegex("E must be > 0"));
  EXPECT_THAT(error_for_coeff("pair_coeff * * 1e5 0.5 0.3 0.1"),
              ::testing::ContainsRegex("nu must be in \\(-1, 0.5\\)"));
  EXPECT_THAT(error_for_coeff("pair_coeff * * 1e5 0.3 -0.1 0.1"),
              ::testing::ContainsRegex("mu must be >= 0"));
  EXPECT_THAT(error_for_coeff("pair_coeff * * 1e5 0.3 0.3 -1"),
              ::testing::ContainsRegex("zeta .* must be >= 0"));
  EXPECT_THAT(error_for_coeff("pair_coeff * * 1e5 0.3 0.3 0.1 gamma -1 volume 1e-3"),
              ::testing::ContainsRegex("gamma must be >= 0"));
  EXPECT_THAT(error_for_coeff("pair_coeff * * 1e5 0.3 0.3 0.1 gamma 1 volume 0"),
              ::testing::ContainsRegex("volume must be > 0"));
  EXPECT_THAT(error_for_coeff("pair_coeff * * 1e5 0.3 0.3 0.1 gamma 1 volume 1e-3 theta 95"),
              ::testing::ContainsRegex("theta must be in \\[0, 90\\)"));
  EXPECT_THAT(error_for_coeff("pair_coeff * * 1e5 0.3 0.3 0.1 damp_t -2"),
              ::testing::ContainsRegex("damp_t must be >= 0"));
}

TEST(PairErrors, NonFinite)
{
  EXPECT_THAT(error_for_coeff("pair_coeff * * inf 0.3 0.3 0.1"),
              ::testing::ContainsRegex("E must be finite|Expected floating point"));
  EXPECT_THAT(error_for_coeff("pair_coeff * * 1e5 nan 0.3 0.1"),
              ::testing::ContainsRegex("nu must be finite|Expected floating point"));
  EXPECT_THAT(error_for_coeff("pair_coeff * * 1e5 0.3 abc 0.1"),
              ::testing::ContainsRegex("Expected floating point"));
}

TEST(PairErrors, IncompleteBridge)
{
  EXPECT_THAT(error_for_coeff("pair_coeff * * 1e5 0.3 0.3 0.1 gamma 1"),
              ::testing::ContainsRegex("gamma > 0 needs the bridge volume"));
  EXPECT_THAT(error_for_coeff("pair_coeff * * 1e5 0.3 0.3 0.1 volume 1e-3"),
              ::testing::ContainsRegex("volume was given without surface tension"));
  EXPECT_THAT(error_for_coeff("pair_coeff * * 1e5 0.3 0.3 0.1 gamma 1 volume 1e-3 vratio 1e-3"),
              ::testing::ContainsRegex("one of volume or vratio"));
  EXPECT_THAT(error_for_coeff("pair_coeff * * 1e5 0.3 0.3 0.1 gamma"),
              ::testing::ContainsRegex("[Mm]issing argument"));
}

TEST(PairErrors, UnknownKeywords)
{
  EXPECT_THAT(error_for_coeff("pair_coeff * * 1e5 0.3 0.3 0.1 colour 3"),
              ::testing::ContainsRegex(
                  "Unknown pair_coeff wet/hertz/mindlin keyword: colour \\(allowed: damp_t"));
  Session s;
  s.cmds(two_grains(0.999));
  EXPECT_LMP_ERROR(s, "pair_style wet/hertz/mindlin speed 2",
                   "Unknown pair_style wet/hertz/mindlin keyword: speed");
  EXPECT_LMP_ERROR(s, "pair_style wet/hertz/mindlin dt_fraction -1",
                   "dt_fraction must be a positive number");
  EXPECT_LMP_ERROR(s, "pair_style wet/hertz/mindlin simd maybe",
                   "simd must be yes, no, avx2 or avx512, got maybe");
  EXPECT_LMP_ERROR(s, "pair_style wet/hertz/mindlin simd", "[Mm]issing argument");
}

TEST(PairErrors, MixingVolumeModes)
{
  Session s;
  s.cmds("units lj\natom_style sphere\ncomm_modify vel yes\nregion b block -3 3 -3 3 -3 "
         "3\ncreate_box 2 b\n"
         "create_atoms 1 single 0 0 0\ncreate_atoms 2 single 1 0 0\nset atom * diameter 1 density "
         "1\n");
  s.cmds(std::string(PS) +
         "pair_coeff 1 1 1e5 0.3 0.3 0.1 gamma 1 volume 1e-3\n"
         "pair_coeff 2 2 1e5 0.3 0.3 0.1 gamma 1 vratio 1e-3\n");
  EXPECT_LMP_ERROR(s, "run 0", "types 1 and 2 give the bridge volume in different ways");
}

// the log of `run 0` in a fresh session with the given time step (warnings go to the log)
std::string run0_log(double dt, const std::string &pair_cmds = PS)
{
  const std::string path = fmt::format("/tmp/gw_dtwarn_{}.log", getpid());
  Session s;
  s.cmds(two_grains(0.99) + pair_cmds + "pair_coeff * * 1e5 0.3 0.3 0.1\n");
  s.cmd(fmt::format("timestep {}", dt));
  s.cmd("log " + path);
  s.cmd("run 0 post no");
  s.cmd("log none");
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::remove(path.c_str());
  return text.str();
}

TEST(PairErrors, TimestepWarning)
{
  // overlap 0.01: sqrt(m*/K_N) = 6.9e-3, so dt = 1e-3 is far above 1/20 of it, 1e-5 is not
  EXPECT_THAT(run0_log(1e-3),
              ::testing::ContainsRegex("timestep 0.001 exceeds 0.05 of the shortest contact time"));
  EXPECT_THAT(run0_log(1e-5), ::testing::Not(::testing::HasSubstr("exceeds")));
  // dt_fraction sets the threshold; a repeated pair_style command without it returns to the default
  EXPECT_THAT(run0_log(1e-5, "pair_style wet/hertz/mindlin dt_fraction 1e-4\n"),
              ::testing::ContainsRegex("exceeds 0.0001 of the shortest contact time"));
  EXPECT_THAT(
      run0_log(1e-5,
               "pair_style wet/hertz/mindlin dt_fraction 1e-4\npair_style wet/hertz/mindlin\n"),
      ::testing::Not(::testing::HasSubstr("exceeds")));
}

// beyond the contact time the integration is unstable (doc/stability.rst: sheared packings lose atoms from
// 1.09 t_c): an error that says what to use, at set-up and when such a contact forms during the run
TEST(PairErrors, TimestepBeyondTheContactTimeIsAnError)
{
  Session s;
  s.cmds(two_grains(0.99) + PS + "pair_coeff * * 1e5 0.3 0.3 0.1\n");
  s.cmd("timestep 1e-2");    // sqrt(m*/K_N) = 6.9e-3 at overlap 0.01
  EXPECT_LMP_ERROR(s, "run 0 post no",
                   "timestep 0.01 exceeds the shortest contact time sqrt\\(m\\*/K_N\\) = "
                   "0.0069[0-9]* of the contacts "
                   "at step 0: the integration is unstable from about one contact time; use dt <= "
                   "0.000345[0-9]* "
                   "\\(0.05 of it\\)");
  Session ok;
  ok.cmds(two_grains(0.99) + PS + "pair_coeff * * 1e5 0.3 0.3 0.1\n");
  ok.cmd("timestep 5e-3");    // above 1/20 (a warning) but below the contact time: runs
  EXPECT_NO_THROW(ok.cmd("run 0 post no"));
}

// an unstable run that lost every atom is told so, not asked for radii
TEST(PairErrors, NoAtomsLeft)
{
  Session s;
  s.cmds(two_grains(0.99) + PS +
         "pair_coeff * * 1e5 0.3 0.3 0.1\nthermo_modify lost ignore\ndelete_atoms group all\n");
  EXPECT_LMP_ERROR(s, "run 0 post no", "has no atoms to run with \\(all lost\\?");
}

TEST(PairErrors, ViscosityKeywords)
{
  const std::string wet = "pair_coeff * * 1e5 0.3 0.3 0.1 gamma 1 volume 1e-3 ";
  EXPECT_THAT(error_for_coeff(wet + "viscosity -0.1"),
              ::testing::ContainsRegex(
                  "Pair_coeff wet/hertz/mindlin: liquid viscosity must be >= 0 \\(0: no "
                  "lubrication\\), got -0.1"));
  EXPECT_THAT(
      error_for_coeff(wet + "viscosity 0.1 hmin 0"),
      ::testing::ContainsRegex(
          "Pair_coeff wet/hertz/mindlin: lubrication cut-off hmin must be a length > 0, got 0"));
  EXPECT_THAT(error_for_coeff(wet + "viscosity 0.1 hmin -1e-3"),
              ::testing::ContainsRegex("hmin must be a length > 0"));
  // visc_t is a yes/no keyword read as LAMMPS reads them all (utils::logical: yes/no, on/off, true/false, 1/0)
  EXPECT_THAT(error_for_coeff(wet + "viscosity 0.1 visc_t maybe"),
              ::testing::ContainsRegex("Expected boolean parameter instead of 'maybe'"));
  EXPECT_EQ(error_for_coeff(wet + "viscosity 0.1 visc_t on"), "");
  EXPECT_THAT(error_for_coeff(wet + "viscosity nan"),
              ::testing::ContainsRegex("viscosity must be finite|Expected floating point"));
  EXPECT_THAT(error_for_coeff(wet + "viscosity"), ::testing::ContainsRegex("[Mm]issing argument"));
  // no bridges: the viscosity would do nothing
  EXPECT_THAT(error_for_coeff("pair_coeff * * 1e5 0.3 0.3 0.1 viscosity 0.1"),
              ::testing::ContainsRegex(
                  "viscosity acts on liquid bridges only: add gamma G > 0 and volume V"));
  EXPECT_THAT(error_for_coeff(wet + "hmin 1e-3"),
              ::testing::ContainsRegex(
                  "hmin has no effect without a liquid viscosity: add viscosity eta > 0"));
  EXPECT_THAT(error_for_coeff(wet + "visc_t yes"),
              ::testing::ContainsRegex("visc_t yes has no effect without a liquid viscosity"));
  // allowed: viscosity 0 (off), visc_t no
  EXPECT_EQ(error_for_coeff(wet + "viscosity 0 visc_t no"), "");
  EXPECT_THAT(error_for_coeff("pair_coeff * * 1e5 0.3 0.3 0.1 colour 3"),
              ::testing::ContainsRegex(
                  "allowed: damp_t, gamma, volume, vratio, theta, viscosity, hmin, visc_t"));
}

TEST(PairErrors, MixingLubricationCutoffModes)
{
  Session s;
  s.cmds("units lj\natom_style sphere\ncomm_modify vel yes\nregion b block -3 3 -3 3 -3 "
         "3\ncreate_box 2 b\n"
         "create_atoms 1 single 0 0 0\ncreate_atoms 2 single 1 0 0\nset atom * diameter 1 density "
         "1\n");
  s.cmds(std::string(PS) +
         "pair_coeff 1 1 1e5 0.3 0.3 0.1 gamma 1 volume 1e-3 viscosity 0.1 hmin 1e-3\n"
         "pair_coeff 2 2 1e5 0.3 0.3 0.1 gamma 1 volume 1e-3 viscosity 0.1\n");
  EXPECT_LMP_ERROR(
      s, "run 0",
      "types 1 and 2 give the lubrication cut-off in different ways \\(hmin h vs the default");
  s.cmd("pair_coeff 1 2 1e5 0.3 0.3 0.1 gamma 1 volume 1e-3 viscosity 0.1");
  EXPECT_EQ(error_of(s, "run 0 post no"), "");
}

TEST(PairErrors, ChoiceKeywords)
{
  const std::string wet = "pair_coeff * * 1e5 0.3 0.3 0.1 gamma 1 volume 1e-3 ";
  EXPECT_THAT(error_for_coeff(wet + "coulomb both"),
              ::testing::ContainsRegex(
                  "Pair_coeff wet/hertz/mindlin: coulomb must be contact or total, got both"));
  EXPECT_THAT(error_for_coeff(wet + "coulomb 1"),
              ::testing::ContainsRegex("coulomb must be contact or total, got 1"));
  EXPECT_THAT(error_for_coeff(wet + "overlap_cap f0"),
              ::testing::ContainsRegex(
                  "Pair_coeff wet/hertz/mindlin: overlap_cap must be F0 or zero, got f0"));
  EXPECT_THAT(error_for_coeff(wet + "overlap_cap 0"),
              ::testing::ContainsRegex("overlap_cap must be F0 or zero, got 0"));
  EXPECT_THAT(error_for_coeff(wet + "coulomb"), ::testing::ContainsRegex("[Mm]issing argument"));
  EXPECT_THAT(error_for_coeff(wet + "overlap_cap"),
              ::testing::ContainsRegex("[Mm]issing argument"));
  // on a dry pair the choices would do nothing; the defaults given explicitly are harmless
  EXPECT_THAT(error_for_coeff("pair_coeff * * 1e5 0.3 0.3 0.1 coulomb total"),
              ::testing::ContainsRegex(
                  "coulomb total concerns the capillary bridge and has no effect on a dry pair"));
  EXPECT_THAT(
      error_for_coeff("pair_coeff * * 1e5 0.3 0.3 0.1 overlap_cap zero"),
      ::testing::ContainsRegex(
          "overlap_cap zero concerns the capillary bridge and has no effect on a dry pair"));
  EXPECT_EQ(error_for_coeff("pair_coeff * * 1e5 0.3 0.3 0.1 coulomb contact overlap_cap F0"), "");
  EXPECT_EQ(error_for_coeff(wet + "coulomb total overlap_cap zero"), "");
  EXPECT_THAT(error_for_coeff("pair_coeff * * 1e5 0.3 0.3 0.1 colour 3"),
              ::testing::ContainsRegex(
                  "allowed: .*visc_t, coulomb, overlap_cap, law, rupture, rolling, twisting\\)"));
}

// law and rupture: the names allowed, only on a wet pair, Willett's fit range, one law per scene, and
// two wet types of different laws or criteria do not mix
TEST(PairErrors, CapillaryLawKeywords)
{
  const std::string wet = "pair_coeff * * 1e5 0.3 0.3 0.1 gamma 1 volume 1e-3 ";
  EXPECT_THAT(error_for_coeff(wet + "law laplace"),
              ::testing::ContainsRegex("Pair_coeff wet/hertz/mindlin: law must be one of maugis, "
                                       "willett, rabinovich, soulie, got laplace"));
  EXPECT_THAT(
      error_for_coeff(wet + "rupture V"),
      ::testing::ContainsRegex(
          "Pair_coeff wet/hertz/mindlin: rupture must be one of cbrt, lian, willett, got V"));
  EXPECT_THAT(error_for_coeff(wet + "law"), ::testing::ContainsRegex("[Mm]issing argument"));
  EXPECT_THAT(error_for_coeff(wet + "rupture"), ::testing::ContainsRegex("[Mm]issing argument"));
  EXPECT_THAT(error_for_coeff("pair_coeff * * 1e5 0.3 0.3 0.1 law soulie"),
              ::testing::ContainsRegex(
                  "law concerns the capillary bridge and has no effect on a dry pair"));
  EXPECT_THAT(error_for_coeff("pair_coeff * * 1e5 0.3 0.3 0.1 rupture cbrt"),
              ::testing::ContainsRegex(
                  "rupture concerns the capillary bridge and has no effect on a dry pair"));
  EXPECT_THAT(error_for_coeff(wet + "law willett theta 55"),
              ::testing::ContainsRegex(
                  "law willett is fitted for contact angles up to 50 degrees, got theta 55"));
  EXPECT_EQ(error_for_coeff(wet + "law willett theta 50 rupture willett"), "");
  EXPECT_EQ(error_for_coeff(wet + "law rabinovich theta 80 rupture cbrt"), "");

  const std::string two = two_types();
  const std::string w = WET_COEFFS;
  {
    Session s;
    s.cmds(two + PS + "pair_coeff 1 1 " + w + " law soulie\npair_coeff 2 2 " + w + "\n");
    // the scene has two laws (whether pair 1 2 is given or mixed)
    EXPECT_LMP_ERROR(s, "run 0",
                     "type pair 2 2 has law maugis, another wet type pair law soulie: all wet "
                     "type pairs of a scene must use the same capillary law");
  }
  {
    Session s;
    s.cmds(two + PS + "pair_coeff 1 1 " + w + " rupture cbrt\npair_coeff 2 2 " + w + "\n");
    EXPECT_LMP_ERROR(s, "run 0",
                     "types 1 and 2 use different rupture criteria: set pair_coeff 1 2 explicitly");
    s.cmd("pair_coeff 1 2 " + w + " rupture willett");
    EXPECT_EQ(error_of(s, "run 0 post no"), "");
  }
  {
    // a dry type mixes with a wet one of any law (the mixed pair is dry)
    Session s;
    s.cmds(two + PS + "pair_coeff 1 1 " + w +
           " law willett rupture willett\npair_coeff 2 2 1e5 0.3 0.3 0.1\n");
    EXPECT_EQ(error_of(s, "run 0 post no"), "");
  }
}

// two wet types with different choices: no mixing (refused until the 1 2 pair is given); a dry type
// mixes with a wet one whatever the wet one chose (the mixed pair is dry)
TEST(PairErrors, MixingChoices)
{
  const std::string two = two_types();
  const std::string w = WET_COEFFS;
  {
    Session s;
    s.cmds(two + PS + "pair_coeff 1 1 " + w + " coulomb total\npair_coeff 2 2 " + w + "\n");
    EXPECT_LMP_ERROR(
        s, "run 0",
        "types 1 and 2 bound friction by different normal forces \\(coulomb contact vs "
        "total\\): set pair_coeff 1 2 explicitly");
    s.cmd("pair_coeff 1 2 " + w + " coulomb total");
    EXPECT_EQ(error_of(s, "run 0 post no"), "");
  }
  {
    Session s;
    s.cmds(two + PS + "pair_coeff 1 1 " + w + "\npair_coeff 2 2 " + w + " overlap_cap zero\n");
    EXPECT_LMP_ERROR(
        s, "run 0",
        "types 1 and 2 give different bridge forces in overlap \\(overlap_cap F0 vs zero\\)");
  }
  {
    Session s;
    s.cmds(two + PS + "pair_coeff 1 1 " + w +
           " coulomb total overlap_cap zero\npair_coeff 2 2 1e5 0.3 0.3 0.1\n");
    EXPECT_EQ(error_of(s, "run 0 post no"), "");
  }
  {
    // the same choice on both wet types mixes: the 1 2 pair has it
    Session s;
    s.cmds(two + PS + "pair_coeff 1 1 " + w + " overlap_cap zero\npair_coeff 2 2 " + w +
           " overlap_cap zero\n");
    s.cmd("set atom 2 x 0.999");
    s.cmd("run 0 post no");
    auto *a = s.lmp->atom;
    // in overlap: Hertz alone (F_N > 0 pushes grain 1 to -x), no -F0
    EXPECT_LT(a->f[a->map(1)][0], 0.0);
  }
}

// rolling and twisting resistance: stock pair granular's keywords, each value in its range, the
// friction they need, the mixing of unlike types, and no change of the history layout between runs
TEST(PairErrors, RollingTwistingValues)
{
  const std::string c = "pair_coeff * * 1e5 0.3 0.3 0.1 ";
  const std::pair<const char *, const char *> cases[] = {
      {"rolling sds -1 1 0.1", "rolling sds k_roll must be > 0, got -1"},
      {"rolling sds 0 1 0.1", "rolling sds k_roll must be > 0, got 0"},
      {"rolling sds 1e3 -1 0.1", "rolling sds gamma_roll must be >= 0, got -1"},
      {"rolling sds 1e3 1 -0.1", "rolling sds mu_roll must be >= 0, got -0.1"},
      {"twisting sds -1 1 0.1", "twisting sds k_twist must be > 0, got -1"},
      {"twisting sds 10 -1 0.1", "twisting sds gamma_twist must be >= 0, got -1"},
      {"twisting sds 10 1 -0.1", "twisting sds mu_twist must be >= 0, got -0.1"},
      {"rolling epsd 1 1 1", "rolling must be sds or none, got epsd"},
      {"twisting spring", "twisting must be sds, marshall or none, got spring"},
      {"rolling sds 1e3 1", "[Mm]issing argument"},
      {"twisting sds 1e3", "[Mm]issing argument"},
      {"rolling sds 1e3 x 0.1", "[Ee]xpected floating point"},
      {"rolling", "[Mm]issing argument"}};
  for (const auto &[words, message] : cases)
    EXPECT_THAT(error_for_coeff(c + words), ::testing::ContainsRegex(message)) << words;
  // resistance to rolling or twisting on frictionless grains
  EXPECT_THAT(
      error_for_coeff("pair_coeff * * 1e5 0.3 0 0.1 rolling sds 1e3 1 0.1"),
      ::testing::ContainsRegex("rolling resistance needs Coulomb friction: mu must be > 0"));
  EXPECT_THAT(
      error_for_coeff("pair_coeff * * 1e5 0.3 0 0.1 twisting marshall"),
      ::testing::ContainsRegex("twisting resistance needs Coulomb friction: mu must be > 0"));
  // stock pair granular does not require rolling with twisting marshall: neither does this style
  EXPECT_EQ(error_for_coeff(c + "twisting marshall"), "");
  EXPECT_EQ(error_for_coeff(c + "rolling sds 1e3 1 0.1 twisting sds 10 0 0.1 damp_t 0.5"), "");
  EXPECT_EQ(error_for_coeff(c + "rolling none twisting none"), "");
}

TEST(PairErrors, RollingMixingAndHistoryLayout)
{
  const std::string two = two_types(0.999);
  {
    // one type with rolling, one without: refused until the 1 2 pair is given, as stock's
    Session s;
    s.cmds(two + PS + "pair_coeff 1 1 1e5 0.3 0.3 0.1 rolling sds 1e3 1 0.1\n" +
           "pair_coeff 2 2 1e5 0.3 0.3 0.1\n");
    EXPECT_LMP_ERROR(s, "run 0",
                     "types 1 and 2 have different rolling or twisting models: set pair_coeff 1 "
                     "2 explicitly");
    s.cmd("pair_coeff 1 2 1e5 0.3 0.3 0.1");
    EXPECT_EQ(error_of(s, "run 0 post no"), "");
  }
  {
    // the same models mix as geometric means (stock's rule): the mixed pair's rolling spring
    // equals that of an explicit line with the mixed values
    Session a, b;
    a.cmds(two + PS + "pair_coeff 1 1 1e5 0.3 0.3 0.1 rolling sds 1e3 4 0.1\n" +
           "pair_coeff 2 2 1e5 0.3 0.3 0.1 rolling sds 4e3 1 0.4\n");
    b.cmds(two + PS + "pair_coeff * * 1e5 0.3 0.3 0.1 rolling sds 2e3 2 0.2\n");
    for (Session *s : {&a, &b}) {
      s->cmd("timestep 1e-5");
      s->cmd("velocity all set 0 0 0");
      s->cmd("set atom 1 omega 0 0 5");
      s->cmd("fix 1 all nve/sphere");
      s->cmd("run 20 post no");
    }
    const double ta = a.lmp->atom->torque[a.lmp->atom->map(1)][2];
    const double tb = b.lmp->atom->torque[b.lmp->atom->map(1)][2];
    EXPECT_LT(tb, 0.0);
    EXPECT_NEAR(ta, tb, 1e-12 * std::fabs(tb));
  }
  {
    // rolling given after the history was made without it: its contacts have no room for it
    Session s;
    s.cmds(two + PS + "pair_coeff * * 1e5 0.3 0.3 0.1\nrun 0 post no\n");
    s.cmd("pair_coeff * * 1e5 0.3 0.3 0.1 rolling sds 1e3 1 0.1");
    EXPECT_LMP_ERROR(s, "run 0",
                     "rolling or twisting resistance was added after the contact history was "
                     "created");
  }
  {
    // a restart file written without it: its contacts keep their tangential springs, and their
    // rolling and twisting springs start from zero (the forces are those without)
    const std::string file = fmt::format("/tmp/gw_roll_layout_{}.bin", getpid());
    Session s;
    s.cmds(two + PS + "pair_coeff * * 1e5 0.3 0.3 0.1\ntimestep 1e-5\n" +
           "set atom 1 omega 0 0 5\nfix 1 all nve/sphere\nrun 20 post no\n");
    s.cmd("write_restart " + file);
    Session with, without;
    for (Session *r : {&with, &without}) {
      r->cmd("read_restart " + file);
      r->cmd("fix 1 all nve/sphere");
    }
    with.cmd("pair_coeff * * 1e5 0.3 0.3 0.1 rolling sds 1e3 1 0.1");
    EXPECT_EQ(error_of(with, "run 0 post no"), "");
    without.cmd("run 0 post no");
    auto *a = with.lmp->atom, *b = without.lmp->atom;
    const int ia = a->map(1), ib = b->map(1);
    EXPECT_NE(b->f[ib][0], 0.0);
    EXPECT_EQ(a->f[ia][1], b->f[ib][1]);    // the tangential spring read back
    // a step on: the rolling spring loads and resists the spin
    with.cmd("run 1 post no");
    without.cmd("run 1 post no");
    EXPECT_LT(a->torque[a->map(1)][2],
              b->torque[b->map(1)][2] - 1e-3 * std::fabs(b->torque[b->map(1)][2]));
    std::remove(file.c_str());
  }
}
