// The judge: frames in (station, version, CDD dialect, held ambiguous frames), events opened and
// closed, and the verdict table; the checks themselves are in judge_<group>.cpp.
#include "judge_impl.hpp"

#include <algorithm>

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

using namespace judging;
using namespace limits;

Judge::Judge(Options options) : impl_(std::make_unique<Impl>()) { impl_->opt = std::move(options); }
Judge::Judge(Judge&&) noexcept = default;
Judge& Judge::operator=(Judge&&) noexcept = default;
Judge::~Judge() = default;

void Judge::note(std::string message) { impl_->capture.notes.push_back(std::move(message)); }
void Judge::add(const capture::Frame& frame) { impl_->add(frame); }

void Judge::Impl::add(const capture::Frame& frame) {
  ++capture.frames;
  if (!capture_start_ms) capture_start_ms = ms_of(frame.time);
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
    if (capture.notes.size() < 20)
      capture.notes.push_back(fmt("frame %llu: %s", (unsigned long long)frame.number, r.message.c_str()));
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
      capture.notes.push_back(fmt("frame %llu: a %zu-octet payload is too short for an ITS PDU header",
                                  (unsigned long long)frame.number, p.size()));
    return;
  }
  const std::uint32_t id = static_cast<std::uint32_t>(p[2]) << 24 | static_cast<std::uint32_t>(p[3]) << 16 |
                           static_cast<std::uint32_t>(p[4]) << 8 | p[5];
  // Which version to judge it as: forced, else protocolVersion; a message that only decodes as
  // the other version is judged as that one (and its header is a finding).
  auto decode_as = [&](int v) {
    relabelled.assign(p.begin(), p.end());
    relabelled[0] = static_cast<std::uint8_t>(v);
    return decode(relabelled, decode_options(std::nullopt, opt.cdd));
  };
  int version = opt.version != 0 ? opt.version : (p[0] == 1 || p[0] == 2 ? p[0] : 0);
  bool mislabelled = false;
  Decoded d;
  if (version != 0 && opt.version != 0) {
    d = decode_as(version);
    mislabelled = p[0] != version && d;
  } else if (version != 0) {
    decode(d, p, decode_options(std::nullopt, opt.cdd));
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
      d = decode(p, decode_options(std::nullopt, opt.cdd));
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
      Held h{pkt,
             Bytes(p.begin(), p.end()),
             std::move(static_cast<DecodeStatus&>(d)),
             std::nullopt,
             frame.number,
             ms_of(frame.time),
             mislabelled};
      if (d.message) h.message = *d.message;
      h.pkt.payload = std::span<const std::uint8_t>(h.payload);
      s.held.push_back(std::move(h));
      if (decides || s.held.size() >= kMaxHeldPerStation) release(s);
      return;
    }
    if (d && d.cdd_ambiguous) {
      relabelled.assign(p.begin(), p.end());
      if (mislabelled) relabelled[0] = 2;
      d = decode(relabelled, decode_options(d.cpm_containers_length, names_of(*s.dialect)));
      d.cdd_ambiguous = true;  // for the station's count: it was ambiguous, and is read in the station's dialect
    }
  }
  if (d)
    facts_of(*d.message, facts);
  else
    clear_facts(facts);
  judge(s, facts, d, pkt, frame.number, ms_of(frame.time), p.size(), mislabelled);
}

// Judges the station's held frames in order: the ambiguous ones in its dialect if that is known
// now, else in the CDD 3.1 reading the codec gave (undetermined).
void Judge::Impl::release(Station& s) {
  std::deque<Held> held = std::move(s.held);
  s.held.clear();
  for (auto& h : held) {
    Decoded d;
    static_cast<DecodeStatus&>(d) = std::move(h.status);
    if (h.message) d.message = &*h.message;
    if (d && d.cdd_ambiguous && s.dialect) {
      relabelled = h.payload;
      if (h.mislabelled) relabelled[0] = 2;
      d = decode(relabelled, decode_options(d.cpm_containers_length, names_of(*s.dialect)));
      d.cdd_ambiguous = true;
    }
    if (d)
      facts_of(*d.message, facts);
    else
      clear_facts(facts);
    judge(s, facts, d, h.pkt, h.frame, h.t_ms, h.payload.size(), h.mislabelled);
  }
}

void Judge::Impl::judge(Station& s, const MessageFacts& f, const Decoded& d, const capture::ItsPacket& pkt,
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
  if (d.cpm_containers_length)
    (*d.cpm_containers_length == CpmContainersLength::WithExtensionBit ? s.form_with : s.form_without) = true;
  if (s.version == 2) dialect(s, d, frame, d.cdd_ambiguous && d.cdd == CddReading::Cdd3 && !s.dialect);

  message_size(s, frame, size);

  // Does this message continue the open event (another segment of it)?
  bool same_event = s.open && s.cur.segmented && f.segment && f.reference == s.cur.reference &&
                    t_ms - s.cur.t_ms < static_cast<double>(rules::kGenCpmMax_ms);
  // The reference time's offset from the capture time (the event's clock and TIM-004).
  const std::int64_t offset = reference_offset(s.version, f.reference, t_ms);
  if (!same_event) begin_event(s, f, frame, t_ms, offset, pkt.payload);
  Event& ev = s.cur;
  ++ev.messages;
  station_type(s, f, pkt, frame);
  message_rate(s, f, frame);

  segment_numbering(s, f, frame, same_event);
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

  reference_time(s, f, frame, t_ms, offset);
  measurement_times(s, f, frame);
  sensor_references(s, f, frame);
  if (f.has_sensor_information) {
    s.sensor_ids = f.sensor_ids;
    s.sensor_seen = true;
  }

  perception_regions(s, f, frame);
  areas(s, f, frame);
  objects(s, f, frame);
  sum.objects += f.objects.size();
}

