// Benchmarks of cpm::encode / cpm::decode on the RSU scenario of messages.hpp
// (v1 and v2, 1/8/32/128 perceived objects). See docs/benchmarks.md.
//
// This one source builds two programs (codec/bench/CMakeLists.txt):
//   cpm_codec_bench      Google Benchmark. Counters per benchmark:
//                          bytes                 wire size of the message
//                          allocs_per_call       heap allocations (operator new) per call
//                          alloc_bytes_per_call  bytes requested from operator new per call
//                          objects               perceived objects in the message
//   cpm_codec_callgrind  (built with CPM_BENCH_CALLGRIND) no Google Benchmark:
//                          cpm_codec_callgrind encode|decode 1|2 OBJECTS N
//                        prepares the message (and its encoding), then runs
//                        exactly one encode or decode N times. Instructions per
//                        call = (Ir(N) - Ir(0)) / N under callgrind; each call
//                        also goes through the non-inlined extern "C" function
//                        cpm_bench_encode_call / cpm_bench_decode_call, so
//                        --toggle-collect=cpm_bench_encode_call works as well.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "cpm/testkit/bench_scene.hpp"

#ifndef CPM_BENCH_CALLGRIND
// ================================================================ Google Benchmark
#include <benchmark/benchmark.h>

#include "cpm/testkit/counting_new.hpp"

// The counting operator new (cpm/testkit/counting_new.hpp): every heap allocation the codec makes.
namespace {
auto& g_allocs = cpm::testkit::counting::allocations;
auto& g_alloc_bytes = cpm::testkit::counting::bytes;
}  // namespace

namespace {

// Setup: the scenario must encode without warnings and round-trip cleanly;
// anything else is a broken benchmark, so stop loudly (not only in Debug).
cpm::Bytes checked_wire(const cpm::Message& m) {
  try {
    return cpm::testkit::bench::encode_checked(m);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "benchmark setup: %s\n", e.what());
    std::abort();
  }
}

void report(benchmark::State& state, std::size_t objects, std::size_t wire_size, std::uint64_t allocs,
            std::uint64_t alloc_bytes) {
  auto iters = static_cast<double>(state.iterations());
  state.counters["bytes"] = static_cast<double>(wire_size);
  state.counters["objects"] = static_cast<double>(objects);
  state.counters["allocs_per_call"] = iters > 0 ? static_cast<double>(allocs) / iters : 0.0;
  state.counters["alloc_bytes_per_call"] = iters > 0 ? static_cast<double>(alloc_bytes) / iters : 0.0;
}

template <int Version>
void BM_Encode(benchmark::State& state) {
  auto objects = static_cast<std::size_t>(state.range(0));
  const cpm::Message message = cpm::testkit::bench::make_message(Version, objects);
  const cpm::Bytes wire = checked_wire(message);
  std::uint64_t a0 = g_allocs.load(), b0 = g_alloc_bytes.load();
  for (auto _ : state) {
    cpm::EncodeResult r = cpm::encode(message);
    benchmark::DoNotOptimize(r);
  }
  std::uint64_t a1 = g_allocs.load(), b1 = g_alloc_bytes.load();
  report(state, objects, wire.size(), a1 - a0, b1 - b0);
}

template <int Version>
void BM_Decode(benchmark::State& state) {
  auto objects = static_cast<std::size_t>(state.range(0));
  const cpm::Message message = cpm::testkit::bench::make_message(Version, objects);
  const cpm::Bytes wire = checked_wire(message);
  std::uint64_t a0 = g_allocs.load(), b0 = g_alloc_bytes.load();
  for (auto _ : state) {
    cpm::DecodeResult r = cpm::decode(wire);
    benchmark::DoNotOptimize(r);
  }
  std::uint64_t a1 = g_allocs.load(), b1 = g_alloc_bytes.load();
  report(state, objects, wire.size(), a1 - a0, b1 - b0);
}

