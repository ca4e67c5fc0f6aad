#include "cpm/conform/judge.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <deque>
#include <map>
#include <numbers>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "cpm/capture/its_frame.hpp"
#include "cpm/capture/its_packet.hpp"
#include "cpm/rules.hpp"
#include "facts.hpp"
#include "limits.hpp"

namespace cpm::conform {

bool Report::any_fail() const {
  return std::any_of(verdicts.begin(), verdicts.end(), [](const VerdictLine& v) { return v.verdict == Verdict::Fail; });
}

bool matches(std::string_view pattern, std::string_view id) {
  // iterative glob with backtracking to the last '*'
  std::size_t p = 0, s = 0, star = std::string_view::npos, mark = 0;
  while (s < id.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == id[s])) {
      ++p, ++s;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++, mark = s;
    } else if (star != std::string_view::npos) {
      p = star + 1, s = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

namespace {

using namespace limits;

// The test purposes by their version-independent part; the catalogue says which versions have each.
enum Tp {
  FMT001, FMT002, FMT003, FMT004, FMT005, FMT006, FMT007, FMT008, FMT009, FMT010, FMT011, FMT012,
  TIM001, TIM002, TIM003, TIM004, TIM005,
  CAD001, CAD002, CAD003,
  OBJ001, OBJ002, OBJ003, OBJ004,
  SEG001, SEG002, SEG003, SEG004,
  TRN001, TRN002,
  kTpCount
};
// The judge's tallies by catalogue key (TestPurpose::key).
constexpr std::array<std::string_view, kTpCount> kTpName = {
    "FMT-001", "FMT-002", "FMT-003", "FMT-004", "FMT-005", "FMT-006", "FMT-007", "FMT-008", "FMT-009", "FMT-010",
    "FMT-011", "FMT-012", "TIM-001", "TIM-002", "TIM-003", "TIM-004", "TIM-005", "CAD-001", "CAD-002", "CAD-003", "OBJ-001",
    "OBJ-002", "OBJ-003", "OBJ-004", "SEG-001", "SEG-002", "SEG-003", "SEG-004", "TRN-001", "TRN-002"};

std::string fmt(const char* f, auto... a) {
  char buf[512];
  std::snprintf(buf, sizeof buf, f, a...);
  return buf;
}

struct Tally {
  std::array<std::uint64_t, 4> n{};
  std::array<std::uint64_t, 4> first{};
  std::array<std::string, 4> evidence;
  // `ev` is only called for the first observation of each verdict.
  template <class F>
  void see(Verdict v, std::uint64_t frame, F&& ev) {
    auto i = static_cast<std::size_t>(v);
    if (n[i]++ == 0) {
      first[i] = frame;
      evidence[i] = ev();
    }
  }
};

struct ObjectState {
  double last_ms = 0;  // capture time of the event that last included it
  std::uint64_t last_frame = 0;
  std::optional<double> east, north, speed, direction;
};

struct Event {
  double t_ms = 0;  // capture time of its first message
  std::uint64_t frame = 0;
  std::int64_t reference = 0;
  bool segmented = false;
  std::int64_t total = 0;
  std::uint64_t seen = 0;  // bit i: segment i+1 seen (segments 1..8 in v2, 1..127 in v1: only 64 tracked)
  std::int64_t first_segment = 0;
  bool sensor_information = false, sensor_information_in_first = false;
  bool regions = false, regions_in_first = false;
  std::uint64_t sensor_fingerprint = 0;
  bool type_a_due = false;
  std::unordered_set<std::int64_t> object_ids;
  std::uint64_t sensor_frame = 0;
};

// A frame held until its station's CDD dialect is known (kMaxHeldPerStation).
struct Held {
  capture::ItsPacket pkt;  // its payload points into `payload`
  Bytes payload;
  DecodeResult d;
  std::uint64_t frame = 0;
  double t_ms = 0;
  bool mislabelled = false;
};

struct Station {
  std::uint32_t id = 0;
  int version = 0;
  StationSummary summary;
  std::array<Tally, kTpCount> tally;

  bool open = false;
  Event cur;
  std::optional<Event> prev;                 // the last closed event
  std::deque<double> event_times;            // recent events' capture times (ms), ascending
  std::optional<double> first_event_ms;
  std::optional<double> last_sensor_ms;      // event with sensor information
  std::uint64_t last_sensor_frame = 0;
  std::uint64_t last_sensor_fingerprint = 0;
  std::vector<std::int64_t> sensor_ids;      // latest sensor information
  bool sensor_seen = false;
  std::unordered_map<std::int64_t, ObjectState> objects;
  std::uint64_t events_since_prune = 0;

  bool origin_set = false;
  double lat0 = 0, lon0 = 0, coslat0 = 1;
  std::optional<std::int64_t> first_offset;
  double interval_sum = 0;
  std::uint64_t intervals = 0;
  double first_ms = 0, last_ms = 0;
  bool form_without = false, form_with = false;

  // CDD dialect (v2)
  std::optional<CddReading> dialect;         // Cdd3 / Cdd4: the first unambiguous message's
  std::uint64_t first_cdd3 = 0, first_cdd4 = 0;  // first message that reads only in 3.1 / 4.x
  bool any_v2 = false;
  std::deque<Held> held;
};

DecodeOptions decode_options(std::optional<CpmContainersLength> form, std::optional<Cdd> cdd) {
  DecodeOptions o;
  o.cpm_containers_length = form;
  o.cdd = cdd;
  return o;
}

double ms_of(capture::Timestamp t) { return static_cast<double>(t.seconds) * 1000.0 + t.nanoseconds / 1e6; }

double wrap_deg(double d) {
  while (d > 180) d -= 360;
  while (d <= -180) d += 360;
  return d;
}

}  // namespace

struct Judge::Impl {
  Options opt;
  CaptureSummary capture;
  std::map<std::pair<std::uint32_t, int>, Station> stations;

  Station& station(std::uint32_t id, int version) {
    auto [it, fresh] = stations.try_emplace({id, version});
    if (fresh) {
      it->second.id = id;
      it->second.version = version;
      it->second.summary.station = id;
      it->second.summary.version = version;
    }
    return it->second;
  }

  void add(const capture::Frame& frame);
  void release(Station& s);
  void dialect(Station& s, const DecodeResult& d, std::uint64_t frame, bool undetermined);
  void judge(Station& s, const MessageFacts& f, const DecodeResult& d, const capture::ItsPacket& pkt, std::uint64_t frame,
             double t_ms, std::size_t size, bool mislabelled);
  void transport(Station& s, const capture::ItsPacket& pkt, std::uint64_t frame);
  void format(Station& s, const MessageFacts& f, const DecodeResult& d, std::uint64_t frame, bool mislabelled);
  void begin_event(Station& s, const MessageFacts& f, std::uint64_t frame, double t_ms);
  void close_event(Station& s);
  void objects(Station& s, const MessageFacts& f, std::uint64_t frame);
  bool event_between(const Station& s, double from_ms, double before_ms) const;
};

Judge::Judge(Options options) : impl_(std::make_unique<Impl>()) { impl_->opt = std::move(options); }
Judge::Judge(Judge&&) noexcept = default;
Judge& Judge::operator=(Judge&&) noexcept = default;
Judge::~Judge() = default;

void Judge::note(std::string message) { impl_->capture.notes.push_back(std::move(message)); }
void Judge::add(const capture::Frame& frame) { impl_->add(frame); }

void Judge::Impl::add(const capture::Frame& frame) {
  ++capture.frames;
  auto r = capture::parse_its_packet(frame.linktype, frame.bytes, capture::Filter{std::nullopt});
  if (r.status == capture::ItsPacketResult::Status::NotCpm) {
    ++capture.other_frames;
    return;
  }
  if (r.status == capture::ItsPacketResult::Status::NotDecodable) {
    ++capture.undecodable_frames;
    return;
  }
  if (r.status == capture::ItsPacketResult::Status::Error) {
    ++capture.damaged_frames;
    if (capture.notes.size() < 20) capture.notes.push_back(fmt("frame %llu: %s", (unsigned long long)frame.number, r.message.c_str()));
    return;
  }
  auto& pkt = *r.packet;
  auto p = pkt.payload;
  // A CPM: whatever BTP port 2009 carries, a bare PDU, or an ITS PDU header saying cpm(14) on another port.
  bool on_port = pkt.btp && pkt.btp->destination_port == 2009;
  bool says_cpm = p.size() >= 2 && (p[0] == 1 || p[0] == 2) && p[1] == 14;
  if (!(on_port || !pkt.btp || says_cpm)) {
    ++capture.other_frames;
    return;
  }
  ++capture.cpm_frames;
  if (p.size() < 6) {
    ++capture.unattributed;
    if (capture.notes.size() < 20)
      capture.notes.push_back(fmt("frame %llu: a %zu-octet payload is too short for an ITS PDU header", (unsigned long long)frame.number, p.size()));
    return;
  }
  const std::uint32_t id = static_cast<std::uint32_t>(p[2]) << 24 | static_cast<std::uint32_t>(p[3]) << 16 |
                           static_cast<std::uint32_t>(p[4]) << 8 | p[5];
  // Which version to judge it as: forced, else protocolVersion; a message that only decodes as
  // the other version is judged as that one (and its header is a finding).
  auto decode_as = [&](int v) {
    Bytes b(p.begin(), p.end());
    b[0] = static_cast<std::uint8_t>(v);
    return cpm::decode(b, decode_options(std::nullopt, opt.cdd));
  };
  int version = opt.version != 0 ? opt.version : (p[0] == 1 || p[0] == 2 ? p[0] : 0);
  bool mislabelled = false;
  DecodeResult d;
  if (version != 0 && opt.version != 0) {
    d = decode_as(version);
    mislabelled = p[0] != version && d;
  } else if (version != 0) {
    d = cpm::decode(p, decode_options(std::nullopt, opt.cdd));
    if (!d) {
      auto other = decode_as(3 - version);
      if (other) d = std::move(other), version = 3 - version, mislabelled = true;
    }
  } else {
    for (int v : {2, 1}) {
      auto t = decode_as(v);
      if (t) {
        d = std::move(t), version = v, mislabelled = true;
        break;
      }
    }
    if (!d) {
      d = cpm::decode(p, decode_options(std::nullopt, opt.cdd));
      auto known = std::find_if(stations.begin(), stations.end(), [&](auto& kv) { return kv.first.first == id; });
      version = known != stations.end() ? known->first.second : 2;
    }
  }
  Station& s = station(id, version);
  if (version == 2 && !opt.cdd) {
    const bool decides = d && !d.cdd_ambiguous && (d.cdd == CddReading::Cdd3 || d.cdd == CddReading::Cdd4);
    if (decides && !s.dialect) s.dialect = d.cdd;
    if (!s.held.empty() || (d && d.cdd_ambiguous && !s.dialect)) {
      // Hold it (and, to keep the order, whatever the station sends after it) until the dialect is known.
      Held h{pkt, Bytes(p.begin(), p.end()), std::move(d), frame.number, ms_of(frame.time), mislabelled};
      h.pkt.payload = std::span<const std::uint8_t>(h.payload);
      s.held.push_back(std::move(h));
      if (decides || s.held.size() >= kMaxHeldPerStation) release(s);
      return;
    }
    if (d && d.cdd_ambiguous) {
      Bytes b(p.begin(), p.end());
      if (mislabelled) b[0] = 2;
      d = cpm::decode(b, decode_options(d.cpm_containers_length, names_of(*s.dialect)));
      d.cdd_ambiguous = true;  // for the station's count: it was ambiguous, and is read in the station's dialect
    }
  }
  MessageFacts f;
  if (d) f = facts_of(*d.message);
  judge(s, f, d, pkt, frame.number, ms_of(frame.time), p.size(), mislabelled);
}

// Judges the station's held frames in order: the ambiguous ones in its dialect if that is known
// now, else in the CDD 3.1 reading the codec gave (undetermined).
void Judge::Impl::release(Station& s) {
  std::deque<Held> held = std::move(s.held);
  s.held.clear();
  for (auto& h : held) {
    DecodeResult d = std::move(h.d);
    if (d && d.cdd_ambiguous && s.dialect) {
      Bytes b = h.payload;
      if (h.mislabelled) b[0] = 2;
      d = cpm::decode(b, decode_options(d.cpm_containers_length, names_of(*s.dialect)));
      d.cdd_ambiguous = true;
    }
    MessageFacts f;
    if (d) f = facts_of(*d.message);
    judge(s, f, d, h.pkt, h.frame, h.t_ms, h.payload.size(), h.mislabelled);
  }
}

void Judge::Impl::dialect(Station& s, const DecodeResult& d, std::uint64_t frame, bool undetermined) {
  auto& sum = s.summary;
  s.any_v2 = true;
  auto at = [&](Verdict v, auto&& what) { s.tally[FMT012].see(v, frame, [&] { return fmt("frame %llu: ", (unsigned long long)frame) + what(); }); };
  if (opt.cdd) {
    at(Verdict::Inconc, [&] { return fmt("the dialect was given (--cdd %s), not observed", to_string(*opt.cdd)); });
    return;
  }
  if (d.cdd_ambiguous) {
    ++sum.cdd_ambiguous;
    if (undetermined) {
      ++sum.cdd_undetermined;
      at(Verdict::Inconc, [&] {
        auto w = std::find_if(d.warnings.begin(), d.warnings.end(), [](const Diagnostic& x) { return x.code == Code::AmbiguousDialect; });
        return fmt("decodes completely in both CDD 3.1 and CDD 4.x to different values, and no message of the station decided its "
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
        return fmt("decodes only in CDD %s, but frame %llu decodes only in CDD %s: the station mixes dialects", four ? "4.x" : "3.1",
                   (unsigned long long)other, four ? "3.1" : "4.x");
      });
    else
      at(Verdict::Pass, [] { return std::string(); });
    return;
  }
  at(Verdict::Pass, [] { return std::string(); });  // either
}

void Judge::Impl::judge(Station& s, const MessageFacts& f, const DecodeResult& d, const capture::ItsPacket& pkt,
                        std::uint64_t frame, double t_ms, std::size_t size, bool mislabelled) {
  auto& sum = s.summary;
  if (sum.messages++ == 0) {
    sum.first_frame = frame;
    s.first_ms = t_ms;
  }
  sum.last_frame = frame;
  s.last_ms = std::max(s.last_ms, t_ms);
  sum.max_size = std::max<std::uint64_t>(sum.max_size, size);
  transport(s, pkt, frame);
  format(s, f, d, frame, mislabelled);
  if (!d) {
    ++sum.undecodable;
    return;
  }
  if (d.cpm_containers_length) (*d.cpm_containers_length == CpmContainersLength::WithExtensionBit ? s.form_with : s.form_without) = true;
  if (s.version == 2) dialect(s, d, frame, d.cdd_ambiguous && d.cdd == CddReading::Cdd3 && !s.dialect);

  // SEG-003: size
  {
    std::size_t limit = opt.max_size.value_or(kDefaultMaxSize);
    if (size > limit)
      s.tally[SEG003].see(opt.max_size ? Verdict::Fail : Verdict::Warn, frame, [&] {
        return fmt("frame %llu: %zu octets, above the %s limit of %zu", (unsigned long long)frame, size,
                   opt.max_size ? "given" : "default", limit);
      });
    else
      s.tally[SEG003].see(Verdict::Pass, frame, [] { return std::string(); });
  }

  // Does this message continue the open event (another segment of it)?
  bool same_event = s.open && s.cur.segmented && f.segment && f.reference == s.cur.reference &&
                    t_ms - s.cur.t_ms < static_cast<double>(rules::kGenCpmMax_ms);
  if (!same_event) begin_event(s, f, frame, t_ms);
  Event& ev = s.cur;

  // SEG-001: segment numbering
  if (f.segment) {
    auto this_no = *f.segment, total = *f.segments;
    if (this_no > total)
      s.tally[SEG001].see(Verdict::Fail, frame, [&] {
        return fmt("frame %llu: segment %lld of %lld", (unsigned long long)frame, (long long)this_no, (long long)total);
      });
    else if (same_event && total != ev.total)
      s.tally[SEG001].see(Verdict::Fail, frame, [&] {
        return fmt("frame %llu: total %lld, but %lld in the event's earlier segments (frame %llu)", (unsigned long long)frame,
                   (long long)total, (long long)ev.total, (unsigned long long)ev.frame);
      });
    else if (this_no >= 1 && this_no <= 64 && (ev.seen >> (this_no - 1) & 1))
      s.tally[SEG001].see(Verdict::Fail, frame, [&] {
        return fmt("frame %llu: segment %lld sent twice in the event of frame %llu", (unsigned long long)frame,
                   (long long)this_no, (unsigned long long)ev.frame);
      });
    else
      s.tally[SEG001].see(Verdict::Pass, frame, [] { return std::string(); });
    if (this_no >= 1 && this_no <= 64) ev.seen |= std::uint64_t{1} << (this_no - 1);
  }
  if (f.has_sensor_information) {
    if (!ev.sensor_information) ev.sensor_frame = frame;
    ev.sensor_information = true;
    ev.sensor_fingerprint = f.sensor_fingerprint;
    if (!f.segment || *f.segment == 1) ev.sensor_information_in_first = true;
  }
  if (f.has_regions) {
    ev.regions = true;
    if (!f.segment || *f.segment == 1) ev.regions_in_first = true;
  }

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
        if (std::llabs(offset + 5000) <= kLeapSecondSlack) why = " (about -5 s: UTC used without the leap seconds TimestampIts counts)";
        else if (std::llabs(unix_offset) <= kTimeOffset) why = " (it matches Unix time: ms since 1970, not TimestampIts since 2004)";
        return fmt("frame %llu: %s is %lld ms from the capture time%s", (unsigned long long)frame,
                   s.version == 1 ? "generationDeltaTime" : "referenceTime", (long long)offset, why.c_str());
      });
    } else if (std::llabs(offset - *s.first_offset) > kTimeOffset) {
      s.tally[TIM004].see(Verdict::Warn, frame, [&] {
        return fmt("frame %llu: the offset from the capture time drifted from %lld ms (frame %llu) to %lld ms",
                   (unsigned long long)frame, (long long)*s.first_offset, (unsigned long long)sum.first_frame, (long long)offset);
      });
    } else {
      s.tally[TIM004].see(Verdict::Pass, frame, [] { return std::string(); });
    }
  }

