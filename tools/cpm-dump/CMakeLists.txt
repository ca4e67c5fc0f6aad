find_package(CLI11 REQUIRED)
add_executable(cpm-dump main.cpp)
target_link_libraries(cpm-dump PRIVATE cpm_codec cpm_capture cpm_tools_common CLI11::CLI11)
install(TARGETS cpm-dump)

if(CPM_BUILD_TESTS)
  add_test(NAME cpm_dump_cli
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_cpm_dump.sh $<TARGET_FILE:cpm-dump> ${CPM_INTEROP_DIR}
                   $<TARGET_FILE:cpm-craft> $<TARGET_FILE:cpm-bench-capture>)
  # CPM v2's two CDD dialects: detection, ambiguity, refusal, names, re-encoding, captures.
  add_test(NAME cpm_dump_cdd
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_cpm_dump_cdd.sh $<TARGET_FILE:cpm-dump> $<TARGET_FILE:cpm-craft>)
  # --lenient: CPMs with out-of-range values shown whole, with every violation.
  add_test(NAME cpm_dump_lenient
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_cpm_dump_lenient.sh $<TARGET_FILE:cpm-dump>
                   $<TARGET_FILE:cpm-random-corpus>)
  # Bad inputs and outputs: exit 2 with a one-line error, never an abort or a hang.
  add_test(NAME cpm_dump_faults
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_cpm_dump_faults.sh $<TARGET_FILE:cpm-dump>
                   $<TARGET_FILE:cpm-bench-capture> ${CPM_INTEROP_DIR})
endif()

if(CPM_BUILD_TESTS)
  file(GLOB _examples ${PROJECT_SOURCE_DIR}/examples/*.uper)
  add_test(NAME cpm_dump_examples COMMAND cpm-dump --strict ${_examples})
endif()
