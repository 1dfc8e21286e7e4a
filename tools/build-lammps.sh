#!/bin/bash
# Build, once each, two LAMMPS with the PLUGIN and MACHDYN packages and
# shared libraries:
#  - from the same Debian 12 source as the system library (29 Sep 2021):
#    hosts the DAMAGE-SPH plugin and the MACHDYN speed anchors;
#    $DSPH_CACHE/lammps-plugin/bin/lmp (+ lib/liblammps.so)
#  - from Debian 13's source of LAMMPS 4 Feb 2025 (tools/setup-deps.sh
#    fetches it): the plugin and in-tree tests against current LAMMPS;
#    $DSPH_CACHE/lammps-4Feb2025/bin/lmp (+ lib/liblammps.so)
# and a third, 4Feb2025 with DAMAGE-SPH as an in-tree package
# (tools/install-in-lammps.sh, -D PKG_DAMAGE-SPH=ON) and no other optional
# package: $DSPH_CACHE/lammps-4Feb2025-dsph/bin/lmp. Its build folder is
# kept, so a change of src/DAMAGE-SPH recompiles only the package.
# A build is skipped when its install carries the stamp of the same source
# and options.
set -euo pipefail
CACHE="${DSPH_CACHE:-/var/cache/damage-sph}"
say() { echo "build-lammps: $*"; }

# build_one SRC DEST STAMP_EXTRA EXTRA_CMAKE_ARGS...
build_one() {
  local src="$1" dest="$2" extra="$3"; shift 3
  [ -f "$src/.version" ] || { echo "build-lammps: no LAMMPS source in $src; run tools/setup-deps.sh first" >&2; exit 1; }
  local stamp="$(cat "$src/.version") PLUGIN MACHDYN shared rpath Release$extra"
  if [ -x "$dest/bin/lmp" ] && [ -f "$dest/.stamp" ] && [ "$(cat "$dest/.stamp")" = "$stamp" ]; then
    say "cached: $dest/bin/lmp ($stamp)"
    return 0
  fi
  say "building LAMMPS ($stamp) into $dest; takes several minutes"
  local b="$dest-build" t0=$SECONDS
  rm -rf "$b"
  cmake -S "$src/cmake" -B "$b" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$dest" \
    -DBUILD_SHARED_LIBS=ON -DCMAKE_INSTALL_RPATH="$dest/lib" -DBUILD_MPI=ON -DBUILD_OMP=OFF \
    -DLAMMPS_SIZES=smallbig -DPKG_PLUGIN=ON -DPKG_MACHDYN=ON -DDOWNLOAD_EIGEN3=OFF \
    -DWITH_JPEG=ON -DWITH_PNG=ON -DWITH_GZIP=ON -DWITH_FFMPEG=OFF "$@" >"$b.cmake.log" 2>&1 \
    || { tail -30 "$b.cmake.log"; exit 1; }
  cmake --build "$b" -j "$(nproc)" >"$b.build.log" 2>&1 || { tail -30 "$b.build.log"; exit 1; }
  cmake --install "$b" >/dev/null
  echo "$stamp" > "$dest/.stamp"
  rm -rf "$b"
  say "done: $dest/bin/lmp ($((SECONDS - t0)) s)"
}

build_one "$CACHE/lammps-src" "$CACHE/lammps-plugin" "" -DLAMMPS_EXCEPTIONS=OFF
# 4Feb2025 always has exceptions and wants C++17. Both 4Feb2025 builds are
# for the tests only: -O1 compiles in less than half the time of -O3
O1="-O1 -DNDEBUG"
build_one "$CACHE/lammps-src-4Feb2025" "$CACHE/lammps-4Feb2025" " C++17 -O1" -DCMAKE_CXX_STANDARD=17 \
  -DCMAKE_CXX_FLAGS_RELEASE="$O1"

# in-tree: a copy of the 4Feb2025 tree (without doc, examples, bench) with
# the package put in it; rebuilt (incrementally) when the package changes
here="$(cd "$(dirname "$0")/.." && pwd)"
SRC25="$CACHE/lammps-src-4Feb2025"
TREE="$CACHE/lammps-4Feb2025-dsph-src"
DEST="$CACHE/lammps-4Feb2025-dsph"
B="$DEST-build"
pkg_hash=$(cat "$here"/src/DAMAGE-SPH/* "$here/cmake/DAMAGE-SPH.cmake" "$here/tools/install-in-lammps.sh" | sha256sum | cut -c1-16)
flags="static C++17 $O1"
stamp="$(cat "$SRC25/.version") DAMAGE-SPH in-tree $flags $pkg_hash"
if [ -x "$DEST/bin/lmp" ] && [ -f "$DEST/.stamp" ] && [ "$(cat "$DEST/.stamp")" = "$stamp" ]; then
  say "cached: $DEST/bin/lmp ($stamp)"
  exit 0
fi
t0=$SECONDS
if [ ! -f "$TREE/.version" ] || [ "$(cat "$TREE/.version")" != "$(cat "$SRC25/.version")" ]; then
  rm -rf "$TREE" "$B"
  mkdir -p "$TREE"
  for d in "$SRC25"/* "$SRC25/.version"; do
    case "$(basename "$d")" in doc|examples|bench|unittest) ;; *) cp -a "$d" "$TREE/" ;; esac
  done
fi
bash "$here/tools/install-in-lammps.sh" "$TREE" >/dev/null
# the kept build folder is reused only when configured with these options
if [ ! -f "$B/.flags" ] || [ "$(cat "$B/.flags")" != "$flags" ]; then
  rm -rf "$B"
fi
say "building LAMMPS with DAMAGE-SPH in-tree ($stamp) into $DEST"
if [ ! -f "$B/CMakeCache.txt" ]; then
  cmake -S "$TREE/cmake" -B "$B" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$DEST" \
    -DBUILD_SHARED_LIBS=OFF -DBUILD_MPI=ON -DBUILD_OMP=OFF -DCMAKE_CXX_STANDARD=17 -DCMAKE_CXX_FLAGS_RELEASE="$O1" \
    -DLAMMPS_SIZES=smallbig -DPKG_DAMAGE-SPH=ON \
    -DWITH_JPEG=ON -DWITH_PNG=ON -DWITH_GZIP=ON -DWITH_FFMPEG=OFF >"$B.cmake.log" 2>&1 \
    || { tail -30 "$B.cmake.log"; rm -rf "$B"; exit 1; }
  echo "$flags" > "$B/.flags"
fi
cmake --build "$B" -j "$(nproc)" >"$B.build.log" 2>&1 || { tail -30 "$B.build.log"; exit 1; }
# static build: the executable is all there is to install (LAMMPS'
# install step also wants the doc, examples and bench folders left out)
install -D -m 755 "$B/lmp" "$DEST/bin/lmp"
echo "$stamp" > "$DEST/.stamp"
say "done: $DEST/bin/lmp ($((SECONDS - t0)) s)"