  // TIM-005: measurement times within what the DEs express
  {
    auto warn = [&](const std::string& what) { s.tally[TIM005].see(Verdict::Warn, frame, [&] { return fmt("frame %llu: %s", (unsigned long long)frame, what.c_str()); }); };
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
          warn(fmt("perceivedObjectContainer[%zu].timeOfMeasurement %lld (at the limit)", i, (long long)o.measurement_raw));
        else
          s.tally[TIM005].see(Verdict::Pass, frame, [] { return std::string(); });
      }
    }
    for (std::size_t i = 0; i < f.regions.size(); ++i) {
      if (f.regions[i].measurement_raw == -2048 || f.regions[i].measurement_raw == 2047)
        warn(fmt("perceptionRegions[%zu].measurementDeltaTime %lld (saturated)", i, (long long)f.regions[i].measurement_raw));
      else
        s.tally[TIM005].see(Verdict::Pass, frame, [] { return std::string(); });
    }
  }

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
          s.tally[FMT009].see(Verdict::Inconc, frame, [&] { return fmt("frame %llu: %s %zu names sensor %lld before any sensor information", (unsigned long long)frame, who, i, (long long)id); });
        else if (!known(id))
          s.tally[FMT009].see(Verdict::Warn, frame, [&] {
            return fmt("frame %llu: %s %zu names sensor %lld, not in the %s sensor information", (unsigned long long)frame, who, i,
                       (long long)id, f.has_sensor_information ? "message's" : "station's latest");
          });
        else
          s.tally[FMT009].see(Verdict::Pass, frame, [] { return std::string(); });
      }
    };
    for (std::size_t i = 0; i < f.objects.size(); ++i) check(f.objects[i].sensor_ids, "object", i);
    for (std::size_t i = 0; i < f.regions.size(); ++i) check(f.regions[i].sensor_ids, "perception region", i);
    for (std::size_t i = 0; i < f.free_space_sensor_ids.size(); ++i) check(f.free_space_sensor_ids[i], "free space addendum", i);
    if (f.has_free_space) {
      bool recent = f.has_sensor_information || ev.sensor_information ||
                    (s.last_sensor_ms && t_ms - *s.last_sensor_ms <= static_cast<double>(rules::kAddSensorInformation_ms + kJitter));
      if (recent)
        s.tally[FMT011].see(Verdict::Pass, frame, [] { return std::string(); });
      else
        s.tally[FMT011].see(Verdict::Warn, frame, [&] {
          return fmt("frame %llu: a free space addendum without sensor information in the last %lld ms", (unsigned long long)frame,
                     (long long)rules::kAddSensorInformation_ms);
        });
    }
  }
  if (f.has_sensor_information) {
    s.sensor_ids = f.sensor_ids;
    s.sensor_seen = true;
  }

  // FMT-010: perception regions (v2)
  if (f.has_regions) {
    std::set<std::int64_t> ids;
    for (auto& o : f.objects)
      if (o.id) ids.insert(*o.id);
    bool segmented = f.segment.has_value() && f.segments.value_or(1) > 1;
    bool clean = true;
    for (std::size_t i = 0; i < f.regions.size(); ++i) {
      auto& r = f.regions[i];
      for (auto id : r.object_ids)
        if (!ids.count(id)) {
          clean = false;
          s.tally[FMT010].see(segmented ? Verdict::Warn : Verdict::Fail, frame, [&] {
            return fmt("frame %llu: perception region %zu lists object %lld, which the message does not carry%s", (unsigned long long)frame,
                       i, (long long)id, segmented ? " (it may be in another segment)" : "");
          });
          break;
        }
      if (r.number_of_objects && static_cast<std::int64_t>(r.object_ids.size()) > *r.number_of_objects) {
        clean = false;
        s.tally[FMT010].see(Verdict::Warn, frame, [&] {
          return fmt("frame %llu: perception region %zu lists %zu objects, numberOfPerceivedObjects says %lld", (unsigned long long)frame, i,
                     r.object_ids.size(), (long long)*r.number_of_objects);
        });
      }
    }
    if (f.regions.size() > static_cast<std::size_t>(rules::kMaxPerceptionRegions)) {
      clean = false;
      s.tally[FMT010].see(Verdict::Warn, frame, [&] {
        return fmt("frame %llu: %zu perception regions (MaxPerceptionRegions is %d)", (unsigned long long)frame, f.regions.size(), rules::kMaxPerceptionRegions);
      });
    }
    if (clean) s.tally[FMT010].see(Verdict::Pass, frame, [] { return std::string(); });
  }

  objects(s, f, frame);
  sum.objects += f.objects.size();
}

