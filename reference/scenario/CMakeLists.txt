# cpm_scenario_definition: the reference CAV scenario file (reference/scene's scene, a Lanelet2 map,
# the CAV), built always: it reads files a user gives. cpm_scenario (with CPM_BUILD_REFERENCE): the
# closed loop of IRSU, V2X link, CAV perception, cost map, hybrid A* and control, and its outputs.
find_package(nlohmann_json 3.10 REQUIRED)
cpm_add_library(scenario_definition SOURCES src/definition.cpp)
target_link_libraries(cpm_scenario_definition PUBLIC cpm_scene cpm_map PRIVATE nlohmann_json::nlohmann_json)

if(CPM_BUILD_REFERENCE)
  cpm_add_library(scenario SOURCES src/runner.cpp src/run.cpp)
  target_link_libraries(cpm_scenario PUBLIC cpm_scenario_definition cpm_cav cpm_control nlohmann_json::nlohmann_json
                                     PRIVATE cpm_costmap cpm_planning cpm_irsu cpm_output)
endif()

if(CPM_BUILD_TESTS)
  add_executable(cpm_scenario_definition_tests test/definition_test.cpp)
  target_link_libraries(cpm_scenario_definition_tests PRIVATE cpm_scenario_definition nlohmann_json::nlohmann_json
                                                              GTest::gtest_main)
  target_compile_options(cpm_scenario_definition_tests PRIVATE -Wall -Wextra)
  target_compile_definitions(cpm_scenario_definition_tests
                             PRIVATE CPM_CAV_SCENARIOS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")
  include(GoogleTest)
  gtest_discover_tests(cpm_scenario_definition_tests TEST_PREFIX "scenario.")
  if(CPM_BUILD_REFERENCE)
    add_executable(cpm_scenario_tests test/runner_test.cpp)
    target_link_libraries(cpm_scenario_tests PRIVATE cpm_scenario GTest::gtest_main)
    target_compile_options(cpm_scenario_tests PRIVATE -Wall -Wextra)
    target_compile_definitions(cpm_scenario_tests PRIVATE CPM_CAV_SCENARIOS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")
    gtest_discover_tests(cpm_scenario_tests TEST_PREFIX "scenario.")
  endif()
endif()
