// cpm-dump: decode CPMs (v1 or v2, detected) from bare UPER, hex text or
// pcap/pcapng captures and print them (JER, XER, text) or re-encode them (UPER,
// hex). Exit status: 0 everything decoded (warnings on stderr); 1 invalid input
// (an error naming the frame and field on stderr; every good frame is still
// printed); 2 usage or I/O error.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <array>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "cli.hpp"
#include "cpm/capture/capture_reader.hpp"
#include "cpm/capture/its_packet.hpp"
#include "cpm/codec.hpp"
#include "cpm/hex.hpp"
#include "cpm/jer.hpp"
#include "cpm/text.hpp"
#include "cpm/xer.hpp"
#include "io.hpp"

namespace {

using namespace cpm::tools;

struct Options {
  std::string format = "jer";
  bool strict = false;
  bool lenient = false;
  std::string form = "without-extension-bit";
  std::string cdd = "auto";
  std::string btp_port = "2009";
  std::string progress = "auto";
  std::vector<std::string> files;
};

// stdout through one large buffer: a long capture prints millions of lines.
// Once a write fails (error: why; empty for a closed pipe) the dump stops.
class Out {
 public:
  std::string buf;
  bool failed = false;
  std::string error;
  void flush_if_full() {
    if (buf.size() >= (1u << 20)) flush();
  }
  void flush() {
    if (!failed && !buf.empty() && !write_stdout(buf, error)) failed = true;
    buf.clear();
  }
};

// A bare message (or its hex) is never near this; more is an endless device such as /dev/zero.
constexpr std::size_t kMaxMessageInput = std::size_t{64} << 20;

class Dumper {
 public:
  Dumper(const Options& o, Out& out) : opt_(o), out_(out) {
    dopt_.strict = o.strict;
    if (o.cdd != "auto") dopt_.cdd = o.cdd == "2.4.1" ? cpm::Cdd::V2_4_1 : cpm::Cdd::V2_1_1;
    eopt_.cpm_containers_length = o.form == "with-extension-bit" ? cpm::CpmContainersLength::WithExtensionBit
                                                                 : cpm::CpmContainersLength::WithoutExtensionBit;
    if (o.btp_port == "any")
      filter_.btp_port.reset();
    else
      filter_.btp_port = static_cast<std::uint16_t>(std::stoul(o.btp_port));
    progress_ = o.progress == "always" || (o.progress == "auto" && ::isatty(2));
  }

  int status = kOk;

  void file(const std::string& name) {
    if (out_.failed) return;  // standard output is gone: stop
    const std::string label = name == "-" ? "<stdin>" : name;
    // Tell a capture from a message by its first bytes; every input is read only once
    // (stdin, a FIFO), and from one descriptor.
    std::string head, err;
    const int fd = open_input(name, head, err);
    if (fd < 0) return problem(kUsage, label + ": " + err);
    // read(2), not fread(stdin): stdio would buffer more than these 4 bytes,
    // and the capture reader continues from the descriptor.
    std::size_t got = head.size();
    head.resize(std::max<std::size_t>(got, 4));
    while (got < 4) {
      ssize_t n = ::read(fd, head.data() + got, 4 - got);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) err = std::string("read error: ") + std::strerror(errno);
      if (n <= 0) break;
      got += static_cast<std::size_t>(n);
    }
    head.resize(got);
    if (err.empty() &&
        cpm::capture::is_capture_magic({reinterpret_cast<const unsigned char*>(head.data()), head.size()})) {
      capture(name, label, head, fd);
      return;
    }
    std::string data = std::move(head);
    if (err.empty()) read_rest(fd, data, kMaxMessageInput, err);
    if (name != "-") ::close(fd);
    if (!err.empty()) {
      problem(kUsage, label + ": " + err);
      return;
    }
    message(label, data);
  }

 private:
  // What a finding names: the input, and in a capture the frame. Made into text only for a
  // finding: the frames of a long capture go by without it.
  struct Where {
    const std::string& label;
    std::uint64_t frame = 0;  // 0: a bare message
    std::string text() const { return frame ? label + ": frame " + std::to_string(frame) : label; }
  };

  // A message that decoded, with what the decoder says of it.
  struct Reading {
    const cpm::Message& message;
    std::optional<cpm::CpmContainersLength> cpm_containers_length;
    std::optional<cpm::CddReading> cdd;
    bool cdd_ambiguous = false;
  };

