find_package(CLI11 REQUIRED)
add_executable(cpm-reference main.cpp)
target_link_libraries(cpm-reference PRIVATE cpm_transform_study cpm_tracking cpm_irsu cpm_scene cpm_scenario
                                            cpm_tools_common CLI11::CLI11)
# The bundled CAV scenarios (`cpm-reference scenario --list`).
target_compile_definitions(cpm-reference PRIVATE CPM_CAV_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/reference/scenario/scenarios")
target_compile_options(cpm-reference PRIVATE -Wall -Wextra)
install(TARGETS cpm-reference)
if(CPM_BUILD_TESTS)
  # The paper's four studies (CPMs of both versions), one test each so that they run side by side.
  foreach(study "1;v2i;2" "1;v2v;1" "2;v2i;1" "2;v2v;2")
    list(JOIN study "_" name)
    add_test(NAME cpm_reference_transform_study_${name}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_transform_study.sh $<TARGET_FILE:cpm-reference>
                     ${PROJECT_SOURCE_DIR}/reference/estimation/study/check_ellipses.py ${study})
  endforeach()
  add_test(NAME cpm_reference_transform_study_errors
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_transform_study.sh $<TARGET_FILE:cpm-reference>
                   ${PROJECT_SOURCE_DIR}/reference/estimation/study/check_ellipses.py errors)
  add_test(NAME cpm_reference_track_study
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_track_study.sh $<TARGET_FILE:cpm-reference>
                   ${CMAKE_CURRENT_SOURCE_DIR}/check_ospa.py)
  # The reference IRSU on the car-park scenarios (reference/irsu/README.md).
  add_test(NAME cpm_reference_irsu
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_irsu.sh $<TARGET_FILE:cpm-reference> $<TARGET_FILE:cpm-conform>
                   $<TARGET_FILE:cpm-dump> ${CMAKE_CURRENT_SOURCE_DIR}/check_irsu.py
                   ${PROJECT_SOURCE_DIR}/reference/scene/scenarios)
  # The reference CAV's scenarios (reference/scenario/README.md).
  add_test(NAME cpm_reference_scenario
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_scenario.sh $<TARGET_FILE:cpm-reference> $<TARGET_FILE:cpm-conform>
                   $<TARGET_FILE:cpm-dump> ${CMAKE_CURRENT_SOURCE_DIR}/check_scenario.py
                   ${PROJECT_SOURCE_DIR}/reference/scenario/scenarios)
  # End-to-end scenarios: run once, not again in the sanitizer stage (scripts/test.sh).
  set_tests_properties(cpm_reference_transform_study_1_v2i_2 cpm_reference_transform_study_1_v2v_1
                       cpm_reference_transform_study_2_v2i_1 cpm_reference_transform_study_2_v2v_2
                       cpm_reference_track_study cpm_reference_irsu cpm_reference_scenario PROPERTIES LABELS scenario)
  # --output DIRs that cannot be, stdout full or closed: exit 2 with a one-line error, no partial output.
  add_test(NAME cpm_reference_faults
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_reference_faults.sh $<TARGET_FILE:cpm-reference>)
endif()
