# cpm_physical: a CPM of either version from its content in SI units (the typed model of
# cpm/physical.hpp), each value turned into its DE; the inverse of cpm::view. Its JSON
# front end (docs/physical-input.md) is in tools/cpm-craft. cpm/translate.hpp translates
# v1 <-> v2 through it; it walks the message with the codec's schema walker (codec/src).
cpm_add_library(physical EXPORT SOURCES src/physical.cpp src/translate.cpp)
target_link_libraries(cpm_physical PUBLIC cpm_codec)
target_include_directories(cpm_physical PRIVATE ${PROJECT_SOURCE_DIR}/codec/src)

if(CPM_BUILD_TESTS)
  set(_interop "${CPM_INTEROP_DIR}")
  if(NOT _interop)  # the cache entry is made by codec/testkit, configured after this folder
    get_filename_component(_interop "${PROJECT_SOURCE_DIR}/../shared/interop" ABSOLUTE)
  endif()
  add_executable(cpm_physical_tests test/physical_test.cpp test/translate_test.cpp)
  target_link_libraries(cpm_physical_tests PRIVATE cpm_physical cpm::testkit GTest::gtest GTest::gtest_main rapidcheck rapidcheck_gtest)
  target_compile_options(cpm_physical_tests PRIVATE -Wall -Wextra)
  target_compile_definitions(cpm_physical_tests PRIVATE CPM_INTEROP_DIR="${_interop}")
  target_include_directories(cpm_physical_tests PRIVATE src)  # offset_point.hpp, to build v1 offsets as the writer does
  include(GoogleTest)
  gtest_discover_tests(cpm_physical_tests TEST_PREFIX "physical." DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "RC_PARAMS=max_success=300")
endif()
