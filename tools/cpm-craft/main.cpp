// cpm-craft: make CPMs from JSON — X.697 JER of the message, or the physical
// description in SI units (docs/physical-input.md) — as bare UPER, hex, or a
// pcap of radio frames (Ethernet + GeoNetworking SHB + BTP-B) that Wireshark
// dissects. Exit status: 0 written (warnings on stderr); 1 an input is not a
// valid CPM, or breaks a semantic rule under --strict (nothing written);
// 2 usage or I/O error.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli.hpp"
#include "cpm/capture/capture_reader.hpp"
#include "cpm/capture/its_frame.hpp"
#include "cpm/capture/its_packet.hpp"
#include "cpm/capture/pcap_writer.hpp"
#include "cpm/codec.hpp"
#include "cpm/hex.hpp"
#include "cpm/jer.hpp"
#include "cpm/translate.hpp"
#include "io.hpp"
#include "physical_json.hpp"

namespace {

using namespace cpm::tools;
using nlohmann::json;

struct Options {
  std::string from;
  std::string input;
  std::string format = "uper";
  std::string output;
  bool strict = false;
  std::optional<std::string> form;
  std::string cdd = "auto";
  int btp_port = 2009;
  int to_version = 0;  // --from cpm
  bool lossy = false;
  std::optional<std::int64_t> timestamp_ms;
  bool format_given = false;
};

struct Failure {
  int code;
  std::string message;
};

// One CPM to write, with what its radio frame needs.
struct Item {
  std::string where;  // "line 3" / "<stdin>"
  cpm::Message message;
  std::optional<cpm::capture::Timestamp> time;
  std::optional<cpm::capture::GnAddress> source;
  std::optional<cpm::CpmContainersLength> form;
  std::optional<cpm::Cdd> cdd;  // the dialect a cpm-dump line or the JER's names say
  cpm::Bytes bytes;
};

std::optional<cpm::capture::Timestamp> parse_time(const json& t, const std::string& where) {
  if (!t.is_number() && !t.is_string())
    throw Failure{kInvalid, where + ": time: expected seconds since 1970 (a number)"};
  // Text keeps every nanosecond of "1700000000.123456789"; a double would not.
  std::string s = t.is_string() ? t.get<std::string>() : t.dump();
  long long sec = 0;
  unsigned long long frac = 0;
  int digits = 0;
  std::size_t i = 0;
  bool neg = false;
  if (i < s.size() && s[i] == '-') neg = true, ++i;
  std::size_t start = i;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) sec = sec * 10 + (s[i++] - '0');
  if (i == start || neg || sec > 4294967295LL)
    throw Failure{kInvalid, where + ": time: \"" + s + "\" is not a time from 1970 to 2106 in seconds"};
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
      if (digits < 9) frac = frac * 10 + static_cast<unsigned>(s[i] - '0'), ++digits;
      ++i;
    }
  }
  if (i != s.size()) throw Failure{kInvalid, where + ": time: \"" + s + "\" is not plain seconds (no exponent)"};
  while (digits < 9) frac *= 10, ++digits;
  return cpm::capture::Timestamp{sec, static_cast<std::uint32_t>(frac)};
}

