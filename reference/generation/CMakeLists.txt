# cpm_generation: the reference CPM generation service (object inclusion, T_GenCpm, sensor
# information cadence, segmentation). Builds messages through the physical (SI) input of cpm-craft.
add_library(cpm_generation src/generation.cpp)
target_include_directories(cpm_generation PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(cpm_generation PUBLIC cpm_codec PRIVATE cpm_physical)
target_compile_options(cpm_generation PRIVATE -Wall -Wextra)
# Its tests judge what it sends: reference/integration.
