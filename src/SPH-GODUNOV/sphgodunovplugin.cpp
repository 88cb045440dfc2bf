// SPH-GODUNOV plugin registration: creators and one lammpsplugin_init, nothing else.
// Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.

#include "sph_godunov_plugin_api.h"
#include "sph_godunov_version.h"

#include "fix_sph_godunov.h"
#include "fix_sph_godunov_block.h"
#include "fix_sph_godunov_gravity.h"
#include "fix_sph_godunov_integrate.h"
#include "pair_godunov_sph.h"
#include "pair_sph_standard.h"
#include "pair_sph_viscous_double_sum.h"
#include "pair_sph_viscous_single_sum.h"

using namespace LAMMPS_NS;

namespace {

template <class PairStyle> void *pair_creator(void *lmp)
{
  return new PairStyle(static_cast<LAMMPS *>(lmp));
}

template <class FixStyle> void *fix_creator(void *lmp, int narg, char **arg)
{
  return new FixStyle(static_cast<LAMMPS *>(lmp), narg, arg);
}

void register_style(lammpsplugin_regfunc register_plugin, void *lmp, void *handle,
                    const char *style, const char *name, const char *info,
                    lammpsplugin_factory1 *pair_factory, lammpsplugin_factory2 *fix_factory)
{
  lammpsplugin_t plugin;
  plugin.version = SPH_GODUNOV_HOST_LAMMPS_VERSION;
  plugin.style = style;
  plugin.name = name;
  plugin.info = info;
  plugin.author = "SPH-GODUNOV developers";
  if (pair_factory)
    plugin.creator.v1 = pair_factory;
  else
    plugin.creator.v2 = fix_factory;
  plugin.handle = handle;
  register_plugin(&plugin, lmp);
}

}    // namespace

extern "C" __attribute__((visibility("default"))) void lammpsplugin_init(void *lmp, void *handle,
                                                                         void *regfunc)
{
  auto register_plugin = (lammpsplugin_regfunc) regfunc;

  register_style(register_plugin, lmp, handle, "fix", "sph/godunov",
                 "SPH-GODUNOV state: density, smoothing length, gradients", nullptr,
                 &fix_creator<FixSPHGodunov>);
  register_style(register_plugin, lmp, handle, "fix", "sph/godunov/integrate",
                 "SPH-GODUNOV integrator with adaptive timestep", nullptr,
                 &fix_creator<FixSPHGodunovIntegrate>);
  register_style(register_plugin, lmp, handle, "fix", "sph/godunov/block",
                 "SPH-GODUNOV moving boundary block", nullptr, &fix_creator<FixSPHGodunovBlock>);
  register_style(register_plugin, lmp, handle, "fix", "sph/godunov/gravity",
                 "SPH-GODUNOV central point-mass gravity with accretion radius", nullptr,
                 &fix_creator<FixSPHGodunovGravity>);
  register_style(register_plugin, lmp, handle, "pair", "godunov/sph",
                 "SPH-GODUNOV Godunov SPH hydrodynamics", &pair_creator<PairGodunovSPH>, nullptr);
  register_style(register_plugin, lmp, handle, "pair", "sph/standard",
                 "SPH-GODUNOV standard SPH with artificial viscosity", &pair_creator<PairSPHStandard>,
                 nullptr);
  register_style(register_plugin, lmp, handle, "pair", "sph/viscous/double-sum",
                 "SPH-GODUNOV double-summation shear viscosity", &pair_creator<PairSPHViscousDoubleSum>,
                 nullptr);
  register_style(register_plugin, lmp, handle, "pair", "sph/viscous/single-sum",
                 "SPH-GODUNOV single-sum (Morris) shear viscosity",
                 &pair_creator<PairSPHViscousSingleSum>, nullptr);
}
