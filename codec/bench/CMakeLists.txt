# Benchmarks of the UPER codec (docs/benchmarks.md says how to run them and
# records the figures). Both programs are built from codec_bench.cpp:
#   cpm_codec_bench      Google Benchmark: time, wire size and heap allocations
#                        per encode/decode call, v1 and v2, 1/8/32/128 objects.
#   cpm_codec_callgrind  no Google Benchmark (CPM_BENCH_CALLGRIND): runs one
#                        prepared encode or decode N times, for instruction
#                        counts per call under valgrind --tool=callgrind.
add_executable(cpm_codec_bench codec_bench.cpp)
target_link_libraries(cpm_codec_bench PRIVATE cpm::testkit benchmark::benchmark)
target_compile_options(cpm_codec_bench PRIVATE -Wall -Wextra)

add_executable(cpm_codec_callgrind codec_bench.cpp)
target_compile_definitions(cpm_codec_callgrind PRIVATE CPM_BENCH_CALLGRIND)
target_link_libraries(cpm_codec_callgrind PRIVATE cpm::testkit)
target_compile_options(cpm_codec_callgrind PRIVATE -Wall -Wextra)
