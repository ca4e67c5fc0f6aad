// fuzz_capture: the capture path of cpm-dump. An input that starts like a
// pcap/pcapng file is read as one (libpcap, then every frame); anything else
// is one frame whose first byte picks the link type. Every CPM found is
// decoded and checked like fuzz_decode's.
#include <cstdint>
#include <cstdio>

#include "check.hpp"
#include "cpm/capture/capture_reader.hpp"
#include "cpm/capture/its_packet.hpp"

namespace {
void packet(int linktype, std::span<const std::uint8_t> frame) {
  auto p = cpm::capture::parse_its_packet(linktype, frame, cpm::capture::Filter{.btp_port = std::nullopt});
  if (p.status == cpm::capture::ItsPacketResult::Status::Packet) {
    const auto& payload = p.packet->payload;
    if (payload.data() < frame.data() || payload.data() + payload.size() > frame.data() + frame.size())
      cpm::fuzz::finding("payload outside the frame");
    auto d = cpm::decode(payload);
    if (d) cpm::fuzz::check_reencodes(d);
  } else if (p.message.empty()) {
    cpm::fuzz::finding("a refused packet without a reason");
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static constexpr int kLinktypes[] = {1, 105, 113, 127, 147, 276};
  if (cpm::capture::is_capture_magic({data, size})) {
    std::FILE* f = fmemopen(const_cast<std::uint8_t*>(data), size, "rb");
    if (!f) return 0;
    auto opened = cpm::capture::CaptureReader::open(f, "fuzz");
    if (!opened) return 0;  // open() closed the stream
    std::uint64_t n = 0;
    while (auto frame = opened.reader->next()) {
      if (frame->number != ++n) cpm::fuzz::finding("frame numbers out of order");
      packet(frame->linktype, frame->bytes);
    }
    return 0;
  }
  if (size == 0) return 0;
  packet(kLinktypes[data[0] % 6], {data + 1, size - 1});
  return 0;
}
