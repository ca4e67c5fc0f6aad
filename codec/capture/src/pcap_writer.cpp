// Classic pcap output (tcpdump.org file format): a 24-byte file header, then
// per frame a 16-byte record header and the captured bytes. Little-endian.
#include "cpm/capture/pcap_writer.hpp"

#include <cerrno>
#include <cstring>
#include <ostream>

namespace cpm::capture {

namespace {
void le32(Bytes& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
void le16(Bytes& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
}
}  // namespace

PcapWriter::PcapWriter(std::FILE* out, Options options) : file_(out), options_(options) {}
PcapWriter::PcapWriter(std::ostream& out, Options options) : stream_(&out), options_(options) {}
PcapWriter::PcapWriter(Bytes& out, Options options) : buffer_(&out), options_(options) {}

Bytes PcapWriter::file_header(const Options& options) {
  // magic 4 | version major 2 (2) | minor 2 (4) | thiszone 4 (0) | sigfigs 4 (0)
  // | snaplen 4 | linktype 4.
  Bytes h;
  le32(h, options.precision == Precision::Nanoseconds ? 0xa1b23c4d : 0xa1b2c3d4);
  le16(h, 2);
  le16(h, 4);
  le32(h, 0);
  le32(h, 0);
  le32(h, options.snaplen);
  le32(h, options.linktype);
  return h;
}

WriteStatus PcapWriter::put(std::span<const std::uint8_t> data) {
  if (!failed_.empty()) return {failed_};
  if (buffer_) {
    buffer_->insert(buffer_->end(), data.begin(), data.end());
  } else if (file_) {
    if (!data.empty() && std::fwrite(data.data(), 1, data.size(), file_) != data.size())
      failed_ = std::string("pcap writer: write failed: ") + std::strerror(errno);
  } else if (stream_) {
    stream_->write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(data.size()));
    if (!*stream_) failed_ = "pcap writer: write to stream failed";
  }
  if (!failed_.empty()) return {failed_};
  bytes_ += data.size();
  return {};
}

WriteStatus PcapWriter::write_header() {
  if (header_written_) return {failed_};
  WriteStatus s = put(file_header(options_));
  header_written_ = s.ok();
  return s;
}

WriteStatus PcapWriter::write(Timestamp time, std::span<const std::uint8_t> frame,
                              std::optional<std::uint32_t> original_length) {
  if (!failed_.empty()) return {failed_};
  if (time.seconds < 0 || time.seconds > 0xffffffffLL || time.nanoseconds >= 1'000'000'000u)
    return {"pcap writer: frame " + std::to_string(frames_ + 1) + ": time " + std::to_string(time.seconds) + "." +
            std::to_string(time.nanoseconds) +
            " does not fit a pcap record (unsigned 32-bit seconds, nanoseconds < 1e9)"};
  if (frame.size() > 0xffffffffu)
    return {"pcap writer: frame " + std::to_string(frames_ + 1) + " is longer than 2^32-1 bytes"};
  if (WriteStatus s = write_header(); !s) return s;
  const auto size = static_cast<std::uint32_t>(frame.size());
  const std::uint32_t captured = std::min(size, options_.snaplen);
  // ts_sec 4 | ts_usec or ts_nsec 4 | incl_len 4 | orig_len 4.
  Bytes record;
  record.reserve(16);
  le32(record, static_cast<std::uint32_t>(time.seconds));
  le32(record, options_.precision == Precision::Nanoseconds ? time.nanoseconds : time.nanoseconds / 1000);
  le32(record, captured);
  le32(record, std::max(original_length.value_or(size), captured));
  if (WriteStatus s = put(record); !s) return s;
  if (WriteStatus s = put(frame.first(captured)); !s) return s;
  ++frames_;
  return {};
}

WriteStatus PcapWriter::flush() {
  if (!failed_.empty()) return {failed_};
  if (file_ && std::fflush(file_) != 0) failed_ = std::string("pcap writer: flush failed: ") + std::strerror(errno);
  if (stream_ && !stream_->flush()) failed_ = "pcap writer: flush of stream failed";
  return {failed_};
}

}  // namespace cpm::capture
