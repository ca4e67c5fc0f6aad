# cpm_irsu: the reference IRSU (README.md): the detector of the paper's Fig. 3 (ground removal,
# Euclidean clustering in a nanoflann KD-tree, projection into the cameras, fusion of boxes with
# clusters), the GM-PHD tracker per class, and CPM generation at 10 Hz.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)  # libnanoflann-dev: header-only
cpm_add_library(irsu SOURCES src/background.cpp src/ground_removal.cpp src/clustering.cpp src/projection.cpp src/fusion.cpp
                             src/detector.cpp src/pipeline.cpp src/metrics.cpp src/radio.cpp src/run.cpp)
target_include_directories(cpm_irsu PRIVATE ${NANOFLANN_INCLUDE_DIR})
find_package(nlohmann_json 3.10 REQUIRED)
target_link_libraries(cpm_irsu PRIVATE cpm_output nlohmann_json::nlohmann_json)  # run.cpp: the files of a run
target_link_libraries(cpm_irsu PUBLIC cpm_sensors cpm_tracking cpm_generation cpm_capture Eigen3::Eigen)

if(CPM_BUILD_TESTS)
  add_executable(cpm_irsu_tests test/background_test.cpp test/ground_removal_test.cpp test/clustering_test.cpp test/projection_test.cpp
                                test/fusion_test.cpp test/detector_test.cpp test/metrics_test.cpp
                                test/pipeline_test.cpp)
  target_link_libraries(cpm_irsu_tests PRIVATE cpm_irsu GTest::gtest_main)
  target_compile_options(cpm_irsu_tests PRIVATE -Wall -Wextra)
  target_compile_definitions(cpm_irsu_tests PRIVATE CPM_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/reference/scene/scenarios")
  include(GoogleTest)
  gtest_discover_tests(cpm_irsu_tests TEST_PREFIX "irsu." DISCOVERY_TIMEOUT 60)
endif()

# The pipeline against real time (docs/benchmarks.md).
if(CPM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(cpm_irsu_bench bench/irsu_bench.cpp)
  target_link_libraries(cpm_irsu_bench PRIVATE cpm_irsu benchmark::benchmark)
  target_compile_options(cpm_irsu_bench PRIVATE -Wall -Wextra)
endif()
