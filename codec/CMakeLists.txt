include(${PROJECT_SOURCE_DIR}/cmake/CpmLibrary.cmake)
cpm_add_library(codec EXPORT SOURCES
  src/uper_v1.cpp
  src/uper_v2.cpp
  src/codec.cpp
  src/semantics.cpp
  src/xer.cpp
  src/jer.cpp
  src/text.cpp
  src/hex.cpp
  src/view.cpp
  src/rules.cpp
  src/units.cpp
  src/confidence.cpp)
add_dependencies(cpm_codec cpm_model_v1 cpm_model_v2)
# The model headers cpm-modelgen writes (cpm/v1/model.hpp, ...) are public headers too.
target_include_directories(cpm_codec PUBLIC $<BUILD_INTERFACE:${CPM_GENERATED_INCLUDE}>)
install(DIRECTORY ${CPM_GENERATED_INCLUDE}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# JER reads and writes JSON; the public header only needs nlohmann's forward declarations.
find_package(nlohmann_json 3.10 REQUIRED)
target_link_libraries(cpm_codec PUBLIC nlohmann_json::nlohmann_json)

# Confidence discretisation (src/confidence.cpp): eigen-decompositions; header-only, not in any public header.
find_package(Eigen3 3.3 REQUIRED NO_MODULE GLOBAL)
target_link_libraries(cpm_codec PRIVATE Eigen3::Eigen)

# The libraries of this layer beside the codec: capture framing, the SI model, staged output
# files, test support.
add_subdirectory(capture)
add_subdirectory(physical)
add_subdirectory(output)
add_subdirectory(testkit)

if(CPM_BUILD_TESTS)
  add_subdirectory(test)
endif()
