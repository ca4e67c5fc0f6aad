// cpm-conform: judges captures of CPMs against the catalogue of test purposes
// (docs/conformance.md), station by station. Exit status: 0 no FAIL; 1 at least
// one FAIL; 2 usage or I/O error.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli.hpp"
#include "cpm/capture/capture_reader.hpp"
#include "cpm/conform/catalogue.hpp"
#include "cpm/conform/judge.hpp"
#include "io.hpp"

namespace {

using namespace cpm::tools;

std::string catalogue_text() {
  std::string s;
  for (auto& t : cpm::conform::catalogue())
    s += std::string(t.id) + "  " + std::string(t.group) + "  " + std::string(t.clause) + "\n    " +
         std::string(t.requirement) + "\n";
  return s;
}

std::string catalogue_json() {
  auto j = nlohmann::json::array();
  for (auto& t : cpm::conform::catalogue())
    j.push_back({{"id", t.id},
                 {"version", t.version},
                 {"group", t.group},
                 {"clause", t.clause},
                 {"requirement", t.requirement},
                 {"observation", t.observation},
                 {"verdicts", t.verdicts}});
  return j.dump(1) + "\n";
}

// Standard output; false after saying why (nothing to say when the reader has gone: `| head`).
bool write_all(const std::string& s) {
  std::string err;
  if (write_stdout(s, err)) return true;
  if (!err.empty()) std::fprintf(stderr, "cpm-conform: %s\n", err.c_str());
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  ignore_output_signals();
  CLI::App app{
      "Judge captures of ETSI ITS Collective Perception Messages against the standard, test purpose by\n"
      "test purpose (CPM v1: ETSI TR 103 562 V2.1.1, v2: ETSI TS 103 324 V2.1.1; the catalogue: --list,\n"
      "docs/conformance.md). Captures are pcap/pcapng files (Ethernet, Linux cooked, IEEE 802.11, radiotap;\n"
      "LINKTYPE_USER0 = a bare CPM per frame); several are judged as consecutive parts of one capture.\n"
      "A CPM is what BTP port 2009 carries, or any ITS PDU with messageId 14. The capture is assumed\n"
      "complete (a conformance test set-up); --lossy for over-the-air captures that may miss frames.\n\n"
      "Verdicts: PASS; FAIL where the capture proves a \"shall\" violated; WARN where a violation is likely\n"
      "but not certain, or redundancy could be reduced; INCONC where the capture cannot tell.\n"
      "Exit status: 0 no FAIL; 1 at least one FAIL; 2 usage or I/O error (nothing is judged).",
      "cpm-conform"};
  one_line_usage_errors(app);
  std::string format = "text", version = "auto";
  bool lossy = false, list = false;
  std::vector<std::string> only, files;
  std::size_t max_size = 0;
  app.add_option(
         "--format", format,
         "text: a summary per station and one line per test purpose; json: {\"capture\", \"stations\",\n"
         "\"verdicts\": [{\"id\", \"clause\", \"station\", \"verdict\", \"count\", \"first_frame\", \"evidence\"}]};\n"
         "markdown (--list only): the catalogue table")
      ->check(CLI::IsMember({"text", "json", "markdown"}))
      ->capture_default_str();
  app.add_option("--version", version,
                 "auto: each CPM's header.protocolVersion decides; 1 or 2: judge every CPM as that version")
      ->check(CLI::IsMember({"auto", "1", "2"}))
      ->capture_default_str();
  std::string cdd = "auto";
  app.add_option("--cdd", cdd,
                 "CPM v2's CDD dialect: auto: each station's, from its messages that decode in only one\n"
                 "(reported in the station summary; mixing them FAILs CPM2-FMT-012); 2.1.1 (CDD 3.1, what\n"
                 "TS 103 324 imports) or 2.4.1 (CDD 4.x, V2.2.1 to V2.4.1): read every v2 CPM in that one")
      ->check(CLI::IsMember({"auto", "2.1.1", "2.4.1"}))
      ->capture_default_str();
  app.add_flag("--lossy", lossy, "The capture may miss frames: verdicts a lost frame could explain become INCONC");
  app.add_option("--only", only,
                 "Only the test purposes whose id matches PATTERN (* and ?), e.g. 'CPM2-TIM-*'; repeatable")
      ->type_name("PATTERN")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  auto* max_opt =
      app.add_option("--max-size", max_size,
                     "MTU_CPM in octets (the access layer's): a larger CPM FAILs CPMn-SEG-003; without it, INCONC")
          ->check(CLI::Range(1, 65535));
  app.add_flag("--list", list, "Print the catalogue of test purposes (text, json or markdown) and exit");
  app.add_option("CAPTURE", files, "pcap or pcapng files; - for standard input");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? kOk : kUsage;
  }
  if (list) {
    const std::string s = format == "json"       ? catalogue_json()
                          : format == "markdown" ? cpm::conform::catalogue_markdown()
                                                 : catalogue_text();
    return write_all(s) ? kOk : kUsage;
  }
  if (format == "markdown") {
    std::fprintf(stderr, "cpm-conform: --format markdown is for --list\n");
    return kUsage;
  }
  if (files.empty()) {
    std::fprintf(stderr, "cpm-conform: no CAPTURE given (see --help)\n");
    return kUsage;
  }

