/* -*- c++ -*- DAMAGE-SPH: the package's style table, shared by the lmp
   driver (registration in LAMMPS' style maps) and the plugin loader. */

#ifndef LMP_DSPH_STYLES_H
#define LMP_DSPH_STYLES_H

#include <cstdio>

namespace LAMMPS_NS {
class LAMMPS;
class Pair;
class Fix;
class Compute;

namespace DSPHStyles {

  struct PairStyleEntry {
    const char *name;
    const char *info;
    Pair *(*create)(LAMMPS *);
  };
  struct FixStyleEntry {
    const char *name;
    const char *info;
    Fix *(*create)(LAMMPS *, int, char **);
  };
  struct ComputeStyleEntry {
    const char *name;
    const char *info;
    Compute *(*create)(LAMMPS *, int, char **);
  };

  // table sizes are compile-time constants so the plugin can make one
  // factory function per entry; dsph_styles.cpp checks them
  constexpr int npair_styles = 1, nfix_styles = 6, ncompute_styles = 4;
  extern const PairStyleEntry pair_styles[npair_styles];
  extern const FixStyleEntry fix_styles[nfix_styles];
  extern const ComputeStyleEntry compute_styles[ncompute_styles];

  // insert all package styles into the style maps of an existing instance
  void register_styles(LAMMPS *lmp);
  // the extra section of "lmp -h"
  void print_style_list(FILE *fp);

}    // namespace DSPHStyles
}    // namespace LAMMPS_NS

#endif
