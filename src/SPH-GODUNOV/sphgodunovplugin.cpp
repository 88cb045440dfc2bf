// SPH-GODUNOV plugin registration: creators and one lammpsplugin_init, which says which build
// it is and refuses a second copy.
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

#include "error.h"
#include "lammps.h"
#include "utils.h"

#include <dlfcn.h>
#include <link.h>
#include <string>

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

/// the file a loaded shared object came from: of this one (the address of a function in it),
/// or of the one behind a dlopen handle
std::string file_of_this_plugin()
{
  Dl_info info;
  return dladdr(reinterpret_cast<void *>(&file_of_this_plugin), &info) && info.dli_fname
      ? info.dli_fname : "?";
}

std::string file_of_handle(void *handle)
{
  struct link_map *map = nullptr;
  return dlinfo(handle, RTLD_DI_LINKMAP, &map) == 0 && map && map->l_name ? map->l_name : "?";
}

}    // namespace

/* ----------------------------------------------------------------------
   the plugin says which build runs (version, commit, build folder, file);
   a second copy from another file would have its styles ignored by LAMMPS,
   one warning per style, and the run would use the first: that is an error
------------------------------------------------------------------------- */

extern "C" __attribute__((visibility("default"))) void lammpsplugin_init(void *lmp, void *handle,
                                                                         void *regfunc)
{
  auto host = static_cast<LAMMPS *>(lmp);
  const std::string here = file_of_this_plugin();
  const int loaded = plugin_find("fix", "sph/godunov");
  if (loaded >= 0) {
    void *other = plugin_get_info(loaded)->handle;
    if (other == handle) {
      utils::logmesg(host, "SPH-GODUNOV is loaded from {} already\n", here);
      return;
    }
    host->error->all(FLERR, "SPH-GODUNOV is already loaded from {}; plugin load {} would load a "
                     "second copy, whose styles LAMMPS ignores. Give plugin clear first (or run "
                     "a LAMMPS that does not load the installed package: the lammps.plugins "
                     "entry point of the lmp command and LAMMPS_PLUGIN_PATH load it)",
                     file_of_handle(other), here);
  }
  utils::logmesg(host, "SPH-GODUNOV {} (commit {}, built in {}) from {}\n", SPH_GODUNOV_VERSION,
                 SPH_GODUNOV_COMMIT, SPH_GODUNOV_BUILD_DIR, here);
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
