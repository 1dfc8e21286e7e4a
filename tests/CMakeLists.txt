# Unit tests of the LAMMPS-free physics headers (GoogleTest) and tests that
# run LAMMPS input scripts through the built lmp driver and plugin.

find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB DSPH_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
foreach(src ${DSPH_UNIT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE dsph_physics GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE DSPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  gtest_discover_tests(${name} TEST_PREFIX "unit." PROPERTIES LABELS unit)
endforeach()

# Debian's python3 (the one tools/setup-deps.sh gives numpy and matplotlib)
if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(MPIRUN NAMES mpirun REQUIRED)
set(DSPH_PLUGIN_LMP "${DSPH_CACHE}/lammps-plugin/bin/lmp" CACHE FILEPATH
    "LAMMPS with the PLUGIN package (tools/build-lammps.sh) for the plugin tests")
set(DSPH_SYSTEM_LMP "/usr/bin/lmp" CACHE FILEPATH "Debian's lmp, the reference for driver tests")

# Every LAMMPS-driven test is a Python script run with the paths it needs in
# its environment; one ctest test per script, named lammps.<script without
# test_>, labelled lammps and by its folder:
#   lammps/styles/    one style's behaviour: closed forms, messages, ranks, restarts
#   lammps/examples/  the examples and their analyses against theory and the paper
#   lammps/install/   builds, installs, plugins, LAMMPS versions, Python, the tree
# with the helpers they share (lmprun.py, dsph_inputs.py, lammps2025.py) in
# lammps/common/, which PYTHONPATH puts on their import path.
set(DSPH_TEST_ENV
    "DSPH_LMP=$<TARGET_FILE:lmp>"
    "DSPH_PLUGIN_SO=$<TARGET_FILE:dsphplugin>"
    "DSPH_PLUGIN_LMP=${DSPH_PLUGIN_LMP}"
    "DSPH_SYSTEM_LMP=${DSPH_SYSTEM_LMP}"
    "DSPH_MPIRUN=${MPIRUN}"
    "DSPH_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
    "DSPH_CACHE=${DSPH_CACHE}"
    "DSPH_BUILD_DIR=${CMAKE_BINARY_DIR}"
    "DSPH_LMP_2025=${DSPH_CACHE}/lammps-4Feb2025/bin/lmp"
    "DSPH_INTREE_LMP_2025=${DSPH_CACHE}/lammps-4Feb2025-dsph/bin/lmp"
    "PYTHONDONTWRITEBYTECODE=1"
    # the shared helpers, and the analysis package (python/dsph_analysis)
    # that some tests import or run
    "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}/lammps/common:${CMAKE_SOURCE_DIR}/python")
if(TARGET dsph_python)
  list(APPEND DSPH_TEST_ENV "DSPH_PYTHON_LIB=$<TARGET_FILE:dsph_python>")
endif()
if(TARGET dsphplugin_2025)
  list(APPEND DSPH_TEST_ENV "DSPH_PLUGIN_SO_2025=$<TARGET_FILE:dsphplugin_2025>")
endif()

# Each test runs through the launcher in lmprun.py with a fresh private
# TMPDIR in the build tree (tmp/<name>, wiped before the test, removed when it
# passes): a test cannot read what an earlier run left in a shared temporary
# folder, and the helpers fail a run that works in the source tree or whose
# relative paths lead out of its temporary copy.
function(dsph_lammps_test name kind script)
  add_test(NAME lammps.${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/lammps/common/lmprun.py
                   ${CMAKE_CURRENT_BINARY_DIR}/tmp/${name}
                   ${CMAKE_CURRENT_SOURCE_DIR}/lammps/${kind}/${script} ${ARGN}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(lammps.${name} PROPERTIES ENVIRONMENT "${DSPH_TEST_ENV}"
                       LABELS "lammps;${kind}" TIMEOUT 600)
endfunction()

# registered in the order of the script names, whatever their folder
set(_dsph_scripts)
foreach(kind styles examples install)
  file(GLOB _found CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/lammps/${kind}
       ${CMAKE_CURRENT_SOURCE_DIR}/lammps/${kind}/test_*.py)
  foreach(fname ${_found})
    list(APPEND _dsph_scripts "${fname}:${kind}")
  endforeach()
endforeach()
list(SORT _dsph_scripts)
set(_dsph_names)
foreach(entry ${_dsph_scripts})
  string(REPLACE ":" ";" entry "${entry}")
  list(GET entry 0 fname)
  list(GET entry 1 kind)
  string(REGEX REPLACE "^test_(.*)\\.py$" "\\1" name ${fname})
  # the test's name is the script's: one script name in two folders is an error
  if(name IN_LIST _dsph_names)
    message(FATAL_ERROR "tests/lammps: test_${name}.py in two folders")
  endif()
  list(APPEND _dsph_names ${name})
  dsph_lammps_test(${name} ${kind} ${fname})
endforeach()
