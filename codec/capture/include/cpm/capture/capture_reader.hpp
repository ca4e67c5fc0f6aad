// Reading pcap and pcapng captures frame by frame (libpcap underneath, not
// visible here). Streaming: memory use does not grow with the capture.
#pragma once
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "cpm/capture/types.hpp"

namespace cpm::capture {

/// One captured frame. `bytes` points into the reader's buffer and stays valid
/// until the next call of CaptureReader::next() (or the reader's destruction).
struct Frame {
  std::uint64_t number = 0;  ///< 1-based position in the capture
  Timestamp time;            ///< capture time, nanosecond resolution
  int linktype = 0;          ///< LINKTYPE_ of the capture (see types.hpp)
  std::uint32_t caplen = 0;  ///< bytes captured (== bytes.size())
  std::uint32_t len = 0;     ///< bytes on the wire (>= caplen when the snap length cut it)
  std::span<const std::uint8_t> bytes;
};

/// Whether `head` starts like a capture: pcap (either byte order, µs or ns) or pcapng.
bool is_capture_magic(std::span<const unsigned char> head);

struct CaptureOpenResult;

class CaptureReader {
 public:
  /// Opens a pcap or pcapng file; "-" reads standard input. Never throws for a
  /// missing, unreadable or malformed file: the result then holds the message.
  static CaptureOpenResult open(const std::string& path);
  /// The same for a stream opened by the caller (e.g. stdin with bytes put
  /// back after sniffing the format); the reader takes ownership and closes it.
  /// `name` labels the messages.
  static CaptureOpenResult open(std::FILE* file, const std::string& name);

  CaptureReader(CaptureReader&&) noexcept;
  CaptureReader& operator=(CaptureReader&&) noexcept;
  ~CaptureReader();

  /// The next frame, or nullopt at the end. The end is either clean (error()
  /// stays empty) or a damaged capture (error() says what libpcap found, e.g.
  /// "frame 3: truncated dump file; tried to read 120 captured bytes, only got
  /// 45"); every complete frame before the damage has been returned.
  std::optional<Frame> next();

  /// Set once next() has stopped at a truncated or corrupt capture.
  const std::optional<std::string>& error() const;

  /// The capture's link type (pcapng: that of its interfaces; libpcap refuses
  /// pcapng files whose interfaces differ).
  int linktype() const;
  /// The capture's snapshot length.
  std::uint32_t snaplen() const;
  /// Frames returned so far.
  std::uint64_t frames_read() const;

  /// Position in the input, for a progress display: exact for regular files;
  /// for pipes (no file position) an estimate counting the pcap record headers
  /// and the captured bytes.
  std::uint64_t bytes_read() const;
  /// Size of the input when it is a regular file; nullopt for stdin pipes etc.
  std::optional<std::uint64_t> size() const;

 private:
  struct Impl;
  explicit CaptureReader(std::unique_ptr<Impl> impl);
  static CaptureOpenResult open_stream(std::FILE* file, const std::string& name, bool close_on_failure);
  std::unique_ptr<Impl> impl_;
};

struct CaptureOpenResult {
  std::optional<CaptureReader> reader;  ///< set exactly when `error` is empty
  std::string error;                    ///< e.g. "x.pcap: cannot open capture: unknown file format"
  explicit operator bool() const { return reader.has_value(); }
};

}  // namespace cpm::capture
