# SPAM as a LAMMPS plugin, for an existing LAMMPS 4Feb2025 built with the PLUGIN and SPH packages
# (and OPENMP for spam/vdw/omp), as in LAMMPS's examples/plugins:
#   cmake -S plugin -B build-plugin -DLAMMPS_SOURCE_DIR=/path/to/lammps/src
#   cmake --build build-plugin          # -> build-plugin/spamplugin.so
#   lmp: plugin load /path/to/spamplugin.so
# The host binary must be of the same LAMMPS version and use the same MPI library.
# The examples need more packages of the host: EXTRA-FIX for examples/rotation and rotation3d
# (fix addtorque), DPD-BASIC for -var kTnoise of examples/oscillation3d and slab and for
# examples/diagnostics/in.shear_wave (pair_style dpd/tstat); see `lmp -h` ("Installed packages").
# Without one of them, LAMMPS stops at the style with an ERROR that names the package.
cmake_minimum_required(VERSION 3.16)
project(spamplugin VERSION 1.0 LANGUAGES CXX)

set(LAMMPS_SOURCE_DIR "" CACHE PATH "src/ folder of the LAMMPS tree the host lmp was built from")
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/lammpsplugin.h")
  message(FATAL_ERROR "Set -DLAMMPS_SOURCE_DIR to the src/ folder of a LAMMPS tree")
endif()
set(LAMMPS_HEADER_DIR "${LAMMPS_SOURCE_DIR}")
option(SPAM_PLUGIN_OMP "Include pair_style spam/vdw/omp (the host needs the OPENMP package)" ON)
if(NOT CMAKE_CXX_STANDARD)
  set(CMAKE_CXX_STANDARD 17)
endif()
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# LAMMPS's own plugin interface: the lammps INTERFACE target with its headers and MPI
include(CheckIncludeFileCXX)
list(APPEND CMAKE_MODULE_PATH "${LAMMPS_SOURCE_DIR}/../examples/plugins")
include(LAMMPSInterfaceCXX)

get_filename_component(SPAM_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)
file(GLOB SPAM_SOURCES CONFIGURE_DEPENDS "${SPAM_ROOT}/src/SPAM/[^.]*.cpp")
add_library(spamplugin MODULE spamplugin.cpp ${SPAM_SOURCES})
target_include_directories(spamplugin PRIVATE "${SPAM_ROOT}/src/SPAM")
if(SPAM_PLUGIN_OMP)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
  target_sources(spamplugin PRIVATE "${SPAM_ROOT}/src/OPENMP/pair_spam_vdw_omp.cpp")
  target_include_directories(spamplugin PRIVATE "${SPAM_ROOT}/src/OPENMP" "${LAMMPS_HEADER_DIR}/OPENMP")
  target_compile_definitions(spamplugin PRIVATE SPAM_PLUGIN_OMP)
  target_link_libraries(spamplugin PRIVATE OpenMP::OpenMP_CXX)
endif()
target_link_libraries(spamplugin PRIVATE lammps)
set_target_properties(spamplugin PROPERTIES PREFIX "" SUFFIX ".so" LINK_FLAGS "-rdynamic")
