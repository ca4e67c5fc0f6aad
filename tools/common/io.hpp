// Input and output helpers shared by the command-line tools.
#pragma once
#include <cstddef>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

namespace cpm::tools {

/// Exit statuses every tool uses.
inline constexpr int kOk = 0, kInvalid = 1, kUsage = 2;

/// The most read_all() takes in by default: an endless input (/dev/zero) is an error, not a
/// machine out of memory.
inline constexpr std::size_t kMaxInput = std::size_t{1} << 30;

/// How long an input FIFO may wait for a writer (and an output FIFO for a reader) before the
/// tools give up instead of hanging.
inline constexpr int kFifoWaitSeconds = 5;

/// A closed pipe or a file size limit become write errors (EPIPE, EFBIG) that the tools
/// report, instead of a death by SIGPIPE or a core dump by SIGXFSZ. Call first in main()
/// (programs it starts, such as gnuplot, inherit the ignored signals).
void ignore_output_signals();

/// Opens an input file ("-": standard input, descriptor 0, taken as it is). A regular file or a
/// character device is read as it is; a FIFO is read like a pipe once a writer has it open (it
/// waits up to kFifoWaitSeconds for one, then refuses it rather than hanging). A directory, a
/// block device or a socket is refused. Returns the descriptor, or -1 with `error` the reason
/// (without the name: "is a directory", "cannot open: No such file or directory"); `head` gets
/// the bytes already read from it (telling whether a FIFO has a writer may read some).
int open_input(const std::string& name, std::string& head, std::string& error);

/// Appends the rest of `fd` to `data`. False with `error` on a read error, or when `data`
/// would grow beyond `max` bytes or out of memory.
bool read_rest(int fd, std::string& data, std::size_t max, std::string& error);

/// The whole of a file, or of standard input for "-" (open_input, then read_rest).
std::optional<std::string> read_all(const std::string& name, std::string& error, std::size_t max = kMaxInput);

/// A FILE* over a descriptor from open_input() that first yields `head` (the bytes already
/// read from it), then the rest; closing it closes fd. For libpcap.
std::FILE* input_file(int fd, std::string head);

/// Standard input as a FILE* that first yields `prefix` (bytes already read
/// from it to tell the input's kind), then the rest of stdin. For handing a
/// capture on a pipe to libpcap without reading it all into memory.
std::FILE* stdin_with_prefix(std::string prefix);

/// Whether a bare input is hex text rather than UPER: only hex digits and white space, and at least
/// one digit (a CPM starts with protocolVersion 1 or 2, never an ASCII hex digit).
bool is_hex_text(std::string_view data);

/// Writes `data` to standard output and flushes it. False on failure, with `error` the reason
/// ("standard output: No space left on device"), or empty when the reader has gone away (EPIPE:
/// `tool ... | head`), which the tools take as a request to stop: no message, exit status 2.
bool write_stdout(std::string_view data, std::string& error);

/// A file that appears under its name only when complete: written to a
/// temporary file beside it, renamed over `path` by commit(); removed if
/// commit() is never reached, so a failed run leaves no partial output.
/// An existing path that is not a regular file (a symlink, a character device
/// such as /dev/null or /dev/full, a FIFO, /dev/stdout) is opened and written in
/// place, as a shell's > does: a rename would replace the link or put a file in
/// the device's place. A directory is refused.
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
