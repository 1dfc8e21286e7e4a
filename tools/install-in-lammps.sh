#!/bin/bash
# Put DAMAGE-SPH into a LAMMPS source tree as a CMake package:
#   bash tools/install-in-lammps.sh /path/to/lammps
#   cmake -S /path/to/lammps/cmake -B build-lammps -D PKG_DAMAGE-SPH=ON [...]
# Copies src/DAMAGE-SPH to <tree>/src/DAMAGE-SPH, cmake/DAMAGE-SPH.cmake to
# <tree>/cmake/Modules/Packages/, and adds DAMAGE-SPH to the package lists
# of <tree>/cmake/CMakeLists.txt (once). Needs FFTW3 (pkg-config fftw3) and
# Eigen 3 (its CMake package, libeigen3-dev).
set -euo pipefail
tree="${1:?usage: install-in-lammps.sh LAMMPS_SOURCE_TREE}"
here="$(cd "$(dirname "$0")/.." && pwd)"
cm="$tree/cmake/CMakeLists.txt"
[ -f "$cm" ] && [ -f "$tree/src/lammps.h" ] || { echo "install-in-lammps: $tree is not a LAMMPS source tree" >&2; exit 1; }

mkdir -p "$tree/src/DAMAGE-SPH"
# copy only what changed, so that an existing build recompiles only that
for f in "$here"/src/DAMAGE-SPH/*.cpp "$here"/src/DAMAGE-SPH/*.h; do
  cmp -s "$f" "$tree/src/DAMAGE-SPH/$(basename "$f")" || cp "$f" "$tree/src/DAMAGE-SPH/"
done
for f in "$tree"/src/DAMAGE-SPH/*; do
  [ -e "$here/src/DAMAGE-SPH/$(basename "$f")" ] || rm -f "$f"
done
cmp -s "$here/cmake/DAMAGE-SPH.cmake" "$tree/cmake/Modules/Packages/DAMAGE-SPH.cmake" || \
  cp "$here/cmake/DAMAGE-SPH.cmake" "$tree/cmake/Modules/Packages/DAMAGE-SPH.cmake"

if ! grep -q "DAMAGE-SPH" "$cm"; then
  grep -q '^set(STANDARD_PACKAGES$' "$cm" && grep -q '^foreach(PKG_WITH_INCL KSPACE ' "$cm" || {
    echo "install-in-lammps: $cm has no 'set(STANDARD_PACKAGES' / 'foreach(PKG_WITH_INCL KSPACE' line to extend" >&2; exit 1; }
  sed -i -e 's/^set(STANDARD_PACKAGES$/&\n  DAMAGE-SPH/' \
         -e 's/^foreach(PKG_WITH_INCL KSPACE /foreach(PKG_WITH_INCL DAMAGE-SPH KSPACE /' "$cm"
fi
echo "install-in-lammps: DAMAGE-SPH in $tree; configure with -D PKG_DAMAGE-SPH=ON"
