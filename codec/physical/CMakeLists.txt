# cpm_physical: a CPM of either version from its content in SI units (the JSON of
# docs/physical-input.md), each value turned into its DE; the inverse of cpm::view.
find_package(nlohmann_json 3.10 REQUIRED)
cpm_add_library(physical EXPORT SOURCES src/physical.cpp)
target_link_libraries(cpm_physical PUBLIC cpm_codec nlohmann_json::nlohmann_json)

if(CPM_BUILD_TESTS)
  add_executable(cpm_physical_tests test/physical_test.cpp)
  target_link_libraries(cpm_physical_tests PRIVATE cpm_physical GTest::gtest GTest::gtest_main rapidcheck rapidcheck_gtest)
  # The JSON examples of docs/physical-input.md are tested as written.
  target_compile_definitions(cpm_physical_tests PRIVATE CPM_PHYSICAL_DOC="${PROJECT_SOURCE_DIR}/docs/physical-input.md")
  include(GoogleTest)
  gtest_discover_tests(cpm_physical_tests TEST_PREFIX "physical." DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "RC_PARAMS=max_success=300")
endif()