std::optional<cpm::capture::GnAddress> parse_gn_address(const json& a, const std::string& where) {
  // "<M>.<ST>.<reserved>.<MID>" as cpm-dump prints it (Wireshark's notation).
  unsigned m, st, res, b[6];
  std::string s = a.is_string() ? a.get<std::string>() : "";
  if (std::sscanf(s.c_str(), "%u.%u.%u.%2x:%2x:%2x:%2x:%2x:%2x", &m, &st, &res, &b[0], &b[1], &b[2], &b[3], &b[4],
                  &b[5]) != 9 ||
      m > 1 || st > 31 || res > 1023)
    throw Failure{kInvalid, where + ": gnSource: expected \"M.ST.reserved.aa:bb:cc:dd:ee:ff\", got " + a.dump()};
  cpm::capture::GnAddress g;
  g.manual = m == 1;
  g.station_type = static_cast<std::uint8_t>(st);
  g.reserved = static_cast<std::uint16_t>(res);
  for (int k = 0; k < 6; ++k) g.mid[static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(b[k]);
  return g;
}

// --cpm-containers-length and --cdd, else what the input showed (a cpm-dump line, the JER's names), else
// the defaults: without the extension bit, CDD 2.1.1.
cpm::EncodeOptions encode_options(const Options& o, std::optional<cpm::CpmContainersLength> seen_form,
                                  std::optional<cpm::Cdd> seen_cdd) {
  cpm::EncodeOptions eo;
  eo.strict = o.strict;
  eo.cpm_containers_length = o.form ? (*o.form == "with-extension-bit" ? cpm::CpmContainersLength::WithExtensionBit
                                                                       : cpm::CpmContainersLength::WithoutExtensionBit)
                                    : seen_form.value_or(cpm::CpmContainersLength::WithoutExtensionBit);
  eo.cdd = o.cdd == "2.4.1"   ? cpm::Cdd::V2_4_1
           : o.cdd == "2.1.1" ? cpm::Cdd::V2_1_1
                              : seen_cdd.value_or(cpm::Cdd::V2_1_1);
  return eo;
}

class Crafter {
 public:
  explicit Crafter(const Options& o) : opt_(o) {}

  // Every frame of the input, converted and encoded; throws Failure.
  std::vector<Item> run(const std::string& text, const std::string& label) {
    std::vector<Item> items;
    // One JSON value (possibly pretty-printed over many lines), or JSON Lines.
    json whole = json::parse(text, nullptr, false);
    if (!whole.is_discarded()) {
      if (!whole.is_object()) throw Failure{kInvalid, label + ": expected a JSON object (or one per line)"};
      items.push_back(item(whole, label));
    } else {
      std::size_t line_no = 0, pos = 0;
      while (pos <= text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string::npos) end = text.size();
        std::string_view line(text.data() + pos, end - pos);
        ++line_no;
        pos = end + 1;
        if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
        const std::string where = label + ": line " + std::to_string(line_no);
        json j;
        try {
          j = json::parse(line);
        } catch (const json::exception& e) {  // parse_error; out_of_range for numbers beyond 64 bits
          std::string what = e.what();
          auto p = what.find("] ");
          throw Failure{kInvalid, where + ": malformed JSON: " + (p == std::string::npos ? what : what.substr(p + 2))};
        }
        if (!j.is_object()) throw Failure{kInvalid, where + ": expected a JSON object"};
        items.push_back(item(j, where));
      }
      if (items.empty()) throw Failure{kInvalid, label + ": no JSON input"};
    }
    return items;
  }

 private:
  const Options& opt_;

  Item item(json j, const std::string& where) {
    Item it{where, {}, {}, {}, {}, {}, {}};
    // Capture time per frame: "time" at the top (physical) or in cpm-dump's JSON line.
    if (auto t = j.find("time"); t != j.end()) {
      it.time = parse_time(*t, where);
      j.erase("time");
    }
    cpm::DecodeResult r;
    if (opt_.from == "jer") {
      const json* cpm_value = &j;
      if (j.contains("cpm") && !j.contains("header")) {
        // A line as cpm-dump --format jer prints it for a capture.
        for (auto m = j.begin(); m != j.end(); ++m) {
          static const char* known[] = {
              "cpm", "frame", "gnSource", "gnHeader", "btpPort", "signed", "cpmContainersLength", "cdd"};
          if (std::find_if(std::begin(known), std::end(known), [&](const char* k) { return m.key() == k; }) ==
              std::end(known))
            throw Failure{kInvalid, where + ": unknown member \"" + m.key() + "\" beside \"cpm\""};
        }
        if (auto g = j.find("gnSource"); g != j.end()) it.source = parse_gn_address(*g, where);
        if (auto f = j.find("cpmContainersLength"); f != j.end()) {
          if (*f == "with-extension-bit")
            it.form = cpm::CpmContainersLength::WithExtensionBit;
          else if (*f == "without-extension-bit")
            it.form = cpm::CpmContainersLength::WithoutExtensionBit;
          else
            throw Failure{kInvalid, where + ": cpmContainersLength: " + f->dump()};
        }
        if (auto c = j.find("cdd"); c != j.end()) {
          if (*c == "4.x")
            it.cdd = cpm::Cdd::V2_4_1;
          else if (*c == "3.1" || *c == "either")
            it.cdd = cpm::Cdd::V2_1_1;
          else
            throw Failure{kInvalid, where + ": cdd: " + c->dump() + " (expected \"3.1\", \"4.x\" or \"either\")"};
        }
        cpm_value = &j["cpm"];
      }
      r = cpm::from_jer_json(*cpm_value);  // semantic findings are reported by encode() below
      if (!r) throw Failure{kInvalid, where + ": " + r.error->to_string()};
      if (!it.cdd && r.cdd == cpm::CddReading::Cdd4) it.cdd = cpm::Cdd::V2_4_1;
    } else {
      auto p = cpm::craft::physical_to_message(j);
      if (!p) throw Failure{kInvalid, where + ": " + p.error->to_string()};
      r.message = std::move(*p.message);
    }
    it.message = std::move(*r.message);
    auto e = cpm::encode(it.message, encode_options(opt_, it.form, it.cdd));
    for (auto& w : e.warnings)
      std::fprintf(stderr, "cpm-craft: %s: %s (encoded anyway)\n", where.c_str(), w.to_string().c_str());
    if (!e) throw Failure{kInvalid, where + ": " + e.error->to_string() + (opt_.strict ? " (--strict)" : "")};
    it.bytes = std::move(*e.bytes);
    return it;
  }
};