void Judge::Impl::transport(Station& s, const capture::ItsPacket& pkt, std::uint64_t frame) {
  if (!pkt.btp)
    s.tally[TRN001].see(Verdict::Inconc, frame, [&] { return fmt("frame %llu: a bare ITS PDU: the capture shows no BTP header", (unsigned long long)frame); });
  else if (pkt.btp->type != capture::BtpType::B)
    s.tally[TRN001].see(Verdict::Fail, frame, [&] { return fmt("frame %llu: BTP-A, destination port %u", (unsigned long long)frame, pkt.btp->destination_port); });
  else if (pkt.btp->destination_port != 2009)
    s.tally[TRN001].see(Verdict::Fail, frame, [&] { return fmt("frame %llu: BTP-B destination port %u, not 2009", (unsigned long long)frame, pkt.btp->destination_port); });
  else
    s.tally[TRN001].see(Verdict::Pass, frame, [] { return std::string(); });
  if (!pkt.gn)
    s.tally[TRN002].see(Verdict::Inconc, frame, [&] { return fmt("frame %llu: no GeoNetworking header in the capture", (unsigned long long)frame); });
  else if (pkt.gn->header_name() != "SHB")
    s.tally[TRN002].see(Verdict::Fail, frame, [&] { return fmt("frame %llu: GeoNetworking %s, not SHB", (unsigned long long)frame, pkt.gn->header_name().c_str()); });
  else
    s.tally[TRN002].see(Verdict::Pass, frame, [] { return std::string(); });
}

