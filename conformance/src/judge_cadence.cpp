// Cadence (CPMn-CAD-*), judged when a generation event closes: sensor information in the first
// CPM, every T_AddSensorInformation, and in the first segment of a segmented event.
#include "judge_impl.hpp"

namespace cpm::conform {

using namespace judging;
using namespace limits;

void Judge::Impl::event_cadence(Station& s) {
  Event& ev = s.cur;
  const std::uint64_t frame = ev.frame;
  auto at = [&](Tp tp, Verdict v, const std::string& what) {
    s.tally[tp].see(v, frame, [&] { return fmt("frame %llu: %s", (unsigned long long)frame, what.c_str()); });
  };
  // CAD-001: sensor information in the first CPM
  if (!s.prev) {
    if (ev.sensor_information)
      at(CAD001, Verdict::Pass, "");
    else
      at(CAD001, opt.lossy ? Verdict::Inconc : Verdict::Fail,
         "the station's first CPM has no sensor information container");
  }
  // CAD-002: sensor information every T_AddSensorInformation
  {
    double since_ref = s.last_sensor_ms.value_or(s.first_event_ms.value_or(ev.t_ms));
    double since = ev.t_ms - since_ref;
    if (ev.sensor_information) {
      if (s.last_sensor_ms && since < static_cast<double>(rules::kAddSensorInformation_ms - kJitter) &&
          ev.sensor_fingerprint == s.last_sensor_fingerprint)
        at(CAD002, Verdict::Warn,
           fmt("unchanged sensor information again %.1f ms after frame %llu", since,
               (unsigned long long)s.last_sensor_frame));
      else if (s.prev)
        at(CAD002, Verdict::Pass, "");
      s.last_sensor_ms = ev.t_ms;
      s.last_sensor_frame = ev.sensor_frame;
      s.last_sensor_fingerprint = ev.sensor_fingerprint;
    } else if (since >= static_cast<double>(rules::kAddSensorInformation_ms + kJitter)) {
      at(CAD002, opt.lossy ? Verdict::Inconc : Verdict::Fail,
         s.last_sensor_ms ? fmt("no sensor information container %.1f ms after the last one (frame %llu)", since,
                                (unsigned long long)s.last_sensor_frame)
                          : fmt("no sensor information container %.1f ms after the station's first CPM", since));
    } else if (s.prev) {
      at(CAD002, Verdict::Pass, "");
    }
  }
  if (ev.segmented) {
    // CAD-003: sensor information and regions in the first segment
    if (ev.sensor_information || ev.regions) {
      if ((ev.sensor_information && !ev.sensor_information_in_first) || (ev.regions && !ev.regions_in_first))
        at(CAD003, Verdict::Warn, "sensor information or perception regions only in a later segment");
      else
        at(CAD003, Verdict::Pass, "");
    }
  }
}

}  // namespace cpm::conform
