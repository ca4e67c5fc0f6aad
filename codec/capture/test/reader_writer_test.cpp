// PcapWriter output bytes, CaptureReader over pcap / pcapng / stdin, truncated
// captures, and the round trip its_frame -> PcapWriter -> file -> CaptureReader
// -> parse_its_packet.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <tuple>
#include <vector>

#include "cpm/capture/capture_reader.hpp"
#include "cpm/capture/its_frame.hpp"
#include "cpm/capture/its_packet.hpp"
#include "cpm/capture/pcap_writer.hpp"
#include "vectors.hpp"

namespace cpm::capture {
namespace {

using test::cat;
using test::TempFile;

// ---- PcapWriter ----------------------------------------------------------------

TEST(PcapWriter, FileHeaderBytes) {
  const Bytes nano = {
      0x4d, 0x3c, 0xb2, 0xa1,  // magic 0xa1b23c4d (nanosecond), little-endian
      0x02, 0x00, 0x04, 0x00,  // version 2.4
      0x00, 0x00, 0x00, 0x00,  // thiszone 0
      0x00, 0x00, 0x00, 0x00,  // sigfigs 0
      0x00, 0x00, 0x04, 0x00,  // snaplen 262144
      0x01, 0x00, 0x00, 0x00,  // linktype 1 Ethernet
  };
  EXPECT_EQ(PcapWriter::file_header({}), nano);
  Bytes micro = nano;
  micro[0] = 0xd4;  // magic 0xa1b2c3d4 (microsecond)
  micro[1] = 0xc3;
  EXPECT_EQ(PcapWriter::file_header({PcapWriter::Precision::Microseconds, 1, 262144}), micro);

  Bytes out;
  PcapWriter empty(out);
  ASSERT_TRUE(empty.write_header());
  ASSERT_TRUE(empty.write_header());  // only once
  EXPECT_EQ(out, nano);
}

TEST(PcapWriter, RecordBytes) {
  Bytes out;
  PcapWriter w(out);
  ASSERT_TRUE(w.write({1715949045, 123456789}, test::kPayload));
  const Bytes expected = cat({
      PcapWriter::file_header({}),
      {0xf5, 0x4d, 0x47, 0x66},  // ts_sec 1715949045
      {0x15, 0xcd, 0x5b, 0x07},  // ts_nsec 123456789
      {0x05, 0x00, 0x00, 0x00},  // incl_len 5
      {0x05, 0x00, 0x00, 0x00},  // orig_len 5
      test::kPayload,
  });
  EXPECT_EQ(out, expected);
  EXPECT_EQ(w.frames_written(), 1u);
  EXPECT_EQ(w.bytes_written(), expected.size());
}

TEST(PcapWriter, MicrosecondsSnaplenAndOriginalLength) {
  Bytes out;
  PcapWriter w(out, {PcapWriter::Precision::Microseconds, 1, 3});
  ASSERT_TRUE(w.write({1715949045, 123456789}, test::kPayload, 1000));
  const Bytes record(out.begin() + 24, out.end());
  const Bytes expected = {
      0xf5, 0x4d, 0x47, 0x66,  // ts_sec
      0x40, 0xe2, 0x01, 0x00,  // ts_usec 123456 (nanoseconds / 1000)
      0x03, 0x00, 0x00, 0x00,  // incl_len 3: the snap length
      0xe8, 0x03, 0x00, 0x00,  // orig_len 1000 as given
      0xde, 0xad, 0xbe,        // the first 3 bytes
  };
  EXPECT_EQ(record, expected);
}

TEST(PcapWriter, RejectsTimesPcapCannotHold) {
  Bytes out;
  PcapWriter w(out);
  WriteStatus s = w.write({-1, 0}, test::kPayload);
  EXPECT_FALSE(s);
  EXPECT_EQ(s.error,
            "pcap writer: frame 1: time -1.0 does not fit a pcap record (unsigned 32-bit seconds, "
            "nanoseconds < 1e9)");
  EXPECT_FALSE(w.write({0x100000000LL, 0}, test::kPayload));
  EXPECT_FALSE(w.write({0, 1'000'000'000}, test::kPayload));
  EXPECT_TRUE(out.empty());                      // nothing written, not even the header
  EXPECT_TRUE(w.write({0, 0}, test::kPayload));  // still usable
}

TEST(PcapWriter, StreamAndFileSinksWriteTheSameBytes) {
  Bytes buffer;
  std::ostringstream stream;
  TempFile file(".pcap");
  std::FILE* f = std::fopen(file.path().c_str(), "wb");
  ASSERT_NE(f, nullptr);
  PcapWriter a(buffer), b(stream), c(f);
  for (PcapWriter* w : {&a, &b, &c}) {
    ASSERT_TRUE(w->write({100, 1}, test::kShbFrame));
    ASSERT_TRUE(w->write({101, 2}, test::kPayload));
    ASSERT_TRUE(w->flush());
  }
  std::fclose(f);
  const std::string s = stream.str();
  EXPECT_EQ(Bytes(s.begin(), s.end()), buffer);
  EXPECT_EQ(std::filesystem::file_size(file.path()), buffer.size());
}

TEST(PcapWriter, WriteErrorsAreReported) {
  std::ostringstream stream;
  stream.setstate(std::ios::badbit);
  PcapWriter w(stream);
  EXPECT_EQ(w.write({0, 0}, test::kPayload).error, "pcap writer: write to stream failed");
  EXPECT_FALSE(w.write({0, 0}, test::kPayload));  // sticky
}

// ---- round trip ----------------------------------------------------------------

TEST(RoundTrip, ItsFramesThroughAPcapFile) {
  const Bytes payload1 = {0x01, 0x02, 0x03};
  const Bytes payload2(300, 0xab);
  const Timestamp t1{1715949045, 123456789}, t2{1715949046, 999999999};
  FrameSpec spec;
  spec.source = {false, 15, 0, {0x0a, 0x0b, 0x0c, 0x0d, 0x0e, 0x0f}};
  spec.latitude = -337654321;
  spec.longitude = 1512345678;

  TempFile file(".pcap");
  {
    std::FILE* f = std::fopen(file.path().c_str(), "wb");
    ASSERT_NE(f, nullptr);
    PcapWriter w(f);
    spec.gn_timestamp = its_timestamp_ms(t1);
    spec.payload = payload1;
    ASSERT_TRUE(w.write(t1, its_frame(spec)));
    spec.gn_timestamp = its_timestamp_ms(t2);
    spec.payload = payload2;
    ASSERT_TRUE(w.write(t2, its_frame(spec)));
    ASSERT_EQ(std::fclose(f), 0);
  }

  CaptureOpenResult opened = CaptureReader::open(file.path());
  ASSERT_TRUE(opened) << opened.error;
  CaptureReader& reader = *opened.reader;
  EXPECT_EQ(reader.linktype(), linktype::ethernet);
  EXPECT_EQ(reader.snaplen(), 262144u);
  EXPECT_EQ(reader.size(), std::filesystem::file_size(file.path()));

  const Bytes* payloads[] = {&payload1, &payload2};
  const Timestamp times[] = {t1, t2};
  for (int i = 0; i < 2; ++i) {
    std::optional<Frame> frame = reader.next();
    ASSERT_TRUE(frame);
    EXPECT_EQ(frame->number, static_cast<std::uint64_t>(i + 1));
    EXPECT_EQ(frame->time, times[i]);
    EXPECT_EQ(frame->linktype, linktype::ethernet);
    EXPECT_EQ(frame->caplen, 14 + 4 + 8 + 28 + 4 + payloads[i]->size());
    EXPECT_EQ(frame->len, frame->caplen);
    ASSERT_EQ(frame->bytes.size(), frame->caplen);
    const ItsPacketResult r = parse_its_packet(frame->linktype, frame->bytes);
    ASSERT_EQ(r.status, ItsPacketResult::Status::Packet) << r.message;
    EXPECT_EQ(Bytes(r.packet->payload.begin(), r.packet->payload.end()), *payloads[i]);
    EXPECT_EQ(r.packet->gn->source.address, spec.source);
    EXPECT_EQ(r.packet->gn->source.address.to_string(), "0.15.0.0a:0b:0c:0d:0e:0f");
    EXPECT_EQ(r.packet->gn->source.timestamp, its_timestamp_ms(times[i]));
    EXPECT_EQ(r.packet->gn->source.latitude, -337654321);
    EXPECT_EQ(r.packet->gn->source.longitude, 1512345678);
    if (i == 0) {
      EXPECT_EQ(reader.bytes_read(), 24u + 16 + frame->caplen);  // exact file position
    }
  }
  EXPECT_FALSE(reader.next());
  EXPECT_FALSE(reader.error());
  EXPECT_FALSE(reader.next());  // stays at the end
  EXPECT_EQ(reader.frames_read(), 2u);
  EXPECT_EQ(reader.bytes_read(), *reader.size());
}

TEST(RoundTrip, MicrosecondPcapIsReadAsNanoseconds) {
  Bytes out;
  PcapWriter w(out, {PcapWriter::Precision::Microseconds, 1, 262144});
  ASSERT_TRUE(w.write({1715949045, 123456789}, test::kShbFrame));
  TempFile file(".pcap");
  file.write(out);
  CaptureOpenResult opened = CaptureReader::open(file.path());
  ASSERT_TRUE(opened) << opened.error;
  std::optional<Frame> frame = opened.reader->next();
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->time, (Timestamp{1715949045, 123456000}));
}

// ---- damaged captures -------------------------------------------------------------

// Three 63-byte frames: file header 24, records at 24, 103, 182 (16-byte
// record header + 63 bytes each), 261 bytes in all; frame 3's data at 198.
Bytes three_frames() {
  Bytes out;
  PcapWriter w(out);
  for (std::int64_t s = 1; s <= 3; ++s) EXPECT_TRUE(w.write({s, 0}, test::kShbFrame));
  EXPECT_EQ(out.size(), 261u);
  return out;
}

void expect_two_frames_then(const Bytes& capture, const std::string& error) {
  TempFile file(".pcap");
  file.write(capture);
  CaptureOpenResult opened = CaptureReader::open(file.path());
  ASSERT_TRUE(opened) << opened.error;
  CaptureReader& reader = *opened.reader;
  for (std::uint64_t n = 1; n <= 2; ++n) {
    std::optional<Frame> frame = reader.next();
    ASSERT_TRUE(frame);
    EXPECT_EQ(frame->number, n);
    EXPECT_EQ(Bytes(frame->bytes.begin(), frame->bytes.end()), test::kShbFrame);
    EXPECT_FALSE(reader.error());
  }
  EXPECT_FALSE(reader.next());
  ASSERT_TRUE(reader.error());
  EXPECT_EQ(*reader.error(), error);
  EXPECT_FALSE(reader.next());
}

TEST(DamagedCapture, CutInTheMiddleOfFrame3) {
  const Bytes full = three_frames();
  expect_two_frames_then(Bytes(full.begin(), full.begin() + 198 + 20),
                         "frame 3: truncated dump file; tried to read 63 captured bytes, only got 20");
}

TEST(DamagedCapture, CutInFrame3RecordHeader) {
  const Bytes full = three_frames();
  expect_two_frames_then(Bytes(full.begin(), full.begin() + 182 + 7),
                         "frame 3: truncated dump file; tried to read 16 header bytes, only got 7");
}

TEST(DamagedCapture, CleanEndAfterFrame2) {
  const Bytes full = three_frames();
  TempFile file(".pcap");
  file.write(Bytes(full.begin(), full.begin() + 182));
  CaptureOpenResult opened = CaptureReader::open(file.path());
  ASSERT_TRUE(opened) << opened.error;
  EXPECT_TRUE(opened.reader->next());
  EXPECT_TRUE(opened.reader->next());
  EXPECT_FALSE(opened.reader->next());
  EXPECT_FALSE(opened.reader->error());
}

TEST(DamagedCapture, OpenErrors) {
  CaptureOpenResult missing = CaptureReader::open("/nonexistent/x.pcap");
  EXPECT_FALSE(missing);
  EXPECT_EQ(missing.error, "/nonexistent/x.pcap: cannot open capture: No such file or directory");

  TempFile garbage(".pcap");
  garbage.write(Bytes(40, 0x42));
  CaptureOpenResult g = CaptureReader::open(garbage.path());
  EXPECT_FALSE(g);
  EXPECT_EQ(g.error, garbage.path() + ": cannot open capture: unknown file format");

  TempFile empty(".pcap");
  empty.write({});
  CaptureOpenResult e = CaptureReader::open(empty.path());
  EXPECT_FALSE(e);
  EXPECT_NE(e.error.find(empty.path() + ": cannot open capture: "), std::string::npos) << e.error;
}

// ---- the reader's own pcap records against libpcap's ---------------------------------

// A pcap file in a regular file has its records read by CaptureReader itself (capture_reader.cpp,
// Records); a stream that is no file (here one over memory, whose position ftello still
// gives), by libpcap. Everything they give must be the same.
struct Reading {
  bool opened = false;
  std::vector<std::tuple<std::uint64_t, Timestamp, int, std::uint32_t, std::uint32_t, Bytes, std::uint64_t>> frames;
  std::optional<std::string> error;
};

Reading read_all(CaptureOpenResult opened) {
  Reading r;
  r.opened = bool(opened);
  if (!opened) return r;
  CaptureReader& reader = *opened.reader;
  while (std::optional<Frame> f = reader.next())
    r.frames.emplace_back(f->number, f->time, f->linktype, f->caplen, f->len, Bytes(f->bytes.begin(), f->bytes.end()),
                          reader.bytes_read());
  EXPECT_FALSE(reader.next());
  r.error = reader.error();
  return r;
}

void expect_read_as_libpcap_reads(const Bytes& capture, const std::string& what) {
  TempFile file(".pcap");
  file.write(capture);
  const Reading own = read_all(CaptureReader::open(file.path()));
  Bytes copy = capture;
  const Reading lib = read_all(CaptureReader::open(::fmemopen(copy.data(), copy.size(), "rb"), "memory"));
  ASSERT_EQ(own.opened, lib.opened) << what;
  // The tools hand over a regular file as a stream: read by CaptureReader too.
  const Reading tools = read_all(CaptureReader::open(std::fopen(file.path().c_str(), "rb"), "stream"));
  EXPECT_EQ(tools.frames, own.frames) << what;
  EXPECT_EQ(tools.error, own.error) << what;
  EXPECT_EQ(own.frames, lib.frames) << what;
  EXPECT_EQ(own.error, lib.error) << what;
}

// The same capture written on a host of the other byte order.
Bytes other_byte_order(Bytes c) {
  auto swap = [&](std::size_t at, std::size_t n) { std::reverse(c.begin() + at, c.begin() + at + n); };
  swap(0, 4);
  swap(4, 2);
  swap(6, 2);
  for (std::size_t at : {8, 12, 16, 20}) swap(at, 4);
  for (std::size_t at = 24; at + 16 <= c.size();) {
    const std::uint32_t caplen = c[at + 8] | c[at + 9] << 8 | c[at + 10] << 16 | std::uint32_t{c[at + 11]} << 24;
    for (std::size_t f = 0; f < 16; f += 4) swap(at + f, 4);
    at += 16 + caplen;
  }
  return c;
}

void put32(Bytes& c, std::size_t at, std::uint32_t v) {  // little-endian, as PcapWriter writes
  for (int i = 0; i < 4; ++i) c[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

TEST(OwnRecords, ReadAsLibpcapReadsThemWhereverTheFileEnds) {
  Bytes micro;
  PcapWriter w(micro, {PcapWriter::Precision::Microseconds, 1, 262144});
  for (std::int64_t s = 1; s <= 3; ++s) ASSERT_TRUE(w.write({s, 999999000}, test::kShbFrame));
  Bytes cut_to_40 = three_frames();  // records of 63 bytes, longer than the snapshot length
  put32(cut_to_40, 16, 40);
  Bytes no_snaplen = three_frames();
  put32(no_snaplen, 16, 0);
  Bytes huge = three_frames();  // frame 2 claims more than any link type's maximum
  put32(huge, 103 + 8, 300000);
  Bytes big_snaplen = huge;  // and a snapshot length above that maximum (libpcap keeps it)
  put32(big_snaplen, 16, 17039360);
  Bytes times = three_frames();  // the time fields' high bits set
  put32(times, 24, 0xfffffff0);
  put32(times, 28, 0xffffffff);
  put32(times, 103 + 4, 0x80000000);
  Bytes micro_times = micro;
  put32(micro_times, 24, 0x80000001);
  put32(micro_times, 28, 0x7fffffff);
  const std::pair<const char*, Bytes> captures[] = {{"nanoseconds", three_frames()},
                                                    {"microseconds", micro},
                                                    {"cut to the snapshot length", cut_to_40},
                                                    {"snapshot length 0", no_snaplen},
                                                    {"a record too long", huge},
                                                    {"a snapshot length too long", big_snaplen},
                                                    {"times", times},
                                                    {"microsecond times", micro_times}};
  for (const auto& [what, capture] : captures) {
    for (const bool swapped : {false, true}) {
      const Bytes c = swapped ? other_byte_order(capture) : capture;
      for (std::size_t size = 24; size <= c.size(); ++size)
        expect_read_as_libpcap_reads(
            Bytes(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(size)),
            std::string(what) + ", " + std::to_string(size) + " bytes" + (swapped ? ", other byte order" : ""));
    }
  }
}

TEST(OwnRecords, ReadAsLibpcapReadsThemWhateverTheHeadersSay) {
  // Random octets put into the headers and records of a good capture (the magic kept), and
  // every link type CaptureReader reads itself or leaves to libpcap.
  std::uint32_t seed = 17;
  auto next = [&] { return seed = seed * 1664525u + 1013904223u; };
  for (int round = 0; round < 600; ++round) {
    Bytes c = round % 2 ? three_frames() : other_byte_order(three_frames());
    const int changes = 1 + static_cast<int>(next() % 3);
    for (int k = 0; k < changes; ++k) c[4 + next() % (c.size() - 4)] = static_cast<std::uint8_t>(next() >> 24);
    expect_read_as_libpcap_reads(c, "round " + std::to_string(round));
  }
  for (std::uint32_t linktype : {1u, 105u, 113u, 127u, 147u, 276u}) {
    Bytes c = three_frames();
    put32(c, 20, linktype);
    expect_read_as_libpcap_reads(c, "link type " + std::to_string(linktype));
    expect_read_as_libpcap_reads(other_byte_order(c), "link type " + std::to_string(linktype) + ", other byte order");
  }
}

// ---- pcapng ------------------------------------------------------------------------

void le16(Bytes& b, std::uint16_t v) {
  b.push_back(static_cast<std::uint8_t>(v));
  b.push_back(static_cast<std::uint8_t>(v >> 8));
}
void le32(Bytes& b, std::uint32_t v) {
  le16(b, static_cast<std::uint16_t>(v));
  le16(b, static_cast<std::uint16_t>(v >> 16));
}

// Section header block (pcapng spec 4.1), 28 bytes, no options.
Bytes pcapng_shb() {
  Bytes b;
  le32(b, 0x0a0d0d0a);  // block type
  le32(b, 28);          // block total length
  le32(b, 0x1a2b3c4d);  // byte-order magic (written little-endian: 4d 3c 2b 1a)
  le16(b, 1);           // major version 1
  le16(b, 0);           // minor version 0
  le32(b, 0xffffffff);  // section length -1 (not given), 64 bits
  le32(b, 0xffffffff);
  le32(b, 28);  // block total length again
  return b;
}

// Interface description block (4.2): linktype Ethernet; with if_tsresol 9
// (nanoseconds) when `nanoseconds`, else the default resolution 10^-6.
Bytes pcapng_idb(bool nanoseconds) {
  Bytes b;
  const std::uint32_t length = nanoseconds ? 32 : 20;
  le32(b, 0x00000001);  // block type
  le32(b, length);      // block total length
  le16(b, 1);           // LinkType 1 Ethernet
  le16(b, 0);           // reserved
  le32(b, 262144);      // SnapLen
  if (nanoseconds) {
    le16(b, 9);                       // option if_tsresol
    le16(b, 1);                       // option length 1
    b.insert(b.end(), {9, 0, 0, 0});  // 10^-9, padded to 32 bits
    le16(b, 0);                       // opt_endofopt
    le16(b, 0);
  }
  le32(b, length);
  return b;
}

// Enhanced packet block (4.3) on interface 0, timestamp in interface units.
Bytes pcapng_epb(std::uint64_t timestamp, const Bytes& data) {
  Bytes b;
  const std::size_t padded = (data.size() + 3) & ~std::size_t{3};
  const auto length = static_cast<std::uint32_t>(32 + padded);
  le32(b, 0x00000006);                                   // block type
  le32(b, length);                                       // block total length
  le32(b, 0);                                            // interface ID
  le32(b, static_cast<std::uint32_t>(timestamp >> 32));  // timestamp (upper)
  le32(b, static_cast<std::uint32_t>(timestamp));        // timestamp (lower)
  le32(b, static_cast<std::uint32_t>(data.size()));      // captured length
  le32(b, static_cast<std::uint32_t>(data.size()));      // original length
  b.insert(b.end(), data.begin(), data.end());
  b.resize(b.size() + padded - data.size(), 0);  // pad to 32 bits
  le32(b, length);
  return b;
}

TEST(Pcapng, NanosecondInterface) {
  // 1715949045.123456789 s and 1715949046.000000001 s as nanosecond counts.
  const Bytes capture = cat({pcapng_shb(), pcapng_idb(true), pcapng_epb(1715949045'123456789ULL, test::kShbFrame),
                             pcapng_epb(1715949046'000000001ULL, test::kPayload)});
  TempFile file(".pcapng");
  file.write(capture);
  CaptureOpenResult opened = CaptureReader::open(file.path());
  ASSERT_TRUE(opened) << opened.error;
  CaptureReader& reader = *opened.reader;
  EXPECT_EQ(reader.linktype(), linktype::ethernet);

  std::optional<Frame> f1 = reader.next();
  ASSERT_TRUE(f1);
  EXPECT_EQ(f1->number, 1u);
  EXPECT_EQ(f1->time, (Timestamp{1715949045, 123456789}));
  EXPECT_EQ(f1->caplen, 63u);
  const ItsPacketResult r = parse_its_packet(f1->linktype, f1->bytes);
  ASSERT_EQ(r.status, ItsPacketResult::Status::Packet) << r.message;
  EXPECT_EQ(Bytes(r.packet->payload.begin(), r.packet->payload.end()), test::kPayload);

  std::optional<Frame> f2 = reader.next();
  ASSERT_TRUE(f2);
  EXPECT_EQ(f2->time, (Timestamp{1715949046, 1}));
  EXPECT_EQ(Bytes(f2->bytes.begin(), f2->bytes.end()), test::kPayload);
  EXPECT_FALSE(reader.next());
  EXPECT_FALSE(reader.error());
  EXPECT_EQ(reader.bytes_read(), capture.size());
}

TEST(Pcapng, DefaultMicrosecondInterface) {
  const Bytes capture =
      cat({pcapng_shb(), pcapng_idb(false), pcapng_epb(1715949045'123456ULL, test::kShbFrame)});  // microseconds
  TempFile file(".pcapng");
  file.write(capture);
  CaptureOpenResult opened = CaptureReader::open(file.path());
  ASSERT_TRUE(opened) << opened.error;
  std::optional<Frame> f = opened.reader->next();
  ASSERT_TRUE(f);
  EXPECT_EQ(f->time, (Timestamp{1715949045, 123456000}));
}

TEST(Pcapng, TruncatedBlock) {
  const Bytes full =
      cat({pcapng_shb(), pcapng_idb(true), pcapng_epb(1, test::kShbFrame), pcapng_epb(2, test::kShbFrame)});
  TempFile file(".pcapng");
  file.write(Bytes(full.begin(), full.end() - 10));
  CaptureOpenResult opened = CaptureReader::open(file.path());
  ASSERT_TRUE(opened) << opened.error;
  EXPECT_TRUE(opened.reader->next());
  EXPECT_FALSE(opened.reader->next());
  ASSERT_TRUE(opened.reader->error());
  EXPECT_EQ(opened.reader->error()->rfind("frame 2: truncated", 0), 0u) << *opened.reader->error();
}

// libpcap would size its buffer from a D-Bus record's claimed length (up to
// 128 MiB) before finding the file short: such captures are refused at open.
TEST(LinkTypes, FramesOfManyMegabytesAreRefusedAtOpen) {
  Bytes pcap = three_frames();
  pcap[20] = 231;  // DLT_DBUS, little-endian file header
  pcap[21] = 0;
  TempFile a(".pcap");
  a.write(pcap);
  CaptureOpenResult p = CaptureReader::open(a.path());
  EXPECT_FALSE(p);
  EXPECT_EQ(p.error, a.path() +
                         ": cannot open capture: link type 231 (D-Bus) carries no ITS packets, and its "
                         "frames may claim up to 128 MiB each");

  Bytes idb = pcapng_idb(false);
  idb[8] = 0x17;  // 279 = DLT_EBHSCR
  idb[9] = 0x01;
  TempFile b(".pcapng");
  b.write(cat({pcapng_shb(), idb, pcapng_epb(1, test::kShbFrame)}));
  CaptureOpenResult g = CaptureReader::open(b.path());
  EXPECT_FALSE(g);
  EXPECT_EQ(g.error, b.path() +
                         ": cannot open capture: link type 279 (EBHSCR) carries no ITS packets, and its "
                         "frames may claim up to 8 MiB each");

  pcap[20] = 249;  // DLT_USBPCAP: at most 1 MiB, read as before
  TempFile c(".pcap");
  c.write(pcap);
  CaptureOpenResult u = CaptureReader::open(c.path());
  ASSERT_TRUE(u) << u.error;
  EXPECT_TRUE(u.reader->next());
}

// ---- standard input -------------------------------------------------------------------

TEST(Stdin, ReadsAPipe) {
  const Bytes capture = three_frames();
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  ASSERT_EQ(::write(fds[1], capture.data(), capture.size()), static_cast<ssize_t>(capture.size()));
  ::close(fds[1]);
  const int saved = ::dup(0);
  ASSERT_EQ(::dup2(fds[0], 0), 0);
  ::close(fds[0]);
  {
    CaptureOpenResult opened = CaptureReader::open("-");
    ASSERT_TRUE(opened) << opened.error;
    CaptureReader& reader = *opened.reader;
    EXPECT_FALSE(reader.size().has_value());  // a pipe has no size
    int frames = 0;
    while (std::optional<Frame> f = reader.next()) {
      ++frames;
      EXPECT_EQ(f->number, static_cast<std::uint64_t>(frames));
    }
    EXPECT_EQ(frames, 3);
    EXPECT_FALSE(reader.error());
    EXPECT_EQ(reader.bytes_read(), capture.size());  // the estimate is exact for pcap
  }
  ::dup2(saved, 0);
  ::close(saved);
  std::clearerr(stdin);
}

}  // namespace
}  // namespace cpm::capture
