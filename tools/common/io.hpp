// Input and output helpers shared by the command-line tools.
#pragma once
#include <cstdio>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace cpm::tools {

/// Exit statuses every tool uses.
inline constexpr int kOk = 0, kInvalid = 1, kUsage = 2;

/// The whole of a file, or of standard input for "-".
std::optional<std::string> read_all(const std::string& name, std::string& error);

/// The first bytes of a pcap (either byte order, µs or ns) or pcapng file.
bool is_capture_magic(std::span<const unsigned char> head);

/// Standard input as a FILE* that first yields `prefix` (bytes already read
/// from it to tell the input's kind), then the rest of stdin. For handing a
/// capture on a pipe to libpcap without reading it all into memory.
std::FILE* stdin_with_prefix(std::string prefix);

/// A file that appears under its name only when complete: written to a
/// temporary file beside it, renamed over `path` by commit(); removed if
/// commit() is never reached, so a failed run leaves no partial output.
class AtomicFile {
 public:
  AtomicFile() = default;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();
  bool open(const std::string& path, std::string& error);
  std::FILE* file() const { return file_; }
  bool commit(std::string& error);

 private:
  std::string path_, temp_;
  std::FILE* file_ = nullptr;
};

}  // namespace cpm::tools
