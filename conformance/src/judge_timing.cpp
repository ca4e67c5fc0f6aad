// Timing (CPMn-TIM-*): generation intervals against T_GenCpmMin / T_GenCpmMax, the reference
// time against the previous event and the capture clock, measurement times within their DEs.
#include "judge_impl.hpp"

#include <cmath>
#include <cstdlib>

namespace cpm::conform {

using namespace judging;
using namespace limits;

namespace {

// generationDeltaTime counts TimestampIts mod 65 536: a difference of two, in 0..65535, and the
// same taken into -32 768..32 767.
constexpr std::int64_t kWrap = 65536;
std::int64_t wrapped(std::int64_t d) { return (d % kWrap + kWrap) % kWrap; }
std::int64_t wrapped_signed(std::int64_t d) {
  const std::int64_t w = wrapped(d);
  return w >= kWrap / 2 ? w - kWrap : w;
}

}  // namespace

std::int64_t judging::reference_offset(int version, std::int64_t reference, double t_ms) {
  capture::Timestamp ts{static_cast<std::int64_t>(std::floor(t_ms / 1000)), 0};
  ts.nanoseconds = static_cast<std::uint32_t>((t_ms - static_cast<double>(ts.seconds) * 1000) * 1e6);
  const std::int64_t its = capture::its_time_ms(ts);
  if (version == 2) return reference - its;
  return wrapped_signed(reference - its);
}

void Judge::Impl::event_timing(Station& s, const MessageFacts& f, std::uint64_t frame, double t_ms, const Event& now,
                               std::span<const std::uint8_t> payload) {
  auto& sum = s.summary;
  if (!s.prev) return;
  const Event& p = *s.prev;
  const double interval = t_ms - p.t_ms;
  auto at = [&](Tp tp, Verdict v, const std::string& what) {
    s.tally[tp].see(v, frame, [&] { return fmt("frame %llu: %s", (unsigned long long)frame, what.c_str()); });
  };
  const char* ref_name = s.version == 1 ? "generationDeltaTime" : "referenceTime";
  // The interval between the two generation events on the sender's clock, when both reference
  // times are on the TimestampIts clock (v1: the step mod 65 536).
  std::optional<std::int64_t> ref_interval;
  if (p.on_reference && now.on_reference) {
    if (s.version == 2) {
      ref_interval = f.reference - p.reference;
    } else {  // generationDeltaTime wraps every 65.536 s: the step nearest the capture-time interval
      const std::int64_t step = wrapped(f.reference - p.reference);
      ref_interval = step + kWrap * std::llround((interval - static_cast<double>(step)) / kWrap);
    }
  }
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
    // TIM-001: T_GenCpmMin (an RSU's shorter minimum is not confirmed: between the two, WARN)
    const auto min_ms = static_cast<double>(rules::kGenCpmMin_ms);
    const auto rsu_min_ms = static_cast<double>(rules::kGenCpmMinRsu_ms);
    const double floor_ms = s.rsu ? rsu_min_ms : min_ms;
    if (ref_interval && static_cast<double>(*ref_interval) < floor_ms - static_cast<double>(kClockResolution))
      at(TIM001, Verdict::Fail,
         fmt("generated %lld ms after the previous CPM (frame %llu, %s); T_GenCpmMin is %lld ms%s",
             (long long)*ref_interval, (unsigned long long)p.frame, ref_name,
             (long long)(s.rsu ? rules::kGenCpmMinRsu_ms : rules::kGenCpmMin_ms),
             s.rsu ? " for a roadside unit by the TS's restatements" : ""));
    else if (ref_interval && static_cast<double>(*ref_interval) < min_ms - static_cast<double>(kClockResolution))
      at(TIM001, Verdict::Warn,
         fmt("a roadside unit generated %lld ms after the previous CPM (frame %llu, %s): below T_GenCpmMin = %lld ms, "
             "above the %lld ms the TS's restatements allow roadside units",
             (long long)*ref_interval, (unsigned long long)p.frame, ref_name, (long long)rules::kGenCpmMin_ms,
             (long long)rules::kGenCpmMinRsu_ms));
    else if (interval < min_ms - static_cast<double>(kJitter))
      at(TIM001, Verdict::Warn,
         ref_interval ? fmt("%.1f ms after the previous CPM (frame %llu) in capture time, but generated %lld ms after "
                            "it (%s): DCC or queueing held the earlier frame",
                            interval, (unsigned long long)p.frame, (long long)*ref_interval, ref_name)
                      : fmt("%.1f ms after the previous CPM (frame %llu) in capture time; the %s is not on the "
                            "TimestampIts clock (CPM%d-TIM-004), so only capture time shows it, and DCC or queueing "
                            "can shorten a capture-time interval",
                            interval, (unsigned long long)p.frame, ref_name, s.version));
    else
      at(TIM001, Verdict::Pass, "");
    // TIM-002: T_GenCpmMax, with the T_GenCpm an event may wait
    const double gap = ref_interval ? static_cast<double>(*ref_interval) : interval;
    const double tol = ref_interval ? static_cast<double>(kJitter) : static_cast<double>(kQueueing);
    const char* clock = ref_interval ? ref_name : "capture time";
    if (gap > static_cast<double>(kLongestSilence) + tol)
      at(TIM002, opt.lossy ? Verdict::Inconc : Verdict::Fail,
         fmt("%.0f ms after the previous CPM (frame %llu, %s): longer than the %lld ms any T_GenCpm allows", gap,
             (unsigned long long)p.frame, clock, (long long)kLongestSilence));
    else if (gap > static_cast<double>(rules::kGenCpmMax_ms + kEventGranularity))
      at(TIM002, opt.lossy ? Verdict::Inconc : Verdict::Warn,
         fmt("%.0f ms after the previous CPM (frame %llu, %s): beyond T_GenCpmMax = %lld ms, within what a T_GenCpm "
             "of up to %lld ms allows",
             gap, (unsigned long long)p.frame, clock, (long long)rules::kGenCpmMax_ms,
             (long long)rules::kGenCpmMax_ms));
    else
      at(TIM002, Verdict::Pass, "");
  }
  // TIM-003: the reference time advances; SEG-005: a second CPM of one event without segmentation information
  std::int64_t step = s.version == 2 ? f.reference - p.reference : wrapped(f.reference - p.reference);
  const bool back = s.version == 2 ? step < 0 : step >= kWrap / 2 && interval < kWrap / 2;
  if (step == 0) {
    const bool repeat = std::equal(payload.begin(), payload.end(), p.first_payload.begin(), p.first_payload.end());
    at(TIM003, Verdict::Warn,
       fmt("%s %lld repeats that of the previous event (frame %llu) without segmentation information", ref_name,
           (long long)f.reference, (unsigned long long)p.frame));
    if (!repeat && !p.first_payload.empty())
      at(SEG005, Verdict::Warn,
         fmt("a CPM different from frame %llu with its %s %lld and no segmentation information: one generation event "
             "in two CPMs without saying so",
             (unsigned long long)p.frame, ref_name, (long long)f.reference));
  } else if (back) {
    at(TIM003, Verdict::Warn,
       fmt("%s %lld is earlier than %lld of the previous event (frame %llu)", ref_name, (long long)f.reference,
           (long long)p.reference, (unsigned long long)p.frame));
  } else {
    at(TIM003, Verdict::Pass, "");
  }
}

void Judge::Impl::reference_time(Station& s, const MessageFacts& f, std::uint64_t frame, double t_ms,
                                 std::int64_t offset) {
  const auto& sum = s.summary;
  // TIM-004: reference time against capture time
  {
    if (!s.first_offset) s.first_offset = offset;
    if (std::llabs(offset) > kTimeOffset) {
      s.tally[TIM004].see(Verdict::Warn, frame, [&] {
        std::string why;
        // Two clocks deployed stacks are known to use instead of TimestampIts.
        std::int64_t unix_offset = f.reference - static_cast<std::int64_t>(std::llround(t_ms));
        if (s.version == 1) {
          unix_offset = wrapped_signed(unix_offset);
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
