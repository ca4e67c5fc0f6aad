# cpm_output: output files that appear together or not at all, and the figures gnuplot draws among
# them (the studies and runs of reference/).
cpm_add_library(output SOURCES src/staged_directory.cpp src/gnuplot.cpp)

if(CPM_BUILD_TESTS)
  add_executable(cpm_output_tests test/staged_directory_test.cpp)
  target_link_libraries(cpm_output_tests PRIVATE cpm_output GTest::gtest_main)
  target_compile_options(cpm_output_tests PRIVATE -Wall -Wextra)
  include(GoogleTest)
  gtest_discover_tests(cpm_output_tests TEST_PREFIX "output.")
endif()
