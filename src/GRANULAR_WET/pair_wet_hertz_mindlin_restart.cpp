/* ----------------------------------------------------------------------
   GRANULAR_WET: wet frictional spheres for LAMMPS (GPL-2.0, as LAMMPS).

   Pair wet/hertz/mindlin: the coefficients in restart files (format 5) and
   in data files (write_data).
------------------------------------------------------------------------- */

#include "pair_wet_hertz_mindlin.h"
#include "pair_wet_hertz_mindlin_common.h"

#include "atom.h"
#include "comm.h"
#include "error.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace GranularWet;
using namespace PairWetHertzMindlinCommon;

/* ---------------------------------------------------------------------- */

void PairWetHertzMindlin::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        const double vals[8] = {E[i][j],      nu[i][j],    mu[i][j],     zeta[i][j],
                                damp_t[i][j], gamma[i][j], volume[i][j], theta[i][j]};
        fwrite(vals, sizeof(double), 8, fp);
        fwrite(&vratio[i][j], sizeof(int), 1, fp);
        const double lub[2] = {eta[i][j], hmin[i][j]};
        fwrite(lub, sizeof(double), 2, fp);
        fwrite(&visc_t[i][j], sizeof(int), 1, fp);
        const int choice[4] = {coulomb[i][j], overlap[i][j], caplaw[i][j], rupture_rule[i][j]};
        fwrite(choice, sizeof(int), 4, fp);
        // rolling and twisting models and coefficients (formats 4 and 5)
        const int models[2] = {roll_model[i][j], twist_model[i][j]};
        fwrite(models, sizeof(int), 2, fp);
        const double rt[6] = {k_roll[i][j],  gamma_roll[i][j],  mu_roll[i][j],
                              k_twist[i][j], gamma_twist[i][j], mu_twist[i][j]};
        fwrite(rt, sizeof(double), 6, fp);
      }
    }
}

