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
  // CAD-001: sensor information in the first CPM, proven only when the capture shows the
  // station's start: the capture ran longer than any silence a running station may keep.
  if (!s.prev) {
    const double silent = ev.t_ms - capture_start_ms.value_or(ev.t_ms);
    const bool started = silent > static_cast<double>(kLongestSilence + kQueueing);
    if (ev.sensor_information)
      at(CAD001, Verdict::Pass, "");
    else if (started && !opt.lossy)
      at(CAD001, Verdict::Fail,
         fmt("the station's first CPM has no sensor information container, and the capture had run %.0f ms without "
             "the station before it",
             silent));
    else
      at(CAD001, Verdict::Inconc,
         fmt("the station's first CPM in the capture has no sensor information container, but it is %.0f ms into the "
             "capture%s: the station may have started before the capture did",
             silent, opt.lossy ? " (--lossy)" : ""));
  }
  // CAD-002: sensor information every T_AddSensorInformation
  {
    double since_ref = s.last_sensor_ms.value_or(s.first_event_ms.value_or(ev.gen_ms));
    double since = ev.gen_ms - since_ref;
    const double tol = tolerance(ev.on_reference, s.last_sensor_ms ? s.last_sensor_on_reference : ev.on_reference);
    if (ev.sensor_information) {
      if (s.last_sensor_ms && since < static_cast<double>(rules::kAddSensorInformation_ms) - tol &&
          ev.sensor_fingerprint == s.last_sensor_fingerprint)
        at(CAD002, Verdict::Warn,
           fmt("unchanged sensor information again %.1f ms after frame %llu", since,
               (unsigned long long)s.last_sensor_frame));
      else if (s.prev)
        at(CAD002, Verdict::Pass, "");
      s.last_sensor_ms = ev.gen_ms;
      s.last_sensor_on_reference = ev.on_reference;
      s.last_sensor_frame = ev.sensor_frame;
      s.last_sensor_fingerprint = ev.sensor_fingerprint;
    } else if (since >= static_cast<double>(rules::kAddSensorInformation_ms) + tol) {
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
  // SEG-005: segmentation information only on an event of more than one CPM
  if (ev.segmented && ev.total == 1)
    at(SEG005, Verdict::Warn, "segmentationInfo on a generation event of one CPM (totalMsgNo 1)");
  else
    at(SEG005, Verdict::Pass, "");
}

}  // namespace cpm::conform