  const Options& opt_;
  Out& out_;
  cpm::DecodeOptions dopt_;
  cpm::EncodeOptions eopt_;
  cpm::capture::Filter filter_;
  bool progress_ = false;
  // One message for the whole run: decode() reuses its storage, so the frames of a capture,
  // which are of similar shape, are decoded without allocating. The same for re-encoding.
  cpm::Message message_;
  cpm::Bytes encoded_;

  void problem(int code, const std::string& text) {
    if (out_.failed) return;  // stopped: standard output is gone
    out_.flush();             // keep stdout and stderr in order on a terminal
    std::fflush(stdout);
    std::fprintf(stderr, "cpm-dump: %s\n", text.c_str());
    if (code == kUsage)
      status = kUsage;
    else if (status == kOk)
      status = kInvalid;
  }

  // One bare message: UPER bytes, or the same as hex text.
  void message(const std::string& label, const std::string& data) {
    const bool is_hex = is_hex_text(data);  // one bare message: UPER, or the same as hex text
    cpm::Bytes bytes;
    if (is_hex) {
      std::string err;
      auto b = cpm::from_hex(data, &err);
      if (!b) return problem(kUsage, label + ": " + err);
      bytes = std::move(*b);
    } else {
      bytes.assign(data.begin(), data.end());
    }
    decoded(bytes, label, Where{label}, nullptr);
  }

  struct FrameInfo {
    const cpm::capture::Frame* frame;
    const cpm::capture::ItsPacket* packet;
  };

  // One CPM of an input or frame: printed, or its error reported.
  void decoded(std::span<const std::uint8_t> bytes, const std::string& label, const Where& where, const FrameInfo* f) {
    auto r = cpm::decode(bytes, message_, dopt_);
    for (auto& w : r.warnings) problem_warning(where, w);
    if (r) {
      const Reading reading{message_, r.cpm_containers_length, r.cdd, r.cdd_ambiguous};
      return print(&reading, nullptr, label, f);
    }
    if (!opt_.lenient) return problem(kInvalid, where.text() + ": " + r.error->to_string());
    // --lenient: the whole message as far as its bits go, with every violation.
    auto l = cpm::decode_lenient(bytes, dopt_);
    if (l.valid()) {  // it failed only through --strict
      problem(kInvalid, where.text() + ": " + r.error->to_string());
    } else {
      for (auto& v : l.violations) problem(kInvalid, where.text() + ": " + v.to_string());
      if (l.stopped) problem(kInvalid, where.text() + ": reading stopped: " + l.stopped->to_string());
    }
    if (l.message || l.stopped) print(nullptr, &l, label, f);
  }

  void problem_warning(const Where& where, const cpm::Diagnostic& w) {
    if (out_.failed) return;
    out_.flush();
    std::fprintf(stderr, "cpm-dump: %s: %s\n", where.text().c_str(), w.to_string().c_str());
  }

