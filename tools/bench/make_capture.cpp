// cpm-bench-capture: writes the benchmark capture of docs/benchmarks.md — the
// RSU scene of codec/testkit/include/cpm/testkit/bench_scene.hpp sent at 10 Hz for FRAMES frames, each
// an Ethernet + GeoNetworking SHB + BTP-B radio frame, with the generation
// time advancing frame by frame (so frames differ as in a real recording).
// Usage: cpm-bench-capture VERSION OBJECTS FRAMES OUT.pcap
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cpm/capture/its_frame.hpp"
#include "cpm/capture/pcap_writer.hpp"
#include "cpm/testkit/bench_scene.hpp"

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: cpm-bench-capture VERSION(1|2) OBJECTS FRAMES OUT.pcap\n");
    return 2;
  }
  int version = std::atoi(argv[1]);
  auto objects = static_cast<std::size_t>(std::atol(argv[2]));
  long frames = std::atol(argv[3]);
  if ((version != 1 && version != 2) || frames < 0) {
    std::fprintf(stderr, "cpm-bench-capture: bad arguments\n");
    return 2;
  }
  std::FILE* out = std::fopen(argv[4], "wb");
  if (!out) {
    std::perror(argv[4]);
    return 2;
  }
  cpm::capture::PcapWriter w(out);
  cpm::Message m = cpm::testkit::bench::make_message(version, objects);
  const cpm::capture::Timestamp start{1'717'200'000, 0};  // 2024-06-01, as the scene's reference time
  for (long i = 0; i < frames; ++i) {
    if (auto* m1 = std::get_if<cpm::v1::CPM>(&m))
      m1->cpm.generationDeltaTime = (i * 100) % 65536;
    else
      std::get<cpm::v2::CollectivePerceptionMessage>(m).payload.managementContainer.referenceTime =
          cpm::testkit::bench::kReferenceTime + i * 100;
    cpm::Bytes bytes = cpm::testkit::bench::encode_checked(m);
    cpm::capture::Timestamp t{start.seconds + i / 10, static_cast<std::uint32_t>((i % 10) * 100'000'000)};
    cpm::capture::FrameSpec spec;
    spec.source.station_type = 15;
    spec.source.mid = {0x02, 0x00, 0x00, 0x01, 0x86, 0xca};  // station id 100042
    spec.latitude = static_cast<std::int32_t>(cpm::testkit::bench::kLatitude);
    spec.longitude = static_cast<std::int32_t>(cpm::testkit::bench::kLongitude);
    spec.gn_timestamp = cpm::capture::its_timestamp_ms(t);
    spec.payload = bytes;
    if (auto st = w.write(t, cpm::capture::its_frame(spec)); !st) {
      std::fprintf(stderr, "cpm-bench-capture: %s\n", st.error.c_str());
      return 2;
    }
  }
  w.write_header();
  if (std::fclose(out) != 0) {
    std::perror(argv[4]);
    return 2;
  }
  return 0;
}
