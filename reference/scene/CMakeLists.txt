# cpm_scene: the reference pipeline's deterministic world, read from a scenario file
# (README.md): buildings that occlude and road users on trajectories.
find_package(nlohmann_json 3.10 REQUIRED)
cpm_add_library(scene SOURCES src/scene.cpp)
target_link_libraries(cpm_scene PUBLIC cpm_codec PRIVATE nlohmann_json::nlohmann_json)  # cpm/diagnostic.hpp: paths

if(CPM_BUILD_TESTS)
  add_executable(cpm_scene_tests test/scene_test.cpp)
  target_link_libraries(cpm_scene_tests PRIVATE cpm_scene GTest::gtest_main rapidcheck rapidcheck_gtest)
  target_compile_options(cpm_scene_tests PRIVATE -Wall -Wextra)
  target_compile_definitions(cpm_scene_tests PRIVATE CPM_SCENARIOS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")
  include(GoogleTest)
  gtest_discover_tests(cpm_scene_tests TEST_PREFIX "scene." PROPERTIES ENVIRONMENT "RC_PARAMS=max_success=300")
endif()
