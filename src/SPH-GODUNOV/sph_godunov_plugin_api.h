/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: the plugin registration interface of LAMMPS.

   The PyPI wheel does not ship LAMMPS's lammpsplugin.h, so the C struct the
   host's plugin loader reads is declared here with the same layout.
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifndef SPH_GODUNOV_PLUGIN_API_H
#define SPH_GODUNOV_PLUGIN_API_H

extern "C" {

typedef void *(lammpsplugin_factory1)(void *);
typedef void *(lammpsplugin_factory2)(void *, int, char **);

typedef struct {
  const char *version;    // LAMMPS version string the plugin was compiled for
  const char *style;      // "pair", "fix", "compute", ...
  const char *name;       // style name as used in input scripts
  const char *info;
  const char *author;
  union {
    lammpsplugin_factory1 *v1;    // pair, bond, ... : creator(LAMMPS *)
    lammpsplugin_factory2 *v2;    // fix, compute, region : creator(LAMMPS *, narg, arg)
  } creator;
  void *handle;    // the DSO handle, filled in by the host
} lammpsplugin_t;

typedef void (*lammpsplugin_regfunc)(lammpsplugin_t *, void *);

// entry point the host looks up with dlsym()
void lammpsplugin_init(void *lmp, void *handle, void *regfunc);
}

// the host's registry of loaded plugins (LAMMPS's plugin.h, which the wheel does not ship
// either): the index of a registered style, or -1, and the entry at an index
namespace LAMMPS_NS {
int plugin_find(const char *style, const char *name);
const lammpsplugin_t *plugin_get_info(int index);
}    // namespace LAMMPS_NS

#endif
