# Tests: unit (pure headers, no LAMMPS), lammps (GoogleTest with a LAMMPS instance and the plugin loaded),
# mpi (the same, launched on 4 ranks), python (pytest). One `ctest` runs them all.
find_package(GTest REQUIRED)
include(GoogleTest)

# Open MPI's settings (root, oversubscription) come from the environment: build/env.sh, which
# tools/test.sh sources before ctest
set(GW_TEST_ENV
  "PYTHONPATH=${CMAKE_SOURCE_DIR}/python" "GRANULAR_WET_PLUGIN=$<TARGET_FILE:granularwetplugin>"
  "GRANULAR_WET_BUILD=${CMAKE_BINARY_DIR}" "PATH=${LAMMPS_DIR}/../../../bin:$ENV{PATH}")

# ---------------- unit tests of the pure headers
# the test sources are listed, not globbed: a new file is added here on purpose
set(UNIT_SOURCES
  unit/test_capillary_law.cpp
  unit/test_contact_batch.cpp
  unit/test_contact_law.cpp
  unit/test_flow_stats.cpp
  unit/test_liquid_migration.cpp
  unit/test_lees_edwards.cpp
  unit/test_rolling_law.cpp
  unit/test_stress_control.cpp
  unit/test_style_blocks.cpp)
list(TRANSFORM UNIT_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
add_executable(unit_tests ${UNIT_SOURCES})
target_include_directories(unit_tests PRIVATE ${CMAKE_SOURCE_DIR}/src/GRANULAR_WET)
target_link_libraries(unit_tests PRIVATE GTest::gtest GTest::gtest_main PkgConfig::FFTW3)
target_compile_options(unit_tests PRIVATE ${GW_FP_FLAGS})    # the batch loop as the plugin compiles it
target_compile_definitions(unit_tests PRIVATE GRANULAR_WET_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(unit_tests TEST_PREFIX "unit." PROPERTIES ENVIRONMENT "${GW_TEST_ENV}")

# ---------------- tests with LAMMPS and the plugin: one executable per file
function(gw_lammps_test src)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/lammps/lmp_session.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/lammps
    ${CMAKE_SOURCE_DIR}/src/GRANULAR_WET ${LAMMPS_SOURCE_DIR}/src)
  target_link_libraries(${name} PRIVATE LAMMPS::lammps MPI::MPI_CXX GTest::gtest GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    GRANULAR_WET_PLUGIN="$<TARGET_FILE:granularwetplugin>"
    GRANULAR_WET_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(${name} granularwetplugin)
endfunction()

set(LMP_SOURCES
  lammps/test_bad_input.cpp
  lammps/test_compute_wet_liquid.cpp
  lammps/test_energy.cpp
  lammps/test_fix_sigma22_ly.cpp
  lammps/test_fix_sigma22_ly_control.cpp
  lammps/test_fix_sigma22_ly_f0.cpp
  lammps/test_flow_linearity.cpp
  lammps/test_flow_stats_fix.cpp
  lammps/test_flow_stress.cpp
  lammps/test_pair_capillary_laws.cpp
  lammps/test_pair_dense.cpp
  lammps/test_pair_errors.cpp
  lammps/test_pair_migration.cpp
  lammps/test_pair_restart.cpp
  lammps/test_pair_two_grains.cpp
  lammps/test_pair_workflows.cpp
  lammps/test_stability.cpp
  lammps/test_write_restart_history.cpp)
list(TRANSFORM LMP_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
foreach(src ${LMP_SOURCES})
  gw_lammps_test(${src})
  get_filename_component(name ${src} NAME_WE)
  gtest_discover_tests(${name} TEST_PREFIX "lammps." DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "${GW_TEST_ENV}" TIMEOUT 900)
endforeach()

# ---------------- MPI tests: whole executables on 4 ranks (they compare 1, 2, 4 ranks inside)
set(MPI_SOURCES
  mpi/test_compute_wet_liquid_mpi.cpp
  mpi/test_fix_sigma22_ly_mpi.cpp
  mpi/test_migration_mpi.cpp
  mpi/test_pair_mpi.cpp
  mpi/test_workflows_mpi.cpp
  mpi/test_write_restart_mpi.cpp)
list(TRANSFORM MPI_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
foreach(src ${MPI_SOURCES})
  gw_lammps_test(${src})
  get_filename_component(name ${src} NAME_WE)
  target_compile_definitions(${name} PRIVATE GW_TEST_RANKS=4)
  add_test(NAME mpi.${name}
    COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 4 $<TARGET_FILE:${name}>)
  set_tests_properties(mpi.${name} PROPERTIES ENVIRONMENT "${GW_TEST_ENV}" TIMEOUT 1200)
endforeach()

# ---------------- python (Debian's pytest through /usr/bin/python3)
# a Python with numpy, matplotlib and pytest (tools/setup.sh passes Debian's); by default the one found
set(GRANULAR_WET_PYTHON "$ENV{GRANULAR_WET_PYTHON}" CACHE FILEPATH "Python interpreter for the python tests")
if(NOT GRANULAR_WET_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(GRANULAR_WET_PYTHON "${Python3_EXECUTABLE}" CACHE FILEPATH "Python interpreter for the python tests" FORCE)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/python)
  add_test(NAME python.pytest
    COMMAND ${GRANULAR_WET_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.pytest PROPERTIES ENVIRONMENT "${GW_TEST_ENV}" TIMEOUT 1800)
endif()

# ---------------- the build: formatting (.clang-format) and the install
add_test(NAME format COMMAND bash ${CMAKE_SOURCE_DIR}/tools/check_format.sh)
add_test(NAME install COMMAND bash ${CMAKE_SOURCE_DIR}/tools/check_install.sh ${CMAKE_BINARY_DIR})
set_tests_properties(install PROPERTIES ENVIRONMENT "${GW_TEST_ENV}" TIMEOUT 300)
