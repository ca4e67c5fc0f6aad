# cpm_estimation: the unscented transform (header-only, Eigen), the paper's transformation of
# perceived objects between station frames with its linearised and Monte Carlo counterparts, and
# the Gaussians a decoded CPM gives (GeographicLib for the local metric frame).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Debian's libgeographiclib-dev ships a find module, not a package config.
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
cpm_add_library(estimation SOURCES src/object_transform.cpp src/cpm_gaussians.cpp)
target_include_directories(cpm_estimation PUBLIC ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(cpm_estimation PUBLIC Eigen3::Eigen cpm_codec ${GeographicLib_LIBRARIES})

# The paper's numerical study through real CPMs (cpm-reference transform-study).
find_package(nlohmann_json 3.10 REQUIRED)
add_library(cpm_transform_study study/transform_study.cpp)
target_include_directories(cpm_transform_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/study)
target_link_libraries(cpm_transform_study PUBLIC cpm_estimation PRIVATE cpm_physical cpm_output nlohmann_json::nlohmann_json)
target_compile_options(cpm_transform_study PRIVATE -Wall -Wextra)

if(CPM_BUILD_TESTS)
  add_executable(cpm_estimation_tests test/unscented_test.cpp test/object_transform_test.cpp test/cpm_gaussians_test.cpp)
  target_link_libraries(cpm_estimation_tests PRIVATE cpm_estimation cpm_physical GTest::gtest_main rapidcheck rapidcheck_gtest)
  include(GoogleTest)
  gtest_discover_tests(cpm_estimation_tests TEST_PREFIX "estimation." DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "RC_PARAMS=max_success=300")
endif()

# Measures the UT parameters against Monte Carlo (docs/estimation.md).
add_executable(cpm-ut-parameters bench/ut_parameters.cpp)
target_link_libraries(cpm-ut-parameters PRIVATE cpm_estimation)