void PairWetHertzMindlin::read_restart(FILE *fp)
{
  const int format = read_restart_format(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (!setflag[i][j]) continue;
      // as write_restart writes them: 8 doubles, vratio, eta and hmin, visc_t, coulomb and overlap,
      // and (format 5) law and rupture; files of formats 3 and 4 have today's defaults for those
      double vals[8], lub[2];
      int ints[6] = {0, 0, 0, 0, LAW_MAUGIS, RUPTURE_LIAN};
      const int nchoice = format >= 5 ? 5 : 3;
      if (me == 0) {
        utils::sfread(FLERR, vals, sizeof(double), 8, fp, nullptr, error);
        utils::sfread(FLERR, &ints[0], sizeof(int), 1, fp, nullptr, error);
        utils::sfread(FLERR, lub, sizeof(double), 2, fp, nullptr, error);
        utils::sfread(FLERR, &ints[1], sizeof(int), nchoice, fp, nullptr, error);
      }
      MPI_Bcast(vals, 8, MPI_DOUBLE, 0, world);
      MPI_Bcast(lub, 2, MPI_DOUBLE, 0, world);
      MPI_Bcast(ints, 6, MPI_INT, 0, world);
      if (ints[4] < 0 || ints[4] >= (int) LAW_NAMES.size() || ints[5] < 0 ||
          ints[5] >= (int) RUPTURE_NAMES.size())
        error->all(FLERR,
                   "Pair {}: restart file has unknown law/rupture values {} {} for types {} {}: "
                   "the file is corrupt",
                   STYLE, ints[4], ints[5], i, j);
      if ((ints[2] != COULOMB_CONTACT && ints[2] != COULOMB_TOTAL) ||
          (ints[3] != OVERLAP_F0 && ints[3] != OVERLAP_ZERO))
        error->all(
            FLERR,
            "Pair {}: restart file has unknown coulomb/overlap_cap values {} {} for types {} "
            "{}: the file is corrupt",
            STYLE, ints[2], ints[3], i, j);
      E[i][j] = vals[0];
      nu[i][j] = vals[1];
      mu[i][j] = vals[2];
      zeta[i][j] = vals[3];
      damp_t[i][j] = vals[4];
      gamma[i][j] = vals[5];
      volume[i][j] = vals[6];
      theta[i][j] = vals[7];
      vratio[i][j] = ints[0];
      eta[i][j] = lub[0];
      hmin[i][j] = lub[1];
      visc_t[i][j] = ints[1];
      coulomb[i][j] = ints[2];
      overlap[i][j] = ints[3];
      caplaw[i][j] = ints[4];
      rupture_rule[i][j] = ints[5];
      // format 3 (written before rolling and twisting existed): none
      int models[2] = {ROLL_NONE, TWIST_NONE};
      double rt[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
      if (format >= 4) {
        if (me == 0) {
          utils::sfread(FLERR, models, sizeof(int), 2, fp, nullptr, error);
          utils::sfread(FLERR, rt, sizeof(double), 6, fp, nullptr, error);
        }
        MPI_Bcast(models, 2, MPI_INT, 0, world);
        MPI_Bcast(rt, 6, MPI_DOUBLE, 0, world);
        if ((models[0] != ROLL_NONE && models[0] != ROLL_SDS) ||
            (models[1] != TWIST_NONE && models[1] != TWIST_SDS && models[1] != TWIST_MARSHALL))
          error->all(FLERR,
                     "Pair {}: restart file has unknown rolling/twisting models {} {} for types {} "
                     "{}: the file is corrupt",
                     STYLE, models[0], models[1], i, j);
      }
      roll_model[i][j] = models[0];
      twist_model[i][j] = models[1];
      k_roll[i][j] = rt[0];
      gamma_roll[i][j] = rt[1];
      mu_roll[i][j] = rt[2];
      k_twist[i][j] = rt[3];
      gamma_twist[i][j] = rt[4];
      mu_twist[i][j] = rt[5];
    }
}

// The settings start with the tag -format (a negative whole number), then dt_fraction. Format 4: the
// coefficients of write_restart per type pair. Still read: format 4 (rolling and twisting, without
// law, rupture and liquid migration) and format 3 (none of them)
static constexpr double RESTART_FORMAT = 5.0, RESTART_FORMAT_OLDEST = 3.0;

void PairWetHertzMindlin::write_restart_settings(FILE *fp)
{
  const double tag = -RESTART_FORMAT;
  fwrite(&tag, sizeof(double), 1, fp);
  fwrite(&dt_fraction, sizeof(double), 1, fp);
  // format 5: liquid migration (its parameters, the quantum, the history values per pair, the name
  // of the film vector)
  const double mig[6] = {(double) migration, mig_vmin, mig_draw,
                         mig_spread,         quantum,  (double) nhist};
  fwrite(mig, sizeof(double), 6, fp);
  const int len = migration ? (int) film_name.size() : 0;
  fwrite(&len, sizeof(int), 1, fp);
  if (len) fwrite(film_name.data(), sizeof(char), len, fp);
}

void PairWetHertzMindlin::read_restart_settings(FILE *fp)
{
  read_restart_format(fp);
}

// the settings; returns the file's format
int PairWetHertzMindlin::read_restart_format(FILE *fp)
{
  double vals[2] = {0.0, 0.0};
  if (comm->me == 0) utils::sfread(FLERR, vals, sizeof(double), 2, fp, nullptr, error);
  MPI_Bcast(vals, 2, MPI_DOUBLE, 0, world);
  const double tag = vals[0];
  dt_fraction = vals[1];
  if (tag != -RESTART_FORMAT && tag != -4.0 && tag != -RESTART_FORMAT_OLDEST)
    error->all(
        FLERR,
        "Pair {}: restart file starts with {} where the format tag {} (or -4, {}) belongs: the "
        "file is corrupt, of another format or not written by this pair style",
        STYLE, tag, -RESTART_FORMAT, -RESTART_FORMAT_OLDEST);
  if (!(dt_fraction > 0.0) || !std::isfinite(dt_fraction))
    error->all(
        FLERR,
        "Pair {}: restart file has dt_fraction {}, not a positive number: the file is corrupt",
        STYLE, dt_fraction);
  const int format = static_cast<int>(-tag);
  if (format >= 5) {
    double mig[6];
    int len = 0;
    if (comm->me == 0) {
      utils::sfread(FLERR, mig, sizeof(double), 6, fp, nullptr, error);
      utils::sfread(FLERR, &len, sizeof(int), 1, fp, nullptr, error);
    }
    MPI_Bcast(mig, 6, MPI_DOUBLE, 0, world);
    MPI_Bcast(&len, 1, MPI_INT, 0, world);
    if (len < 0 || len > 4096 || (mig[5] != NHIST && mig[5] != NHIST + 1 && mig[5] != NHIST_ROLL))
      error->all(FLERR, "Pair {}: restart file has a corrupt migration record", STYLE);
    std::string name(len, ' ');
    if (comm->me == 0 && len) utils::sfread(FLERR, &name[0], sizeof(char), len, fp, nullptr, error);
    MPI_Bcast(&name[0], len, MPI_CHAR, 0, world);
    migration = mig[0] != 0.0;
    mig_vmin = mig[1];
    mig_draw = mig[2];
    mig_spread = mig[3];
    quantum = mig[4];
    restart_nhist = (int) mig[5];
    film_name = name;
  }
  return format;
}

/* ---------------------------------------------------------------------- */

static void write_coeff_line(FILE *fp, double E, double nu, double mu, double zeta, double damp_t,
                             double gamma, double volume, double theta, int ratio, double eta,
                             double hmin, int visc_t, int coulomb, int overlap, int law,
                             int rupture, const std::string &more)
{
  fmt::print(fp, " {:.17g} {:.17g} {:.17g} {:.17g} damp_t {:.17g}", E, nu, mu, zeta, damp_t);
  if (gamma > 0.0)
    fmt::print(fp, " gamma {:.17g} {} {:.17g} theta {:.17g}", gamma, ratio ? "vratio" : "volume",
               volume, theta);
  if (gamma > 0.0 && eta > 0.0) {
    fmt::print(fp, " viscosity {:.17g} visc_t {}", eta, visc_t ? "yes" : "no");
    if (hmin > 0.0) fmt::print(fp, " hmin {:.17g}", hmin);
  }
  if (gamma > 0.0)
    fmt::print(fp, " coulomb {} overlap_cap {}", coulomb == COULOMB_TOTAL ? "total" : "contact",
               overlap == OVERLAP_ZERO ? "zero" : "F0");
  if (gamma > 0.0 && (law != LAW_MAUGIS || rupture != RUPTURE_LIAN))
    fmt::print(fp, " law {} rupture {}", LAW_NAMES[law], RUPTURE_NAMES[rupture]);
  fmt::print(fp, "{}\n", more);
}

void PairWetHertzMindlin::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++) {
    fmt::print(fp, "{}", i);
    write_coeff_line(fp, E[i][i], nu[i][i], mu[i][i], zeta[i][i], damp_t[i][i], gamma[i][i],
                     volume[i][i], theta[i][i], vratio[i][i], eta[i][i], hmin[i][i], visc_t[i][i],
                     coulomb[i][i], overlap[i][i], caplaw[i][i], rupture_rule[i][i],
                     rolling_words(i, i));
  }
}

void PairWetHertzMindlin::write_data_all(FILE *fp)
{
  // every pair I <= J, as read_data's PairIJ Coeffs needs. A mixed pair is written as an explicit
  // one: its E*, G* as the one material that gives them (equivalent_material), the mixed values of
  // the rest (init_one has set them)
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      double Ej = E[i][j], nuj = nu[i][j];
      if (!setflag[i][j])
        equivalent_material(effective_youngs(E[i][i], nu[i][i], E[j][j], nu[j][j]),
                            effective_shear(E[i][i], nu[i][i], E[j][j], nu[j][j]), Ej, nuj);
      fmt::print(fp, "{} {}", i, j);
      write_coeff_line(fp, Ej, nuj, mu[i][j], zeta[i][j], damp_t[i][j], gamma[i][j], volume[i][j],
                       theta[i][j], vratio[i][j], eta[i][j], hmin[i][j], visc_t[i][j],
                       coulomb[i][j], overlap[i][j], caplaw[i][j], rupture_rule[i][j],
                       rolling_words(i, j));
    }
}
