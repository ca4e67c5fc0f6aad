// CaptureReader over libpcap's savefile reader (pcap and pcapng). libpcap opens every capture
// (its header checks, link types and messages); the records of a classic pcap file in a regular
// file are then read here, from one buffer (Records), with libpcap's checks and messages.
#include "cpm/capture/capture_reader.hpp"

#include <pcap/pcap.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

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

// The records of a pcap 2.4 file in a regular file, read from the stream libpcap opened (just
// after the file header) through one buffer: libpcap reads each record with two freads, whose cost was a
// tenth of cpm-conform's time. The checks, the cut to the snapshot length and the messages
// are those of libpcap 1.10's savefile reader (sf-pcap.c), for the link types whose
// records it passes on untouched (no pseudo-header to swap) and whose maximum record is
// 256 KiB; every other capture is read by libpcap (tests OwnRecords.*: both read alike).
namespace {
struct Records {
  static constexpr std::uint32_t kMaxCaplen = 262144;  // libpcap's MAXIMUM_SNAPLEN
  bool swapped = false;
  bool micro = false;          // microsecond time stamps, scaled to nanoseconds as libpcap does
  std::uint32_t snapshot = 0;  // pcap_snapshot(): the file header's, as libpcap took it
  std::vector<std::uint8_t> buffer = std::vector<std::uint8_t>(std::size_t{1} << 19);  // > 16 + kMaxCaplen
  std::size_t begin = 0, end = 0;  // the bytes read and not yet used
  std::uint64_t position = 0;      // in the file, of buffer[begin]

  // At least `need` bytes from `begin` unless the file ends first (or a read fails: errno set).
  std::size_t fill(std::FILE* file, std::size_t need) {
    if (end - begin >= need) return end - begin;
    std::memmove(buffer.data(), buffer.data() + begin, end - begin);
    end -= begin;
    begin = 0;
    end += std::fread(buffer.data() + end, 1, buffer.size() - end, file);
    return end;
  }
};

bool reads_records_itself(int linktype) {
  return linktype == DLT_EN10MB || linktype == DLT_IEEE802_11 || linktype == DLT_IEEE802_11_RADIO ||
         linktype == DLT_USER0;
}
}  // namespace

struct CaptureReader::Impl {
  std::unique_ptr<pcap_t, PcapClose> pcap;
  std::optional<std::uint64_t> size;
  std::optional<std::string> error;
  std::uint64_t frames = 0;
  std::uint64_t estimate = 24;  // pcap file header; + 16 + caplen per record
  bool done = false;
  std::optional<Records> records;  // set: the records are read here, not by libpcap

  std::optional<Frame> next_record();
  // Ends the reading at damage: "frame N: " and what libpcap (or next_record) found.
  std::nullopt_t fail(const std::string& what) {
    done = true;
    error = "frame " + std::to_string(frames + 1) + ": " + what;
    return std::nullopt;
  }
};

