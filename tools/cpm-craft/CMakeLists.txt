# cpm-craft: the command line of cpm::physical (codec/physical) and of the JER reader.
find_package(CLI11 REQUIRED)
add_executable(cpm-craft main.cpp)
target_link_libraries(cpm-craft PRIVATE cpm_physical cpm_capture cpm_tools_common CLI11::CLI11)
target_compile_options(cpm-craft PRIVATE -Wall -Wextra)
install(TARGETS cpm-craft)
if(CPM_BUILD_TESTS)
  add_test(NAME cpm_craft_cli
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_cpm_craft.sh $<TARGET_FILE:cpm-craft> $<TARGET_FILE:cpm-dump>
                   ${CPM_INTEROP_DIR} ${PROJECT_SOURCE_DIR}/docs/physical-input.md)
  # Bad inputs and outputs: exit 2 with a one-line error, no partial output, never an abort or a hang.
  add_test(NAME cpm_craft_faults
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_cpm_craft_faults.sh $<TARGET_FILE:cpm-craft> $<TARGET_FILE:cpm-dump>
                   ${CPM_INTEROP_DIR})
endif()
