// cpm-random-corpus: writes random valid CPMs (one bare UPER PDU per file) for
// the external oracles and as fuzz seeds, or (--violations) CPMs of a faulty
// sender for lenient reading. Test tool; not installed.
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <string>

#include "cpm/testkit/random_message.hpp"
#include "cpm/testkit/unchecked.hpp"

int main(int argc, char** argv) {
  int version = 1;
  std::size_t count = 100;
  std::uint64_t seed = 1;
  std::string out;
  cpm::CpmContainersLength form = cpm::CpmContainersLength::WithoutExtensionBit;
  cpm::testkit::GenConfig cfg;
  cfg.unknown_extensions = false;
  bool cpm_message_id = false;      // header message id cpm(14), which dissectors need to look further
  cpm::Cdd cdd = cpm::Cdd::V2_1_1;  // v2: the CDD dialect of the values and of the encoding
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "cpm-random-corpus: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--version")
      version = std::stoi(next());
    else if (a == "--count")
      count = std::stoul(next());
    else if (a == "--seed")
      seed = std::stoull(next());
    else if (a == "--out")
      out = next();
    else if (a == "--unknown-extensions")
      cfg.unknown_extensions = true;
    else if (a == "--no-extension-values")
      cfg.extension_values = false;
    else if (a == "--cpm-message-id")
      cpm_message_id = true;
    else if (a == "--max-list")
      cfg.max_list = std::stoul(next());
    else if (a == "--violations")
      cfg.violations = std::stod(next());
    else if (a == "--cpm-containers-length") {
      std::string f = next();
      if (f == "with-extension-bit")
        form = cpm::CpmContainersLength::WithExtensionBit;
      else if (f == "without-extension-bit")
        form = cpm::CpmContainersLength::WithoutExtensionBit;
      else {
        std::cerr << "cpm-random-corpus: unknown form " << f << "\n";
        return 2;
      }
    } else if (a == "--cdd") {
      std::string d = next();
      if (d == "2.1.1")
        cdd = cpm::Cdd::V2_1_1;
      else if (d == "2.4.1")
        cdd = cpm::Cdd::V2_4_1;
      else {
        std::cerr << "cpm-random-corpus: unknown CDD edition " << d << " (2.1.1 or 2.4.1)\n";
        return 2;
      }
    } else if (a == "--help") {
      std::cout << "usage: cpm-random-corpus --version 1|2 --count N --seed S --out DIR\n"
                   "       [--cpm-containers-length with-extension-bit|without-extension-bit]\n"
                   "       [--unknown-extensions] [--no-extension-values] [--cpm-message-id] [--max-list N]\n"
                   "       [--cdd 2.1.1|2.4.1]   v2: values and encoding of CDD 3.1 (default) or CDD 4.x\n"
                   "       [--violations P]      each value, size or ENUMERATED index outside its constraint with\n"
                   "                             probability P where its bits can hold it; only messages that\n"
                   "                             decode() rejects are written\n";
      return 0;
    } else {
      std::cerr << "cpm-random-corpus: unknown argument " << a << "\n";
      return 2;
    }
  }
  if (out.empty() || (version != 1 && version != 2)) {
    std::cerr << "cpm-random-corpus: --out DIR and --version 1|2 are required\n";
    return 2;
  }
  cfg.cdd4 = cdd == cpm::Cdd::V2_4_1;
  std::filesystem::create_directories(out);
  std::mt19937_64 rng(seed);
  for (std::size_t i = 0; i < count; ++i) {
    auto m = cpm::testkit::random_message(rng, version, cfg);
    if (cpm_message_id) {
      if (auto* m1 = std::get_if<cpm::v1::CPM>(&m))
        m1->header.messageID = 14;
      else
        std::get<cpm::v2::CollectivePerceptionMessage>(m).header.messageId = 14;
    }
    const cpm::EncodeOptions eopt{.cpm_containers_length = form, .cdd = cdd};
    auto e = cfg.violations > 0 ? cpm::testkit::encode_unchecked(m, eopt) : cpm::encode(m, eopt);
    if (cfg.violations > 0 && e &&
        cpm::decode(*e.bytes, cpm::DecodeOptions{.cpm_containers_length = form, .cdd = cdd})) {
      --i;  // no violation came out: draw again
      continue;
    }
    if (!e) {
      std::cerr << "cpm-random-corpus: message " << i << ": " << e.error->to_string() << "\n";
      return 1;
    }
    char name[32];
    std::snprintf(name, sizeof name, "%04zu.uper", i);
    std::ofstream f(std::filesystem::path(out) / name, std::ios::binary);
    f.write(reinterpret_cast<const char*>(e.bytes->data()), static_cast<std::streamsize>(e.bytes->size()));
  }
  std::cout << "cpm-random-corpus: wrote " << count << " v" << version << " messages";
  if (version == 2) std::cout << " (CDD " << (cfg.cdd4 ? "4.x" : "3.1") << ")";
  std::cout << " to " << out << "\n";
  return 0;
}
