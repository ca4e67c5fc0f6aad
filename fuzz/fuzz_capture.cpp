// fuzz_capture: the capture path of cpm-dump. An input that starts like a
// pcap/pcapng file is read as one (libpcap, then every frame); anything else
// is one frame whose first byte picks the link type. Every CPM found is
// decoded and checked like fuzz_decode's. A capture is read twice: from a stream
// over memory (libpcap reads the records) and from a file (CaptureReader reads a
// pcap file's records itself): both must give the same frames and the same end.
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <tuple>
#include <vector>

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

struct Reading {
  bool opened = false;
  std::vector<std::tuple<std::uint64_t, cpm::capture::Timestamp, int, std::uint32_t, std::uint32_t,
                         std::vector<std::uint8_t>, std::uint64_t>>
      frames;
  std::optional<std::string> error;
};

// Every frame of the capture in `f` (the reader closes it), each through `packet` if `check`.
Reading read(std::FILE* f, bool check) {
  Reading r;
  if (!f) return r;
  auto opened = cpm::capture::CaptureReader::open(f, "fuzz");
  if (!opened) return r;  // open() closed the stream
  r.opened = true;
  std::uint64_t n = 0;
  while (auto frame = opened.reader->next()) {
    if (frame->number != ++n) cpm::fuzz::finding("frame numbers out of order");
    if (check) packet(frame->linktype, frame->bytes);
    r.frames.emplace_back(frame->number, frame->time, frame->linktype, frame->caplen, frame->len,
                          std::vector<std::uint8_t>(frame->bytes.begin(), frame->bytes.end()),
                          opened.reader->bytes_read());
  }
  r.error = opened.reader->error();
  return r;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static constexpr int kLinktypes[] = {1, 105, 113, 127, 147, 276};
  if (cpm::capture::is_capture_magic({data, size})) {
    const Reading stream = read(fmemopen(const_cast<std::uint8_t*>(data), size, "rb"), true);
    static const int file = memfd_create("fuzz_capture", 0);  // a regular file, in memory
    if (file < 0 || ftruncate(file, 0) != 0 || pwrite(file, data, size, 0) != static_cast<ssize_t>(size) ||
        lseek(file, 0, SEEK_SET) != 0)
      cpm::fuzz::finding("no file for the capture");
    const int copy = dup(file);
    std::FILE* f = copy < 0 ? nullptr : fdopen(copy, "rb");
    if (!f) cpm::fuzz::finding("no stream over the capture's file");
    const Reading from_file = read(f, false);
    if (from_file.opened != stream.opened || from_file.frames != stream.frames || from_file.error != stream.error)
      cpm::fuzz::finding("a capture read from a file gives other frames than from a stream (libpcap)");
    return 0;
  }
  if (size == 0) return 0;
  packet(kLinktypes[data[0] % 6], {data + 1, size - 1});
  return 0;
}