// The radio frame's source: the one given, else from the message (station
// type; the station id in a locally administered MAC address).
cpm::capture::FrameSpec frame_spec(const Item& it) {
  cpm::capture::FrameSpec s;
  std::uint32_t id = 0;
  int station_type = 15;
  std::int64_t lat = 0, lon = 0;
  if (auto* m1 = std::get_if<cpm::v1::CPM>(&it.message)) {
    id = static_cast<std::uint32_t>(m1->header.stationID);
    station_type = static_cast<int>(m1->cpm.cpmParameters.managementContainer.stationType);
    lat = m1->cpm.cpmParameters.managementContainer.referencePosition.latitude;
    lon = m1->cpm.cpmParameters.managementContainer.referencePosition.longitude;
  } else {
    auto& m2 = std::get<cpm::v2::CollectivePerceptionMessage>(it.message);
    id = static_cast<std::uint32_t>(m2.header.stationId);
    station_type = 15;
    for (auto& c : m2.payload.cpmContainers)
      if (std::holds_alternative<cpm::v2::OriginatingVehicleContainer>(c.containerData)) station_type = 5;
    lat = m2.payload.managementContainer.referencePosition.latitude;
    lon = m2.payload.managementContainer.referencePosition.longitude;
  }
  if (it.source) {
    s.source = *it.source;
  } else {
    s.source.manual = false;
    s.source.station_type = static_cast<std::uint8_t>(station_type & 31);
    s.source.mid = {0x02,
                    0x00,
                    static_cast<std::uint8_t>(id >> 24),
                    static_cast<std::uint8_t>(id >> 16),
                    static_cast<std::uint8_t>(id >> 8),
                    static_cast<std::uint8_t>(id)};
  }
  // "unavailable" codes (900000001, 1800000001) do not fit a GN position; send 0.
  s.latitude = std::abs(lat) <= 900000000 ? static_cast<std::int32_t>(lat) : 0;
  s.longitude = std::abs(lon) <= 1800000000 ? static_cast<std::int32_t>(lon) : 0;
  return s;
}

void emit(const Options& o, const std::string& data);

