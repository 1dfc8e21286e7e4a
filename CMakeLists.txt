cmake_minimum_required(VERSION 3.20)
project(DAMAGE-SPH VERSION 0.1 LANGUAGES C CXX)

# Default: Release with -O3 (LAMMPS' own Release flags are -O3 too)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

set(DSPH_CACHE "/var/cache/damage-sph" CACHE PATH "where tools/setup-deps.sh keeps the LAMMPS source")
set(LAMMPS_SOURCE_DIR "${DSPH_CACHE}/lammps-src" CACHE PATH
    "LAMMPS source tree of exactly the version of the LAMMPS library linked against")
set(LAMMPS_LIBRARY "/usr/lib/x86_64-linux-gnu/liblammps.so.0" CACHE FILEPATH
    "LAMMPS shared library the lmp driver links against (Debian's liblammps0)")
option(DSPH_BUILD_DRIVER "build the lmp driver against the system LAMMPS library" ON)
option(DSPH_BUILD_PLUGIN "build dsphplugin.so for LAMMPS with the PLUGIN package" ON)
option(DSPH_BUILD_TESTS "build the test suite" ON)

if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/src/lammps.h")
  message(FATAL_ERROR "LAMMPS headers not found in ${LAMMPS_SOURCE_DIR}/src; run tools/setup-deps.sh "
                      "or set -DLAMMPS_SOURCE_DIR=<LAMMPS source tree>")
endif()

