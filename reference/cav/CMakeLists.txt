# cpm_cav: the CAV's perception from the IRSU's CPMs (README.md): the V2X link, reception
# (GN/BTP, decode, Gaussians), the CAV's localisation error model, the object transformation
# into the CAV's frame, a GM-PHD tracker per class, and constant-velocity prediction.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
cpm_add_library(cav SOURCES src/link.cpp src/reception.cpp src/localisation.cpp src/perception.cpp
                            src/prediction.cpp)
target_link_libraries(cpm_cav PUBLIC cpm_irsu cpm_estimation cpm_tracking cpm_capture cpm_codec Eigen3::Eigen)

if(CPM_BUILD_TESTS)
  add_executable(cpm_cav_tests test/link_test.cpp test/reception_test.cpp test/localisation_test.cpp
                               test/perception_test.cpp test/prediction_test.cpp)
  target_link_libraries(cpm_cav_tests PRIVATE cpm_cav GTest::gtest_main)
  target_compile_options(cpm_cav_tests PRIVATE -Wall -Wextra)
  target_compile_definitions(cpm_cav_tests PRIVATE CPM_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/reference/scene/scenarios")
  include(GoogleTest)
  gtest_discover_tests(cpm_cav_tests TEST_PREFIX "cav." DISCOVERY_TIMEOUT 60)
endif()
