/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   Copyright (2003) Sandia Corporation.  Under the terms of Contract
   DE-AC04-94AL85000 with Sandia Corporation, the U.S. Government retains
   certain rights in this software.  This software is distributed under
   the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: the SPAM package developers
   The SPAM styles as a LAMMPS plugin: plugin load spamplugin.so
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "version.h"

#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"

#include "compute_spam_atom.h"
#include "compute_spam_radial.h"
#include "compute_spam_shape.h"
#include "compute_spam_temp.h"
#include "fix_spam_rk4.h"
#include "pair_spam_vdw.h"
#include "spam_temp.h"

#include <cstdio>
#include <string>
#ifdef SPAM_PLUGIN_OMP
#include "pair_spam_vdw_omp.h"
#endif

using namespace LAMMPS_NS;

namespace {
template <class T> void *new_pair(void *lmp)
{
  return new T((LAMMPS *) lmp);
}
template <class T> void *new_styled(void *lmp, int narg, char **arg)
{
  return new T((LAMMPS *) lmp, narg, arg);
}

// whether LAMMPS knows a style of that kind and name already (built in, or loaded before)
bool known(LAMMPS *lmp, const std::string &kind, const std::string &name)
{
  if (kind == "pair") return lmp->force->pair_map->count(name) > 0;
  if (kind == "fix") return lmp->modify->fix_map->count(name) > 0;
  if (kind == "compute") return lmp->modify->compute_map->count(name) > 0;
  if (kind == "command") return lmp->input->command_map->count(name) > 0;
  return true;
}

// one registration per style, each with the library's handle (LAMMPS counts them, and
// closes the library when the last of its styles is unloaded).  LAMMPS prints "Loading
// plugin: <info> by <author>" for each: the first style prints it, the others are registered
// with the screen and log file set aside, unless LAMMPS has something to say about them (a
// style of that name exists: it warns that the plugin overrides it, or ignores the load)
struct Registrar {
  LAMMPS *lmp;
  void *handle;
  lammpsplugin_regfunc add;
  int count;
  void style(const char *kind, const char *name, lammpsplugin_factory1 *one, lammpsplugin_factory2 *two)
  {
    lammpsplugin_t plugin;
    plugin.version = LAMMPS_VERSION;
    plugin.style = kind;
    plugin.name = name;
    plugin.info = "SPAM (smoothed-particle van der Waals fluid): pair spam/vdw, fix spam/rk4, "
                  "compute spam/atom|radial|shape|temp, command spam_temp";
    plugin.author = "the SPAM package developers";
    if (one) plugin.creator.v1 = one;
    else plugin.creator.v2 = two;
    plugin.handle = handle;
    const bool quiet = count++ > 0 && !known(lmp, kind, name);
    FILE *screen = lmp->screen, *logfile = lmp->logfile;
    if (quiet) lmp->screen = lmp->logfile = nullptr;
    (*add)(&plugin, lmp);
    lmp->screen = screen;
    lmp->logfile = logfile;
  }
};
}    // namespace

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  Registrar reg{(LAMMPS *) lmp, handle, (lammpsplugin_regfunc) regfunc, 0};
  reg.style("pair", "spam/vdw", &new_pair<PairSPAMVdw>, nullptr);
#ifdef SPAM_PLUGIN_OMP
  reg.style("pair", "spam/vdw/omp", &new_pair<PairSPAMVdwOMP>, nullptr);
#endif
  reg.style("fix", "spam/rk4", nullptr, &new_styled<FixSPAMRK4>);
  reg.style("compute", "spam/atom", nullptr, &new_styled<ComputeSPAMAtom>);
  reg.style("compute", "spam/radial", nullptr, &new_styled<ComputeSPAMRadial>);
  reg.style("compute", "spam/shape", nullptr, &new_styled<ComputeSPAMShape>);
  reg.style("compute", "spam/temp", nullptr, &new_styled<ComputeSPAMTemp>);
  reg.style("command", "spam_temp", &new_pair<SPAMTemp>, nullptr);
}