# LAMMPS version as a number (e.g. 20210929) for src/DAMAGE-SPH/dsph_compat.h,
# and the C++ standard for it: C++11 like Debian's LAMMPS 29Sep2021, C++17
# for a LAMMPS whose lmptype.h stops below C++17 unless LAMMPS_CXX11 is
# defined (4Feb2025 does) or from 22Jul2025 on
function(dsph_lammps_version srcdir version_var std_var)
  file(STRINGS "${srcdir}/src/version.h" _lmpver REGEX "LAMMPS_VERSION")
  string(REGEX MATCH "\"([0-9]+) ([A-Za-z]+) ([0-9]+)\"" _m "${_lmpver}")
  set(_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
  list(FIND _months "${CMAKE_MATCH_2}" _mi)
  math(EXPR _mi "${_mi} + 1")
  set(_day "${CMAKE_MATCH_1}")
  set(_year "${CMAKE_MATCH_3}")
  if(_mi LESS 10)
    set(_mi "0${_mi}")
  endif()
  if(_day LESS 10)
    set(_day "0${_day}")
  endif()
  set(_ver "${_year}${_mi}${_day}")
  file(READ "${srcdir}/src/lmptype.h" _lmptype)
  string(FIND "${_lmptype}" "LAMMPS_CXX11" _cxx11_guard)
  if(_cxx11_guard EQUAL -1 AND _ver LESS 20250722)
    set(_std 11)
  else()
    set(_std 17)
  endif()
  set(${version_var} ${_ver} PARENT_SCOPE)
  set(${std_var} ${_std} PARENT_SCOPE)
endfunction()

dsph_lammps_version("${LAMMPS_SOURCE_DIR}" DSPH_LAMMPS_VERSION _dsph_std)
message(STATUS "LAMMPS source: ${LAMMPS_SOURCE_DIR} (version ${DSPH_LAMMPS_VERSION}, C++${_dsph_std})")
set(DSPH_CXX_STANDARD ${_dsph_std} CACHE STRING "C++ standard for the package")
set(CMAKE_CXX_STANDARD ${DSPH_CXX_STANDARD})

# A second LAMMPS the plugin is built against for the tests: 4 Feb 2025
# (tools/setup-deps.sh fetches it, tools/build-lammps.sh builds it)
set(DSPH_LAMMPS2025_SOURCE_DIR "${DSPH_CACHE}/lammps-src-4Feb2025" CACHE PATH
    "LAMMPS 4Feb2025 source tree: dsphplugin.so is also built against it (lammps-4Feb2025/)")
if(EXISTS "${DSPH_LAMMPS2025_SOURCE_DIR}/src/lammps.h")
  set(_dsph_2025_default ON)
else()
  set(_dsph_2025_default OFF)
endif()
option(DSPH_BUILD_PLUGIN_2025 "also build lammps-4Feb2025/dsphplugin.so" ${_dsph_2025_default})

find_package(MPI REQUIRED COMPONENTS CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
# Eigen (header only): the closed-form 3x3 principal stresses (dsph_principal.h)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# Compile definitions must match the LAMMPS library's ABI (Debian: smallbig,
# no exceptions, gzip/png/jpeg on; class layouts depend on some of them).
set(DSPH_LAMMPS_DEFS LAMMPS_SMALLBIG LAMMPS_GZIP LAMMPS_PNG LAMMPS_JPEG
    DSPH_LAMMPS_VERSION=${DSPH_LAMMPS_VERSION})

# Physics headers only: no LAMMPS, usable from the unit tests
add_library(dsph_physics INTERFACE)
target_include_directories(dsph_physics INTERFACE ${CMAKE_SOURCE_DIR}/src/DAMAGE-SPH)
target_link_libraries(dsph_physics INTERFACE PkgConfig::FFTW3 Eigen3::Eigen)
# ... and the build holds them to it: each physics header is compiled on its
# own with no LAMMPS (or MPI) include directory, so one that includes a
# LAMMPS header, directly or through a plumbing header, fails the build.
# The plumbing headers (LAMMPS adapters shared by the styles) are named here.
set(DSPH_PLUMBING_HEADERS dsph_args.h dsph_compat.h dsph_restart.h dsph_state.h dsph_styles.h)
file(GLOB DSPH_PHYSICS_HEADERS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/DAMAGE-SPH/dsph_*.h)
set(_dsph_header_checks)
foreach(_h ${DSPH_PHYSICS_HEADERS})
  get_filename_component(_name ${_h} NAME)
  if(_name IN_LIST DSPH_PLUMBING_HEADERS)
    continue()
  endif()
  get_filename_component(_stem ${_h} NAME_WE)
  set(_tu ${CMAKE_BINARY_DIR}/physics_header_check/${_stem}.cpp)
  file(CONFIGURE OUTPUT ${_tu} CONTENT "#include \"${_name}\"\n")
  list(APPEND _dsph_header_checks ${_tu})
endforeach()
add_library(dsph_physics_check OBJECT ${_dsph_header_checks})
target_link_libraries(dsph_physics_check PRIVATE dsph_physics)

file(GLOB DSPH_STYLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/DAMAGE-SPH/*.cpp)
list(FILTER DSPH_STYLE_SOURCES EXCLUDE REGEX "dsph_plugin\\.cpp$")

add_library(dsph_styles OBJECT ${DSPH_STYLE_SOURCES})
target_include_directories(dsph_styles PUBLIC ${CMAKE_SOURCE_DIR}/src/DAMAGE-SPH ${LAMMPS_SOURCE_DIR}/src)
target_compile_definitions(dsph_styles PUBLIC ${DSPH_LAMMPS_DEFS})
target_link_libraries(dsph_styles PUBLIC dsph_physics MPI::MPI_CXX)
# -fno-math-errno: std::sqrt in the pair loops becomes one instruction (the
# package never reads errno); results are unchanged
target_compile_options(dsph_styles PRIVATE -Wall -Wextra -Wno-unused-parameter -fno-math-errno)
# -DDSPH_ARCH=native (or x86-64-v3, ...): the package's loops for that
# instruction set; measured on the 2D block 3226 -> 2648 instructions per
# particle-step with x86-64-v3 and a 10-18 % faster force pass
# (doc/performance.md, "SIMD"). Results then differ at round-off (fused
# multiply-adds); the default is a portable build.
set(DSPH_ARCH "" CACHE STRING "-march= value for the package's styles (empty: portable)")
if(DSPH_ARCH)
  target_compile_options(dsph_styles PRIVATE -march=${DSPH_ARCH})
endif()

if(DSPH_BUILD_PLUGIN_2025)
  dsph_lammps_version("${DSPH_LAMMPS2025_SOURCE_DIR}" _v2025 _std2025)
  message(STATUS "LAMMPS source for the second plugin: ${DSPH_LAMMPS2025_SOURCE_DIR} "
                 "(version ${_v2025}, C++${_std2025})")
  add_library(dsph_styles_2025 OBJECT ${DSPH_STYLE_SOURCES} src/DAMAGE-SPH/dsph_plugin.cpp)
  target_include_directories(dsph_styles_2025 PUBLIC ${CMAKE_SOURCE_DIR}/src/DAMAGE-SPH
                             ${DSPH_LAMMPS2025_SOURCE_DIR}/src)
  target_compile_definitions(dsph_styles_2025 PUBLIC LAMMPS_SMALLBIG LAMMPS_GZIP LAMMPS_PNG
                             LAMMPS_JPEG DSPH_LAMMPS_VERSION=${_v2025})
  target_link_libraries(dsph_styles_2025 PUBLIC dsph_physics MPI::MPI_CXX)
  target_compile_options(dsph_styles_2025 PRIVATE -Wall -Wextra -Wno-unused-parameter -fno-math-errno)
  set_target_properties(dsph_styles_2025 PROPERTIES CXX_STANDARD ${_std2025})
  add_library(dsphplugin_2025 MODULE $<TARGET_OBJECTS:dsph_styles_2025>)
  target_link_libraries(dsphplugin_2025 PRIVATE dsph_styles_2025)
  set_target_properties(dsphplugin_2025 PROPERTIES PREFIX "" SUFFIX ".so" OUTPUT_NAME dsphplugin
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lammps-4Feb2025)
endif()

if(DSPH_BUILD_DRIVER)
  if(NOT EXISTS "${LAMMPS_LIBRARY}")
    message(FATAL_ERROR "LAMMPS library ${LAMMPS_LIBRARY} not found (apt-get install liblammps0)")
  endif()
  add_executable(lmp src/driver/main.cpp $<TARGET_OBJECTS:dsph_styles>)
  target_link_libraries(lmp PRIVATE dsph_styles ${LAMMPS_LIBRARY})
endif()

if(DSPH_BUILD_DRIVER)
  # for Debian's python3-lammps (same library): python/dsph.py loads it
  add_library(dsph_python SHARED src/python/dsph_python.cpp $<TARGET_OBJECTS:dsph_styles>)
  target_link_libraries(dsph_python PRIVATE dsph_styles ${LAMMPS_LIBRARY})
endif()

if(DSPH_BUILD_PLUGIN)
  add_library(dsphplugin MODULE src/DAMAGE-SPH/dsph_plugin.cpp $<TARGET_OBJECTS:dsph_styles>)
  target_link_libraries(dsphplugin PRIVATE dsph_styles)
  set_target_properties(dsphplugin PROPERTIES PREFIX "" SUFFIX ".so")
endif()

# cmake --install build [--prefix P] (default /usr/local): P/bin/lmp, which a
# Debian shell finds before /usr/bin/lmp; P/lib/dsph/dsphplugin.so; and
# python/dsph.py with libdsph_python.so in P/lib/python3/dist-packages
# (on the path of Debian's python3 for P = /usr/local). python/dsph_analysis
# stays in the source tree: its modules run and read the examples and doc/
# there (PYTHONPATH=python).
include(GNUInstallDirs)
if(DSPH_BUILD_DRIVER)
  install(TARGETS lmp RUNTIME DESTINATION bin)
  install(TARGETS dsph_python LIBRARY DESTINATION lib/python3/dist-packages)
  install(FILES python/dsph.py DESTINATION lib/python3/dist-packages)
endif()
if(DSPH_BUILD_PLUGIN)
  install(TARGETS dsphplugin LIBRARY DESTINATION lib/dsph)
endif()

if(DSPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
