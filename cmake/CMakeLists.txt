# Build LAMMPS with the SPAM package compiled in:  cmake -S cmake -B build -DLAMMPS_SOURCE_DIR=...
#
# LAMMPS's own cmake/ tree is added as a subdirectory, unchanged; SPAM's sources are then added
# to its `lammps` target and the style headers are regenerated with LAMMPS's own functions.
# src/SPAM itself has the upstream package layout and needs none of this inside a LAMMPS tree.
cmake_minimum_required(VERSION 3.16)
project(spam LANGUAGES C CXX)

set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS source tree (4Feb2025 or newer): its top folder or its src/")
if(EXISTS "${LAMMPS_SOURCE_DIR}/src/version.h")
  set(LAMMPS_TREE "${LAMMPS_SOURCE_DIR}")
elseif(EXISTS "${LAMMPS_SOURCE_DIR}/version.h")
  get_filename_component(LAMMPS_TREE "${LAMMPS_SOURCE_DIR}/.." ABSOLUTE)
else()
  message(FATAL_ERROR "Set -DLAMMPS_SOURCE_DIR to a LAMMPS source tree (tools/fetch-lammps.sh fetches one)")
endif()
file(STRINGS "${LAMMPS_TREE}/src/version.h" LAMMPS_VERSION_LINE REGEX "LAMMPS_VERSION")
message(STATUS "SPAM: LAMMPS source tree ${LAMMPS_TREE} (${LAMMPS_VERSION_LINE})")

# SPAM needs atom_style sph (SPH) and fix addtorque (EXTRA-FIX); OPENMP for spam/vdw/omp;
# DPD-BASIC for the thermal motion of examples/oscillation3d (-var kTnoise, pair dpd/tstat).
set(PKG_SPH ON CACHE BOOL "" FORCE)
set(PKG_DPD-BASIC ON CACHE BOOL "" FORCE)
set(PKG_EXTRA-FIX ON CACHE BOOL "" FORCE)
set(PKG_OPENMP ON CACHE BOOL "" FORCE)
set(BUILD_SHARED_LIBS ON CACHE BOOL "" FORCE)
set(LAMMPS_EXCEPTIONS ON CACHE BOOL "")
add_subdirectory("${LAMMPS_TREE}/cmake" lammps)

get_filename_component(SPAM_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)
set(SPAM_DIR "${SPAM_ROOT}/src/SPAM")
file(GLOB SPAM_SOURCES CONFIGURE_DEPENDS "${SPAM_DIR}/[^.]*.cpp")
target_sources(lammps PRIVATE ${SPAM_SOURCES})
target_include_directories(lammps PRIVATE "${SPAM_DIR}")
RegisterStyles("${SPAM_DIR}")
# OpenMP versions live in src/OPENMP, as upstream keeps them; LAMMPS's own function finds
# the ones whose base style is registered
RegisterStylesExt("${SPAM_ROOT}/src/OPENMP" omp SPAM_OMP_SOURCES)
get_property(SPAM_OMP_SOURCES GLOBAL PROPERTY SPAM_OMP_SOURCES)
target_sources(lammps PRIVATE ${SPAM_OMP_SOURCES})
target_include_directories(lammps PRIVATE "${SPAM_ROOT}/src/OPENMP")
GenerateStyleHeaders("${CMAKE_CURRENT_BINARY_DIR}/lammps/styles")

# lmp -h and LAMMPS::installed_packages list the packages from lmpinstalledpkgs.h, which
# LAMMPS's cmake writes from its own package list; SPAM is added to it here, in sorted order
set(SPAM_PKGS_HEADER "${CMAKE_CURRENT_BINARY_DIR}/lammps/styles/lmpinstalledpkgs.h")
file(READ "${SPAM_PKGS_HEADER}" SPAM_PKGS)
if(NOT SPAM_PKGS MATCHES "\"SPAM\"")
  string(REPLACE "  \"SPH\",\n" "  \"SPAM\",\n  \"SPH\",\n" SPAM_PKGS "${SPAM_PKGS}")
  file(WRITE "${SPAM_PKGS_HEADER}" "${SPAM_PKGS}")
endif()

# The LAMMPS Python module, usable in place: build/python/lammps with liblammps.so beside it.
add_custom_target(spam-python ALL
  COMMAND ${CMAKE_COMMAND} -E copy_directory "${LAMMPS_TREE}/python/lammps" "${CMAKE_BINARY_DIR}/python/lammps"
  COMMAND ${CMAKE_COMMAND} -E create_symlink "$<TARGET_FILE:lammps>" "${CMAKE_BINARY_DIR}/python/lammps/liblammps.so"
  DEPENDS lammps
  COMMENT "Copying the LAMMPS Python module to ${CMAKE_BINARY_DIR}/python")

option(SPAM_TESTS "Build SPAM's C++ unit tests (needs Debian's googletest)" ON)
if(SPAM_TESTS)
  enable_testing()
  add_subdirectory("${SPAM_ROOT}/unittest" unittest)
endif()
