# physical JSON (SI units) -> CPM of either version (docs/physical-input.md).
find_package(nlohmann_json 3.10 REQUIRED)
add_library(cpm_physical STATIC physical.cpp)
target_include_directories(cpm_physical PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cpm_physical PUBLIC cpm_codec nlohmann_json::nlohmann_json)
target_compile_options(cpm_physical PRIVATE -Wall -Wextra)

if(CPM_BUILD_TESTS)
  add_executable(cpm_physical_tests physical_test.cpp)
  target_link_libraries(cpm_physical_tests PRIVATE cpm_physical GTest::gtest GTest::gtest_main rapidcheck rapidcheck_gtest)
  # The JSON examples of docs/physical-input.md are tested as written.
  target_compile_definitions(cpm_physical_tests PRIVATE CPM_PHYSICAL_DOC="${PROJECT_SOURCE_DIR}/docs/physical-input.md")
  include(GoogleTest)
  gtest_discover_tests(cpm_physical_tests TEST_PREFIX "physical." DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "RC_PARAMS=max_success=300")
endif()

find_package(CLI11 REQUIRED)
add_executable(cpm-craft main.cpp)
target_link_libraries(cpm-craft PRIVATE cpm_physical cpm_capture cpm_tools_common CLI11::CLI11)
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
endif()
