// Object inclusion (CPMn-OBJ-*): the Type-A / Type-B rules on each object's re-inclusion, new
// objects sent at once; and SEG-004 (an object in two segments of one event) on the way.
#include "judge_impl.hpp"

#include <cmath>
#include <numbers>

namespace cpm::conform {

using namespace judging;
using namespace limits;

void Judge::Impl::objects(Station& s, const MessageFacts& f, std::uint64_t frame) {
  Event& ev = s.cur;
  const double t = ev.gen_ms;
  // Local East/North of the reference position, around the station's first one.
  std::optional<std::pair<double, double>> ref;
  if (f.latitude_deg && f.longitude_deg) {
    if (!s.origin_set) {
      s.origin_set = true;
      s.lat0 = *f.latitude_deg, s.lon0 = *f.longitude_deg;
      s.coslat0 = std::cos(s.lat0 * std::numbers::pi / 180);
    }
    constexpr double m_per_deg = 6378137.0 * std::numbers::pi / 180;
    ref = std::pair{(*f.longitude_deg - s.lon0) * m_per_deg * s.coslat0, (*f.latitude_deg - s.lat0) * m_per_deg};
  }
  // A Type-A object due (500 ms since its last inclusion) makes every Type-A object's inclusion due.
  for (auto& o : f.objects) {
    if (!o.type_a || !o.id) continue;
    auto it = s.objects.find(*o.id);
    if (it != s.objects.end() && t - it->second.last_ms >= static_cast<double>(rules::kTypeAPeriod_ms) -
                                                               tolerance(ev.on_reference, it->second.last_on_reference))
      ev.type_a_due = true;
  }
  auto at = [&](Tp tp, Verdict v, auto&& what) {
    s.tally[tp].see(v, frame, [&] { return fmt("frame %llu: ", (unsigned long long)frame) + what(); });
  };
  for (auto& o : f.objects) {
    if (!o.id) continue;
    const std::int64_t id = *o.id;
    if (ev.segmented) {
      if (!s.event_object_ids.insert(id).second) {
        at(SEG004, Verdict::Warn, [&] {
          return fmt("object %lld in two segments of the event of frame %llu", (long long)id,
                     (unsigned long long)ev.frame);
        });
        continue;
      }
      at(SEG004, Verdict::Pass, [] { return std::string(); });
    }
    std::optional<double> east, north;
    if (ref && o.east_m) east = ref->first + *o.east_m, north = ref->second + *o.north_m;
    // OBJ-005: above the objectPerceptionQuality threshold (v2)
    if (o.quality_raw) {
      if (*o.quality_raw <= rules::kObjectPerceptionQualityThreshold)
        at(OBJ005, Verdict::Warn, [&] {
          return fmt(
              "object %lld included with objectPerceptionQuality %lld, not above the threshold of %lld "
              "(allowed only with ObjectInclusionConfig 0)",
              (long long)id, (long long)*o.quality_raw, (long long)rules::kObjectPerceptionQualityThreshold);
        });
      else
        at(OBJ005, Verdict::Pass, [] { return std::string(); });
    }
    const bool below_threshold = o.quality_raw && *o.quality_raw <= rules::kObjectPerceptionQualityThreshold;
    auto it = s.objects.find(id);
    if (it == s.objects.end() || t - it->second.last_ms > static_cast<double>(kObjectMemory)) {
      // OBJ-004: a new object is sent at once (the rule is on objects above the quality threshold)
      if (!s.prev || below_threshold) {
        // the station's first event: everything is new, nothing to judge
      } else if (!o.age_ms || o.age_at_cap) {
        at(OBJ004, Verdict::Inconc, [&] {
          return fmt("new object %lld: %s", (long long)id, !o.age_ms ? "no objectAge" : "objectAge at its cap");
        });
      } else {
        // objectAge counts back from the reference time
        double detected = t - *o.age_ms;
        const double tol = static_cast<double>(kDetectionLatency) +
                           (ev.on_reference && s.prev->on_reference ? 0.0 : static_cast<double>(kQueueing));
        if (detected < s.prev->gen_ms - tol)
          at(OBJ004, Verdict::Warn, [&] {
            return fmt(
                "new object %lld is %.0f ms old: detected %.0f ms before the previous event (frame %llu) but not sent "
                "in it",
                (long long)id, *o.age_ms, s.prev->gen_ms - detected, (unsigned long long)s.prev->frame);
          });
        else
          at(OBJ004, Verdict::Pass, [] { return std::string(); });
      }
      if (it == s.objects.end()) it = s.objects.emplace(id, ObjectState{}).first;
    } else {
      ObjectState& st = it->second;
      const double gap = t - st.last_ms;
      const double tol = tolerance(ev.on_reference, st.last_on_reference);
      const double period = static_cast<double>(o.type_a ? rules::kTypeAPeriod_ms : rules::kGenCpmMax_ms);
      bool redetected = o.age_ms && !o.age_at_cap && *o.age_ms < gap - tol;
      bool late = !redetected && event_between(s, st.last_ms + period + tol, t);
      // OBJ-006: the identifier stays with its object
      if (east && st.east && (o.speed_mps || st.speed)) {
        const double dt = gap / 1000;
        const double v = std::max(o.speed_mps.value_or(0.0), st.speed.value_or(0.0));
        const double reach = v * dt + 0.5 * kMaxAcceleration_mps2 * dt * dt + kIdJump_m;
        const double jump = std::hypot(*east - *st.east, *north - *st.north);
        if (!redetected && jump > reach)
          at(OBJ006, Verdict::Warn, [&] {
            std::string other;
            for (auto& [oid, ost] : s.objects)
              if (oid != id && ost.east && std::hypot(*east - *ost.east, *north - *ost.north) <= kIdJump_m) {
                other = fmt(", where object %lld was (frame %llu)", (long long)oid, (unsigned long long)ost.last_frame);
                break;
              }
            return fmt(
                "object %lld moved %.1f m in %.0f ms since frame %llu, more than %.1f m at %.1f m/s: the "
                "identifier went to another object%s",
                (long long)id, jump, gap, (unsigned long long)st.last_frame, reach, v, other.c_str());
          });
        else
          at(OBJ006, Verdict::Pass, [] { return std::string(); });
      }
      Tp late_tp = o.type_a ? OBJ003 : OBJ002;
      if (late)
        at(late_tp, opt.lossy ? Verdict::Inconc : Verdict::Warn, [&] {
          return fmt(
              "object %lld re-included %.0f ms after frame %llu: an event in between came more than %.0f ms after its "
              "last inclusion",
              (long long)id, gap, (unsigned long long)st.last_frame, period);
        });
      if (o.type_a) {
        if (!late && gap < static_cast<double>(rules::kTypeAPeriod_ms) - tol && !ev.type_a_due)
          at(OBJ003, Verdict::Warn, [&] {
            return fmt("Type-A object %lld re-included %.0f ms after frame %llu though no Type-A object was due",
                       (long long)id, gap, (unsigned long long)st.last_frame);
          });
        else if (!late)
          at(OBJ003, Verdict::Pass, [] { return std::string(); });
      } else {
        if (!late) at(OBJ002, Verdict::Pass, [] { return std::string(); });
        // OBJ-001: a re-inclusion within T_GenCpmMax needs a trigger
        if (gap < static_cast<double>(rules::kGenCpmMax_ms) - tol) {
          if (!east || !st.east) {
            at(OBJ001, Verdict::Inconc, [&] { return fmt("object %lld: no position to compare", (long long)id); });
          } else {
            double moved = std::hypot(*east - *st.east, *north - *st.north);
            double dv = o.speed_mps && st.speed ? std::abs(*o.speed_mps - *st.speed) : 0.0;
            double dd = o.direction_deg && st.direction && *o.speed_mps >= rules::kMinSpeedForDirection_mps &&
                                *st.speed >= rules::kMinSpeedForDirection_mps
                            ? std::abs(wrap_deg(*o.direction_deg - *st.direction))
                            : 0.0;
            if (moved > rules::kPositionChange_m - kPositionSlack_m || dv > rules::kSpeedChange_mps - kSpeedSlack_mps ||
                dd > rules::kDirectionChange_deg - kDirectionSlack_deg)
              at(OBJ001, Verdict::Pass, [] { return std::string(); });
            else
              at(OBJ001, Verdict::Warn, [&] {
                return fmt(
                    "object %lld re-included %.0f ms after frame %llu having moved %.2f m, speed changed %.2f m/s, "
                    "direction %.1f deg",
                    (long long)id, gap, (unsigned long long)st.last_frame, moved, dv, dd);
              });
          }
        } else {
          at(OBJ001, Verdict::Pass, [] { return std::string(); });
        }
      }
    }
    ObjectState& st = it->second;
    st.last_ms = t;
    st.last_on_reference = ev.on_reference;
    st.last_frame = frame;
    st.east = east, st.north = north;
    st.speed = o.speed_mps, st.direction = o.direction_deg;
  }
}

}  // namespace cpm::conform
