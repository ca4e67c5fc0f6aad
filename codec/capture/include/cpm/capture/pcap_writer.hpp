// Writing classic pcap files (not pcapng) into a buffer, a std::FILE* or a
// std::ostream owned by the caller. The byte order is always little-endian, so
// the output is the same on every host. No libpcap involved.
#pragma once
#include <cstdint>
#include <cstdio>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>

#include "cpm/capture/types.hpp"

namespace cpm::capture {

struct WriteStatus {
  std::string error;  ///< empty on success
  bool ok() const { return error.empty(); }
  explicit operator bool() const { return ok(); }
};

class PcapWriter {
 public:
  enum class Precision {
    Microseconds,  ///< magic 0xa1b2c3d4
    Nanoseconds,   ///< magic 0xa1b23c4d
  };
  struct Options {
    Precision precision = Precision::Nanoseconds;
    std::uint32_t linktype = 1;      ///< LINKTYPE_ETHERNET
    std::uint32_t snaplen = 262144;  ///< longer frames are cut (orig_len keeps the size)
  };

  /// Appends to `out` (not flushed or closed by the writer).
  explicit PcapWriter(std::FILE* out, Options options);
  explicit PcapWriter(std::FILE* out) : PcapWriter(out, Options{}) {}
  explicit PcapWriter(std::ostream& out, Options options);
  explicit PcapWriter(std::ostream& out) : PcapWriter(out, Options{}) {}
  /// Appends to `out`.
  explicit PcapWriter(Bytes& out, Options options);
  explicit PcapWriter(Bytes& out) : PcapWriter(out, Options{}) {}

  /// Writes the 24-byte file header unless already written. write() does this
  /// itself; call it directly for a capture without frames.
  WriteStatus write_header();
  /// Writes one record (and the file header first if needed); frames longer
  /// than the snap length are cut, orig_len keeps `original_length` (default:
  /// the frame's size). Fails, writing nothing, for times before 1970 or after
  /// 2106 (32-bit seconds); fails on I/O errors, after which the writer refuses
  /// all further writes (the sink may hold a partial record).
  WriteStatus write(Timestamp time, std::span<const std::uint8_t> frame,
                    std::optional<std::uint32_t> original_length = std::nullopt);
  /// Flushes a FILE* or ostream sink.
  WriteStatus flush();

  std::uint64_t frames_written() const { return frames_; }
  std::uint64_t bytes_written() const { return bytes_; }
  const Options& options() const { return options_; }

  /// The 24-byte pcap file header these options produce.
  static Bytes file_header(const Options& options);

 private:
  WriteStatus put(std::span<const std::uint8_t> data);
  std::FILE* file_ = nullptr;
  std::ostream* stream_ = nullptr;
  Bytes* buffer_ = nullptr;
  Options options_;
  bool header_written_ = false;
  std::string failed_;
  std::uint64_t frames_ = 0;
  std::uint64_t bytes_ = 0;
};

}  // namespace cpm::capture
