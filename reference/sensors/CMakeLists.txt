# cpm_sensors: the reference IRSU's simulated sensors (README.md): a 16-beam lidar ray-cast against
# the scene with occlusion, and pinhole cameras with a simulated classifier.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
cpm_add_library(sensors SOURCES src/raycast.cpp src/lidar.cpp src/camera.cpp src/rig.cpp)
target_link_libraries(cpm_sensors PUBLIC cpm_scene Eigen3::Eigen)

if(CPM_BUILD_TESTS)
  add_executable(cpm_sensors_tests test/lidar_test.cpp test/camera_test.cpp)
  target_link_libraries(cpm_sensors_tests PRIVATE cpm_sensors GTest::gtest_main)
  target_compile_options(cpm_sensors_tests PRIVATE -Wall -Wextra)
  include(GoogleTest)
  gtest_discover_tests(cpm_sensors_tests TEST_PREFIX "sensors." DISCOVERY_TIMEOUT 60)
endif()
