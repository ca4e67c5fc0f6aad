# cpm_map: Lanelet2 maps in their OSM XML format (pugixml), projected into the local metric frame
# (the reference CAV's cost map and speed profile, issue 16).
find_package(pugixml REQUIRED)
cpm_add_library(map SOURCES src/map.cpp)
target_link_libraries(cpm_map PUBLIC cpm_estimation PRIVATE pugixml::pugixml)

if(CPM_BUILD_TESTS)
  add_executable(cpm_map_tests test/map_test.cpp)
  target_link_libraries(cpm_map_tests PRIVATE cpm_map GTest::gtest_main)
  target_compile_options(cpm_map_tests PRIVATE -Wall -Wextra)
  include(GoogleTest)
  gtest_discover_tests(cpm_map_tests TEST_PREFIX "map.")
endif()
