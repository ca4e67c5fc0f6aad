find_package(CLI11 REQUIRED)
add_executable(cpm-reference main.cpp)
target_link_libraries(cpm-reference PRIVATE cpm_transform_study cpm_tracking cpm_tools_common CLI11::CLI11)
target_compile_options(cpm-reference PRIVATE -Wall -Wextra)
install(TARGETS cpm-reference)
if(CPM_BUILD_TESTS)
  add_test(NAME cpm_reference_transform_study
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_transform_study.sh $<TARGET_FILE:cpm-reference>
                   ${PROJECT_SOURCE_DIR}/reference/estimation/study/check_ellipses.py)
  add_test(NAME cpm_reference_track_study
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_track_study.sh $<TARGET_FILE:cpm-reference>
                   ${CMAKE_CURRENT_SOURCE_DIR}/check_ospa.py)
endif()