  // A decoded message (`r`), or a lenient reading with violations (`l`).
  void print(const Reading* r, const cpm::LenientResult* l, const std::string& label, const FrameInfo* f) {
    std::string& o = out_.buf;
    const auto form = r ? r->cpm_containers_length : l->cpm_containers_length;
    const auto cdd = r ? r->cdd : l->cdd;
    // Names, value forms and re-encoding follow the dialect the message was read in.
    const cpm::Cdd names = cpm::names_of(cdd.value_or(cpm::CddReading::Either));
    auto jer = [&] {
      if (r)
        cpm::append_jer(o, r->message, names);
      else
        cpm::append_jer(o, *l);
    };
    if (opt_.format == "jer") {
      if (f) {
        append_frame_head(o, *f, form, cdd);
        jer();
        o += "}\n";
      } else {
        jer();
        o += '\n';
      }
    } else if (opt_.format == "xer" || opt_.format == "text") {
      std::string about = label;
      if (f) about += ": " + frame_summary(*f);
      const int v = r ? cpm::version_of(r->message) : (l->message ? cpm::version_of(*l->message) : 0);
      if (v) about += std::string(": CPM v") + (v == 1 ? "1 (ETSI TR 103 562)" : "2 (ETSI TS 103 324)");
      if (form) about += std::string(", cpmContainers length ") + cpm::to_string(*form);
      if (cdd) about += std::string(", CDD ") + cpm::to_string(*cdd) + (r && r->cdd_ambiguous ? " (ambiguous)" : "");
      if (l) {
        about += ", read leniently: " + std::to_string(l->violations.size()) +
                 (l->violations.size() == 1 ? " violation" : " violations");
        if (l->stopped) about += ", reading stopped at bit " + std::to_string(l->stopped->bit_offset);
      }
      if (opt_.format == "xer") {
        o += "<!-- " + about + " -->\n";
        o += cpm::to_xer(r->message, names);
      } else {
        o += "# " + about + "\n";
        if (r)
          cpm::append_text(o, r->message, 0, names);
        else
          cpm::append_text(o, *l, 0);
      }
    } else {
      if (l)
        return problem(kInvalid, label + ": not re-encoded (--format " + opt_.format + "): " +
                                     (l->stopped ? "reading stopped before its end"
                                                 : "it breaks its constraints (" +
                                                       std::to_string(l->violations.size()) + " violations)"));
      cpm::EncodeOptions eopt = eopt_;
      eopt.cdd = names;
      auto e = cpm::encode(r->message, encoded_, eopt);
      if (!e) return problem(kInvalid, label + ": re-encoding failed: " + e.error->to_string());
      if (opt_.format == "hex") {
        cpm::append_hex(o, encoded_);
        o += '\n';
      } else {
        o.append(reinterpret_cast<const char*>(encoded_.data()), encoded_.size());
      }
    }
    out_.flush_if_full();
  }

  // The frame's members of a JER line, up to "cpm": written into a local buffer (every part has a
  // bound), then appended at once.
  static void append_frame_head(std::string& o, const FrameInfo& f, std::optional<cpm::CpmContainersLength> form,
                                std::optional<cpm::CddReading> cdd) {
    std::array<char, 384> buf;
    char* p = buf.data();
    auto put = [&](std::string_view s) {
      std::memcpy(p, s.data(), s.size());
      p += s.size();
    };
    auto number = [&](auto x) { p = std::to_chars(p, p + 24, x).ptr; };
    put("{\"frame\":");
    number(f.frame->number);
    // A string, as tshark's frame.time_epoch: a JSON number read as a double loses the nanoseconds.
    put(",\"time\":\"");
    p = put_time(p, f.frame->time);
    put("\"");
    if (f.packet->gn) {
      put(",\"gnSource\":\"");
      p = put_gn_address(p, f.packet->gn->source.address);
      put("\",\"gnHeader\":\"");
      put(f.packet->gn->header_name());  // "SHB", ..., "HT<n>": a few characters
      put("\"");
    }
    if (f.packet->btp) {
      put(",\"btpPort\":");
      number(f.packet->btp->destination_port);
    }
    put(f.packet->is_signed ? ",\"signed\":true" : ",\"signed\":false");
    if (form) {
      put(",\"cpmContainersLength\":\"");
      put(cpm::to_string(*form));
      put("\"");
    }
    if (cdd) {
      put(",\"cdd\":\"");
      put(cpm::to_string(*cdd));
      put("\"");
    }
    put(",\"cpm\":");
    o.append(buf.data(), p);
  }

  // "<seconds>.<nanoseconds, 9 digits>" (as time_text()), at most 31 characters.
  static char* put_time(char* p, const cpm::capture::Timestamp& t) {
    p = std::to_chars(p, p + 21, static_cast<long long>(t.seconds)).ptr;
    *p++ = '.';
    std::uint32_t ns = t.nanoseconds;
    if (ns > 999'999'999u) return std::to_chars(p, p + 10, ns).ptr;  // (never: the reader's nanoseconds)
    for (int i = 8; i >= 0; --i, ns /= 10) p[i] = static_cast<char>('0' + ns % 10);
    return p + 9;
  }

  // GnAddress::to_string() ("<M>.<ST>.<reserved>.<MID as aa:bb:...>"), at most 29 characters.
  static char* put_gn_address(char* p, const cpm::capture::GnAddress& a) {
    constexpr const char* hex = "0123456789abcdef";
    *p++ = a.manual ? '1' : '0';
    *p++ = '.';
    p = std::to_chars(p, p + 3, unsigned{a.station_type}).ptr;
    *p++ = '.';
    p = std::to_chars(p, p + 5, unsigned{a.reserved}).ptr;
    for (std::size_t i = 0; i < a.mid.size(); ++i) {
      *p++ = i ? ':' : '.';
      *p++ = hex[a.mid[i] >> 4];
      *p++ = hex[a.mid[i] & 15];
    }
    return p;
  }