std::optional<Frame> CaptureReader::Impl::next_record() {
  Records& r = *records;
  std::FILE* file = pcap_file(pcap.get());
  auto read_error = [&] { return fail(std::string("error reading dump file: ") + std::strerror(errno)); };
  std::size_t have = r.fill(file, 16);
  if (have < 16) {
    if (std::ferror(file)) return read_error();
    if (have == 0) {
      done = true;
      return std::nullopt;
    }
    return fail("truncated dump file; tried to read 16 header bytes, only got " + std::to_string(have));
  }
  std::uint32_t h[4];  // seconds, subseconds, caplen, len
  std::memcpy(h, r.buffer.data() + r.begin, sizeof h);
  if (r.swapped)
    for (auto& v : h) v = __builtin_bswap32(v);
  const std::uint32_t caplen = h[2];
  if (caplen > Records::kMaxCaplen)  // (libpcap prints its snapshot length as an int)
    return fail("invalid packet capture length " + std::to_string(caplen) +
                (caplen > r.snapshot ? ", bigger than snaplen of " + std::to_string(static_cast<int>(r.snapshot))
                                     : ", bigger than maximum of " + std::to_string(Records::kMaxCaplen)));
  have = r.fill(file, 16 + std::size_t{caplen}) - 16;
  if (have < caplen) {
    if (std::ferror(file)) return read_error();
    // A record longer than the snapshot length is cut to it; libpcap reads the snapshot first.
    const std::uint32_t tried = caplen > r.snapshot && have < r.snapshot ? r.snapshot : caplen;
    return fail("truncated dump file; tried to read " + std::to_string(tried) + " captured bytes, only got " +
                std::to_string(have));
  }
  Frame f;
  f.number = ++frames;
  // As libpcap 1.10 has them: the seconds signed when in this host's byte order, unsigned when
  // swapped (its SWAPLONG gives an unsigned value); microseconds times 1000, in 32 bits.
  const std::int64_t seconds = r.swapped ? std::int64_t{h[0]} : std::int64_t{static_cast<std::int32_t>(h[0])};
  f.time = {seconds, r.micro ? h[1] * 1000u : h[1]};
  f.linktype = pcap_datalink(pcap.get());
  f.caplen = std::min(caplen, r.snapshot);
  f.len = h[3];
  f.bytes = {r.buffer.data() + r.begin + 16, f.caplen};
  r.begin += 16 + std::size_t{caplen};
  r.position += 16 + std::uint64_t{caplen};
  return f;
}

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
  // A pcap 2.4 file in a regular file: its records are read here (Records). Its magic, for the
  // time stamps' precision, is read without moving the stream: 24 octets before where libpcap
  // left it.
  const off_t after_header = impl->size ? ftello(file) : -1;
  unsigned char magic[4];
  if (after_header >= 24 && pcap_major_version(p) == 2 && pcap_minor_version(p) == 4 &&
      reads_records_itself(linktype) &&
      ::pread(fileno(file), magic, sizeof magic, after_header - 24) == static_cast<ssize_t>(sizeof magic)) {
    auto is = [&](std::uint32_t big_endian) {  // the magic, in either byte order
      const std::uint32_t read =
          std::uint32_t{magic[0]} << 24 | std::uint32_t{magic[1]} << 16 | std::uint32_t{magic[2]} << 8 | magic[3];
      return read == big_endian || read == __builtin_bswap32(big_endian);
    };
    const bool micro = is(0xa1b2c3d4), nano = is(0xa1b23c4d);
    if (micro || nano) {
      Records& r = impl->records.emplace();
      r.swapped = pcap_is_swapped(p) == 1;
      r.micro = micro;
      r.snapshot = static_cast<std::uint32_t>(pcap_snapshot(p));
      r.position = static_cast<std::uint64_t>(after_header);
    }
  }
  result.reader.emplace(CaptureReader(std::move(impl)));
  return result;
}

std::optional<Frame> CaptureReader::next() {
  Impl& m = *impl_;
  if (m.done) return std::nullopt;
  if (m.records) return m.next_record();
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
  if (rc == PCAP_ERROR_BREAK) {  // -2: end of file; -1 (or anything else): damaged
    m.done = true;
    return std::nullopt;
  }
  return m.fail(rc == PCAP_ERROR ? std::string(pcap_geterr(m.pcap.get())) : "libpcap returned " + std::to_string(rc));
}

const std::optional<std::string>& CaptureReader::error() const { return impl_->error; }
int CaptureReader::linktype() const { return pcap_datalink(impl_->pcap.get()); }
std::uint32_t CaptureReader::snaplen() const { return static_cast<std::uint32_t>(pcap_snapshot(impl_->pcap.get())); }
std::uint64_t CaptureReader::frames_read() const { return impl_->frames; }

std::uint64_t CaptureReader::bytes_read() const {
  if (impl_->records) return impl_->records->position;
  if (std::FILE* f = pcap_file(impl_->pcap.get())) {
    const off_t pos = ftello(f);
    if (pos >= 0) return static_cast<std::uint64_t>(pos);
  }
  return impl_->estimate;
}

std::optional<std::uint64_t> CaptureReader::size() const { return impl_->size; }

}  // namespace cpm::capture
