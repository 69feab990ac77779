# C++ unit tests of SPAM, built against Debian's googletest (no download).
find_package(GTest REQUIRED)

add_executable(test_spam_kernel test_spam_kernel.cpp)
target_include_directories(test_spam_kernel PRIVATE "${SPAM_DIR}" "${LAMMPS_TREE}/src")
target_link_libraries(test_spam_kernel PRIVATE GTest::gtest_main)
add_test(NAME SPAMKernel COMMAND test_spam_kernel)
