// C entry point for Python (python/dsph.py): registers the package's styles
// in a LAMMPS instance made by Debian's python3-lammps. Built into
// build/libdsph_python.so against the same LAMMPS library (liblammps0), not
// part of the plugin or of an in-tree build.

#include "dsph_styles.h"

using namespace LAMMPS_NS;

// handle: lammps().lmp, the LAMMPS pointer of the library interface;
// returns the number of styles registered
extern "C" int dsph_register_styles(void *handle)
{
  if (!handle) return 0;
  DSPHStyles::register_styles(static_cast<LAMMPS *>(handle));
  return DSPHStyles::npair_styles + DSPHStyles::nfix_styles + DSPHStyles::ncompute_styles;
}