// The reusing API: one message / one buffer for all the calls (the steady state of a
// tool reading a stream): no heap allocation per call once the first call has sized them.
template <int Version>
void BM_EncodeReuse(benchmark::State& state) {
  auto objects = static_cast<std::size_t>(state.range(0));
  const cpm::Message message = cpm::testkit::bench::make_message(Version, objects);
  const cpm::Bytes wire = checked_wire(message);
  cpm::Bytes out;
  if (!cpm::encode(message, out) || out != wire) std::abort();
  std::uint64_t a0 = g_allocs.load(), b0 = g_alloc_bytes.load();
  for (auto _ : state) {
    cpm::EncodeStatus r = cpm::encode(message, out);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(out.data());
  }
  std::uint64_t a1 = g_allocs.load(), b1 = g_alloc_bytes.load();
  report(state, objects, wire.size(), a1 - a0, b1 - b0);
}

template <int Version>
void BM_DecodeReuse(benchmark::State& state) {
  auto objects = static_cast<std::size_t>(state.range(0));
  const cpm::Message message = cpm::testkit::bench::make_message(Version, objects);
  const cpm::Bytes wire = checked_wire(message);
  cpm::Message into;
  if (!cpm::decode(wire, into) || !(into == message)) std::abort();
  std::uint64_t a0 = g_allocs.load(), b0 = g_alloc_bytes.load();
  for (auto _ : state) {
    cpm::DecodeStatus r = cpm::decode(wire, into);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(into);
  }
  std::uint64_t a1 = g_allocs.load(), b1 = g_alloc_bytes.load();
  report(state, objects, wire.size(), a1 - a0, b1 - b0);
}

// v2 with the CDD dialect given: the baseline the default (auto) decode is held to.
void BM_DecodeV2GivenDialect(benchmark::State& state) {
  auto objects = static_cast<std::size_t>(state.range(0));
  const cpm::Message message = cpm::testkit::bench::make_message(2, objects);
  const cpm::Bytes wire = checked_wire(message);
  cpm::DecodeOptions given;
  given.cdd = cpm::Cdd::V2_1_1;
  std::uint64_t a0 = g_allocs.load(), b0 = g_alloc_bytes.load();
  for (auto _ : state) {
    cpm::DecodeResult r = cpm::decode(wire, given);
    benchmark::DoNotOptimize(r);
  }
  std::uint64_t a1 = g_allocs.load(), b1 = g_alloc_bytes.load();
  report(state, objects, wire.size(), a1 - a0, b1 - b0);
}

void object_counts(benchmark::internal::Benchmark* b) {
  b->ArgName("objects");
  for (int n : {1, 8, 32, 128}) b->Arg(n);
}

}  // namespace

BENCHMARK_TEMPLATE(BM_Encode, 1)->Apply(object_counts);
BENCHMARK_TEMPLATE(BM_Encode, 2)->Apply(object_counts);
BENCHMARK_TEMPLATE(BM_Decode, 1)->Apply(object_counts);
BENCHMARK_TEMPLATE(BM_Decode, 2)->Apply(object_counts);
BENCHMARK(BM_DecodeV2GivenDialect)->Apply(object_counts);
BENCHMARK_TEMPLATE(BM_EncodeReuse, 1)->Apply(object_counts);
BENCHMARK_TEMPLATE(BM_EncodeReuse, 2)->Apply(object_counts);
BENCHMARK_TEMPLATE(BM_DecodeReuse, 1)->Apply(object_counts);
BENCHMARK_TEMPLATE(BM_DecodeReuse, 2)->Apply(object_counts);

BENCHMARK_MAIN();