void Judge::Impl::format(Station& s, const MessageFacts& f, const DecodeResult& d, std::uint64_t frame, bool mislabelled) {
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
    at(FMT001, Verdict::Fail, fmt("protocolVersion %lld, but the message is a %s CPM", (long long)f.protocol_version,
                                  s.version == 1 ? "TR 103 562 (v1)" : "TS 103 324 (v2)"));
  else if (f.message_id != 14)
    at(FMT001, s.version == 2 ? Verdict::Fail : Verdict::Warn, fmt("%s %lld is not cpm(14)", s.version == 2 ? "messageId" : "messageID", (long long)f.message_id));
  else
    pass(FMT001);
  // FMT-003: canonical encoding
  {
    auto nc = std::find_if(d.warnings.begin(), d.warnings.end(), [](const Diagnostic& w) { return w.code == Code::NonCanonical; });
    if (nc != d.warnings.end()) at(FMT003, Verdict::Warn, nc->to_string());
    else pass(FMT003);
  }
  // FMT-004: originating station containers
  if (s.version == 2) {
    bool veh = std::count(f.container_ids.begin(), f.container_ids.end(), 1) > 0;
    bool rsu = std::count(f.container_ids.begin(), f.container_ids.end(), 2) > 0;
    if (veh && rsu) at(FMT004, Verdict::Fail, "both an originating vehicle (1) and an originating RSU (2) container");
    else pass(FMT004);
    // FMT-005: container ids once each
    std::set<std::int64_t> seen;
    std::optional<std::int64_t> twice;
    for (auto id : f.container_ids)
      if (!seen.insert(id).second && !twice) twice = id;
    if (twice) at(FMT005, Verdict::Warn, fmt("containerId %lld appears twice", (long long)*twice));
    else pass(FMT005);
  } else {
    auto type = f.station_type.value_or(0);
    bool vehicle_type = type >= 1 && type <= 10;
    if (f.station_data == 1 && type == 15) at(FMT004, Verdict::Fail, "an originating vehicle container from stationType 15 (roadSideUnit)");
    else if (f.station_data == 2 && vehicle_type) at(FMT004, Verdict::Fail, fmt("an originating RSU container from stationType %lld (a vehicle)", (long long)type));
    else if (f.station_data == 0 && vehicle_type) at(FMT004, Verdict::Warn, fmt("stationType %lld (a vehicle) without a station data container", (long long)type));
    else pass(FMT004);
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
    std::unordered_map<std::int64_t, std::size_t> seen;
    bool dup = false;
    for (std::size_t i = 0; i < f.objects.size() && !dup; ++i) {
      if (!f.objects[i].id) continue;
      auto [it, fresh] = seen.emplace(*f.objects[i].id, i);
      if (!fresh) {
        dup = true;
        at(FMT007, Verdict::Fail, fmt("objects %zu and %zu share the identifier %lld", it->second, i, (long long)*f.objects[i].id));
      }
    }
    if (!dup) pass(FMT007);
  }
  // FMT-008: sensor ids unique
  if (f.has_sensor_information) {
    std::set<std::int64_t> seen;
    std::optional<std::int64_t> twice;
    for (auto id : f.sensor_ids)
      if (!seen.insert(id).second && !twice) twice = id;
    if (twice) at(FMT008, Verdict::Fail, fmt("sensor identifier %lld appears twice in the sensor information container", (long long)*twice));
    else pass(FMT008);
  }
}

