# Integration tests that join the reference generation service to the conformance judge:
# every test purpose on a generated capture with one defect added (judge_test,
# dialect_judge_test), and the generated captures passing the whole catalogue
# (generation_test). scene.hpp (the roadside scene) and capture_builder.hpp (captures
# of CPMs fed to the judge) are their support.
add_executable(cpm_integration_tests judge_test.cpp dialect_judge_test.cpp generation_test.cpp)
target_link_libraries(cpm_integration_tests PRIVATE cpm_conform cpm_generation GTest::gtest_main)
target_include_directories(cpm_integration_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
include(GoogleTest)
gtest_discover_tests(cpm_integration_tests DISCOVERY_TIMEOUT 60)
