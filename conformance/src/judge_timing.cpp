// Timing (CPMn-TIM-*): generation intervals against T_GenCpmMin / T_GenCpmMax, the reference
// time against the previous event and the capture clock, measurement times within their DEs.
#include "judge_impl.hpp"

#include <cmath>
#include <cstdlib>

namespace cpm::conform {

using namespace judging;
using namespace limits;

void Judge::Impl::event_timing(Station& s, const MessageFacts& f, std::uint64_t frame, double t_ms) {
  auto& sum = s.summary;
  if (s.prev) {
    const Event& p = *s.prev;
    double interval = t_ms - p.t_ms;
    auto at = [&](Tp tp, Verdict v, const std::string& what) {
      s.tally[tp].see(v, frame, [&] { return fmt("frame %llu: %s", (unsigned long long)frame, what.c_str()); });
    };
    if (interval < 0) {
      if (capture.notes.size() < 20)
        capture.notes.push_back(
            fmt("frame %llu: earlier than the frame before it of station %u (capture not in time order)",
                (unsigned long long)frame, s.id));
      at(TIM001, Verdict::Inconc, "capture not in time order");
      at(TIM002, Verdict::Inconc, "capture not in time order");
    } else {
      s.interval_sum += interval;
      ++s.intervals;
      sum.interval_min_ms = std::min(sum.interval_min_ms.value_or(interval), interval);
      sum.interval_max_ms = std::max(sum.interval_max_ms.value_or(interval), interval);
      if (interval < static_cast<double>(rules::kGenCpmMin_ms - kJitter))
        at(TIM001, Verdict::Fail,
           fmt("%.1f ms after the previous CPM (frame %llu); T_GenCpmMin is %lld ms", interval,
               (unsigned long long)p.frame, (long long)rules::kGenCpmMin_ms));
      else
        at(TIM001, Verdict::Pass, "");
      if (interval > static_cast<double>(rules::kGenCpmMax_ms + kEventGranularity))
        at(TIM002, opt.lossy ? Verdict::Inconc : Verdict::Fail,
           fmt("%.1f ms after the previous CPM (frame %llu); T_GenCpmMax is %lld ms", interval,
               (unsigned long long)p.frame, (long long)rules::kGenCpmMax_ms));
      else
        at(TIM002, Verdict::Pass, "");
    }
    // TIM-003: the reference time advances
    if (s.version == 2) {
      if (f.reference < p.reference)
        at(TIM003, Verdict::Fail,
           fmt("referenceTime %lld is earlier than %lld of the previous event (frame %llu)", (long long)f.reference,
               (long long)p.reference, (unsigned long long)p.frame));
      else if (f.reference == p.reference)
        at(TIM003, Verdict::Warn,
           fmt("referenceTime %lld repeats that of the previous event (frame %llu) without segmentation information",
               (long long)f.reference, (unsigned long long)p.frame));
      else
        at(TIM003, Verdict::Pass, "");
    } else {
      std::int64_t step = ((f.reference - p.reference) % 65536 + 65536) % 65536;
      if (step == 0)
        at(TIM003, Verdict::Warn,
           fmt("generationDeltaTime %lld repeats that of the previous event (frame %llu) without segment information",
               (long long)f.reference, (unsigned long long)p.frame));
      else if (step >= 32768 && interval < 32768)
        at(TIM003, Verdict::Fail,
           fmt("generationDeltaTime went back from %lld (frame %llu) to %lld", (long long)p.reference,
               (unsigned long long)p.frame, (long long)f.reference));
      else
        at(TIM003, Verdict::Pass, "");
    }
  }
}

void Judge::Impl::reference_time(Station& s, const MessageFacts& f, std::uint64_t frame, double t_ms) {
  const auto& sum = s.summary;
  // TIM-004: reference time against capture time
  {
    capture::Timestamp ts{static_cast<std::int64_t>(std::floor(t_ms / 1000)), 0};
    ts.nanoseconds = static_cast<std::uint32_t>((t_ms - static_cast<double>(ts.seconds) * 1000) * 1e6);
    std::int64_t its = capture::its_time_ms(ts);
    std::int64_t offset = f.reference - its;
    if (s.version == 1) {
      offset = ((f.reference - its) % 65536 + 65536) % 65536;
      if (offset >= 32768) offset -= 65536;
    }
    if (!s.first_offset) s.first_offset = offset;
    if (std::llabs(offset) > kTimeOffset) {
      s.tally[TIM004].see(Verdict::Warn, frame, [&] {
        std::string why;
        // Two clocks deployed stacks are known to use instead of TimestampIts.
        std::int64_t unix_offset = f.reference - static_cast<std::int64_t>(std::llround(t_ms));
        if (s.version == 1) {
          unix_offset = ((unix_offset % 65536) + 65536) % 65536;
          if (unix_offset >= 32768) unix_offset -= 65536;
        }
        if (std::llabs(offset + 5000) <= kLeapSecondSlack)
          why = " (about -5 s: UTC used without the leap seconds TimestampIts counts)";
        else if (std::llabs(unix_offset) <= kTimeOffset)
          why = " (it matches Unix time: ms since 1970, not TimestampIts since 2004)";
        return fmt("frame %llu: %s is %lld ms from the capture time%s", (unsigned long long)frame,
                   s.version == 1 ? "generationDeltaTime" : "referenceTime", (long long)offset, why.c_str());
      });
    } else if (std::llabs(offset - *s.first_offset) > kTimeOffset) {
      s.tally[TIM004].see(Verdict::Warn, frame, [&] {
        return fmt("frame %llu: the offset from the capture time drifted from %lld ms (frame %llu) to %lld ms",
                   (unsigned long long)frame, (long long)*s.first_offset, (unsigned long long)sum.first_frame,
                   (long long)offset);
      });
    } else {
      s.tally[TIM004].see(Verdict::Pass, frame, [] { return std::string(); });
    }
  }
}

void Judge::Impl::measurement_times(Station& s, const MessageFacts& f, std::uint64_t frame) {
  // TIM-005: measurement times within what the DEs express
  {
    auto warn = [&](const std::string& what) {
      s.tally[TIM005].see(Verdict::Warn, frame,
                          [&] { return fmt("frame %llu: %s", (unsigned long long)frame, what.c_str()); });
    };
    for (std::size_t i = 0; i < f.objects.size(); ++i) {
      auto& o = f.objects[i];
      if (s.version == 2) {
        if (o.measurement_raw == -2048 || o.measurement_raw == 2047)
          warn(fmt("perceivedObjects[%zu].measurementDeltaTime %lld (saturated)", i, (long long)o.measurement_raw));
        else if (o.age_raw && *o.age_raw > rules::kObjectAgeMax_ms)
          warn(fmt("perceivedObjects[%zu].objectAge %lld above 1500", i, (long long)*o.age_raw));
        else
          s.tally[TIM005].see(Verdict::Pass, frame, [] { return std::string(); });
      } else {
        if (std::llabs(o.measurement_raw) >= 1500)
          warn(fmt("perceivedObjectContainer[%zu].timeOfMeasurement %lld (at the limit)", i,
                   (long long)o.measurement_raw));
        else
          s.tally[TIM005].see(Verdict::Pass, frame, [] { return std::string(); });
      }
    }
    for (std::size_t i = 0; i < f.regions.size(); ++i) {
      if (f.regions[i].measurement_raw == -2048 || f.regions[i].measurement_raw == 2047)
        warn(fmt("perceptionRegions[%zu].measurementDeltaTime %lld (saturated)", i,
                 (long long)f.regions[i].measurement_raw));
      else
        s.tally[TIM005].see(Verdict::Pass, frame, [] { return std::string(); });
    }
  }
}

}  // namespace cpm::conform
