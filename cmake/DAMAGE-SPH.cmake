# DAMAGE-SPH as an in-tree LAMMPS package: LAMMPS' CMake includes this file
# (as cmake/Modules/Packages/DAMAGE-SPH.cmake) when configured with
# -D PKG_DAMAGE-SPH=ON, after the package's sources in src/DAMAGE-SPH have
# been added to the lammps target. tools/install-in-lammps.sh puts it there.

find_package(PkgConfig REQUIRED)
pkg_check_modules(DSPH_FFTW3 REQUIRED IMPORTED_TARGET fftw3)
target_link_libraries(lammps PRIVATE PkgConfig::DSPH_FFTW3)
# Eigen (header only): closed-form 3x3 principal stresses (dsph_principal.h)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(lammps PRIVATE Eigen3::Eigen)

# the version switches of src/DAMAGE-SPH/dsph_compat.h (yyyymmdd, from
# LAMMPS' own cmake/Modules/LAMMPSUtils.cmake)
get_lammps_version(${LAMMPS_SOURCE_DIR}/version.h _dsph_version)
# DSPH_IN_TREE: dsph_plugin.cpp compiles to nothing (styles come from the
# FixStyle/PairStyle/ComputeStyle blocks of the headers)
target_compile_definitions(lammps PRIVATE DSPH_LAMMPS_VERSION=${_dsph_version}
                           DSPH_IN_TREE)
