# cpm_scenario: the reference CAV scenarios (issue 16): the scenario file (reference/scene's scene,
# a Lanelet2 map, the CAV), and the closed loop of IRSU, V2X link, CAV perception, cost map, hybrid
# A* and control.
find_package(nlohmann_json 3.10 REQUIRED)
cpm_add_library(scenario SOURCES src/definition.cpp src/runner.cpp src/run.cpp)
target_link_libraries(cpm_scenario PUBLIC cpm_scene cpm_map cpm_cav cpm_control nlohmann_json::nlohmann_json
                           PRIVATE cpm_costmap cpm_planning cpm_irsu cpm_output)

if(CPM_BUILD_TESTS)
  add_executable(cpm_scenario_tests test/definition_test.cpp)
  target_link_libraries(cpm_scenario_tests PRIVATE cpm_scenario nlohmann_json::nlohmann_json GTest::gtest_main)
  target_compile_options(cpm_scenario_tests PRIVATE -Wall -Wextra)
  target_compile_definitions(cpm_scenario_tests PRIVATE CPM_CAV_SCENARIOS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")
  include(GoogleTest)
  gtest_discover_tests(cpm_scenario_tests TEST_PREFIX "scenario.")
endif()
