// Segmentation (CPMn-SEG-*): message size against MTU_CPM, segment numbering, every segment of an
// event sent. SEG-004 (an object in two segments) is judged with the objects (judge_inclusion.cpp).
#include "judge_impl.hpp"

#include <algorithm>
#include <string>

namespace cpm::conform {

using namespace judging;
using namespace limits;

void Judge::Impl::message_size(Station& s, std::uint64_t frame, std::size_t size) {
  // SEG-003: size against MTU_CPM, which depends on the access layer: only the user can state it
  if (!opt.max_size)
    s.tally[SEG003].see(Verdict::Inconc, frame, [] {
      return std::string(
          "no --max-size given: MTU_CPM depends on the access layer (the 1100 octets TR 103 562 simulates with are no "
          "limit); the station summary gives the largest message");
    });
  else if (size > *opt.max_size)
    s.tally[SEG003].see(Verdict::Fail, frame, [&] {
      return fmt("frame %llu: %zu octets, above the given MTU_CPM of %zu", (unsigned long long)frame, size,
                 *opt.max_size);
    });
  else
    s.tally[SEG003].see(Verdict::Pass, frame, [] { return std::string(); });
}

void Judge::Impl::segment_numbering(Station& s, const MessageFacts& f, std::uint64_t frame, bool same_event) {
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
        return fmt("frame %llu: total %lld, but %lld in the event's earlier segments (frame %llu)",
                   (unsigned long long)frame, (long long)total, (long long)ev.total, (unsigned long long)ev.frame);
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
}

void Judge::Impl::event_segments(Station& s) {
  Event& ev = s.cur;
  const std::uint64_t frame = ev.frame;
  auto at = [&](Tp tp, Verdict v, const std::string& what) {
    s.tally[tp].see(v, frame, [&] { return fmt("frame %llu: %s", (unsigned long long)frame, what.c_str()); });
  };
  if (ev.segmented) {
    // SEG-002: every segment
    std::string missing;
    for (std::int64_t i = 1; i <= std::min<std::int64_t>(ev.total, 64); ++i)
      if (!(ev.seen >> (i - 1) & 1)) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
    if (!missing.empty())
      at(SEG002, opt.lossy ? Verdict::Inconc : Verdict::Warn,
         fmt("segment(s) %s of %lld missing (reference time %lld): not sent, or sent on another channel or dropped "
             "by DCC",
             missing.c_str(), (long long)ev.total, (long long)ev.reference));
    else
      at(SEG002, Verdict::Pass, "");
  }
}

}  // namespace cpm::conform
