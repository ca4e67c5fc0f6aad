// CaptureReader over libpcap's savefile reader (pcap and pcapng).
#include "cpm/capture/capture_reader.hpp"

#include <pcap/pcap.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace cpm::capture {

bool is_capture_magic(std::span<const unsigned char> h) {
  if (h.size() < 4) return false;
  auto m = [&](unsigned a, unsigned b, unsigned c, unsigned d) {
    return h[0] == a && h[1] == b && h[2] == c && h[3] == d;
  };
  return m(0xd4, 0xc3, 0xb2, 0xa1) || m(0xa1, 0xb2, 0xc3, 0xd4) ||  // pcap, microseconds
         m(0x4d, 0x3c, 0xb2, 0xa1) || m(0xa1, 0xb2, 0x3c, 0x4d) ||  // pcap, nanoseconds
         m(0x0a, 0x0d, 0x0d, 0x0a);                                 // pcapng section header block
}

namespace {
struct PcapClose {
  void operator()(pcap_t* p) const { pcap_close(p); }  // closes the FILE* too (not stdin)
};
}  // namespace

struct CaptureReader::Impl {
  std::unique_ptr<pcap_t, PcapClose> pcap;
  std::optional<std::uint64_t> size;
  std::optional<std::string> error;
  std::uint64_t frames = 0;
  std::uint64_t estimate = 24;  // pcap file header; + 16 + caplen per record
  bool done = false;
};

CaptureReader::CaptureReader(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
CaptureReader::CaptureReader(CaptureReader&&) noexcept = default;
CaptureReader& CaptureReader::operator=(CaptureReader&&) noexcept = default;
CaptureReader::~CaptureReader() = default;

CaptureOpenResult CaptureReader::open(const std::string& path) {
  CaptureOpenResult result;
  const bool is_stdin = path == "-";
  const std::string name = is_stdin ? std::string("standard input") : path;
  std::FILE* file = is_stdin ? stdin : std::fopen(path.c_str(), "rb");
  if (!file) {
    result.error = name + ": cannot open capture: " + std::strerror(errno);
    return result;
  }
  if (is_stdin) return open_stream(file, name, false);
  // libpcap reads a record with two freads: with stdio's 4 KiB buffer, a read(2) per 4 KiB
  // of capture. (Only on a stream nothing has read from yet, so not on stdin.)
  std::setvbuf(file, nullptr, _IOFBF, std::size_t{1} << 18);
  return open_stream(file, name, true);
}

CaptureOpenResult CaptureReader::open(std::FILE* file, const std::string& name) {
  if (!file) {
    CaptureOpenResult result;
    result.error = name + ": cannot open capture";
    return result;
  }
  return open_stream(file, name, true);
}

CaptureOpenResult CaptureReader::open_stream(std::FILE* file, const std::string& name, bool close_on_failure) {
  CaptureOpenResult result;
  auto impl = std::make_unique<Impl>();
  struct stat st {};
  if (fstat(fileno(file), &st) == 0 && S_ISREG(st.st_mode)) impl->size = static_cast<std::uint64_t>(st.st_size);
  char errbuf[PCAP_ERRBUF_SIZE] = {};
  // Nanosecond precision: libpcap scales pcap (us or ns) and pcapng
  // (if_tsresol) timestamps to it.
  pcap_t* p = pcap_fopen_offline_with_tstamp_precision(file, PCAP_TSTAMP_PRECISION_NANO, errbuf);
  if (!p) {
    if (close_on_failure) std::fclose(file);  // libpcap leaves it open on failure
    result.error = name + ": cannot open capture: " + errbuf;
    return result;
  }
  impl->pcap.reset(p);
  // libpcap sizes its frame buffer from each record's claimed length, up to
  // the link type's maximum: 128 MiB for D-Bus, 8 MiB for EBHSCR, 256 KiB for
  // the rest. A few hundred bytes of a D-Bus "capture" would make it allocate
  // 128 MiB before finding the file short, and neither carries ITS packets.
  // (libpcap 1.10 gives all of a pcapng's interfaces the first one's type.)
  const int linktype = pcap_datalink(p);
  if (linktype == DLT_DBUS || linktype == DLT_EBHSCR) {
    result.error = name + ": cannot open capture: link type " + std::to_string(linktype) + " (" +
                   (linktype == DLT_DBUS ? "D-Bus" : "EBHSCR") +
                   ") carries no ITS packets, and its frames may claim up to " + (linktype == DLT_DBUS ? "128" : "8") +
                   " MiB each";
    return result;  // impl's pcap_t closes the file
  }
  result.reader.emplace(CaptureReader(std::move(impl)));
  return result;
}

std::optional<Frame> CaptureReader::next() {
  Impl& m = *impl_;
  if (m.done) return std::nullopt;
  pcap_pkthdr* header = nullptr;
  const u_char* data = nullptr;
  const int rc = pcap_next_ex(m.pcap.get(), &header, &data);
  if (rc == 1) {
    Frame f;
    f.number = ++m.frames;
    f.time = {static_cast<std::int64_t>(header->ts.tv_sec),
              static_cast<std::uint32_t>(header->ts.tv_usec)};  // nanoseconds, see open()
    f.linktype = pcap_datalink(m.pcap.get());
    f.caplen = header->caplen;
    f.len = header->len;
    f.bytes = {data, header->caplen};
    m.estimate += 16 + header->caplen;
    return f;
  }
  m.done = true;
  if (rc != PCAP_ERROR_BREAK)  // -2: end of file; -1 (or anything else): damaged
    m.error = "frame " + std::to_string(m.frames + 1) + ": " +
              (rc == PCAP_ERROR ? std::string(pcap_geterr(m.pcap.get())) : "libpcap returned " + std::to_string(rc));
  return std::nullopt;
}

const std::optional<std::string>& CaptureReader::error() const { return impl_->error; }
int CaptureReader::linktype() const { return pcap_datalink(impl_->pcap.get()); }
std::uint32_t CaptureReader::snaplen() const { return static_cast<std::uint32_t>(pcap_snapshot(impl_->pcap.get())); }
std::uint64_t CaptureReader::frames_read() const { return impl_->frames; }

std::uint64_t CaptureReader::bytes_read() const {
  if (std::FILE* f = pcap_file(impl_->pcap.get())) {
    const off_t pos = ftello(f);
    if (pos >= 0) return static_cast<std::uint64_t>(pos);
  }
  return impl_->estimate;
}

std::optional<std::uint64_t> CaptureReader::size() const { return impl_->size; }

}  // namespace cpm::capture
