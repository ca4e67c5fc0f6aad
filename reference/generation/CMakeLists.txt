# cpm_generation: the reference CPM generation service (object inclusion, T_GenCpm, sensor
# information cadence, segmentation). Builds messages through the physical (SI) input of cpm-craft.
cpm_add_library(generation SOURCES src/generation.cpp)
target_link_libraries(cpm_generation PUBLIC cpm_codec PRIVATE cpm_physical)
# Its tests judge what it sends: reference/integration.