void write_output(const Options& o, std::vector<Item>& items) {
  std::string data;
  if (o.format == "uper") {
    if (items.size() != 1)
      throw Failure{kUsage, std::to_string(items.size()) +
                                " CPMs: bare UPER holds one message; use --format hex (one line each) or pcap"};
    data.assign(items[0].bytes.begin(), items[0].bytes.end());
  } else if (o.format == "hex") {
    for (auto& it : items) {
      cpm::append_hex(data, it.bytes);
      data += '\n';
    }
  } else {
    cpm::capture::Bytes pcap;
    cpm::capture::PcapWriter w(pcap);
    cpm::capture::Timestamp t{0, 0};
    bool first = true;
    for (auto& it : items) {
      // Frames without a time follow the previous one at the CPM's 10 Hz.
      if (it.time)
        t = *it.time;
      else if (!first) {
        t.nanoseconds += 100'000'000;
        if (t.nanoseconds >= 1'000'000'000) t.nanoseconds -= 1'000'000'000, ++t.seconds;
      }
      first = false;
      auto spec = frame_spec(it);
      spec.payload = it.bytes;
      spec.btp_port = static_cast<std::uint16_t>(o.btp_port);
      spec.gn_timestamp = cpm::capture::its_timestamp_ms(t);
      auto frame = cpm::capture::its_frame(spec);
      if (frame.empty()) throw Failure{kInvalid, it.where + ": the CPM is too long for one GeoNetworking packet"};
      if (auto st = w.write(t, frame); !st) throw Failure{kUsage, st.error};
    }
    if (auto st = w.write_header(); !st) throw Failure{kUsage, st.error};
    data.assign(pcap.begin(), pcap.end());
  }
  emit(o, data);
}

// Writes the whole output, or nothing: to a file atomically, or to standard output.
void emit(const Options& o, const std::string& data) {
  std::string err;
  if (o.output.empty() || o.output == "-") {
    if (o.format != "hex" && ::isatty(1))
      throw Failure{kUsage, "not writing binary " + o.format + " to a terminal; give --output FILE or redirect"};
    if (!write_stdout(data, err)) throw Failure{kUsage, err};  // err empty: a closed pipe, no message
    return;
  }
  AtomicFile f;
  if (!f.open(o.output, err)) throw Failure{kUsage, err};
  if (std::fwrite(data.data(), 1, data.size(), f.file()) != data.size())
    throw Failure{kUsage, o.output + ": write error: " + std::strerror(errno)};
  if (!f.commit(err)) throw Failure{kUsage, err};
}

// ------------------------------------------------ --from cpm --to-version --

// One CPM translated and encoded; its losses on stderr. Throws Failure for what stops the run.
class Translator {
 public:
  explicit Translator(const Options& o) : opt_(o) {}
  bool lost = false;  // a loss without --lossy: nothing is written

  cpm::Bytes run(std::span<const std::uint8_t> in, const std::string& where, std::optional<std::int64_t> time_ms,
                 std::optional<int> gn_station_type) {
    cpm::DecodeOptions d;
    if (opt_.cdd != "auto") d.cdd = opt_.cdd == "2.4.1" ? cpm::Cdd::V2_4_1 : cpm::Cdd::V2_1_1;
    auto r = cpm::decode(in, d);
    if (!r) throw Failure{kInvalid, where + ": " + r.error->to_string()};
    cpm::translate::Options t;
    t.to_version = opt_.to_version;
    t.timestamp_ms = opt_.timestamp_ms ? opt_.timestamp_ms : time_ms;
    t.gn_station_type = gn_station_type;
    auto x = cpm::translate::translate(*r.message, t);
    if (!x.message) throw Failure{kInvalid, where + ": " + x.error->to_string()};
    for (const auto& l : x.losses) {
      std::fprintf(stderr, "cpm-craft: %s: %s%s\n", where.c_str(), l.to_string().c_str(),
                   opt_.lossy ? " (--lossy)" : "");
      lost = true;
    }
    auto e = cpm::encode(*x.message, encode_options(opt_, r.cpm_containers_length, std::nullopt));
    for (auto& w : e.warnings)
      std::fprintf(stderr, "cpm-craft: %s: %s (encoded anyway)\n", where.c_str(), w.to_string().c_str());
    if (!e) throw Failure{kInvalid, where + ": " + e.error->to_string() + (opt_.strict ? " (--strict)" : "")};
    return std::move(*e.bytes);
  }

 private:
  const Options& opt_;
};

void losses_stop(const Options& o, const Translator& t) {
  if (t.lost && !o.lossy)
    throw Failure{kInvalid, "not written: the fields above have no counterpart in CPM v" +
                                std::to_string(o.to_version) +
                                " or do not fit it; --lossy writes the translation without them"};
}

void translate_input(const Options& o, const std::string& data, const std::string& label) {
  Translator t(o);
  const auto* head = reinterpret_cast<const unsigned char*>(data.data());
  if (!cpm::capture::is_capture_magic({head, data.size()})) {
    const bool is_hex = is_hex_text(data);  // one bare message: UPER, or the same as hex text
    cpm::Bytes in;
    if (is_hex) {
      std::string err;
      auto b = cpm::from_hex(data, &err);
      if (!b) throw Failure{kInvalid, label + ": " + err};
      in = std::move(*b);
    } else {
      in.assign(data.begin(), data.end());
    }
    if (in.empty()) throw Failure{kInvalid, label + ": empty input"};
    auto bytes = t.run(in, label, std::nullopt, std::nullopt);
    losses_stop(o, t);
    std::string out;
    if (o.format == "hex") {
      cpm::append_hex(out, bytes);
      out += '\n';
    } else if (o.format == "pcap") {
      throw Failure{kUsage, label + ": --format pcap needs a capture as input (a bare CPM has no frame to keep)"};
    } else {
      out.assign(bytes.begin(), bytes.end());
    }
    emit(o, out);
    return;
  }
  // A capture: frame for frame, CPMs translated in place, every other byte and frame kept.
  if (o.format_given && o.format == "uper")
    throw Failure{kUsage, label + ": --format uper writes one bare message; a capture gives a capture (pcap) or hex"};
  std::FILE* f = ::fmemopen(const_cast<char*>(data.data()), data.size(), "rb");
  if (!f) throw Failure{kUsage, label + ": " + std::strerror(errno)};
  auto opened = cpm::capture::CaptureReader::open(f, label);
  if (!opened) throw Failure{kInvalid, opened.error};
  auto& reader = *opened.reader;
  cpm::capture::Bytes pcap;
  std::string hex;
  std::optional<cpm::capture::PcapWriter> w;
  cpm::capture::Filter filter;
  filter.btp_port = static_cast<std::uint16_t>(o.btp_port);
  std::uint64_t cpms = 0;
  while (auto frame = reader.next()) {
    if (!w) {
      cpm::capture::PcapWriter::Options wo;
      wo.linktype = static_cast<std::uint32_t>(frame->linktype);
      w.emplace(pcap, wo);
    }
    const std::string where = label + ": frame " + std::to_string(frame->number);
    auto p = cpm::capture::parse_its_packet(frame->linktype, frame->bytes, filter);
    std::vector<std::uint8_t> out(frame->bytes.begin(), frame->bytes.end());
    if (p.status == cpm::capture::ItsPacketResult::Status::Packet) {
      ++cpms;
      std::optional<int> gn_type;
      if (p.packet->gn) gn_type = p.packet->gn->source.address.station_type;
      auto bytes = t.run(p.packet->payload, where, cpm::capture::its_time_ms(frame->time), gn_type);
      if (o.format == "hex") {
        cpm::append_hex(hex, bytes);
        hex += '\n';
      }
      std::string err;
      auto replaced = cpm::capture::replace_payload(frame->linktype, frame->bytes, bytes, err);
      if (!replaced) throw Failure{kInvalid, where + ": " + err};
      out = std::move(*replaced);
    } else if (p.status == cpm::capture::ItsPacketResult::Status::Error) {
      throw Failure{kInvalid, where + ": " + p.message};
    }
    std::uint32_t orig = frame->len - frame->caplen + static_cast<std::uint32_t>(out.size());
    if (auto st = w->write(frame->time, out, orig); !st) throw Failure{kUsage, st.error};
  }
  if (reader.error())
    throw Failure{kInvalid, label + ": capture damaged after frame " + std::to_string(reader.frames_read()) + ": " +
                                *reader.error()};
  if (cpms == 0)
    throw Failure{kInvalid, label + ": no CPM in the capture (BTP port " + std::to_string(o.btp_port) + ")"};
  losses_stop(o, t);
  if (o.format == "hex") return emit(o, hex);
  if (!w) w.emplace(pcap);
  if (auto st = w->write_header(); !st) throw Failure{kUsage, st.error};
  emit(o, std::string(pcap.begin(), pcap.end()));
}

}  // namespace