bool Judge::Impl::event_between(const Station& s, double from_ms, double before_ms) const {
  // The newest time before `before_ms` decides: found from the newest back, usually the first
  // (a binary search of the deque cost more); past 16 times at or after `before_ms` (reference
  // times that went back), a binary search.
  int steps = 0;
  for (auto it = s.event_times.rbegin(); it != s.event_times.rend(); ++it) {
    if (*it < before_ms) return *it >= from_ms;
    if (++steps == 16) {
      auto lb = std::lower_bound(s.event_times.begin(), s.event_times.end(), from_ms);
      return lb != s.event_times.end() && *lb < before_ms;
    }
  }
  return false;
}

void Judge::Impl::begin_event(Station& s, const MessageFacts& f, std::uint64_t frame, double t_ms, std::int64_t offset,
                              std::span<const std::uint8_t> payload) {
  if (s.open) close_event(s);
  auto& sum = s.summary;
  ++sum.events;
  Event now;
  now.t_ms = t_ms;
  now.on_reference = std::llabs(offset) <= kTimeOffset;
  now.gen_ms = now.on_reference ? t_ms + static_cast<double>(offset) : t_ms;
  event_timing(s, f, frame, t_ms, now, payload);
  if (!s.first_event_ms) s.first_event_ms = now.gen_ms;
  if (!s.first_gen_ms) s.first_gen_ms = now.gen_ms;
  s.last_gen_ms = now.gen_ms;
  ++s.gen_events;
  s.open = true;
  s.cur = std::move(now);
  if (!s.event_object_ids.empty()) s.event_object_ids.clear();
  if (!f.segment) {
    s.cur.first_payload = std::move(s.spare_payload);  // (its storage, without an allocation per event)
    s.cur.first_payload.assign(payload.begin(), payload.end());
  }
  s.cur.frame = frame;
  s.cur.reference = f.reference;
  s.cur.segmented = f.segment.has_value();
  s.cur.total = f.segments.value_or(0);
  s.cur.first_segment = f.segment.value_or(0);
  if (s.cur.segmented) ++sum.segmented_events;
}

void Judge::Impl::close_event(Station& s) {
  Event& ev = s.cur;
  event_cadence(s);
  event_segments(s);
  // (sorted: a reference time that goes back is a finding, TIM-003, not a reason to lose events)
  if (s.event_times.empty() || s.event_times.back() <= ev.gen_ms)
    s.event_times.push_back(ev.gen_ms);  // (the usual case, without a search)
  else
    s.event_times.insert(std::upper_bound(s.event_times.begin(), s.event_times.end(), ev.gen_ms), ev.gen_ms);
  while (!s.event_times.empty() &&
         s.event_times.front() < ev.gen_ms - static_cast<double>(kObjectMemory + rules::kGenCpmMax_ms))
    s.event_times.pop_front();
  if (++s.events_since_prune >= 64) {
    s.events_since_prune = 0;
    std::erase_if(s.objects,
                  [&](auto& kv) { return kv.second.last_ms < ev.gen_ms - static_cast<double>(kObjectMemory); });
  }
  if (s.prev) s.spare_payload = std::move(s.prev->first_payload);
  s.prev = std::move(s.cur);
  s.open = false;
}

Report Judge::finish() {
  auto& I = *impl_;
  Report r;
  r.capture = I.capture;
  for (auto& [key, s] : I.stations) {
    if (!s.held.empty()) I.release(s);
    if (s.open) I.close_event(s);
    I.message_rate_at_end(s);
    auto sum = s.summary;
    sum.duration_s = (s.last_ms - s.first_ms) / 1000;
    if (s.intervals) sum.interval_mean_ms = s.interval_sum / static_cast<double>(s.intervals);
    if (s.version == 2)
      sum.cpm_containers_length = s.form_with && s.form_without ? "both"
                                  : s.form_with                 ? "with-extension-bit"
                                  : s.form_without              ? "without-extension-bit"
                                                                : "";
    if (s.version == 2 && s.any_v2) {
      if (I.opt.cdd)
        sum.cdd = *I.opt.cdd == Cdd::V2_4_1 ? "4.x" : "3.1";
      else if (s.first_cdd3 && s.first_cdd4)
        sum.cdd = "mixed";
      else if (s.first_cdd3 || s.first_cdd4)
        sum.cdd = s.first_cdd4 ? "4.x" : "3.1";
      else
        sum.cdd = sum.cdd_undetermined ? "undetermined" : "either";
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
        if (line.verdict != Verdict::Pass && line.count > 1)
          line.evidence += fmt(" (%llu such observations)", (unsigned long long)line.count);
        if (line.verdict == Verdict::Pass)
          line.evidence = fmt("%llu observation%s", (unsigned long long)line.count, line.count == 1 ? "" : "s");
      }
      r.verdicts.push_back(std::move(line));
    }
  }
  return r;
}

}  // namespace cpm::conform
