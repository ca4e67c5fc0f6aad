find_package(CLI11 REQUIRED)
add_executable(cpm-conform main.cpp)
target_link_libraries(cpm-conform PRIVATE cpm_conform cpm_capture cpm_tools_common CLI11::CLI11)
install(TARGETS cpm-conform)

if(CPM_BUILD_TESTS)
  add_test(NAME cpm_conform_cli
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_cpm_conform.sh $<TARGET_FILE:cpm-conform> $<TARGET_FILE:cpm-craft>
                   $<TARGET_FILE:cpm-dump> ${CPM_INTEROP_DIR} ${PROJECT_SOURCE_DIR}/fuzz/corpus/capture
                   ${PROJECT_SOURCE_DIR}/docs/conformance.md)
  # Bad captures and outputs: exit 2 with a one-line error, never an abort or a hang.
  add_test(NAME cpm_conform_faults
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_cpm_conform_faults.sh $<TARGET_FILE:cpm-conform>
                   $<TARGET_FILE:cpm-bench-capture>)
endif()
