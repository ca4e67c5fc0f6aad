// Format (CPMn-FMT-*): what each message says of itself: decodable, header, canonical encoding,
// containers, identifiers, sensor references, perception regions, and the v2 CDD dialect.
#include "judge_impl.hpp"

#include <algorithm>
#include <set>
#include <unordered_map>

namespace cpm::conform {

using namespace judging;
using namespace limits;

namespace {

// Up to this many values, the uniqueness checks compare pairs instead of filling a node-based
// container (a CPM lists a few containers, sensors and objects; no allocation per frame).
constexpr std::size_t kPairwise = 64;

// The first value, in order, that repeats an earlier one.
std::optional<std::int64_t> first_repeat(const std::vector<std::int64_t>& ids) {
  if (ids.size() <= kPairwise) {
    for (std::size_t i = 1; i < ids.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (ids[j] == ids[i]) return ids[i];
    return std::nullopt;
  }
  std::set<std::int64_t> seen;
  for (auto id : ids)
    if (!seen.insert(id).second) return id;
  return std::nullopt;
}

}  // namespace

void Judge::Impl::format(Station& s, const MessageFacts& f, const Decoded& d, std::uint64_t frame, bool mislabelled) {
  auto pass = [&](Tp tp) { s.tally[tp].see(Verdict::Pass, frame, [] { return std::string(); }); };
  auto at = [&](Tp tp, Verdict v, const std::string& what) {
    s.tally[tp].see(v, frame, [&] { return fmt("frame %llu: %s", (unsigned long long)frame, what.c_str()); });
  };
  if (!d) {
    at(FMT002, Verdict::Fail, d.error ? d.error->to_string() : std::string("not decodable"));
    return;
  }
  pass(FMT002);
  // FMT-001: header
  if (mislabelled)
    at(FMT001, Verdict::Fail,
       fmt("protocolVersion %lld, but the message is a %s CPM", (long long)f.protocol_version,
           s.version == 1 ? "TR 103 562 (v1)" : "TS 103 324 (v2)"));
  else if (f.message_id != 14)
    at(FMT001, s.version == 2 ? Verdict::Fail : Verdict::Warn,
       fmt("%s %lld is not cpm(14)", s.version == 2 ? "messageId" : "messageID", (long long)f.message_id));
  else
    pass(FMT001);
  // FMT-003: canonical encoding
  {
    auto nc = std::find_if(d.warnings.begin(), d.warnings.end(),
                           [](const Diagnostic& w) { return w.code == Code::NonCanonical; });
    if (nc != d.warnings.end())
      at(FMT003, Verdict::Warn, nc->to_string());
    else
      pass(FMT003);
  }
  // FMT-004: originating station containers
  if (s.version == 2) {
    bool veh = std::count(f.container_ids.begin(), f.container_ids.end(), 1) > 0;
    bool rsu = std::count(f.container_ids.begin(), f.container_ids.end(), 2) > 0;
    if (veh && rsu)
      at(FMT004, Verdict::Fail, "both an originating vehicle (1) and an originating RSU (2) container");
    else
      pass(FMT004);
    // FMT-005: container ids once each
    const std::optional<std::int64_t> twice = first_repeat(f.container_ids);
    if (twice)
      at(FMT005, Verdict::Warn, fmt("containerId %lld appears twice", (long long)*twice));
    else
      pass(FMT005);
  } else {
    auto type = f.station_type.value_or(0);
    bool vehicle_type = type >= 1 && type <= 10;
    if (f.station_data == 1 && type == 15)
      at(FMT004, Verdict::Fail, "an originating vehicle container from stationType 15 (roadSideUnit)");
    else if (f.station_data == 2 && vehicle_type)
      at(FMT004, Verdict::Fail, fmt("an originating RSU container from stationType %lld (a vehicle)", (long long)type));
    else if (f.station_data == 0 && vehicle_type)
      at(FMT004, Verdict::Warn, fmt("stationType %lld (a vehicle) without a station data container", (long long)type));
    else
      pass(FMT004);
  }
  // FMT-006: numberOfPerceivedObjects
  for (auto [n, listed] : f.object_counts) {
    if (n < static_cast<std::int64_t>(listed))
      at(FMT006, Verdict::Fail, fmt("numberOfPerceivedObjects %lld, but %zu objects listed", (long long)n, listed));
    else
      pass(FMT006);
  }
  // FMT-007: object ids unique
  if (f.objects.size() >= 2) {
    // the first object whose identifier an earlier one has, and that earlier one
    std::optional<std::pair<std::size_t, std::size_t>> dup;
    if (f.objects.size() <= kPairwise) {
      for (std::size_t i = 1; i < f.objects.size() && !dup; ++i) {
        if (!f.objects[i].id) continue;
        for (std::size_t j = 0; j < i; ++j)
          if (f.objects[j].id == f.objects[i].id) {
            dup.emplace(j, i);
            break;
          }
      }
    } else {
      std::unordered_map<std::int64_t, std::size_t> seen;
      for (std::size_t i = 0; i < f.objects.size() && !dup; ++i) {
        if (!f.objects[i].id) continue;
        auto [it, fresh] = seen.emplace(*f.objects[i].id, i);
        if (!fresh) dup.emplace(it->second, i);
      }
    }
    if (dup)
      at(FMT007, Verdict::Fail,
         fmt("objects %zu and %zu share the identifier %lld", dup->first, dup->second,
             (long long)*f.objects[dup->second].id));
    else
      pass(FMT007);
  }
  // FMT-008: sensor ids unique
  if (f.has_sensor_information) {
    const std::optional<std::int64_t> twice = first_repeat(f.sensor_ids);
    if (twice)
      at(FMT008, Verdict::Fail,
         fmt("sensor identifier %lld appears twice in the sensor information container", (long long)*twice));
    else
      pass(FMT008);
  }
}

void Judge::Impl::dialect(Station& s, const Decoded& d, std::uint64_t frame, bool undetermined) {
  auto& sum = s.summary;
  s.any_v2 = true;
  auto at = [&](Verdict v, auto&& what) {
    s.tally[FMT012].see(v, frame, [&] { return fmt("frame %llu: ", (unsigned long long)frame) + what(); });
  };
  if (opt.cdd) {
    at(Verdict::Inconc, [&] { return fmt("the dialect was given (--cdd %s), not observed", to_string(*opt.cdd)); });
    return;
  }
  if (d.cdd_ambiguous) {
    ++sum.cdd_ambiguous;
    if (undetermined) {
      ++sum.cdd_undetermined;
      at(Verdict::Inconc, [&] {
        auto w = std::find_if(d.warnings.begin(), d.warnings.end(),
                              [](const Diagnostic& x) { return x.code == Code::AmbiguousDialect; });
        return fmt("decodes completely in both CDD 3.1 and CDD 4.x to different values, and no message of the station "
                   "decided its "
                   "dialect within %zu messages: judged in the CDD 3.1 reading",
                   kMaxHeldPerStation) +
               (w != d.warnings.end() ? " (" + w->path + ": " + w->message + ")" : std::string());
      });
    } else {
      at(Verdict::Pass, [] { return std::string(); });
    }
    return;
  }
  if (d.cdd == CddReading::Cdd3 || d.cdd == CddReading::Cdd4) {
    const bool four = d.cdd == CddReading::Cdd4;
    std::uint64_t& mine = four ? s.first_cdd4 : s.first_cdd3;
    const std::uint64_t other = four ? s.first_cdd3 : s.first_cdd4;
    if (!mine) mine = frame;
    if (other)
      at(Verdict::Fail, [&] {
        return fmt("decodes only in CDD %s, but frame %llu decodes only in CDD %s: the station mixes dialects",
                   four ? "4.x" : "3.1", (unsigned long long)other, four ? "3.1" : "4.x");
      });
    else
      at(Verdict::Pass, [] { return std::string(); });
    return;
  }
  at(Verdict::Pass, [] { return std::string(); });  // either
}

void Judge::Impl::sensor_references(Station& s, const MessageFacts& f, std::uint64_t frame) {
  Event& ev = s.cur;
  // FMT-009: sensor references; FMT-011: free space addenda
  {
    auto known = [&](std::int64_t id) {
      auto& ids = f.has_sensor_information ? f.sensor_ids : s.sensor_ids;
      return std::find(ids.begin(), ids.end(), id) != ids.end();
    };
    bool have_sensors = f.has_sensor_information || s.sensor_seen;
    auto check = [&](const std::vector<std::int64_t>& ids, const char* who, std::size_t i) {
      for (auto id : ids) {
        if (!have_sensors)
          s.tally[FMT009].see(Verdict::Inconc, frame, [&] {
            return fmt("frame %llu: %s %zu names sensor %lld before any sensor information", (unsigned long long)frame,
                       who, i, (long long)id);
          });
        else if (!known(id))
          s.tally[FMT009].see(Verdict::Warn, frame, [&] {
            return fmt("frame %llu: %s %zu names sensor %lld, not in the %s sensor information",
                       (unsigned long long)frame, who, i, (long long)id,
                       f.has_sensor_information ? "message's" : "station's latest");
          });
        else
          s.tally[FMT009].see(Verdict::Pass, frame, [] { return std::string(); });
      }
    };
    for (std::size_t i = 0; i < f.objects.size(); ++i) check(f.objects[i].sensor_ids, "object", i);
    for (std::size_t i = 0; i < f.regions.size(); ++i) check(f.regions[i].sensor_ids, "perception region", i);
    for (std::size_t i = 0; i < f.free_space_sensor_ids.size(); ++i)
      check(f.free_space_sensor_ids[i], "free space addendum", i);
    if (f.has_free_space) {
      bool recent = f.has_sensor_information || ev.sensor_information ||
                    (s.last_sensor_ms &&
                     ev.gen_ms - *s.last_sensor_ms <= static_cast<double>(rules::kAddSensorInformation_ms) +
                                                          tolerance(ev.on_reference, s.last_sensor_on_reference));
      if (recent)
        s.tally[FMT011].see(Verdict::Pass, frame, [] { return std::string(); });
      else
        s.tally[FMT011].see(Verdict::Warn, frame, [&] {
          return fmt("frame %llu: a free space addendum without sensor information in the last %lld ms",
                     (unsigned long long)frame, (long long)rules::kAddSensorInformation_ms);
        });
    }
  }
}

void Judge::Impl::perception_regions(Station& s, const MessageFacts& f, std::uint64_t frame) {
  // FMT-010: perception regions (v2)
  if (f.has_regions) {
    std::set<std::int64_t> ids;  // (many objects only; else f.objects is searched)
    const bool pairwise = f.objects.size() <= kPairwise;
    if (!pairwise)
      for (auto& o : f.objects)
        if (o.id) ids.insert(*o.id);
    auto carried = [&](std::int64_t id) {
      if (!pairwise) return ids.count(id) > 0;
      return std::any_of(f.objects.begin(), f.objects.end(), [&](const ObjectFacts& o) { return o.id == id; });
    };
    bool segmented = f.segment.has_value() && f.segments.value_or(1) > 1;
    bool clean = true;
    for (std::size_t i = 0; i < f.regions.size(); ++i) {
      auto& r = f.regions[i];
      for (auto id : r.object_ids)
        if (!carried(id)) {
          clean = false;
          s.tally[FMT010].see(segmented ? Verdict::Warn : Verdict::Fail, frame, [&] {
            return fmt("frame %llu: perception region %zu lists object %lld, which the message does not carry%s",
                       (unsigned long long)frame, i, (long long)id, segmented ? " (it may be in another segment)" : "");
          });
          break;
        }
      if (r.number_of_objects && static_cast<std::int64_t>(r.object_ids.size()) > *r.number_of_objects) {
        clean = false;
        s.tally[FMT010].see(Verdict::Warn, frame, [&] {
          return fmt("frame %llu: perception region %zu lists %zu objects, numberOfPerceivedObjects says %lld",
                     (unsigned long long)frame, i, r.object_ids.size(), (long long)*r.number_of_objects);
        });
      }
    }
    if (f.regions.size() > static_cast<std::size_t>(rules::kMaxPerceptionRegions)) {
      clean = false;
      s.tally[FMT010].see(Verdict::Warn, frame, [&] {
        return fmt("frame %llu: %zu perception regions (MaxPerceptionRegions is %d)", (unsigned long long)frame,
                   f.regions.size(), rules::kMaxPerceptionRegions);
      });
    }
    if (clean) s.tally[FMT010].see(Verdict::Pass, frame, [] { return std::string(); });
  }
}

}  // namespace cpm::conform

namespace cpm::conform {

void Judge::Impl::station_type(Station& s, const MessageFacts& f, const capture::ItsPacket& pkt, std::uint64_t frame) {
  // FMT-014: the GeoNetworking address's station type against the message's originating station
  const int gn = pkt.gn ? pkt.gn->source.address.station_type : -1;
  if (f.originating == 2 || gn == 15) s.rsu = true;
  // the evidence is written for the first observation of each verdict only
  auto at = [&](Verdict v, auto&& what) {
    s.tally[FMT014].see(v, frame, [&] { return fmt("frame %llu: ", (unsigned long long)frame) + what(); });
  };
  const bool gn_vehicle = gn >= 1 && gn <= 10;
  const char* what = s.version == 2 ? "container" : "CPM";
  if (gn < 0)
    at(Verdict::Inconc, [] { return std::string("a bare ITS PDU: no GeoNetworking address"); });
  else if (gn == 0)
    at(Verdict::Inconc, [] { return std::string("the GeoNetworking address says station type 0 (unknown)"); });
  else if (gn == 15 && f.originating == 1)
    at(Verdict::Warn,
       [&] { return fmt("an originating vehicle %s from a GeoNetworking address of a roadside unit (15)", what); });
  else if (gn_vehicle && f.originating == 2)
    at(Verdict::Warn, [&] {
      return fmt("an originating RSU %s from a GeoNetworking address of a vehicle (station type %d)", what, gn);
    });
  else if (gn_vehicle && f.originating == 0)
    at(Verdict::Warn,
       [&] { return fmt("a vehicle (GeoNetworking station type %d) without an originating vehicle container", gn); });
  else if (s.version == 1 && f.station_type && *f.station_type != gn)
    at(Verdict::Warn,
       [&] { return fmt("stationType %lld, but the GeoNetworking address says %d", (long long)*f.station_type, gn); });
  else
    at(Verdict::Pass, [] { return std::string(); });
}

void Judge::Impl::message_rate(Station& s, const MessageFacts& f, std::uint64_t frame) {
  // FMT-013: messageRateRange (v2), the range itself here, the observed rate at the end
  if (!f.rate_min_hz) return;
  if (*f.rate_min_hz > *f.rate_max_hz) {
    s.tally[FMT013].see(Verdict::Warn, frame, [&] {
      return fmt("frame %llu: messageRateRange from %g Hz to %g Hz: the minimum is above the maximum",
                 (unsigned long long)frame, *f.rate_min_hz, *f.rate_max_hz);
    });
    return;
  }
  s.rate_min_hz = std::min(s.rate_min_hz.value_or(*f.rate_min_hz), *f.rate_min_hz);
  s.rate_max_hz = std::max(s.rate_max_hz.value_or(*f.rate_max_hz), *f.rate_max_hz);
  s.rate_frame = frame;
}

void Judge::Impl::message_rate_at_end(Station& s) {
  if (!s.rate_min_hz) return;
  const double span_s = s.first_gen_ms && s.last_gen_ms ? (*s.last_gen_ms - *s.first_gen_ms) / 1000 : 0.0;
  if (s.gen_events < 2 || span_s < static_cast<double>(rules::kGenCpmMax_ms) / 1000) {
    s.tally[FMT013].see(Verdict::Inconc, s.rate_frame, [] {
      return std::string("messageRateRange announced, but the capture is too short to measure the rate");
    });
    return;
  }
  const double rate = static_cast<double>(s.gen_events - 1) / span_s;
  const bool low = rate<*s.rate_min_hz*(1 - kRateSlack), high = rate> * s.rate_max_hz * (1 + kRateSlack);
  if (low || high)
    s.tally[FMT013].see(low && opt.lossy ? Verdict::Inconc : Verdict::Warn, s.rate_frame, [&] {
      return fmt(
          "%.2f generation events per second over %.1f s, outside the messageRateRange of %g Hz to %g Hz "
          "announced (last in frame %llu)",
          rate, span_s, *s.rate_min_hz, *s.rate_max_hz, (unsigned long long)s.rate_frame);
    });
  else
    s.tally[FMT013].see(Verdict::Pass, s.rate_frame, [] { return std::string(); });
}

void Judge::Impl::areas(Station& s, const MessageFacts& f, std::uint64_t frame) {
  // FMT-015: the areas a message describes against its objects
  // (`what` is called for a verdict's first observation only: no string per frame)
  auto at = [&](Verdict v, auto&& what) {
    s.tally[FMT015].see(v, frame, [&] { return fmt("frame %llu: %s", (unsigned long long)frame, what().c_str()); });
  };
  auto none = [] { return std::string(); };
  auto where = [&](const ObjectFacts& o) { return o.x_m && o.y_m; };
  for (std::size_t k = 0; k < f.free_space.size(); ++k) {
    // v1: a free space addendum's area is free: none of the message's objects lies in it
    const auto& fs = f.free_space[k];
    if (!fs.area || fs.confidence < kFreeSpaceConfidence || fs.confidence > 100) {
      at(Verdict::Inconc, [&] {
        return fmt("free space addendum %zu: %s", k,
                   !fs.area ? "an area given in latitude / longitude or an unknown alternative"
                            : "a freeSpaceConfidence too low or unknown to contradict an object");
      });
      continue;
    }
    const ObjectFacts* in = nullptr;
    for (auto& o : f.objects)
      if (where(o) && surely_inside(*fs.area, *o.x_m, *o.y_m, kAreaMargin_m)) {
        in = &o;
        break;
      }
    if (in)
      at(Verdict::Warn, [&] {
        return fmt(
            "object %lld lies %.0f m or more inside free space addendum %zu (freeSpaceConfidence "
            "%lld %%)",
            (long long)in->id.value_or(-1), kAreaMargin_m, k, (long long)fs.confidence);
      });
    else
      at(Verdict::Pass, none);
  }
  for (std::size_t k = 0; k < f.regions.size(); ++k) {
    // v2: a region's perceivedObjectIds and numberOfPerceivedObjects are the message's objects in its shape
    const auto& r = f.regions[k];
    if (!r.area) {
      at(Verdict::Inconc,
         [&] { return fmt("perception region %zu: a radial shape (relative to a sensor) or an unknown one", k); });
      continue;
    }
    if (f.segment) {
      at(Verdict::Inconc,
         [&] { return fmt("perception region %zu: a segmented event (its objects may be in another segment)", k); });
      continue;
    }
    std::size_t inside = 0;
    std::string finding;
    for (auto& o : f.objects) {
      if (!where(o) || !o.id) continue;
      const bool listed = std::find(r.object_ids.begin(), r.object_ids.end(), *o.id) != r.object_ids.end();
      const bool in = surely_inside(*r.area, *o.x_m, *o.y_m, kAreaMargin_m);
      inside += in;
      if (finding.empty() && r.lists_objects && listed && surely_outside(*r.area, *o.x_m, *o.y_m, kAreaMargin_m))
        finding = fmt("perception region %zu lists object %lld, which lies %.0f m or more outside its shape", k,
                      (long long)*o.id, kAreaMargin_m);
      if (finding.empty() && r.lists_objects && !listed && in)
        finding = fmt("perception region %zu does not list object %lld, which lies %.0f m or more inside its shape", k,
                      (long long)*o.id, kAreaMargin_m);
    }
    if (finding.empty() && r.number_of_objects && static_cast<std::size_t>(*r.number_of_objects) < inside)
      finding = fmt("perception region %zu: numberOfPerceivedObjects %lld, but %zu of the message's objects lie in it",
                    k, (long long)*r.number_of_objects, inside);
    if (!finding.empty())
      at(Verdict::Warn, [&] { return finding; });
    else
      at(Verdict::Pass, none);
  }
}

}  // namespace cpm::conform
