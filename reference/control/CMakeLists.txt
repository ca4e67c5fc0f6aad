# cpm_control: the reference CAV's motion (issue 16): a kinematic bicycle, pure pursuit and the
# speed profile; free of the simulation, on the planning core's poses.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
cpm_add_library(control SOURCES src/bicycle.cpp src/pure_pursuit.cpp src/speed_profile.cpp)
target_link_libraries(cpm_control PUBLIC cpm_planning Eigen3::Eigen)

if(CPM_BUILD_TESTS)
  add_executable(cpm_control_tests test/bicycle_test.cpp test/pure_pursuit_test.cpp test/speed_profile_test.cpp)
  target_link_libraries(cpm_control_tests PRIVATE cpm_control GTest::gtest_main)
  target_compile_options(cpm_control_tests PRIVATE -Wall -Wextra)
  include(GoogleTest)
  gtest_discover_tests(cpm_control_tests TEST_PREFIX "control.")
endif()