  static std::string time_text(const cpm::capture::Timestamp& t) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%lld.%09u", static_cast<long long>(t.seconds), t.nanoseconds);
    return buf;
  }

  static std::string frame_summary(const FrameInfo& f) {
    std::string s = "frame " + std::to_string(f.frame->number) + ", time " + time_text(f.frame->time);
    if (f.packet->gn) s += ", GN " + f.packet->gn->header_name() + " from " + f.packet->gn->source.address.to_string();
    if (f.packet->btp) s += ", BTP port " + std::to_string(f.packet->btp->destination_port);
    if (f.packet->is_signed) s += ", signed (signature not checked)";
    return s;
  }

  void capture(const std::string& name, const std::string& label, const std::string& head, int fd) {
    if (opt_.format == "uper") {
      if (name != "-") ::close(fd);
      return problem(kUsage,
                     label + ": --format uper writes one bare message; for a capture use hex, jer, xer or text");
    }
    auto opened = name == "-" ? cpm::capture::CaptureReader::open(stdin_with_prefix(head), "<stdin>")
                              : cpm::capture::CaptureReader::open(input_file(fd, head), name);
    if (!opened) return problem(kUsage, opened.error);
    auto& reader = *opened.reader;
    auto size = reader.size();
    auto last = std::chrono::steady_clock::now();
    bool shown = false;
    std::uint64_t cpms = 0;
    while (auto frame = reader.next()) {
      if (out_.failed) break;  // standard output is gone: stop reading
      auto p = cpm::capture::parse_its_packet(frame->linktype, frame->bytes, filter_);
      const Where where{label, frame->number};
      using S = cpm::capture::ItsPacketResult::Status;
      if (p.status == S::Error) {
        problem(kInvalid, where.text() + ": " + p.message);
      } else if (p.status == S::Packet) {
        ++cpms;
        FrameInfo info{&*frame, &*p.packet};
        decoded(p.packet->payload, label, where, &info);
      }
      if (progress_ && (frame->number & 1023) == 0) {
        auto now = std::chrono::steady_clock::now();
        if (now - last > std::chrono::milliseconds(250)) {
          last = now;
          shown = true;
          if (size && *size > 0)
            std::fprintf(stderr, "\rcpm-dump: %s: %3.0f %% (%llu frames, %llu CPMs)", label.c_str(),
                         100.0 * static_cast<double>(reader.bytes_read()) / static_cast<double>(*size),
                         static_cast<unsigned long long>(frame->number), static_cast<unsigned long long>(cpms));
          else
            std::fprintf(stderr, "\rcpm-dump: %s: %llu frames, %llu CPMs", label.c_str(),
                         static_cast<unsigned long long>(frame->number), static_cast<unsigned long long>(cpms));
        }
      }
    }
    if (progress_ && !out_.failed) {
      if (shown) std::fprintf(stderr, "\r\033[K");
      std::fprintf(stderr, "cpm-dump: %s: %llu frames, %llu CPMs\n", label.c_str(),
                   static_cast<unsigned long long>(reader.frames_read()), static_cast<unsigned long long>(cpms));
    }
    if (reader.error())
      problem(kInvalid,
              label + ": capture damaged after frame " + std::to_string(reader.frames_read()) + ": " + *reader.error());
  }
};

}  // namespace

