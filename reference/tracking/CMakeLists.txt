# cpm_tracking: a GM-PHD filter (Vo & Ma 2006) built of small stages (prediction, measurement-driven
# birth, update, reduction, labels, extraction), a multi-class front, the OSPA metric with its own
# optimal assignment, the Vo & Ma scenario generator, and the tracking study (docs/tracking.md).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
cpm_add_library(tracking SOURCES src/gm_phd.cpp src/multi_class.cpp src/ospa.cpp src/tracking_scenario.cpp
                                 src/track_study.cpp)
target_link_libraries(cpm_tracking PUBLIC Eigen3::Eigen cpm_codec PRIVATE cpm_output)  # cpm::rules: the road-user kinds

if(CPM_BUILD_TESTS)
  add_executable(cpm_tracking_tests test/gm_phd_test.cpp test/ospa_test.cpp test/scenario_test.cpp
                                    test/track_study_test.cpp)
  target_link_libraries(cpm_tracking_tests PRIVATE cpm_tracking GTest::gtest_main rapidcheck rapidcheck_gtest)
  target_compile_options(cpm_tracking_tests PRIVATE -Wall -Wextra)
  include(GoogleTest)
  gtest_discover_tests(cpm_tracking_tests TEST_PREFIX "tracking." DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "RC_PARAMS=max_success=300")
endif()

# Mean OSPA and cardinality error of the study over seeds 1..N (docs/tracking.md).
add_executable(cpm-track-bench bench/track_bench.cpp)
target_link_libraries(cpm-track-bench PRIVATE cpm_tracking)
target_compile_options(cpm-track-bench PRIVATE -Wall -Wextra)
