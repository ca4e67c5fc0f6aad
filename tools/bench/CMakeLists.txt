# The capture cpm-dump is benchmarked on (docs/benchmarks.md, scripts/bench-dump.sh).
add_executable(cpm-bench-capture make_capture.cpp)
target_include_directories(cpm-bench-capture PRIVATE ${PROJECT_SOURCE_DIR}/codec/bench)
target_link_libraries(cpm-bench-capture PRIVATE cpm_codec cpm_capture)
