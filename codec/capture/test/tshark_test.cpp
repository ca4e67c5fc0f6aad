// Wireshark as an independent reader of what we write and of the hand-written
// vectors the parser tests rely on. Skipped when tshark is not installed
// (/usr/bin/tshark, or the program named by $CPM_TSHARK).
//
// Field names checked with `tshark -G fields` (Wireshark 4.0): the GN
// dissector's fields are geonw.* (protocol filter name "gnw"), BTP-B's btpb.*.
// The payload is arbitrary bytes, so the ITS dissector (which would decode
// port 2009 as a CPM and report it malformed) is disabled.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "cpm/capture/its_frame.hpp"
#include "cpm/capture/pcap_writer.hpp"
#include "vectors.hpp"

namespace cpm::capture {
namespace {

using test::cat;
using test::TempFile;

std::string tshark_path() {
  if (const char* env = std::getenv("CPM_TSHARK"); env && *env) return env;
  return "/usr/bin/tshark";
}

const char* const kFields[] = {
    "geonw.bh.version",  "geonw.bh.nh",       "geonw.bh.lt",        "geonw.ch.nh",
    "geonw.ch.htype",    "geonw.ch.plength",  "geonw.ch.mhl",       "geonw.src_pos.addr",
    "geonw.src_pos.tst", "geonw.src_pos.lat", "geonw.src_pos.long", "geonw.src_pos.speed",
    "geonw.src_pos.hdg", "btpb.dstport",      "btpb.dstportinf",    "_ws.col.Source",
    "data.len",          "_ws.malformed",     "_ws.expert.message",
};

// One line of fields per frame, split at '|'.
std::vector<std::vector<std::string>> run_tshark(const std::string& pcap) {
  std::string cmd =
      "'" + tshark_path() + "' -n -r '" + pcap + "' --disable-protocol its -T fields -E separator='|' -E occurrence=a";
  for (const char* f : kFields) cmd += std::string(" -e ") + f;
  cmd += " 2>/dev/null";
  std::FILE* p = ::popen(cmd.c_str(), "r");
  std::vector<std::vector<std::string>> lines;
  if (!p) return lines;
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int status = ::pclose(p);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    for (std::size_t bar; (bar = line.find('|', start)) != std::string::npos; start = bar + 1)
      fields.push_back(line.substr(start, bar - start));
    fields.push_back(line.substr(start));
    fields.resize(std::size(kFields));
    lines.push_back(fields);
  }
  return lines;
}

std::string field(const std::vector<std::string>& line, const std::string& name) {
  for (std::size_t i = 0; i < std::size(kFields); ++i)
    if (name == kFields[i]) return line[i];
  ADD_FAILURE() << "no field " << name;
  return {};
}

#define SKIP_WITHOUT_TSHARK()                          \
  if (::access(tshark_path().c_str(), X_OK) != 0) {    \
    GTEST_SKIP() << tshark_path() << " not installed"; \
  }

TEST(Tshark, ReadsFramesWrittenByItsFrameAndPcapWriter) {
  SKIP_WITHOUT_TSHARK();
  struct Case {
    FrameSpec spec;
    Bytes payload;
  };
  std::vector<Case> cases(3);
  cases[0].payload = {0x02, 0x0e, 0x00, 0x00, 0x30, 0x39, 0x81, 0x7f, 0xff};  // arbitrary
  cases[1].payload = Bytes(200, 0xa5);
  cases[1].spec.source = {false, 15, 0, {0x0a, 0x0b, 0x0c, 0x0d, 0x0e, 0x0f}};
  cases[1].spec.latitude = -337654321;
  cases[1].spec.longitude = 1512345678;
  cases[1].spec.speed = 2500;
  cases[1].spec.heading = 3599;
  cases[1].spec.gn_timestamp = 0xfedcba98;
  cases[2].payload = {0x00};
  cases[2].spec.btp_port = 2001;
  cases[2].spec.btp_port_info = 7;
  cases[2].spec.lifetime_ms = 600'000;  // 60 x 10 s = 0xf2 = 242

  TempFile file(".pcap");
  {
    Bytes out;
    PcapWriter w(out);
    std::int64_t t = 1715949045;
    for (Case& c : cases) {
      c.spec.payload = c.payload;
      ASSERT_TRUE(w.write({t++, 0}, its_frame(c.spec)));
    }
    file.write(out);
  }
  const auto lines = run_tshark(file.path());
  ASSERT_EQ(lines.size(), cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    SCOPED_TRACE("frame " + std::to_string(i + 1));
    const auto& l = lines[i];
    const FrameSpec& s = cases[i].spec;
    EXPECT_EQ(field(l, "geonw.bh.version"), "1");
    EXPECT_EQ(field(l, "geonw.bh.nh"), "1");
    EXPECT_EQ(field(l, "geonw.bh.lt"), std::to_string(encode_lifetime(s.lifetime_ms)));
    EXPECT_EQ(field(l, "geonw.ch.nh"), "2");        // BTP-B
    EXPECT_EQ(field(l, "geonw.ch.htype"), "0x50");  // TSB, single hop: SHB
    EXPECT_EQ(field(l, "geonw.ch.plength"), std::to_string(4 + cases[i].payload.size()));
    EXPECT_EQ(field(l, "geonw.ch.mhl"), "1");
    EXPECT_EQ(field(l, "_ws.col.Source"), s.source.to_string());
    EXPECT_EQ(field(l, "geonw.src_pos.tst"), std::to_string(s.gn_timestamp));
    EXPECT_EQ(field(l, "geonw.src_pos.lat"), std::to_string(s.latitude));
    EXPECT_EQ(field(l, "geonw.src_pos.long"), std::to_string(s.longitude));
    EXPECT_EQ(field(l, "geonw.src_pos.speed"), std::to_string(s.speed));
    EXPECT_EQ(field(l, "geonw.src_pos.hdg"), std::to_string(s.heading));
    EXPECT_EQ(field(l, "btpb.dstport"), std::to_string(s.btp_port));
    char info[8];
    std::snprintf(info, sizeof info, "0x%04x", s.btp_port_info);
    EXPECT_EQ(field(l, "btpb.dstportinf"), info);
    EXPECT_EQ(field(l, "data.len"), std::to_string(cases[i].payload.size()));
    EXPECT_EQ(field(l, "_ws.malformed"), "");
    EXPECT_EQ(field(l, "_ws.expert.message"), "");  // not even notes
  }
  EXPECT_EQ(field(lines[0], "_ws.col.Source"), "0.5.0.02:00:00:00:00:01");  // the default source
}

TEST(Tshark, AgreesWithTheHandWrittenVectors) {
  SKIP_WITHOUT_TSHARK();
  struct Case {
    const char* name;
    std::uint32_t linktype;
    Bytes frame;
    const char* expert;  // what Wireshark notes, if anything
  };
  const Case cases[] = {
      {"Ethernet SHB", 1, test::kShbFrame, ""},
      // Wireshark notes RHL < 5 whenever the basic header's next header is not
      // the common header, even for SHB.
      {"Ethernet signed SHB", 1, test::kSignedShbFrame, "\"Remain Hop Limit\" only 1"},
      {"Linux cooked", 113, cat({test::kLinuxSll, test::kShbPacket}), ""},
      {"Linux cooked v2", 276, cat({test::kLinuxSll2, test::kShbPacket}), ""},
      {"802.11 QoS data", 105, cat({test::kQosDataHeader, test::kLlcSnap, test::kShbPacket}), ""},
      {"radiotap + 802.11 with FCS", 127,
       cat({test::radiotap_tsft_flags(0x10),
            test::kQosDataHeader,
            test::kLlcSnap,
            test::kShbPacket,
            {0x9a, 0xbc, 0xde, 0xf0}}),
       ""},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    Bytes out;
    PcapWriter w(out, {PcapWriter::Precision::Nanoseconds, c.linktype, 262144});
    ASSERT_TRUE(w.write({1715949045, 0}, c.frame));
    TempFile file(".pcap");
    file.write(out);
    const auto lines = run_tshark(file.path());
    ASSERT_EQ(lines.size(), 1u);
    const auto& l = lines[0];
    EXPECT_EQ(field(l, "geonw.bh.version"), "1");
    EXPECT_EQ(field(l, "geonw.ch.htype"), "0x50");
    EXPECT_EQ(field(l, "geonw.ch.plength"), "9");
    EXPECT_EQ(field(l, "geonw.src_pos.addr"), "9400021122334455");
    EXPECT_EQ(field(l, "_ws.col.Source"), "1.5.0.02:11:22:33:44:55");
    EXPECT_EQ(field(l, "geonw.src_pos.tst"), "305419896");  // 0x12345678
    EXPECT_EQ(field(l, "geonw.src_pos.lat"), "481234567");
    EXPECT_EQ(field(l, "geonw.src_pos.long"), "-11234567");
    EXPECT_EQ(field(l, "geonw.src_pos.speed"), "-100");
    EXPECT_EQ(field(l, "geonw.src_pos.hdg"), "1800");
    EXPECT_EQ(field(l, "btpb.dstport"), "2009");
    EXPECT_EQ(field(l, "data.len"), "5");
    EXPECT_EQ(field(l, "_ws.malformed"), "");
    EXPECT_EQ(field(l, "_ws.expert.message"), c.expert);
  }
}

}  // namespace
}  // namespace cpm::capture
