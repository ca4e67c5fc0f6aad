# cpm_conform: the catalogue of test purposes and the judge that applies them to a
# capture (cpm-conform, tools/cpm-conform, is its command line).
cpm_add_library(conform EXPORT SOURCES
  src/catalogue.cpp
  src/areas.cpp
  src/facts.cpp
  src/judge.cpp
  src/judge_format.cpp
  src/judge_timing.cpp
  src/judge_cadence.cpp
  src/judge_inclusion.cpp
  src/judge_segmentation.cpp
  src/judge_transport.cpp
  src/report.cpp)
target_link_libraries(cpm_conform PUBLIC cpm_codec cpm_capture)

if(CPM_BUILD_TESTS)
  # (the judge on the generation service's captures: reference/integration)
  add_executable(cpm_conform_tests test/catalogue_test.cpp test/facts_test.cpp)
  target_link_libraries(cpm_conform_tests PRIVATE cpm_conform cpm::testkit GTest::gtest_main)
  target_compile_definitions(cpm_conform_tests PRIVATE CPM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  include(GoogleTest)
  gtest_discover_tests(cpm_conform_tests)
endif()
