// SPH-GODUNOV: finding the hub (fix sph/godunov) through its interface.
// Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.

#include "sph_godunov_interfaces.h"

#include "error.h"
#include "fix.h"
#include "force.h"
#include "lammps.h"
#include "modify.h"
#include "pair.h"
#include "utils.h"

#include <algorithm>

namespace LAMMPS_NS {
namespace SPHHub {

Hub *find_optional_hub(LAMMPS *lmp, const char *caller)
{
  auto hubs = lmp->modify->get_fix_by_style("^sph/godunov$");
  if (hubs.empty()) return nullptr;
  if (hubs.size() > 1) lmp->error->all(FLERR, "{}: more than one fix sph/godunov", caller);
  return dynamic_cast<Hub *>(hubs.front());
}

Hub &find_hub(LAMMPS *lmp, const char *caller)
{
  Hub *hub = find_optional_hub(lmp, caller);
  if (!hub) lmp->error->all(FLERR, "{} requires fix sph/godunov", caller);
  return *hub;
}

/* ----------------------------------------------------------------------
   every pair style in force: the pair style itself or each sub-style of a
   hybrid (found by name through Force::pair_match, since the host's public
   headers do not include the hybrid's class)
------------------------------------------------------------------------- */

std::vector<Pair *> pair_styles_in_force(Force *force)
{
  std::vector<Pair *> styles;
  if (!force->pair) return styles;
  if (!utils::strmatch(force->pair_style, "^hybrid")) return {force->pair};
  for (const auto &entry : *force->pair_map)
    for (int k = 1;; ++k) {
      Pair *sub = force->pair_match(entry.first, 1, k);
      if (!sub || std::find(styles.begin(), styles.end(), sub) != styles.end()) break;
      styles.push_back(sub);
    }
  return styles;
}

}    // namespace SPHHub
}    // namespace LAMMPS_NS
