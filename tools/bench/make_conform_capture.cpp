// Writes the capture cpm-conform is benchmarked on (docs/benchmarks.md, scripts/bench-conform.sh):
// STATIONS roadside units, each running the reference generation service at 10 Hz for SECONDS over
// a scene in which something is due at every event (a car at 45 m/s moves more than 4 m per
// 100 ms), so every station sends 10 CPMs a second; Ethernet + GN SHB + BTP-B frames.
//   cpm-bench-conform-capture VERSION STATIONS SECONDS OUT.pcap
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cpm/capture/its_frame.hpp"
#include "cpm/capture/pcap_writer.hpp"
#include "cpm/reference/generation.hpp"

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s VERSION STATIONS SECONDS OUT.pcap\n", argv[0]);
    return 2;
  }
  const int version = std::atoi(argv[1]), stations = std::atoi(argv[2]);
  const long seconds = std::atol(argv[3]);
  std::FILE* out = std::fopen(argv[4], "wb");
  if (!out || (version != 1 && version != 2) || stations < 1) {
    std::fprintf(stderr, "%s: bad arguments or cannot write %s\n", argv[0], argv[4]);
    return 2;
  }
  cpm::capture::PcapWriter w(out);
  std::vector<cpm::reference::GenerationService> gens;
  for (int s = 0; s < stations; ++s) {
    cpm::reference::StationConfig c;
    c.version = version;
    c.station_id = static_cast<std::uint32_t>(1000 + s);
    c.latitude_deg = 48.1 + 0.01 * s, c.longitude_deg = 11.5;
    gens.emplace_back(c);
  }
  const double unix0 = 1767225600.0;  // 2026-01-01T00:00:00Z; TimestampIts adds the 5 leap seconds
  const std::int64_t its0 = (1767225600LL - 1072915200LL + 5) * 1000;
  for (long k = 0; k < seconds * 10; ++k) {
    const double t = 0.1 * static_cast<double>(k);
    for (int s = 0; s < stations; ++s) {
      std::vector<cpm::reference::PerceivedObject> objs;
      auto add = [&](std::int64_t id, double x, double y, double vx, double vy, const char* cls, double age) {
        cpm::reference::PerceivedObject o;
        o.id = id, o.x_m = x, o.y_m = y, o.vx_mps = vx, o.vy_mps = vy, o.class_name = cls, o.age_s = age;
        objs.push_back(o);
      };
      // A fast car crosses the 1800 m field every 40 s, each one a new object (identifier 20..219).
      const double lap = std::fmod(t, 40.0);
      add(20 + static_cast<std::int64_t>(t / 40.0) % 200, -900 + 45 * lap, -3, 45, 0, "vehicle/passengerCar", lap);
      add(2, 20, 10, 0, 0, "vehicle/passengerCar", t);
      {  // the pedestrian walks 42 m and back, every 60 s (a jump back would be another object: CPMn-OBJ-006)
        const double leg = std::fmod(t, 60.0), back = leg >= 30.0 ? 1.0 : 0.0;
        const double y = -20 + 1.4 * (back ? 60.0 - leg : leg);
        add(3, 5, y, 0, back ? -1.4 : 1.4, version == 1 ? "person/pedestrian" : "vru/pedestrian", t);
      }
      for (int i = 0; i < 5; ++i) add(10 + i, -40 + 8.0 * i, 20, 0, 0, "vehicle/bus", t);
      const std::int64_t now = its0 + 100 * k + s;  // stations a millisecond apart
      for (auto& b : gens[static_cast<std::size_t>(s)].generate(now, objs)) {
        cpm::capture::FrameSpec spec;
        spec.source.station_type = 15;  // roadside units
        spec.source.mid[5] = static_cast<std::uint8_t>(s);
        spec.payload = b;
        auto frame = cpm::capture::its_frame(spec);
        double when = unix0 + t + 0.001 * s + 0.002;
        cpm::capture::Timestamp ts{static_cast<std::int64_t>(std::floor(when)),
                                   static_cast<std::uint32_t>(std::llround((when - std::floor(when)) * 1e6)) * 1000u};
        if (ts.nanoseconds >= 1'000'000'000u) ts.seconds += 1, ts.nanoseconds -= 1'000'000'000u;
        if (!w.write(ts, frame)) {
          std::fprintf(stderr, "%s: write error\n", argv[0]);
          return 2;
        }
      }
    }
  }
  if (!w.flush() || std::fclose(out) != 0) {
    std::fprintf(stderr, "%s: write error\n", argv[0]);
    return 2;
  }
  std::printf("%llu frames\n", static_cast<unsigned long long>(w.frames_written()));
  return 0;
}
