# The capture cpm-dump is benchmarked on (docs/benchmarks.md, scripts/bench-dump.sh).
add_executable(cpm-bench-capture make_capture.cpp)
target_link_libraries(cpm-bench-capture PRIVATE cpm::testkit cpm_capture)