int main(int argc, char** argv) {
  ignore_output_signals();
  CLI::App app{
      "Make ETSI ITS Collective Perception Messages (CPM) from JSON, or translate CPMs between versions.\n"
      "  --from jer:      ITU-T X.697 JSON of the message (what cpm-dump --format jer prints; its\n"
      "                   per-frame lines for captures are accepted too, keeping time and GN source);\n"
      "  --from physical: the perception in SI units, converted with 95 % confidences\n"
      "                   (docs/physical-input.md); \"version\" picks CPM v1 or v2;\n"
      "  --from cpm:      a CPM (bare UPER or hex) or a capture, translated to --to-version through the\n"
      "                   SI model (README, \"v1 <-> v2 translation\"). A capture gives a capture, frame\n"
      "                   for frame, with times and GeoNetworking fields kept. Every field without a\n"
      "                   counterpart in the target, or that does not fit it, is reported with its path;\n"
      "                   then nothing is written (exit 1) unless --lossy.\n"
      "One JSON object, or JSON Lines with one frame per line (optional \"time\": capture time in s since\n"
      "1970; frames without one follow the previous at 0.1 s). A message that breaks a semantic rule of\n"
      "the standard is encoded anyway with a warning, so non-conforming test captures can be made;\n"
      "--strict refuses it.\n\n"
      "Exit status: 0 written; 1 an input is not a valid CPM, or a translation loses a field without\n"
      "--lossy (nothing written); 2 usage or I/O error.",
      "cpm-craft"};
  one_line_usage_errors(app);
  Options o;
  app.add_option("--from", o.from, "Input kind: jer, physical or cpm")
      ->required()
      ->check(CLI::IsMember({"jer", "physical", "cpm"}));
  auto* to_version =
      app.add_option("--to-version", o.to_version, "--from cpm: the CPM version to translate to (1 or 2)")
          ->check(CLI::IsMember({1, 2}));
  auto* lossy = app.add_flag("--lossy", o.lossy,
                             "--from cpm: write the translation even when fields are dropped or changed (each is "
                             "still reported)");
  auto* timestamp = app.add_option(
      "--timestamp-ms", o.timestamp_ms,
      "--from cpm: TimestampIts (ms since 2004, TAI) near the generation time, for v1 -> v2 of a bare CPM\n"
      "(v1 carries it mod 65536 only); default for a capture: each frame's time");
  app.add_option("FILE", o.input, "Input file; - for standard input")->required();
  auto* format =
      app.add_option("--format", o.format,
                     "uper: one bare UPER message; hex: one line of hex per CPM; pcap: Ethernet + GeoNetworking\n"
                     "SHB + BTP-B radio frames (LINKTYPE_ETHERNET), one per CPM")
          ->check(CLI::IsMember({"uper", "hex", "pcap"}))
          ->capture_default_str();
  app.add_option("--output,-o", o.output, "Output file, written atomically (default: standard output)");
  app.add_flag("--strict", o.strict, "Refuse messages that break a semantic rule (warnings)");
  app.add_option("--cpm-containers-length", o.form,
                 "v2: form of the cpmContainers length: without-extension-bit (Wireshark, deployed stacks;\n"
                 "the default unless a cpm-dump line says otherwise) or with-extension-bit (X.691 as written)")
      ->check(CLI::IsMember({"with-extension-bit", "without-extension-bit"}));
  app.add_option("--cdd", o.cdd,
                 "v2: the CDD dialect to encode in. 2.1.1: CDD 3.1, what TS 103 324 V2.1.1 imports; 2.4.1:\n"
                 "CDD 4.x (V2.2.1 to V2.4.1: vanetza, Artery, Wireshark >= 4.4); auto: the dialect a cpm-dump\n"
                 "line names (\"cdd\") or the JER's member names and value forms use, else 2.1.1. A value the\n"
                 "dialect cannot hold (e.g. the 4.x bicyclist roadbike in 2.1.1) is an error naming the field.")
      ->check(CLI::IsMember({"auto", "2.1.1", "2.4.1"}))
      ->capture_default_str();
  app.add_option("--btp-port", o.btp_port, "pcap: BTP-B destination port (2009: CPM)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? kOk : kUsage;
  }
  o.format_given = format->count() > 0;
  if (o.from == "cpm" && !to_version->count()) {
    std::fprintf(stderr, "cpm-craft: --from cpm needs --to-version 1 or 2\n");
    return kUsage;
  }
  if (o.from != "cpm" && (to_version->count() || lossy->count() || timestamp->count())) {
    std::fprintf(stderr, "cpm-craft: --to-version, --lossy and --timestamp-ms are for --from cpm\n");
    return kUsage;
  }
  const std::string label = o.input == "-" ? "<stdin>" : o.input;
  std::string err;
  auto text = read_all(o.input, err);
  if (!text) {
    std::fprintf(stderr, "cpm-craft: %s: %s\n", label.c_str(), err.c_str());
    return kUsage;
  }
  try {
    if (o.from == "cpm") {
      translate_input(o, *text, label);
      return kOk;
    }
    Crafter c(o);
    auto items = c.run(*text, label);
    write_output(o, items);
  } catch (const Failure& f) {
    if (!f.message.empty()) std::fprintf(stderr, "cpm-craft: %s\n", f.message.c_str());
    return f.code;
  }
  return kOk;
}