bool Judge::Impl::event_between(const Station& s, double from_ms, double before_ms) const {
  auto it = std::lower_bound(s.event_times.begin(), s.event_times.end(), from_ms);
  return it != s.event_times.end() && *it < before_ms;
}

void Judge::Impl::begin_event(Station& s, const MessageFacts& f, std::uint64_t frame, double t_ms) {
  if (s.open) close_event(s);
  auto& sum = s.summary;
  ++sum.events;
  if (s.prev) {
    const Event& p = *s.prev;
    double interval = t_ms - p.t_ms;
    auto at = [&](Tp tp, Verdict v, const std::string& what) {
      s.tally[tp].see(v, frame, [&] { return fmt("frame %llu: %s", (unsigned long long)frame, what.c_str()); });
    };
    if (interval < 0) {
      if (capture.notes.size() < 20)
        capture.notes.push_back(fmt("frame %llu: earlier than the frame before it of station %u (capture not in time order)",
                                    (unsigned long long)frame, s.id));
      at(TIM001, Verdict::Inconc, "capture not in time order");
      at(TIM002, Verdict::Inconc, "capture not in time order");
    } else {
      s.interval_sum += interval;
      ++s.intervals;
      sum.interval_min_ms = std::min(sum.interval_min_ms.value_or(interval), interval);
      sum.interval_max_ms = std::max(sum.interval_max_ms.value_or(interval), interval);
      if (interval < static_cast<double>(rules::kGenCpmMin_ms - kJitter))
        at(TIM001, Verdict::Fail, fmt("%.1f ms after the previous CPM (frame %llu); T_GenCpmMin is %lld ms", interval,
                                      (unsigned long long)p.frame, (long long)rules::kGenCpmMin_ms));
      else
        at(TIM001, Verdict::Pass, "");
      if (interval > static_cast<double>(rules::kGenCpmMax_ms + kEventGranularity))
        at(TIM002, opt.lossy ? Verdict::Inconc : Verdict::Fail,
           fmt("%.1f ms after the previous CPM (frame %llu); T_GenCpmMax is %lld ms", interval, (unsigned long long)p.frame,
               (long long)rules::kGenCpmMax_ms));
      else
        at(TIM002, Verdict::Pass, "");
    }
    // TIM-003: the reference time advances
    if (s.version == 2) {
      if (f.reference < p.reference)
        at(TIM003, Verdict::Fail, fmt("referenceTime %lld is earlier than %lld of the previous event (frame %llu)", (long long)f.reference,
                                      (long long)p.reference, (unsigned long long)p.frame));
      else if (f.reference == p.reference)
        at(TIM003, Verdict::Warn, fmt("referenceTime %lld repeats that of the previous event (frame %llu) without segmentation information",
                                      (long long)f.reference, (unsigned long long)p.frame));
      else
        at(TIM003, Verdict::Pass, "");
    } else {
      std::int64_t step = ((f.reference - p.reference) % 65536 + 65536) % 65536;
      if (step == 0)
        at(TIM003, Verdict::Warn, fmt("generationDeltaTime %lld repeats that of the previous event (frame %llu) without segment information",
                                      (long long)f.reference, (unsigned long long)p.frame));
      else if (step >= 32768 && interval < 32768)
        at(TIM003, Verdict::Fail, fmt("generationDeltaTime went back from %lld (frame %llu) to %lld", (long long)p.reference,
                                      (unsigned long long)p.frame, (long long)f.reference));
      else
        at(TIM003, Verdict::Pass, "");
    }
  }
  if (!s.first_event_ms) s.first_event_ms = t_ms;
  s.open = true;
  s.cur = Event{};
  s.cur.t_ms = t_ms;
  s.cur.frame = frame;
  s.cur.reference = f.reference;
  s.cur.segmented = f.segment.has_value();
  s.cur.total = f.segments.value_or(0);
  s.cur.first_segment = f.segment.value_or(0);
  if (s.cur.segmented) ++sum.segmented_events;
}

