// cpm-bench-capture-allocs: heap allocations per frame of the capture path of cpm-dump and of
// cpm-conform's judge, stage by stage, counted by a replaced operator new (docs/benchmarks.md).
// Every frame of CAPTURE is read (CaptureReader), taken apart (parse_its_packet), decoded into one
// Message (the reusing decode()), written as JER into one output string (emptied every 1 MiB, as
// cpm-dump's buffer), and given to a cpm::conform::Judge. The first WARMUP frames (default 100)
// size the reused storage and are not counted.
// Usage: cpm-bench-capture-allocs CAPTURE [WARMUP]
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cpm/capture/capture_reader.hpp"
#include "cpm/capture/its_packet.hpp"
#include "cpm/codec.hpp"
#include "cpm/conform/judge.hpp"
#include "cpm/jer.hpp"
#include "cpm/testkit/counting_new.hpp"

namespace {
const auto& g_allocs = cpm::testkit::counting::allocations;  // (cpm/testkit/counting_new.hpp)
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: cpm-bench-capture-allocs CAPTURE [WARMUP]\n");
    return 2;
  }
  const std::uint64_t warmup = argc == 3 ? std::strtoull(argv[2], nullptr, 10) : 100;
  auto opened = cpm::capture::CaptureReader::open(argv[1]);
  if (!opened) {
    std::fprintf(stderr, "cpm-bench-capture-allocs: %s\n", opened.error.c_str());
    return 2;
  }
  auto& reader = *opened.reader;
  cpm::Message message;
  std::string out;
  cpm::conform::Judge judge;
  enum { Read, Parse, Decode, Jer, Judge, Stages };
  const char* names[Stages] = {"capture reader", "link/GN/BTP parsing", "decode (reusing)", "JER writing",
                               "judge (cpm-conform)"};
  std::uint64_t counts[Stages] = {}, frames = 0, decoded = 0;
  std::uint64_t mark = g_allocs;
  auto stage = [&](int s, bool counted) {
    if (counted) counts[s] += g_allocs - mark;
    mark = g_allocs;
  };
  for (;;) {
    auto frame = reader.next();
    const bool counting = frames >= warmup;
    stage(Read, counting);
    if (!frame) break;
    ++frames;
    auto p = cpm::capture::parse_its_packet(frame->linktype, frame->bytes);
    stage(Parse, counting);
    if (p.status == cpm::capture::ItsPacketResult::Status::Packet) {
      auto r = cpm::decode(p.packet->payload, message);
      stage(Decode, counting);
      if (r) {
        ++decoded;
        cpm::append_jer(out, message, cpm::names_of(r.cdd.value_or(cpm::CddReading::Either)));
        out += '\n';
        if (out.size() >= (1u << 20)) out.clear();
      }
      stage(Jer, counting);
    }
    judge.add(*frame);
    stage(Judge, counting);
  }
  const std::uint64_t n = frames > warmup ? frames - warmup : 0;
  std::printf("%llu frames (%llu decoded), allocations per frame after the first %llu:\n",
              static_cast<unsigned long long>(frames), static_cast<unsigned long long>(decoded),
              static_cast<unsigned long long>(warmup));
  for (int s = 0; s < Stages; ++s)
    std::printf("  %-22s %10.3f\n", names[s], n ? static_cast<double>(counts[s]) / static_cast<double>(n) : 0.0);
  return 0;
}
