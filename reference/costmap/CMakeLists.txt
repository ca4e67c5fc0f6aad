# cpm_costmap: the reference CAV's moving local cost map (issue 16): the Lanelet2 map's road,
# lanes and bounds and the road users' 95 % ellipses on the planning core's grid.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
cpm_add_library(costmap SOURCES src/costmap.cpp)
target_link_libraries(cpm_costmap PUBLIC cpm_map cpm_planning Eigen3::Eigen)

if(CPM_BUILD_TESTS)
  add_executable(cpm_costmap_tests test/costmap_test.cpp)
  target_link_libraries(cpm_costmap_tests PRIVATE cpm_costmap GTest::gtest_main)
  target_compile_options(cpm_costmap_tests PRIVATE -Wall -Wextra)
  include(GoogleTest)
  gtest_discover_tests(cpm_costmap_tests TEST_PREFIX "costmap.")
endif()
