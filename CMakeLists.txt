# GRANULAR_WET: a LAMMPS plugin for wet granular materials in shear flow.
# Build against one LAMMPS version: its source tree (LAMMPS_SOURCE_DIR, for the internal headers a
# plugin needs) and its installed package (CMAKE_PREFIX_PATH, for liblammps and its compile flags).
# tools/setup.sh does all of this; see doc/Build_granular_wet.rst.
cmake_minimum_required(VERSION 3.16)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "In-source builds are not supported: use a build folder, e.g. cmake -S . -B build "
    "(tools/setup.sh does), and remove the CMakeCache.txt and CMakeFiles/ just made here")
endif()
project(GRANULAR_WET VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
include(GNUInstallDirs)
# as LAMMPS's examples/plugins: install into $HOME/.local by default, so that no root is needed
if(CMAKE_INSTALL_PREFIX_INITIALIZED_TO_DEFAULT)
  set(CMAKE_INSTALL_PREFIX "$ENV{HOME}/.local" CACHE PATH "Install prefix" FORCE)
endif()

set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS source tree (the folder holding src/ and cmake/)")
set(GRANULAR_WET_LAMMPS_VERSION "" CACHE STRING "Expected LAMMPS version (YYYYMMDD); empty: any")
option(GRANULAR_WET_TESTS "Build the tests" ON)

# ---------------------------------------------------------------- LAMMPS, same version twice
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/src/version.h")
  message(FATAL_ERROR "LAMMPS_SOURCE_DIR='${LAMMPS_SOURCE_DIR}' is not a LAMMPS source tree (no src/version.h)")
endif()
find_package(LAMMPS REQUIRED CONFIG)
file(STRINGS "${LAMMPS_SOURCE_DIR}/src/version.h" _ver REGEX "^#define LAMMPS_VERSION ")
string(REGEX REPLACE ".*\"([0-9]+) ([A-Za-z]+) ([0-9]+)\".*" "\\3;\\2;\\1" _ver "${_ver}")
list(GET _ver 0 _y)
list(GET _ver 1 _m)
list(GET _ver 2 _d)
set(_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
list(FIND _months ${_m} _mi)
math(EXPR _mi "${_mi} + 1")
# YYYYMMDD from year, month and day numbers
function(gw_yyyymmdd out y m d)
  math(EXPR m "${m}")
  math(EXPR d "${d}")
  if(m LESS 10)
    set(m "0${m}")
  endif()
  if(d LESS 10)
    set(d "0${d}")
  endif()
  set(${out} "${y}${m}${d}" PARENT_SCOPE)
endfunction()
gw_yyyymmdd(LAMMPS_SOURCE_VERSION ${_y} ${_mi} ${_d})
# the installed package says 20250204 (4 Feb 2025) or 2026.7.4.0 (4 Jul 2026): make both YYYYMMDD
if(LAMMPS_VERSION MATCHES "^([0-9][0-9][0-9][0-9])\\.([0-9]+)\\.([0-9]+)")
  gw_yyyymmdd(LAMMPS_VERSION ${CMAKE_MATCH_1} ${CMAKE_MATCH_2} ${CMAKE_MATCH_3})
endif()
if(NOT LAMMPS_SOURCE_VERSION STREQUAL LAMMPS_VERSION)
  message(FATAL_ERROR "LAMMPS source tree is version ${LAMMPS_SOURCE_VERSION} but the installed LAMMPS "
    "(${LAMMPS_DIR}) is ${LAMMPS_VERSION}: build the plugin against one version")
endif()
if(GRANULAR_WET_LAMMPS_VERSION AND NOT GRANULAR_WET_LAMMPS_VERSION STREQUAL LAMMPS_VERSION)
  message(FATAL_ERROR "LAMMPS ${LAMMPS_VERSION} found, but GRANULAR_WET_LAMMPS_VERSION=${GRANULAR_WET_LAMMPS_VERSION} "
    "was asked for")
endif()
set(GRANULAR_WET_SUPPORTED_LAMMPS 20250204 20260704)
if(NOT LAMMPS_VERSION IN_LIST GRANULAR_WET_SUPPORTED_LAMMPS)
  message(FATAL_ERROR "LAMMPS ${LAMMPS_VERSION} is not supported (supported: ${GRANULAR_WET_SUPPORTED_LAMMPS})")
endif()
message(STATUS "GRANULAR_WET: LAMMPS ${LAMMPS_VERSION} from ${LAMMPS_SOURCE_DIR}")

set(MPI_CXX_SKIP_MPICXX TRUE)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)

# ---------------------------------------------------------------- the plugin
set(GW_SOURCES
  compute_flow_linearity.cpp
  compute_flow_stress.cpp
  compute_wet_liquid.cpp
  fix_flow_stats.cpp
  fix_neigh_history_wet.cpp
  fix_sigma22_ly.cpp
  granularwetplugin.cpp
  pair_wet_hertz_mindlin.cpp
  pair_wet_hertz_mindlin_checks.cpp
  pair_wet_hertz_mindlin_kernel.cpp
  pair_wet_hertz_mindlin_migration.cpp
  pair_wet_hertz_mindlin_restart.cpp
  pair_wet_hertz_mindlin_rolling.cpp
  pair_wet_hertz_mindlin_single.cpp)
list(TRANSFORM GW_SOURCES PREPEND ${CMAKE_SOURCE_DIR}/src/GRANULAR_WET/)
add_library(granularwetplugin MODULE ${GW_SOURCES})
set_target_properties(granularwetplugin PROPERTIES PREFIX "" SUFFIX ".so")
target_include_directories(granularwetplugin PRIVATE ${CMAKE_SOURCE_DIR}/src/GRANULAR_WET ${LAMMPS_SOURCE_DIR}/src)
# LAMMPS's own compile definitions (integer sizes, ...) without linking liblammps: lmp resolves the symbols
target_compile_definitions(granularwetplugin PRIVATE
  $<TARGET_PROPERTY:LAMMPS::lammps,INTERFACE_COMPILE_DEFINITIONS>
  GRANULAR_WET_LAMMPS_VERSION=${LAMMPS_VERSION})
target_link_libraries(granularwetplugin PRIVATE MPI::MPI_CXX PkgConfig::FFTW3)
# no errno from sqrt (inlined square roots) and no floating-point traps (lets the compiler turn the
# selects of contact_batch.h into SIMD blends): nothing here reads errno or enables FP exceptions
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(GW_FP_FLAGS -fno-math-errno -fno-trapping-math)
  target_compile_options(granularwetplugin PRIVATE -Wall -Wextra -Wno-unused-parameter ${GW_FP_FLAGS})
endif()
# the link, per platform as LAMMPS's examples/plugins has it: the plugin's LAMMPS symbols are those
# of the lmp that loads it (ELF and Mach-O resolve them at load time; a Windows DLL cannot, and
# links the LAMMPS library instead)
if(CMAKE_SYSTEM_NAME STREQUAL "Darwin")
  target_link_options(granularwetplugin PRIVATE "LINKER:-undefined,dynamic_lookup")
elseif(CMAKE_SYSTEM_NAME STREQUAL "Windows")
  target_link_libraries(granularwetplugin PRIVATE LAMMPS::lammps)
  set_target_properties(granularwetplugin PROPERTIES WINDOWS_EXPORT_ALL_SYMBOLS TRUE)
  if(CMAKE_CROSSCOMPILING)
    target_link_options(granularwetplugin PRIVATE "LINKER:--export-all-symbols")
  endif()
elseif(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_link_options(granularwetplugin PRIVATE -rdynamic)
endif()

# ---------------------------------------------------------------- install
# the plugin where LAMMPS_PLUGIN_PATH can point, the python package (python3 -m granular_wet with
# PYTHONPATH=<prefix>/<GRANULAR_WET_INSTALL_PYTHONDIR>) and the rst pages with their figures and tables
set(GRANULAR_WET_INSTALL_PLUGINDIR "${CMAKE_INSTALL_LIBDIR}/lammps/plugins" CACHE STRING
  "Install folder of granularwetplugin.so (relative: to the prefix)")
set(GRANULAR_WET_INSTALL_PYTHONDIR "${CMAKE_INSTALL_LIBDIR}/python3/site-packages" CACHE STRING
  "Install folder of the python package granular_wet (relative: to the prefix)")
install(TARGETS granularwetplugin LIBRARY DESTINATION ${GRANULAR_WET_INSTALL_PLUGINDIR}
  RUNTIME DESTINATION ${GRANULAR_WET_INSTALL_PLUGINDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/python/granular_wet DESTINATION ${GRANULAR_WET_INSTALL_PYTHONDIR}
  FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/doc/ DESTINATION ${CMAKE_INSTALL_DOCDIR}
  FILES_MATCHING PATTERN "*.rst" PATTERN "*.inc" PATTERN "*.png")
install(FILES ${CMAKE_SOURCE_DIR}/README.md ${CMAKE_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})

# ---------------------------------------------------------------- the capillary laws' curves (optional)
# `cmake --build build --target capillary_law_curves`: the CSV behind doc/capillary_laws.png
add_executable(capillary_law_curves EXCLUDE_FROM_ALL examples/capillary_laws/capillary_law_curves.cpp)
target_include_directories(capillary_law_curves PRIVATE ${CMAKE_SOURCE_DIR}/src/GRANULAR_WET)

# ---------------------------------------------------------------- tests
if(GRANULAR_WET_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
