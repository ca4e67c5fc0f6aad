# cpm_physical: a CPM of either version from its content in SI units (the typed model of
# cpm/physical.hpp), each value turned into its DE; the inverse of cpm::view. Its JSON
# front end (docs/physical-input.md) is in tools/cpm-craft.
cpm_add_library(physical EXPORT SOURCES src/physical.cpp)
target_link_libraries(cpm_physical PUBLIC cpm_codec)

if(CPM_BUILD_TESTS)
  add_executable(cpm_physical_tests test/physical_test.cpp)
  target_link_libraries(cpm_physical_tests PRIVATE cpm_physical GTest::gtest GTest::gtest_main rapidcheck rapidcheck_gtest)
  target_compile_options(cpm_physical_tests PRIVATE -Wall -Wextra)
  include(GoogleTest)
  gtest_discover_tests(cpm_physical_tests TEST_PREFIX "physical." DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "RC_PARAMS=max_success=300")
endif()
