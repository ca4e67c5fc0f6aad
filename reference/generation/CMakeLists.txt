# cpm_generation: the reference CPM generation service (object inclusion, T_GenCpm, sensor
# information cadence, segmentation). Builds messages through the physical (SI) input of cpm-craft.
add_library(cpm_generation src/generation.cpp)
target_include_directories(cpm_generation PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(cpm_generation PUBLIC cpm_codec PRIVATE cpm_physical)
target_compile_options(cpm_generation PRIVATE -Wall -Wextra)

if(CPM_BUILD_TESTS)
  add_executable(cpm_generation_tests test/generation_test.cpp)
  target_link_libraries(cpm_generation_tests PRIVATE cpm_generation cpm_conform GTest::gtest_main)
  include(GoogleTest)
  gtest_discover_tests(cpm_generation_tests DISCOVERY_TIMEOUT 60)
endif()