int main(int argc, char** argv) {
  ignore_output_signals();
  CLI::App app{
      "Decode ETSI ITS Collective Perception Messages (CPM) and print or re-encode them.\n"
      "The version comes from header.protocolVersion: 1 = ETSI TR 103 562 V2.1.1, 2 = ETSI TS 103 324 V2.1.1.\n"
      "Inputs, told apart by their content: bare UPER, the same bytes as hex text, or a pcap/pcapng\n"
      "capture (Ethernet, Linux cooked, IEEE 802.11 with or without radiotap; GeoNetworking with any\n"
      "header type, secured packets included; BTP-A/B to --btp-port; LINKTYPE_USER0 = a bare CPM).\n\n"
      "Exit status: 0 every input decoded (warnings on stderr); 1 an input or frame is not a valid CPM\n"
      "or a capture is damaged (the error, with frame and field path, on stderr; the rest is still\n"
      "printed); 2 usage or I/O error.",
      "cpm-dump"};
  one_line_usage_errors(app);
  Options o;
  app.add_option(
         "--format", o.format,
         "jer: ITU-T X.697 JSON, one line per CPM (for a capture: {\"frame\", \"time\" (\"s.nnnnnnnnn\" since 1970),\n"
         "\"gnSource\", \"gnHeader\", \"btpPort\", \"signed\", v2: \"cpmContainersLength\", \"cdd\"; \"cpm\": JER});\n"
         "xer: X.693 XER;\n"
         "text: readable tree with each value's physical meaning; uper: the re-encoded message\n"
         "(binary, bare inputs only); hex: the re-encoded message as hex, one line per CPM.")
      ->check(CLI::IsMember({"jer", "xer", "text", "uper", "hex"}))
      ->capture_default_str();
  app.add_flag("--strict", o.strict, "Treat warnings (non-canonical encodings, semantic findings) as errors");
  app.add_flag("--lenient", o.lenient,
               "Show an invalid CPM whole: read on past every constraint violation whose bits still fix the\n"
               "value (an INTEGER outside its range, an ENUMERATED index beyond its root, a SIZE outside its\n"
               "bounds, a WITH COMPONENTS rule broken), stopping only where the structure is lost (e.g. at\n"
               "truncation), and print what was read. Each violation goes to stderr with its path, bit offset\n"
               "and rule, and is shown in the output: jer, in the message's object, \"_violations\": [{\"path\",\n"
               "\"bit\", \"rule\", \"message\"}] and \"_stopped\" (an index beyond the root: \"_outsideRoot<k>\");\n"
               "text, marked on the member's line. The exit status stays 1; uper/hex refuse such a message;\n"
               "not with --format xer.");
  app.add_option("--cpm-containers-length", o.form,
                 "v2 only: form of the cpmContainers length when re-encoding (uper, hex). Input in either form\n"
                 "is accepted; the form it used is reported.\n"
                 "without-extension-bit: Wireshark and the deployed asn1c-based stacks (default);\n"
                 "with-extension-bit: X.691 as the schema is written (Erlang/OTP, rasn).")
      ->check(CLI::IsMember({"with-extension-bit", "without-extension-bit"}))
      ->capture_default_str();
  app.add_option(
         "--cdd", o.cdd,
         "v2 only: the CDD dialect (the edition of ETSI TS 102 894-2 the sender compiled TS 103 324 against).\n"
         "2.1.1: CDD 3.1, what TS 103 324 V2.1.1 imports; 2.4.1: CDD 4.x (V2.2.1 to V2.4.1: vanetza,\n"
         "Artery, Wireshark >= 4.4); auto: the dialect in which the message decodes completely; a message\n"
         "that decodes in both to different values is read as 2.1.1 with a warning naming the field\n"
         "(an error with --strict). The dialect read is reported (JER lines: \"cdd\": \"3.1\"|\"4.x\"|\"either\"),\n"
         "names and value forms follow it, and uper/hex re-encode in it.")
      ->check(CLI::IsMember({"auto", "2.1.1", "2.4.1"}))
      ->capture_default_str();
  app.add_option("--btp-port", o.btp_port,
                 "Captures: the BTP destination port of CPMs (2009, ETSI TS 103 248), or \"any\"")
      ->check(CLI::IsMember({"any"}) | CLI::Range(0, 65535))
      ->capture_default_str();
  app.add_option("--progress", o.progress,
                 "Progress of captures on stderr: auto (when stderr is a terminal), always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}))
      ->capture_default_str();
  app.add_option("FILE", o.files, "Input files; - for standard input")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? kOk : kUsage;
  }
  if (o.lenient && o.format == "xer") {
    std::fprintf(stderr, "cpm-dump: --lenient shows violations in jer and text output; xer has no place for them\n");
    return kUsage;
  }

  Out out;
  Dumper d(o, out);
  for (const auto& name : o.files) d.file(name);
  out.flush();
  if (out.failed || !write_stdout("", out.error)) {
    // A closed pipe (cpm-dump ... | head) ends it quietly, with exit status 2.
    if (!out.error.empty()) std::fprintf(stderr, "cpm-dump: %s\n", out.error.c_str());
    return kUsage;
  }
  return d.status;
}
