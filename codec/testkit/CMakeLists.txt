# Test support of the codec layer, shared by codec's tests and benchmarks, fuzz and
# tools/bench (cpm-bench-capture): random messages from the schema, the faulty sender's
# encoder, small hand-built messages, the benchmark scene, file helpers and the asn1c
# oracle. Not installed: it reaches into codec/src (uper.hpp, internal.hpp) on purpose,
# to generate through the codec's own walk and to encode without validation.
cpm_add_library(testkit INTERFACE)
target_include_directories(cpm_testkit INTERFACE ${PROJECT_SOURCE_DIR}/codec/src)
target_link_libraries(cpm_testkit INTERFACE cpm_codec)

# The asn1c oracle (an independent UPER implementation from the same modules) is built
# only with the tests and for the fuzz targets (fuzz_differential): the asn1c libraries
# are test-only.
if(CPM_BUILD_TESTS OR CPM_FUZZ)
  get_filename_component(CPM_INTEROP_DIR "${PROJECT_SOURCE_DIR}/../shared/interop" ABSOLUTE)
  set(CPM_INTEROP_DIR "${CPM_INTEROP_DIR}" CACHE PATH "Folder with the CPMs of other encoders (SOURCES.md)")
  cpm_add_library(testkit_oracle SOURCES src/asn1c_oracle.cpp)
  target_link_libraries(cpm_testkit_oracle PUBLIC cpm_testkit cpm_asn1c_v1 cpm_asn1c_v2 cpm_asn1c_v2cdd4)
  target_compile_definitions(cpm_testkit_oracle PUBLIC CPM_INTEROP_DIR="${CPM_INTEROP_DIR}")
endif()
