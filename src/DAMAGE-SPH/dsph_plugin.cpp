// Plugin entry point: "plugin load dsphplugin.so" in a LAMMPS built with the
// PLUGIN package registers the same styles the lmp driver has built in.

// In a LAMMPS tree (cmake/DAMAGE-SPH.cmake defines DSPH_IN_TREE) the
// styles are built in and this file is empty.
#ifndef DSPH_IN_TREE

#include "dsph_styles.h"

#include "lammpsplugin.h"
#include "version.h"

using namespace LAMMPS_NS;

namespace {
template <int I> void *pair_factory(void *lmp)
{
  return DSPHStyles::pair_styles[I].create(static_cast<LAMMPS *>(lmp));
}
template <int I> void *fix_factory(void *lmp, int narg, char **arg)
{
  return DSPHStyles::fix_styles[I].create(static_cast<LAMMPS *>(lmp), narg, arg);
}
template <int I> void *compute_factory(void *lmp, int narg, char **arg)
{
  return DSPHStyles::compute_styles[I].create(static_cast<LAMMPS *>(lmp), narg, arg);
}
// the plugin API wants plain function pointers: one instantiation per entry
lammpsplugin_factory1 *const pair_factories[] = {&pair_factory<0>};
lammpsplugin_factory2 *const fix_factories[] = {&fix_factory<0>, &fix_factory<1>, &fix_factory<2>,
                                                 &fix_factory<3>, &fix_factory<4>, &fix_factory<5>};
lammpsplugin_factory2 *const compute_factories[] = {&compute_factory<0>, &compute_factory<1>,
                                                     &compute_factory<2>, &compute_factory<3>};
static_assert(sizeof(pair_factories) / sizeof(pair_factories[0]) == DSPHStyles::npair_styles,
              "one pair factory per entry of DSPHStyles::pair_styles");
static_assert(sizeof(fix_factories) / sizeof(fix_factories[0]) == DSPHStyles::nfix_styles,
              "one fix factory per entry of DSPHStyles::fix_styles");
static_assert(sizeof(compute_factories) / sizeof(compute_factories[0]) == DSPHStyles::ncompute_styles,
              "one compute factory per entry of DSPHStyles::compute_styles");
}    // namespace

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto reg = (lammpsplugin_regfunc) regfunc;
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.author = "DAMAGE-SPH developers";
  plugin.handle = handle;

  const int np = DSPHStyles::npair_styles, nf = DSPHStyles::nfix_styles, nc = DSPHStyles::ncompute_styles;

  plugin.style = "pair";
  for (int i = 0; i < np; ++i) {
    plugin.name = DSPHStyles::pair_styles[i].name;
    plugin.info = DSPHStyles::pair_styles[i].info;
    plugin.creator.v1 = pair_factories[i];
    (*reg)(&plugin, lmp);
  }
  plugin.style = "fix";
  for (int i = 0; i < nf; ++i) {
    plugin.name = DSPHStyles::fix_styles[i].name;
    plugin.info = DSPHStyles::fix_styles[i].info;
    plugin.creator.v2 = fix_factories[i];
    (*reg)(&plugin, lmp);
  }
  plugin.style = "compute";
  for (int i = 0; i < nc; ++i) {
    plugin.name = DSPHStyles::compute_styles[i].name;
    plugin.info = DSPHStyles::compute_styles[i].info;
    plugin.creator.v2 = compute_factories[i];
    (*reg)(&plugin, lmp);
  }
}

#endif    // DSPH_IN_TREE
