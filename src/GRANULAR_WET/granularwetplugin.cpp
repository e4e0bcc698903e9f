/* ----------------------------------------------------------------------
   GRANULAR_WET plugin registration (GPL-2.0, as LAMMPS): every style of the
   package, nothing else. Pair styles use factory v1, fixes and computes v2.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "version.h"

#include "compute_flow_linearity.h"
#include "compute_flow_stress.h"
#include "compute_wet_liquid.h"
#include "fix_flow_stats.h"
#include "fix_neigh_history_wet.h"
#include "fix_sigma22_ly.h"
#include "pair_wet_hertz_mindlin.h"

using namespace LAMMPS_NS;

namespace {

template <class T> void *pair_creator(void *lmp)
{
  return new T(static_cast<LAMMPS *>(lmp));
}

template <class T> void *style_creator(void *lmp, int narg, char **arg)
{
  return new T(static_cast<LAMMPS *>(lmp), narg, arg);
}

// one style: pair styles are created by factory v1 (LAMMPS *), fixes and computes by v2
void register_one(lammpsplugin_regfunc reg, void *lmp, void *handle, const char *style,
                  const char *name, const char *info, lammpsplugin_factory1 *v1,
                  lammpsplugin_factory2 *v2)
{
  lammpsplugin_t p{};
  p.version = LAMMPS_VERSION;
  p.style = style;
  p.name = name;
  p.info = info;
  p.author = "GRANULAR_WET developers";
  if (v1)
    p.creator.v1 = v1;
  else
    p.creator.v2 = v2;
  p.handle = handle;
  (*reg)(&p, lmp);
}

void register_pair(lammpsplugin_regfunc reg, void *lmp, void *handle, const char *name,
                   const char *info, lammpsplugin_factory1 *creator)
{
  register_one(reg, lmp, handle, "pair", name, info, creator, nullptr);
}

void register_style(lammpsplugin_regfunc reg, void *lmp, void *handle, const char *style,
                    const char *name, const char *info, lammpsplugin_factory2 *creator)
{
  register_one(reg, lmp, handle, style, name, info, nullptr, creator);
}

}    // namespace

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto reg = (lammpsplugin_regfunc) regfunc;
  register_pair(reg, lmp, handle, "wet/hertz/mindlin",
                "Hertz-Mindlin-Coulomb contact with Maugis capillary bridges (GRANULAR_WET)",
                &pair_creator<PairWetHertzMindlin>);
  register_style(
      reg, lmp, handle, "fix", "flow/stats",
      "steady-state mean, block-transform error bar and tau_int of scalars (GRANULAR_WET)",
      &style_creator<FixFlowStats>);
  register_style(
      reg, lmp, handle, "compute", "flow/stress",
      "contact/capillary/kinetic stress split, coordination and bridge counts (GRANULAR_WET)",
      &style_creator<ComputeFlowStress>);
  register_style(
      reg, lmp, handle, "compute", "flow/linearity",
      "deviation of a binned v_x(y) profile from the affine shear profile (GRANULAR_WET)",
      &style_creator<ComputeFlowLinearity>);
  register_style(reg, lmp, handle, "compute", "wet/liquid",
                 "film and bridge liquid of liquid migration, liquid moved (GRANULAR_WET)",
                 &style_creator<ComputeWetLiquid>);
  register_style(
      reg, lmp, handle, "fix", "NEIGH_HISTORY/WET",
      "contact and bridge history of pair wet/hertz/mindlin, created by the pair (GRANULAR_WET)",
      &style_creator<FixNeighHistoryWet>);
  register_style(reg, lmp, handle, "fix", "sigma22/ly",
                 "sigma22 held by the box height in Lees-Edwards shear (GRANULAR_WET)",
                 &style_creator<FixSigma22Ly>);
}
