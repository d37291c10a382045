// PcapSource: every supported link type, VLAN tags, filters, truncation and bad files.
#include "lins/io/pcap_source.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

#include "lins/io/pcap_writer.hpp"
#include "test_frames.hpp"

namespace lins::io {
namespace {

using test::Bytes;
using test::IpSpec;
using namespace std::chrono_literals;

constexpr TimeNs kT0 = 1'700'000'000 * kNsPerSec + 123'456'789;

std::vector<SourceRecord> read_all(PcapSource& src, std::vector<Bytes>* payloads = nullptr) {
  std::vector<SourceRecord> out;
  SourceRecord rec;
  while (src.read(rec, 0ms) == ReadStatus::kOk) {
    out.push_back(rec);
    if (payloads != nullptr) payloads->emplace_back(rec.data.begin(), rec.data.end());
  }
  return out;
}

TEST(PcapSource, EthernetRoundTripThroughWriter) {
  test::TempDir dir("eth");
  const auto path = dir.file("a.pcap");
  {
    PcapWriter w(path);
    EXPECT_TRUE(w.write_udp(kT0, 0xC0A801C9, 2368, 0xC0A801FF, 2368, test::pattern(1206, 1)));
    EXPECT_TRUE(
        w.write_udp(kT0 + 1'000, 0xC0A801C9, 8308, 0xC0A801FF, 8308, test::pattern(512, 2)));
    EXPECT_TRUE(w.write_udp(kT0 + 2'000, 0x0A000001, 40000, 0xC0A801FF, 2368, test::pattern(3, 3)));
    EXPECT_EQ(w.records(), 3U);
  }
  PcapSource src(path);
  EXPECT_EQ(src.link_type(), 1);
  std::vector<Bytes> payloads;
  const auto recs = read_all(src, &payloads);
  ASSERT_EQ(recs.size(), 3U);
  EXPECT_EQ(payloads[0], test::pattern(1206, 1));
  EXPECT_EQ(payloads[1], test::pattern(512, 2));
  EXPECT_EQ(payloads[2], test::pattern(3, 3));
  EXPECT_EQ(recs[0].kind, SourceRecord::Kind::kDatagram);
  EXPECT_EQ(recs[0].src_ip, 0xC0A801C9U);
  EXPECT_EQ(recs[0].dst_ip, 0xC0A801FFU);
  EXPECT_EQ(recs[1].src_port, 8308);
  EXPECT_EQ(recs[2].src_ip, 0x0A000001U);
  EXPECT_EQ(recs[2].src_port, 40000);
  // Microsecond file: the stamp keeps microseconds.
  EXPECT_EQ(recs[0].receive_time, kT0 - 789);
  EXPECT_EQ(recs[1].receive_time, kT0 - 789 + 1'000);
  EXPECT_EQ(src.stats().records, 3U);
  EXPECT_EQ(src.stats().bytes, 1206U + 512U + 3U);
  SourceRecord rec;
  EXPECT_EQ(src.read(rec, 0ms), ReadStatus::kEndOfStream);
  EXPECT_EQ(src.read(rec, 0ms), ReadStatus::kEndOfStream);
}

TEST(PcapSource, WriterProducesValidIpv4HeaderChecksum) {
  test::TempDir dir("csum");
  const auto path = dir.file("a.pcap");
  {
    PcapWriter w(path);
    w.write_udp(kT0, 0xC0A801C9, 2368, 0xC0A80164, 2368, test::pattern(100, 9));
  }
  std::ifstream in(path, std::ios::binary);
  Bytes file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_EQ(file.size(), 24U + 16U + 14U + 20U + 8U + 100U);
  const ByteSpan ip = ByteSpan(file).subspan(24 + 16 + 14, 20);
  std::uint32_t sum = 0;  // one's complement sum over the header including the checksum
  for (std::size_t i = 0; i < 20; i += 2) sum += (ip[i] << 8U) | ip[i + 1];
  while (sum >> 16U) sum = (sum & 0xFFFF) + (sum >> 16U);
  EXPECT_EQ(sum, 0xFFFFU);
  EXPECT_NE(load_be<std::uint16_t>(ip, 10), 0);
  EXPECT_EQ(ip[9], 17);
}

// Writes one record per frame with the given link type; returns the file.
std::filesystem::path write_frames(const test::TempDir& dir, std::uint32_t link,
                                   const std::vector<Bytes>& frames, PcapFileOptions opt = {}) {
  const auto path = dir.file("frames.pcap");
  opt.link_type = link;
  PcapWriter w(path, opt);
  TimeNs t = kT0;
  for (const auto& f : frames) w.write_record(t += kNsPerMs, f);
  return path;
}

struct LinkCase {
  const char* label;
  std::uint32_t link;
  Bytes (*wrap)(const Bytes&);
};

class PcapLink : public ::testing::TestWithParam<LinkCase> {};

TEST_P(PcapLink, DeliversUdpAndSkipsUnrelated) {
  const auto& c = GetParam();
  test::TempDir dir(c.label);
  const Bytes p1 = test::pattern(1206, 4);
  const Bytes p2 = test::pattern(40, 5);
  IpSpec tcp;
  tcp.protocol = 6;
  const std::vector<Bytes> frames = {
      c.wrap(test::ipv4_udp({}, 2368, 2368, p1)),
      c.wrap(test::ipv4_udp(tcp, 2368, 2368, p2)),  // TCP: unrelated
      c.wrap(test::ipv4_udp({}, 8308, 8308, p2)),
  };
  PcapSource src(write_frames(dir, c.link, frames));
  std::vector<Bytes> payloads;
  const auto recs = read_all(src, &payloads);
  ASSERT_EQ(recs.size(), 2U) << c.label;
  EXPECT_EQ(payloads[0], p1);
  EXPECT_EQ(payloads[1], p2);
  EXPECT_EQ(recs[0].dst_port, 2368);
  EXPECT_EQ(recs[1].dst_port, 8308);
  EXPECT_EQ(recs[0].src_ip, 0xC0A801C9U);
  EXPECT_EQ(src.stats().filtered, 1U);
  EXPECT_EQ(recs[1].receive_time, kT0 - 789 + 3 * kNsPerMs);  // microsecond file
}

Bytes wrap_eth(const Bytes& l3) {
  return test::ethernet({}, 0x0800, l3);
}
Bytes wrap_vlan(const Bytes& l3) {
  return test::ethernet({0x8100}, 0x0800, l3);
}
Bytes wrap_qinq(const Bytes& l3) {
  return test::ethernet({0x88A8, 0x8100}, 0x0800, l3);
}
Bytes wrap_sll(const Bytes& l3) {
  return test::linux_sll(0x0800, l3);
}
Bytes wrap_sll_vlan(const Bytes& l3) {
  Bytes tagged = {0x00, 0x64, 0x08, 0x00};
  test::append(tagged, l3);
  return test::linux_sll(0x8100, tagged);
}
Bytes wrap_sll2(const Bytes& l3) {
  return test::linux_sll2(0x0800, l3);
}
Bytes wrap_sll2_vlan(const Bytes& l3) {
  Bytes tagged = {0x00, 0x64, 0x08, 0x00};
  test::append(tagged, l3);
  return test::linux_sll2(0x8100, tagged);
}
Bytes wrap_raw(const Bytes& l3) {
  return l3;
}

INSTANTIATE_TEST_SUITE_P(
    AllLinks, PcapLink,
    ::testing::Values(LinkCase{"ethernet", kLinkTypeEthernet, wrap_eth},
                      LinkCase{"vlan", kLinkTypeEthernet, wrap_vlan},
                      LinkCase{"qinq", kLinkTypeEthernet, wrap_qinq},
                      LinkCase{"sll", kLinkTypeLinuxSll, wrap_sll},
                      LinkCase{"sll_vlan", kLinkTypeLinuxSll, wrap_sll_vlan},
                      LinkCase{"sll2", kLinkTypeLinuxSll2, wrap_sll2},
                      LinkCase{"sll2_vlan", kLinkTypeLinuxSll2, wrap_sll2_vlan},
                      LinkCase{"raw", kLinkTypeRaw, wrap_raw}),
    [](const ::testing::TestParamInfo<LinkCase>& p) { return std::string(p.param.label); });

TEST(PcapSource, NanosecondAndBigEndianFiles) {
  for (const bool big : {false, true}) {
    for (const bool nano : {false, true}) {
      test::TempDir dir(std::string("ts") + (big ? "b" : "l") + (nano ? "n" : "u"));
      PcapFileOptions opt;
      opt.nanosecond = nano;
      opt.big_endian = big;
      const Bytes p = test::pattern(77, 6);
      const auto path =
          write_frames(dir, kLinkTypeEthernet, {wrap_eth(test::ipv4_udp({}, 1, 2368, p))}, opt);
      PcapSource src(path);
      std::vector<Bytes> payloads;
      const auto recs = read_all(src, &payloads);
      ASSERT_EQ(recs.size(), 1U);
      EXPECT_EQ(payloads[0], p);
      const TimeNs expected = kT0 + kNsPerMs;
      EXPECT_EQ(recs[0].receive_time, nano ? expected : expected - expected % kNsPerUs)
          << "big=" << big << " nano=" << nano;
    }
  }
}

TEST(PcapSource, FiltersByPortAndSourceAddress) {
  test::TempDir dir("filter");
  IpSpec other;
  other.src = 0x0A000002;
  const Bytes p = test::pattern(10, 7);
  const std::vector<Bytes> frames = {
      wrap_eth(test::ipv4_udp({}, 2368, 2368, p)),       // accepted
      wrap_eth(test::ipv4_udp({}, 53, 53, p)),           // wrong port
      wrap_eth(test::ipv4_udp(other, 2368, 2368, p)),    // wrong source
      wrap_eth(test::ipv4_udp({}, 8308, 8308, p)),       // accepted
      test::ethernet({}, 0x0806, test::pattern(28, 1)),  // ARP
      test::ethernet({}, 0x86DD, test::pattern(60, 1)),  // IPv6
  };
  PcapSource src(write_frames(dir, kLinkTypeEthernet, frames),
                 PcapFilter{{2368, 8308}, 0xC0A801C9});
  const auto recs = read_all(src);
  ASSERT_EQ(recs.size(), 2U);
  EXPECT_EQ(recs[0].dst_port, 2368);
  EXPECT_EQ(recs[1].dst_port, 8308);
  EXPECT_EQ(src.stats().filtered, 4U);
  EXPECT_EQ(src.stats().records, 2U);
}

TEST(PcapSource, IpOptionsFragmentsAndShortCaptures) {
  test::TempDir dir("ipopt");
  IpSpec options;
  options.option_words = 3;  // IHL 8
  IpSpec more_fragments;
  more_fragments.flags_fragment = 0x2000;
  IpSpec later_fragment;
  later_fragment.flags_fragment = 0x00B9;
  const Bytes p = test::pattern(200, 8);
  Bytes cut = wrap_eth(test::ipv4_udp({}, 2368, 2368, p));
  cut.erase(cut.end() - 50, cut.end());  // snapped: caplen < UDP length
  Bytes bad_udp = wrap_eth(test::ipv4_udp({}, 2368, 2368, {}));
  bad_udp[14 + 20 + 5] = 4;  // UDP length 4 < 8
  const std::vector<Bytes> frames = {
      wrap_eth(test::ipv4_udp(options, 2368, 2368, p)),
      wrap_eth(test::ipv4_udp(more_fragments, 2368, 2368, p)),
      wrap_eth(test::ipv4_udp(later_fragment, 2368, 2368, p)),
      cut,
      bad_udp,
      Bytes{0x01, 0x02, 0x03},  // runt: not even an Ethernet header
      wrap_eth(test::ipv4_udp({}, 2368, 2368, test::pattern(5, 1))),
  };
  PcapSource src(write_frames(dir, kLinkTypeEthernet, frames));
  std::vector<Bytes> payloads;
  const auto recs = read_all(src, &payloads);
  ASSERT_EQ(recs.size(), 2U);
  EXPECT_EQ(payloads[0], p);  // found after the 12 option bytes
  EXPECT_EQ(payloads[1], test::pattern(5, 1));
  EXPECT_EQ(src.stats().fragments, 2U);
  EXPECT_EQ(src.stats().truncated, 2U);  // the snapped datagram and the runt
  EXPECT_EQ(src.stats().malformed, 1U);
}

TEST(PcapSource, EthernetPaddingIsNotPayload) {
  test::TempDir dir("pad");
  Bytes f = wrap_eth(test::ipv4_udp({}, 2368, 2368, test::pattern(4, 1)));
  test::append(f, Bytes(60 - 46, 0xEE));  // padded to the minimum Ethernet frame (60)
  PcapSource src(write_frames(dir, kLinkTypeEthernet, {f}));
  std::vector<Bytes> payloads;
  ASSERT_EQ(read_all(src, &payloads).size(), 1U);
  EXPECT_EQ(payloads[0], test::pattern(4, 1));
}

TEST(PcapSource, CutOffLastRecordWarnsWithOffsetAndKeepsCompletePackets) {
  for (const std::size_t cut :
       {std::size_t{1}, std::size_t{1000}, std::size_t{16 + 1206 + 42 - 5}}) {
    test::TempDir dir("cut" + std::to_string(cut));
    const auto path = dir.file("cut.pcap");
    constexpr std::size_t kRecord = 16 + 14 + 20 + 8 + 1206;
    {
      PcapWriter w(path);
      for (int i = 0; i < 5; ++i) {
        w.write_udp(kT0 + i, 0xC0A801C9, 2368, 0xC0A801FF, 2368, test::pattern(1206, i));
      }
    }
    std::filesystem::resize_file(path, 24 + 5 * kRecord - cut);
    test::LogCapture log;
    PcapSource src(path);
    std::vector<Bytes> payloads;
    const auto recs = read_all(src, &payloads);
    ASSERT_EQ(recs.size(), 4U) << "cut " << cut;
    for (int i = 0; i < 4; ++i) EXPECT_EQ(payloads[i], test::pattern(1206, i));
    SourceRecord rec;
    EXPECT_EQ(src.read(rec, 0ms), ReadStatus::kEndOfStream);
    const std::uint64_t offset = 24 + 4 * kRecord;
    ASSERT_TRUE(src.truncated_tail_offset().has_value());
    EXPECT_EQ(*src.truncated_tail_offset(), offset);
    EXPECT_EQ(src.stats().truncated, 1U);
    EXPECT_EQ(src.stats().errors, 0U);
    const std::string text = log.text();
    EXPECT_NE(text.find(path.string()), std::string::npos) << text;
    EXPECT_NE(text.find("offset " + std::to_string(offset)), std::string::npos) << text;
    EXPECT_NE(text.find("warn"), std::string::npos) << text;
  }
}

TEST(PcapSource, NotAPcapNamesTheFile) {
  test::TempDir dir("bad");
  const auto path = dir.file("notes.txt");
  test::write_bytes(path, "this is not a capture file, just some text that is long enough\n");
  try {
    PcapSource src(path);
    FAIL() << "expected runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  const auto missing = dir.file("missing.pcap");
  try {
    PcapSource src(missing);
    FAIL() << "expected runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
}

TEST(PcapSource, UnsupportedLinkTypeNamesTheFileAndType) {
  test::TempDir dir("dlt");
  const auto path = write_frames(dir, 105, {test::pattern(30, 1)});  // IEEE 802.11
  try {
    PcapSource src(path);
    FAIL() << "expected runtime_error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
    EXPECT_NE(what.find("unsupported link type 105"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace lins::io
