// cpm-dump: decode CPMs (v1 or v2, detected) and print them as XER, or
// re-encode them (UPER or hex). Exit status: 0 decoded (warnings on stderr),
// 1 invalid input (error with field path on stderr), 2 usage or I/O error.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "cpm/codec.hpp"
#include "cpm/xer.hpp"

namespace {

constexpr int kOk = 0, kInvalid = 1, kUsage = 2;

std::optional<cpm::Bytes> read_input(const std::string& name, std::string& err) {
  std::string data;
  if (name == "-") {
    data.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
  } else {
    std::ifstream f(name, std::ios::binary);
    if (!f) {
      err = "cannot open";
      return std::nullopt;
    }
    data.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
    if (f.bad()) {
      err = "read error";
      return std::nullopt;
    }
  }
  // A CPM starts with protocolVersion 1 or 2, never an ASCII hex digit, so
  // text made only of hex digits and white space is hex.
  bool is_hex = !data.empty();
  std::size_t digits = 0;
  for (unsigned char c : data) {
    if (std::isxdigit(c)) ++digits;
    else if (!std::isspace(c)) { is_hex = false; break; }
  }
  if (!is_hex || digits == 0) return cpm::Bytes(data.begin(), data.end());
  if (digits % 2) {
    err = "hex text with an odd number of digits";
    return std::nullopt;
  }
  cpm::Bytes out;
  int hi = -1;
  for (unsigned char c : data) {
    if (!std::isxdigit(c)) continue;
    int v = std::isdigit(c) ? c - '0' : (std::tolower(c) - 'a' + 10);
    if (hi < 0) hi = v;
    else {
      out.push_back(static_cast<std::uint8_t>(hi * 16 + v));
      hi = -1;
    }
  }
  return out;
}

std::string hex(const cpm::Bytes& b) {
  static const char* d = "0123456789abcdef";
  std::string s;
  for (auto x : b) {
    s += d[x >> 4];
    s += d[x & 15];
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Decode ETSI ITS Collective Perception Messages (CPM) and print or re-encode them.\n"
      "The version comes from header.protocolVersion: 1 = ETSI TR 103 562 V2.1.1, 2 = ETSI TS 103 324 V2.1.1.\n"
      "Input: bare UPER (binary) or the same bytes as hex text, detected automatically.\n\n"
      "Exit status: 0 every input decoded (warnings on stderr); 1 an input is not a valid CPM\n"
      "(the error, with the field path, on stderr); 2 usage or I/O error.",
      "cpm-dump"};
  std::string format = "xer";
  bool strict = false;
  std::string form = "without-extension-bit";
  std::vector<std::string> files;
  app.add_option("--format", format,
                 "xer: X.693 XER, open types as their decoded value; uper: the re-encoded message (binary);\n"
                 "hex: the re-encoded message as hex text. A canonical input re-encodes byte for byte.")
      ->check(CLI::IsMember({"xer", "uper", "hex"}))
      ->capture_default_str();
  app.add_flag("--strict", strict, "Treat warnings (non-canonical encodings, semantic findings) as errors");
  app.add_option("--cpm-containers-length", form,
                 "v2 only: form of the cpmContainers length when re-encoding (uper, hex). Input in either form\n"
                 "is accepted; the form it used is reported in the XER output.\n"
                 "without-extension-bit: Wireshark and the deployed asn1c-based stacks (default);\n"
                 "with-extension-bit: X.691 as the schema is written (Erlang/OTP, rasn).")
      ->check(CLI::IsMember({"with-extension-bit", "without-extension-bit"}))
      ->capture_default_str();
  app.add_option("FILE", files, "Input files; - for standard input")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? kOk : kUsage;
  }

  cpm::DecodeOptions dopt;
  dopt.strict = strict;
  cpm::EncodeOptions eopt;
  eopt.cpm_containers_length = form == "with-extension-bit" ? cpm::CpmContainersLength::WithExtensionBit
                                                            : cpm::CpmContainersLength::WithoutExtensionBit;
  int status = kOk;
  for (const auto& name : files) {
    const std::string label = name == "-" ? "<stdin>" : name;
    std::string err;
    auto bytes = read_input(name, err);
    if (!bytes) {
      std::cerr << "cpm-dump: " << label << ": " << err << "\n";
      status = kUsage;
      continue;
    }
    auto r = cpm::decode(*bytes, dopt);
    for (auto& w : r.warnings) std::cerr << "cpm-dump: " << label << ": " << w.to_string() << "\n";
    if (!r) {
      std::cerr << "cpm-dump: " << label << ": " << r.error->to_string() << "\n";
      if (status == kOk) status = kInvalid;
      continue;
    }
    if (format == "xer") {
      int v = cpm::version_of(*r.message);
      std::cout << "<!-- " << label << ": CPM v" << v << (v == 1 ? " (ETSI TR 103 562)" : " (ETSI TS 103 324)");
      if (r.cpm_containers_length) std::cout << ", cpmContainers length " << cpm::to_string(*r.cpm_containers_length);
      std::cout << " -->\n" << cpm::to_xer(*r.message);
      continue;
    }
    auto e = cpm::encode(*r.message, eopt);
    if (!e) {  // cannot happen for a decoded message; reported rather than hidden
      std::cerr << "cpm-dump: " << label << ": re-encoding failed: " << e.error->to_string() << "\n";
      if (status == kOk) status = kInvalid;
      continue;
    }
    if (format == "hex") {
      std::cout << hex(*e.bytes) << "\n";
    } else {
      std::cout.write(reinterpret_cast<const char*>(e.bytes->data()), static_cast<std::streamsize>(e.bytes->size()));
    }
  }
  std::cout.flush();
  if (!std::cout) {
    std::cerr << "cpm-dump: write error on standard output\n";
    return kUsage;
  }
  return status;
}
