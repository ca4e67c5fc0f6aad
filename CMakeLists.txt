cmake_minimum_required(VERSION 3.25)
project(cpm-conformance VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Tests and benchmarks by default only when this is the project being built, not a
# subproject of another (add_subdirectory, FetchContent).
option(CPM_BUILD_TESTS "Build the test suites" ${PROJECT_IS_TOP_LEVEL})
option(CPM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(CPM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# OFF: the sanitizer stage of scripts/test.sh, which covers the parsers of untrusted input;
# the reference pipeline and its scenarios are tested once, in the normal build.
option(CPM_BUILD_REFERENCE "Build the reference pipeline (reference/estimation, reference/tracking, cpm-reference)" ON)
option(CPM_FUZZ "Build the libFuzzer targets fuzz_* (needs clang: CC=clang-14 CXX=clang++-14)" OFF)

if(CPM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(CPM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(rapidcheck REQUIRED)
endif()

add_subdirectory(asn1)
add_subdirectory(codec)
add_subdirectory(tools)
add_subdirectory(conformance)
add_subdirectory(reference)
add_subdirectory(fuzz)
if(CPM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(codec/bench)
endif()

# The package other CMake projects find with find_package(cpm) (examples/consumer).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(CPM_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/cpm)
install(EXPORT cpmTargets NAMESPACE cpm:: DESTINATION ${CPM_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/cpmConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/cpmConfig.cmake
                              INSTALL_DESTINATION ${CPM_INSTALL_CMAKEDIR})
# 0.x: a minor version may change the API.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/cpmConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/cpmConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/cpmConfigVersion.cmake
        DESTINATION ${CPM_INSTALL_CMAKEDIR})
if(CPM_BUILD_TESTS)
  # Installs this build into a staged prefix and builds examples/consumer against it.
  add_test(NAME package_consumer
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/test-consumer.sh ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/package-test)
  set_tests_properties(package_consumer PROPERTIES LABELS package)
  # The includes keep to the layers (README "Layout"): no library below tools/ includes tools/,
  # no include cycle between components, no test folder or private header of another one.
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  # Every C/C++ source follows .clang-format (format a change with scripts/format.sh).
  find_program(CPM_CLANG_FORMAT NAMES clang-format-14 clang-format)
  if(CPM_CLANG_FORMAT)
    add_test(NAME format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/format.sh --check ${CPM_CLANG_FORMAT})
  endif()
  add_test(NAME layers COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-layers.py ${PROJECT_SOURCE_DIR})
endif()
