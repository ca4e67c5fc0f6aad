add_executable(cpm_codec_tests golden_test.cpp container_test.cpp property_test.cpp view_test.cpp jer_test.cpp
               dialect_test.cpp lenient_test.cpp skim_test.cpp rules_test.cpp path_test.cpp)
target_link_libraries(cpm_codec_tests PRIVATE cpm::testkit_oracle GTest::gtest GTest::gtest_main rapidcheck rapidcheck_gtest)
include(GoogleTest)
# RapidCheck runs 100 cases by default; CI runs more.
gtest_discover_tests(cpm_codec_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "RC_PARAMS=max_success=1000")

# The physical-meaning table of cpm-dump --format text (codec/src/units.hpp). units.cpp is
# compiled in directly: the test needs only it, the confidence table it is checked against and
# the generated schemas, not the whole codec.
add_executable(cpm_units_test units_test.cpp ${PROJECT_SOURCE_DIR}/codec/src/units.cpp
                              ${PROJECT_SOURCE_DIR}/codec/src/confidence.cpp)
target_include_directories(cpm_units_test PRIVATE ${PROJECT_SOURCE_DIR}/codec/src ${PROJECT_SOURCE_DIR}/codec/include
                           ${CPM_GENERATED_INCLUDE})
add_dependencies(cpm_units_test cpm_model_v1 cpm_model_v2)
target_compile_options(cpm_units_test PRIVATE -Wall -Wextra)
target_link_libraries(cpm_units_test PRIVATE Eigen3::Eigen GTest::gtest GTest::gtest_main)
gtest_discover_tests(cpm_units_test DISCOVERY_TIMEOUT 60)

# Random valid CPMs as files, for the external oracles (Erlang) and fuzz seeds.
add_executable(cpm-random-corpus random_corpus.cpp)
target_link_libraries(cpm-random-corpus PRIVATE cpm::testkit_oracle)

# Erlang/OTP asn1 as an independent UPER implementation (where erl is installed).
add_subdirectory(erlang)
cpm_add_erlang_random_test(erlang_random_v1 1 cpm-random-corpus without-extension-bit)
cpm_add_erlang_random_test(erlang_random_v2_with_extension_bit 2 cpm-random-corpus with-extension-bit)
cpm_add_erlang_random_test(erlang_random_v2_without_extension_bit 2 cpm-random-corpus without-extension-bit)

# Confidence discretisation (cpm/confidence.hpp): DE table, view agreement, RapidCheck properties.
add_executable(cpm_confidence_tests confidence_test.cpp)
target_link_libraries(cpm_confidence_tests PRIVATE cpm_codec Eigen3::Eigen GTest::gtest GTest::gtest_main rapidcheck rapidcheck_gtest)
gtest_discover_tests(cpm_confidence_tests TEST_PREFIX "confidence." DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "RC_PARAMS=max_success=1000")

# Heap allocations of the reusing decode on a varying stream (its own program: it replaces
# the global operator new with a counting one).
add_executable(cpm_alloc_tests alloc_test.cpp)
target_link_libraries(cpm_alloc_tests PRIVATE cpm::testkit_oracle GTest::gtest GTest::gtest_main)
gtest_discover_tests(cpm_alloc_tests TEST_PREFIX "alloc." DISCOVERY_TIMEOUT 60)
