# C++ tests of SPAM: googletest built from Debian's sources (package googletest, /usr/src),
# offline; libyaml from Debian's libyaml-dev.
set(GOOGLETEST_SOURCE_DIR "/usr/src/googletest" CACHE PATH "googletest sources (Debian: googletest)")
set(BUILD_SHARED_LIBS OFF)      # static gtest/gmock in this folder; LAMMPS stays shared
set(INSTALL_GTEST OFF)
add_subdirectory("${GOOGLETEST_SOURCE_DIR}" googletest EXCLUDE_FROM_ALL)

add_executable(test_spam_kernel test_spam_kernel.cpp)
target_include_directories(test_spam_kernel PRIVATE "${SPAM_DIR}" "${LAMMPS_TREE}/src")
target_link_libraries(test_spam_kernel PRIVATE gtest_main)
add_test(NAME SPAMKernel COMMAND test_spam_kernel)

add_executable(test_spam_random test_spam_random.cpp)
target_include_directories(test_spam_random PRIVATE "${SPAM_DIR}")
target_link_libraries(test_spam_random PRIVATE gtest_main)
add_test(NAME SPAMRandom COMMAND test_spam_random)

# LAMMPS's force-style harness (unittest/force-styles of the LAMMPS tree, unchanged but for
# one hunk) runs the YAML tests in force-styles/tests: forces, energy and virial with
# newton on and off, after restart and data-file round trips, and with /omp.
find_path(YAML_INCLUDE_DIR yaml.h)
find_library(YAML_LIBRARY yaml)
if(NOT YAML_INCLUDE_DIR OR NOT YAML_LIBRARY)
  message(FATAL_ERROR "SPAM tests need libyaml (Debian: libyaml-dev)")
endif()
set(HARNESS_DIR "${LAMMPS_TREE}/unittest/force-styles")
set(SPAM_YAML_DIR "${CMAKE_CURRENT_SOURCE_DIR}/force-styles/tests")

# The harness integrates its 4-step run with fix nve, which SPAM refuses on fluid atoms (it
# leaves out the energy equation); force-styles/test_pair_style.patch runs SPAM styles with
# fix spam/rk4 instead.  It is the hunk an upstream merge adds (tools/install-upstream.sh does),
# as test_pair_style.cpp has its cases for kim, pod and rann.
set(HARNESS_PATCHED "${CMAKE_CURRENT_BINARY_DIR}/test_pair_style.cpp")
execute_process(COMMAND patch -s -o "${HARNESS_PATCHED}.new" "${HARNESS_DIR}/test_pair_style.cpp"
                        "${CMAKE_CURRENT_SOURCE_DIR}/force-styles/test_pair_style.patch"
                RESULT_VARIABLE HARNESS_PATCH_STATUS)
if(NOT HARNESS_PATCH_STATUS EQUAL 0)
  message(FATAL_ERROR "SPAM: force-styles/test_pair_style.patch does not apply to ${HARNESS_DIR}")
endif()
configure_file("${HARNESS_PATCHED}.new" "${HARNESS_PATCHED}" COPYONLY)    # rewritten only if changed

add_library(spam_style_tests STATIC "${HARNESS_DIR}/yaml_writer.cpp" "${HARNESS_DIR}/error_stats.cpp"
            "${HARNESS_DIR}/test_config_reader.cpp" "${HARNESS_DIR}/test_main.cpp")
target_compile_definitions(spam_style_tests PRIVATE TEST_INPUT_FOLDER=${SPAM_YAML_DIR})
target_include_directories(spam_style_tests PUBLIC "${HARNESS_DIR}" "${YAML_INCLUDE_DIR}")
target_link_libraries(spam_style_tests PUBLIC gmock lammps "${YAML_LIBRARY}")

add_executable(test_pair_style "${HARNESS_PATCHED}")
target_link_libraries(test_pair_style PRIVATE spam_style_tests)

file(GLOB SPAM_PAIR_TESTS LIST_DIRECTORIES false CONFIGURE_DEPENDS "${SPAM_YAML_DIR}/atomic-pair-*.yaml")
foreach(TEST ${SPAM_PAIR_TESTS})
  string(REGEX REPLACE "^.*atomic-pair-(.*)\\.yaml$" "AtomicPairStyle:\\1" TNAME "${TEST}")
  add_test(NAME ${TNAME} COMMAND test_pair_style "${TEST}")
  set_tests_properties(${TNAME} PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false")
endforeach()
