# cpm-craft: the command line of cpm::physical (codec/physical) and of the JER reader.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
# The JSON front end of the physical model (docs/physical-input.md).
add_library(cpm_craft_physical_json STATIC physical_json.cpp)
target_include_directories(cpm_craft_physical_json PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cpm_craft_physical_json PUBLIC cpm_physical nlohmann_json::nlohmann_json)
target_compile_options(cpm_craft_physical_json PRIVATE -Wall -Wextra)

add_executable(cpm-craft main.cpp)
target_link_libraries(cpm-craft PRIVATE cpm_craft_physical_json cpm_capture cpm_tools_common CLI11::CLI11)
target_compile_options(cpm-craft PRIVATE -Wall -Wextra)
install(TARGETS cpm-craft)
if(CPM_BUILD_TESTS)
  add_test(NAME cpm_craft_cli
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_cpm_craft.sh $<TARGET_FILE:cpm-craft> $<TARGET_FILE:cpm-dump>
                   ${CPM_INTEROP_DIR} ${PROJECT_SOURCE_DIR}/docs/physical-input.md)
  # Bad inputs and outputs: exit 2 with a one-line error, no partial output, never an abort or a hang.
  add_test(NAME cpm_craft_faults
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_cpm_craft_faults.sh $<TARGET_FILE:cpm-craft> $<TARGET_FILE:cpm-dump>
                   ${CPM_INTEROP_DIR})
  # --from cpm --to-version: v1 <-> v2 translation of bare CPMs and captures.
  add_test(NAME cpm_craft_translate
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_cpm_craft_translate.sh $<TARGET_FILE:cpm-craft>
                   $<TARGET_FILE:cpm-dump> ${PROJECT_SOURCE_DIR}/examples ${CPM_INTEROP_DIR})
  # The JSON front end: the documented examples as written, its errors, and the same
  # conversion properties as the model's tests, seen through the JSON.
  add_executable(cpm_craft_physical_json_tests test/physical_json_test.cpp)
  target_link_libraries(cpm_craft_physical_json_tests PRIVATE cpm_craft_physical_json GTest::gtest GTest::gtest_main
                        rapidcheck rapidcheck_gtest)
  target_compile_definitions(cpm_craft_physical_json_tests PRIVATE CPM_PHYSICAL_DOC="${PROJECT_SOURCE_DIR}/docs/physical-input.md")
  include(GoogleTest)
  gtest_discover_tests(cpm_craft_physical_json_tests TEST_PREFIX "physical." DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "RC_PARAMS=max_success=300")
endif()
