# The capture cpm-dump is benchmarked on (docs/benchmarks.md, scripts/bench-dump.sh).
add_executable(cpm-bench-capture make_capture.cpp)
target_link_libraries(cpm-bench-capture PRIVATE cpm::testkit cpm_capture)
# The capture cpm-conform is benchmarked on (scripts/bench-conform.sh, docs/benchmarks.md) and
# the quick start judges: RSUs running the reference generation service.
add_executable(cpm-bench-conform-capture make_conform_capture.cpp)
target_link_libraries(cpm-bench-conform-capture PRIVATE cpm_generation cpm_capture)
# Heap allocations per frame of the capture path (cpm-dump's layers and the judge), stage by stage.
add_executable(cpm-bench-capture-allocs capture_allocs.cpp)
target_link_libraries(cpm-bench-capture-allocs PRIVATE cpm_conform cpm_codec cpm_capture cpm::testkit)
