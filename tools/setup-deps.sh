#!/bin/bash
# Install what DAMAGE-SPH needs on Debian 12 (run as root) and fetch the
# LAMMPS source package whose headers match the installed liblammps0.
# Idempotent: a second run installs and downloads nothing.
set -euo pipefail

CACHE="${DSPH_CACHE:-/var/cache/damage-sph}"
# libeigen3-dev: the closed-form 3x3 principal stresses of DAMAGE-SPH
# (dsph_principal.h), and the MACHDYN package of tools/build-lammps.sh
PKGS=(lammps liblammps-dev liblammps0 openmpi-bin libopenmpi-dev libeigen3-dev
      libfftw3-dev libpng-dev libjpeg-dev libgtest-dev cmake g++ make dpkg-dev
      python3 python3-numpy python3-matplotlib python3-lammps)

say() { echo "setup-deps: $*"; }

# add_deb_src FILE SUITES...: a deb-src entry for Debian's main archive
add_deb_src() {
  local file="$1"; shift
  say "adding a deb-src entry ($file: $*)"
  printf 'Types: deb-src\nURIs: http://deb.debian.org/debian\nSuites: %s\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' \
    "$*" | $SUDO tee "$file" >/dev/null
  $SUDO apt-get update -q
}

missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"

if [ ${#missing[@]} -gt 0 ]; then
  say "installing: ${missing[*]}"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  say "all ${#PKGS[@]} packages already installed"
fi

# LAMMPS source of exactly the installed binary version (headers + source builds)
ver=$(dpkg-query -W -f='${Version}' liblammps0)
upstream=${ver%%+*}            # e.g. 20220106.git7586adbb6a
upstream=${upstream#*:}
src="$CACHE/lammps-src"
if [ -f "$src/.version" ] && [ "$(cat "$src/.version")" = "$ver" ]; then
  say "LAMMPS source $ver already in $src"
else
  if ! grep -rqs '^Types:.*deb-src' /etc/apt/sources.list.d/ && \
     ! grep -qs '^deb-src' /etc/apt/sources.list; then
    add_deb_src /etc/apt/sources.list.d/damage-sph-src.sources bookworm bookworm-updates
  fi
  # Debian's patches touch the doc build, tools/phonon and the potentials
  # search path (utils.cpp, PYTHON, ML-IAP), no header: unpacked without them
  say "downloading LAMMPS source package lammps=$ver into $CACHE"
  $SUDO mkdir -p "$CACHE"
  tmp=$(mktemp -d "$CACHE/dl.XXXX")
  (cd "$tmp" && apt-get source -q --download-only "lammps=$ver" && \
     dpkg-source -x --skip-patches ./*.dsc lammps-src >/dev/null)
  rm -rf "$src"
  mv "$tmp/lammps-src" "$src"
  rm -rf "$tmp"
  echo "$ver" > "$src/.version"
  say "LAMMPS source unpacked in $src"
fi
# LAMMPS 4 Feb 2025 (Debian 13's source package) for the tests against
# current LAMMPS (tools/build-lammps.sh). Only the upstream tarball is used:
# the .dsc may not be served, so apt-get source downloads (and may then
# fail on the .dsc) and the tarball is checked against its known sha256.
V25="20250204+dfsg.1-2"
ORIG25="lammps_20250204+dfsg.1.orig.tar.xz"
SHA25="3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7"
src25="$CACHE/lammps-src-4Feb2025"
if [ -f "$src25/.version" ] && [ "$(cat "$src25/.version")" = "$V25" ]; then
  say "LAMMPS source $V25 already in $src25"
else
  if ! apt-cache showsrc "lammps=$V25" 2>/dev/null | grep -q "^Version: $V25"; then
    add_deb_src /etc/apt/sources.list.d/damage-sph-src-trixie.sources trixie
  fi
  say "downloading LAMMPS source package lammps=$V25 into $CACHE"
  $SUDO mkdir -p "$CACHE"
  tmp=$(mktemp -d "$CACHE/dl.XXXX")
  (cd "$tmp" && apt-get source -q --download-only "lammps=$V25") || true
  echo "$SHA25  $tmp/$ORIG25" | sha256sum -c --quiet - || { echo "setup-deps: $ORIG25 missing or not the expected file" >&2; exit 1; }
  tar -xJf "$tmp/$ORIG25" -C "$tmp"
  rm -rf "$src25"
  mv "$tmp/lammps-4Feb2025" "$src25"
  rm -rf "$tmp"
  echo "$V25" > "$src25/.version"
  say "LAMMPS source unpacked in $src25"
fi
say "done"
