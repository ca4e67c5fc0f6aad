# Benchmarks of the UPER codec (see docs/benchmarks.md for how to run them).
#   cpm_codec_bench      Google Benchmark: time, wire size and heap allocations
#                        per encode/decode call, v1 and v2, 1/8/32/128 objects.
#   cpm_codec_callgrind  plain program running one prepared encode or decode
#                        N times, for instruction counts under valgrind/callgrind.
add_executable(cpm_codec_bench codec_bench.cpp)
target_link_libraries(cpm_codec_bench PRIVATE cpm_codec benchmark::benchmark)
target_compile_options(cpm_codec_bench PRIVATE -Wall -Wextra)

add_executable(cpm_codec_callgrind callgrind_main.cpp)
target_link_libraries(cpm_codec_callgrind PRIVATE cpm_codec)
target_compile_options(cpm_codec_callgrind PRIVATE -Wall -Wextra)
