# cpm_estimation: the unscented transform (header-only, Eigen) and the paper's transformation of
# perceived objects between station frames, with its linearised and Monte Carlo counterparts.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(cpm_estimation src/object_transform.cpp)
target_include_directories(cpm_estimation PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(cpm_estimation PUBLIC Eigen3::Eigen)
target_compile_options(cpm_estimation PRIVATE -Wall -Wextra)

if(CPM_BUILD_TESTS)
  add_executable(cpm_estimation_tests test/unscented_test.cpp test/object_transform_test.cpp)
  target_link_libraries(cpm_estimation_tests PRIVATE cpm_estimation GTest::gtest_main rapidcheck rapidcheck_gtest)
  include(GoogleTest)
  gtest_discover_tests(cpm_estimation_tests TEST_PREFIX "estimation." DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "RC_PARAMS=max_success=300")
endif()

# Measures the UT parameters against Monte Carlo (docs/estimation.md).
add_executable(cpm-ut-parameters bench/ut_parameters.cpp)
target_link_libraries(cpm-ut-parameters PRIVATE cpm_estimation)