#else
// ================================================================ callgrind driver
// Kept out of line and with C linkage so that callgrind names them plainly.
extern "C" __attribute__((noinline)) std::size_t cpm_bench_encode_call(const cpm::Message* m) {
  cpm::EncodeResult r = cpm::encode(*m);
  return r.bytes ? r.bytes->size() : 0;
}
extern "C" __attribute__((noinline)) std::size_t cpm_bench_decode_call(const cpm::Bytes* wire) {
  cpm::DecodeResult r = cpm::decode(*wire);
  return r.message ? 1 : 0;
}
extern "C" __attribute__((noinline)) std::size_t cpm_bench_decode_given_call(const cpm::Bytes* wire) {
  cpm::DecodeOptions given;
  given.cdd = cpm::Cdd::V2_1_1;
  cpm::DecodeResult r = cpm::decode(*wire, given);
  return r.message ? 1 : 0;
}

extern "C" __attribute__((noinline)) std::size_t cpm_bench_encode_reuse_call(const cpm::Message* m, cpm::Bytes* out) {
  cpm::EncodeStatus r = cpm::encode(*m, *out);
  return r ? out->size() : 0;
}
extern "C" __attribute__((noinline)) std::size_t cpm_bench_decode_reuse_call(const cpm::Bytes* wire,
                                                                             cpm::Message* into) {
  cpm::DecodeStatus r = cpm::decode(*wire, *into);
  return r ? 1 : 0;
}

namespace {
[[noreturn]] void usage() {
  std::fprintf(stderr,
               "usage: cpm_codec_callgrind encode|decode|decode-given|encode-reuse|decode-reuse 1|2 OBJECTS N\n"
               "  prepares the RSU scenario message with OBJECTS perceived objects (CPM v1 or v2),\n"
               "  then runs exactly one encode or one decode of it N times (decode-given: with\n"
               "  the CDD dialect given, 2.1.1, instead of detected; *-reuse: into one buffer /\n"
               "  message for all the calls, sized by one call before them).\n");
  std::exit(2);
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) usage();
  std::string op = argv[1];
  std::string ver = argv[2];
  if (!ver.empty() && (ver[0] == 'v' || ver[0] == 'V')) ver.erase(0, 1);  // accept "v2" as well as "2"
  if ((op != "encode" && op != "decode" && op != "decode-given" && op != "encode-reuse" && op != "decode-reuse") ||
      (ver != "1" && ver != "2"))
    usage();
  char* end = nullptr;
  unsigned long objects = std::strtoul(argv[3], &end, 10);
  if (*end != '\0') usage();
  unsigned long n = std::strtoul(argv[4], &end, 10);
  if (*end != '\0') usage();

  cpm::Message message;
  cpm::Bytes wire;
  try {
    message = cpm::testkit::bench::make_message(std::stoi(ver), objects);
    wire = cpm::testkit::bench::encode_checked(message);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "setup: %s\n", e.what());
    return 1;
  }

  volatile std::size_t sink = 0;
  cpm::Bytes out;
  cpm::Message into;
  if (op == "encode-reuse") {
    cpm_bench_encode_reuse_call(&message, &out);
    for (unsigned long i = 0; i < n; ++i) sink = sink + cpm_bench_encode_reuse_call(&message, &out);
  } else if (op == "decode-reuse") {
    cpm_bench_decode_reuse_call(&wire, &into);
    for (unsigned long i = 0; i < n; ++i) sink = sink + cpm_bench_decode_reuse_call(&wire, &into);
  } else if (op == "encode") {
    for (unsigned long i = 0; i < n; ++i) sink = sink + cpm_bench_encode_call(&message);
  } else if (op == "decode") {
    for (unsigned long i = 0; i < n; ++i) sink = sink + cpm_bench_decode_call(&wire);
  } else {
    for (unsigned long i = 0; i < n; ++i) sink = sink + cpm_bench_decode_given_call(&wire);
  }
  std::printf("%s v%s objects=%lu calls=%lu wire=%zu bytes sink=%zu\n", op.c_str(), ver.c_str(), objects, n,
              wire.size(), static_cast<std::size_t>(sink));
  return 0;
}
#endif
