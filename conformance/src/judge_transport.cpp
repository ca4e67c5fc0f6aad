// Transport (CPMn-TRN-*): BTP-B port 2009 and GeoNetworking single-hop broadcast.
#include "judge_impl.hpp"

namespace cpm::conform {

using namespace judging;
using namespace limits;

void Judge::Impl::transport(Station& s, const capture::ItsPacket& pkt, std::uint64_t frame) {
  if (!pkt.btp)
    s.tally[TRN001].see(Verdict::Inconc, frame, [&] {
      return fmt("frame %llu: a bare ITS PDU: the capture shows no BTP header", (unsigned long long)frame);
    });
  else if (pkt.btp->type != capture::BtpType::B)
    s.tally[TRN001].see(Verdict::Fail, frame, [&] {
      return fmt("frame %llu: BTP-A, destination port %u", (unsigned long long)frame, pkt.btp->destination_port);
    });
  else if (pkt.btp->destination_port != 2009)
    s.tally[TRN001].see(Verdict::Fail, frame, [&] {
      return fmt("frame %llu: BTP-B destination port %u, not 2009", (unsigned long long)frame,
                 pkt.btp->destination_port);
    });
  else
    s.tally[TRN001].see(Verdict::Pass, frame, [] { return std::string(); });
  if (!pkt.gn)
    s.tally[TRN002].see(Verdict::Inconc, frame, [&] {
      return fmt("frame %llu: no GeoNetworking header in the capture", (unsigned long long)frame);
    });
  else if (pkt.gn->header_type != capture::HeaderType::TopologicallyScopedBroadcast || pkt.gn->header_subtype != 0)
    s.tally[TRN002].see(Verdict::Fail, frame, [&] {
      return fmt("frame %llu: GeoNetworking %s, not SHB", (unsigned long long)frame, pkt.gn->header_name().c_str());
    });
  else
    s.tally[TRN002].see(Verdict::Pass, frame, [] { return std::string(); });
  // TRN-003: packet lifetime and traffic class
  if (!pkt.gn)
    s.tally[TRN003].see(Verdict::Inconc, frame, [&] {
      return fmt("frame %llu: no GeoNetworking header in the capture", (unsigned long long)frame);
    });
  else if (pkt.gn->lifetime_ms() > static_cast<std::uint32_t>(rules::kPacketLifetime_ms))
    s.tally[TRN003].see(Verdict::Warn, frame, [&] {
      return fmt("frame %llu: GeoNetworking lifetime %u ms, above %lld ms (a CPM is stale after it)",
                 (unsigned long long)frame, pkt.gn->lifetime_ms(), (long long)rules::kPacketLifetime_ms);
    });
  else if ((pkt.gn->traffic_class & 0x3f) != rules::kTrafficClassId)
    s.tally[TRN003].see(Verdict::Warn, frame, [&] {
      return fmt("frame %llu: traffic class %u, not DP%d", (unsigned long long)frame, pkt.gn->traffic_class & 0x3f,
                 rules::kTrafficClassId);
    });
  else
    s.tally[TRN003].see(Verdict::Pass, frame, [] { return std::string(); });
}

}  // namespace cpm::conform
