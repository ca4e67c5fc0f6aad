add_library(cpm_codec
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
add_library(cpm::codec ALIAS cpm_codec)
add_dependencies(cpm_codec cpm_model_v1 cpm_model_v2)
target_include_directories(cpm_codec PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CPM_GENERATED_INCLUDE}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(cpm_codec PRIVATE -Wall -Wextra)
# JER reads and writes JSON; the public header only needs nlohmann's forward declarations.
find_package(nlohmann_json 3.10 REQUIRED)
target_link_libraries(cpm_codec PUBLIC nlohmann_json::nlohmann_json)

# Confidence discretisation (src/confidence.cpp): eigen-decompositions; header-only, not in any public header.
find_package(Eigen3 3.3 REQUIRED NO_MODULE GLOBAL)
target_link_libraries(cpm_codec PRIVATE Eigen3::Eigen)

if(CPM_BUILD_TESTS)
  add_subdirectory(test)
endif()

# The libraries of this layer beside the codec: capture framing and the SI model.
add_subdirectory(capture)
add_subdirectory(physical)