  cpm::conform::Options o;
  o.lossy = lossy;
  if (cdd != "auto") o.cdd = cdd == "2.4.1" ? cpm::Cdd::V2_4_1 : cpm::Cdd::V2_1_1;
  o.version = version == "auto" ? 0 : std::stoi(version);
  o.only = only;
  if (*max_opt) o.max_size = max_size;
  for (auto& p : only) {
    bool any = false;
    for (auto& t : cpm::conform::catalogue()) any |= cpm::conform::matches(p, t.id);
    if (!any) {
      std::fprintf(stderr, "cpm-conform: --only %s matches no test purpose (see --list)\n", p.c_str());
      return kUsage;
    }
  }
  // Open every capture first: an unreadable one is a usage error before anything is judged.
  std::vector<cpm::capture::CaptureReader> readers;
  std::vector<std::string> names;
  bool stdin_used = false;
  for (auto& f : files) {
    if (f == "-") {
      if (stdin_used) {
        std::fprintf(stderr, "cpm-conform: - (standard input) given twice\n");
        return kUsage;
      }
      stdin_used = true;
    }
    std::string head, err;
    const int fd = open_input(f, head, err);  // a directory, a FIFO with no writer, ...: refused here
    if (fd < 0) {
      std::fprintf(stderr, "cpm-conform: %s: %s\n", f.c_str(), err.c_str());
      return kUsage;
    }
    auto opened = f == "-" ? cpm::capture::CaptureReader::open(stdin, "<stdin>")
                           : cpm::capture::CaptureReader::open(input_file(fd, head), f);
    if (!opened) {
      std::fprintf(stderr, "cpm-conform: %s\n", opened.error.c_str());
      return kUsage;
    }
    readers.push_back(std::move(*opened.reader));
    names.push_back(f == "-" ? "<stdin>" : f);
  }
  cpm::conform::Judge judge(o);
  std::uint64_t offset = 0;
  for (std::size_t i = 0; i < readers.size(); ++i) {
    auto& reader = readers[i];
    while (auto frame = reader.next()) {
      frame->number += offset;  // frames are numbered across the captures, in the order given
      judge.add(*frame);
    }
    if (reader.error()) judge.note(names[i] + ": " + *reader.error());
    offset += reader.frames_read();
  }
  auto report = judge.finish();
  const std::string s = format == "json" ? cpm::conform::to_json(report) : cpm::conform::to_text(report);
  if (!write_all(s)) return kUsage;
  return report.any_fail() ? kInvalid : kOk;
}
