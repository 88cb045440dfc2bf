// SPH-GODUNOV: the pair styles in force, for the hub to ask (sph_godunov_interfaces.h).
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