void Judge::Impl::close_event(Station& s) {
  Event& ev = s.cur;
  const std::uint64_t frame = ev.frame;
  auto at = [&](Tp tp, Verdict v, const std::string& what) {
    s.tally[tp].see(v, frame, [&] { return fmt("frame %llu: %s", (unsigned long long)frame, what.c_str()); });
  };
  // CAD-001: sensor information in the first CPM
  if (!s.prev) {
    if (ev.sensor_information) at(CAD001, Verdict::Pass, "");
    else at(CAD001, opt.lossy ? Verdict::Inconc : Verdict::Fail, "the station's first CPM has no sensor information container");
  }
  // CAD-002: sensor information every T_AddSensorInformation
  {
    double since_ref = s.last_sensor_ms.value_or(s.first_event_ms.value_or(ev.t_ms));
    double since = ev.t_ms - since_ref;
    if (ev.sensor_information) {
      if (s.last_sensor_ms && since < static_cast<double>(rules::kAddSensorInformation_ms - kJitter) &&
          ev.sensor_fingerprint == s.last_sensor_fingerprint)
        at(CAD002, Verdict::Warn, fmt("unchanged sensor information again %.1f ms after frame %llu", since, (unsigned long long)s.last_sensor_frame));
      else if (s.prev)
        at(CAD002, Verdict::Pass, "");
      s.last_sensor_ms = ev.t_ms;
      s.last_sensor_frame = ev.sensor_frame;
      s.last_sensor_fingerprint = ev.sensor_fingerprint;
    } else if (since >= static_cast<double>(rules::kAddSensorInformation_ms + kJitter)) {
      at(CAD002, opt.lossy ? Verdict::Inconc : Verdict::Fail,
         s.last_sensor_ms ? fmt("no sensor information container %.1f ms after the last one (frame %llu)", since, (unsigned long long)s.last_sensor_frame)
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
    // SEG-002: every segment
    std::string missing;
    for (std::int64_t i = 1; i <= std::min<std::int64_t>(ev.total, 64); ++i)
      if (!(ev.seen >> (i - 1) & 1)) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
    if (!missing.empty())
      at(SEG002, opt.lossy ? Verdict::Inconc : Verdict::Fail,
         fmt("segment(s) %s of %lld missing (reference time %lld)", missing.c_str(), (long long)ev.total, (long long)ev.reference));
    else
      at(SEG002, Verdict::Pass, "");
  }
  s.event_times.push_back(ev.t_ms);
  while (!s.event_times.empty() && s.event_times.front() < ev.t_ms - static_cast<double>(kObjectMemory + rules::kGenCpmMax_ms))
    s.event_times.pop_front();
  if (++s.events_since_prune >= 64) {
    s.events_since_prune = 0;
    std::erase_if(s.objects, [&](auto& kv) { return kv.second.last_ms < ev.t_ms - static_cast<double>(kObjectMemory); });
  }
  s.prev = std::move(s.cur);
  s.prev->object_ids.clear();
  s.open = false;
}

void Judge::Impl::objects(Station& s, const MessageFacts& f, std::uint64_t frame) {
  Event& ev = s.cur;
  const double t = ev.t_ms;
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
    if (it != s.objects.end() && t - it->second.last_ms >= static_cast<double>(rules::kTypeAPeriod_ms - kJitter)) ev.type_a_due = true;
  }
  auto at = [&](Tp tp, Verdict v, auto&& what) { s.tally[tp].see(v, frame, [&] { return fmt("frame %llu: ", (unsigned long long)frame) + what(); }); };
  for (auto& o : f.objects) {
    if (!o.id) continue;
    const std::int64_t id = *o.id;
    if (ev.segmented) {
      if (!ev.object_ids.insert(id).second) {
        at(SEG004, Verdict::Warn, [&] { return fmt("object %lld in two segments of the event of frame %llu", (long long)id, (unsigned long long)ev.frame); });
        continue;
      }
      at(SEG004, Verdict::Pass, [] { return std::string(); });
    }
    std::optional<double> east, north;
    if (ref && o.east_m) east = ref->first + *o.east_m, north = ref->second + *o.north_m;
    auto it = s.objects.find(id);
    if (it == s.objects.end() || t - it->second.last_ms > static_cast<double>(kObjectMemory)) {
      // OBJ-004: a new object is sent at once
      if (!s.prev) {
        // the station's first event: everything is new, nothing to judge
      } else if (!o.age_ms || o.age_at_cap) {
        at(OBJ004, Verdict::Inconc, [&] { return fmt("new object %lld: %s", (long long)id, !o.age_ms ? "no objectAge" : "objectAge at its cap"); });
      } else {
        double detected = t - *o.age_ms;
        if (detected < s.prev->t_ms - static_cast<double>(kJitter))
          at(OBJ004, Verdict::Warn, [&] {
            return fmt("new object %lld is %.0f ms old: detected before the previous event (frame %llu) but not sent in it", (long long)id,
                       *o.age_ms, (unsigned long long)s.prev->frame);
          });
        else
          at(OBJ004, Verdict::Pass, [] { return std::string(); });
      }
      if (it == s.objects.end()) it = s.objects.emplace(id, ObjectState{}).first;
    } else {
      ObjectState& st = it->second;
      const double gap = t - st.last_ms;
      const double period = static_cast<double>(o.type_a ? rules::kTypeAPeriod_ms : rules::kGenCpmMax_ms);
      bool redetected = o.age_ms && !o.age_at_cap && *o.age_ms < gap - static_cast<double>(kJitter);
      bool late = !redetected && event_between(s, st.last_ms + period + static_cast<double>(kJitter), t);
      Tp late_tp = o.type_a ? OBJ003 : OBJ002;
      if (late)
        at(late_tp, opt.lossy ? Verdict::Inconc : Verdict::Warn, [&] {
          return fmt("object %lld re-included %.0f ms after frame %llu: an event in between came more than %.0f ms after its last inclusion",
                     (long long)id, gap, (unsigned long long)st.last_frame, period);
        });
      if (o.type_a) {
        if (!late && gap < static_cast<double>(rules::kTypeAPeriod_ms - kJitter) && !ev.type_a_due)
          at(OBJ003, Verdict::Warn, [&] {
            return fmt("Type-A object %lld re-included %.0f ms after frame %llu though no Type-A object was due", (long long)id, gap,
                       (unsigned long long)st.last_frame);
          });
        else if (!late)
          at(OBJ003, Verdict::Pass, [] { return std::string(); });
      } else {
        if (!late) at(OBJ002, Verdict::Pass, [] { return std::string(); });
        // OBJ-001: a re-inclusion within T_GenCpmMax needs a trigger
        if (gap < static_cast<double>(rules::kGenCpmMax_ms - kJitter)) {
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
                return fmt("object %lld re-included %.0f ms after frame %llu having moved %.2f m, speed changed %.2f m/s, direction %.1f deg",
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
    st.last_frame = frame;
    st.east = east, st.north = north;
    st.speed = o.speed_mps, st.direction = o.direction_deg;
  }
}

Report Judge::finish() {
  auto& I = *impl_;
  Report r;
  r.capture = I.capture;
  for (auto& [key, s] : I.stations) {
    if (!s.held.empty()) I.release(s);
    if (s.open) I.close_event(s);
    auto sum = s.summary;
    sum.duration_s = (s.last_ms - s.first_ms) / 1000;
    if (s.intervals) sum.interval_mean_ms = s.interval_sum / static_cast<double>(s.intervals);
    if (s.version == 2)
      sum.cpm_containers_length = s.form_with && s.form_without ? "both"
                                  : s.form_with                 ? "with-extension-bit"
                                  : s.form_without              ? "without-extension-bit"
                                                                : "";
    if (s.version == 2 && s.any_v2) {
      if (I.opt.cdd) sum.cdd = *I.opt.cdd == Cdd::V2_4_1 ? "4.x" : "3.1";
      else if (s.first_cdd3 && s.first_cdd4) sum.cdd = "mixed";
      else if (s.first_cdd3 || s.first_cdd4) sum.cdd = s.first_cdd4 ? "4.x" : "3.1";
      else sum.cdd = sum.cdd_undetermined ? "undetermined" : "either";
    }
    r.stations.push_back(sum);
    for (const TestPurpose& entry : catalogue()) {
      if (entry.version != s.version) continue;
      const TestPurpose* t = &entry;
      const std::string id(t->id);
      auto name = std::find(kTpName.begin(), kTpName.end(), t->key());
      if (name == kTpName.end()) continue;  // (Catalogue.EveryEntryIsJudged keeps this from happening)
      const int tp = static_cast<int>(name - kTpName.begin());
      if (!I.opt.only.empty() &&
          std::none_of(I.opt.only.begin(), I.opt.only.end(), [&](const std::string& p) { return matches(p, id); }))
        continue;
      const Tally& ta = s.tally[tp];
      VerdictLine line;
      line.id = id;
      line.clause = std::string(t->clause);
      line.station = s.id;
      int worst = -1;
      for (int v = 3; v >= 0; --v)
        if (ta.n[v]) {
          worst = v;
          break;
        }
      if (worst < 0) {
        line.verdict = Verdict::Inconc;
        line.evidence = std::string(t->unobserved);
      } else {
        line.verdict = static_cast<Verdict>(worst);
        line.count = ta.n[worst];
        line.first_frame = ta.first[worst];
        line.evidence = ta.evidence[worst];
        if (line.verdict != Verdict::Pass && line.count > 1) line.evidence += fmt(" (%llu such observations)", (unsigned long long)line.count);
        if (line.verdict == Verdict::Pass) line.evidence = fmt("%llu observation%s", (unsigned long long)line.count, line.count == 1 ? "" : "s");
      }
      r.verdicts.push_back(std::move(line));
    }
  }
  return r;
}

}  // namespace cpm::conform
