# cpm_planning: the reference CAV's planning core (README.md): a hybrid A* over a cost grid with
# Dubins (in-house, src/dubins.hpp says why) / Reeds-Shepp (OMPL) analytic expansions, and a path smoother. Only a grid in and a path
# out, so it is tested without the cost map or a simulation.
# Debian's libompl-dev gives variables, no target. Its OMPL_LIBRARIES also names the Boost
# development links (libboost_serialization.so, ...), which libompl-dev does not install;
# libompl.so carries those dependencies itself, so only it is linked.
find_package(ompl REQUIRED)
find_library(CPM_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIRS} NO_DEFAULT_PATH REQUIRED)
cpm_add_library(planning SOURCES src/grid.cpp src/dubins.cpp src/hybrid_astar.cpp src/smoother.cpp)
# OMPL stays private: the public headers do not include it. SYSTEM: its headers' own warnings.
target_include_directories(cpm_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(cpm_planning PRIVATE ${CPM_OMPL_LIBRARY})

if(CPM_BUILD_TESTS)
  add_executable(cpm_planning_tests test/grid_test.cpp test/dubins_test.cpp test/hybrid_astar_test.cpp
                                  test/smoother_test.cpp)
  target_include_directories(cpm_planning_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)  # dubins.hpp
  target_link_libraries(cpm_planning_tests PRIVATE cpm_planning GTest::gtest_main rapidcheck rapidcheck_gtest)
  target_compile_options(cpm_planning_tests PRIVATE -Wall -Wextra)
  include(GoogleTest)
  gtest_discover_tests(cpm_planning_tests TEST_PREFIX "planning." DISCOVERY_TIMEOUT 60)
endif()

# Replanning against the 10 Hz budget (docs/benchmarks.md).
if(CPM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(cpm_planning_bench bench/planning_bench.cpp)
  target_link_libraries(cpm_planning_bench PRIVATE cpm_planning benchmark::benchmark)
  target_compile_options(cpm_planning_bench PRIVATE -Wall -Wextra)
endif()
