// The sensor front ends (lins/frontend): the one port rule, the lidar-driver interface for both
// models, scans from an encoded VLP-16 stream (both scans a single packet can complete), and the
// IMU path through the ImuSampleExtractor (packet counter over every message, StatusByte).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

#include "drivers/robosense/rs16_encoder.hpp"
#include "drivers/velodyne/vlp16_encoder.hpp"
#include "drivers/xsens/xbus_constants.hpp"
#include "drivers/xsens/xbus_writer.hpp"
#include "lins/core/config.hpp"
#include "lins/frontend/imu_front_end.hpp"
#include "lins/frontend/lidar_driver.hpp"
#include "lins/frontend/lidar_front_end.hpp"

namespace lins {
namespace {

constexpr TimeNs kT0 = 1'700'000'000LL * kNsPerSec;  // a whole hour: us past the hour = offset
constexpr double kBlockUs = 110.592;
constexpr double kPacketUs = 12 * kBlockUs;
constexpr double kCdegPerBlock = 600.0 / 60.0 * 36000.0 * kBlockUs * 1e-6;  // 600 rpm

/// Packet `i` of a VLP-16 spinning at 600 rpm from azimuth 0, strongest return, every record
/// 10 m; its sensor stamp is `i` packet periods (+ `shift_us`) past the hour.
std::array<std::uint8_t, 1206> vlp16_packet(std::int64_t i, double shift_us = 0.0) {
  Vlp16PacketSpec spec;
  const double t_us = static_cast<double>(i) * kPacketUs + shift_us;
  spec.timestamp_us = static_cast<std::uint32_t>(std::llround(t_us));
  const double first_block = t_us / kBlockUs;
  for (std::size_t b = 0; b < 12; ++b) {
    const double az = (first_block + static_cast<double>(b)) * kCdegPerBlock;
    spec.azimuth_cdeg[b] = static_cast<std::uint16_t>(std::llround(az) % 36000);
    spec.distance_raw[b].fill(5000);  // 10 m
    spec.reflectivity[b].fill(40);
  }
  return encode_vlp16_data_packet(spec);
}

io::SourceRecord record(ByteSpan data, std::uint16_t port, TimeNs receive_time) {
  io::SourceRecord r;
  r.receive_time = receive_time;
  r.dst_port = port;
  r.data = data;
  return r;
}

TimeNs receive_time(double t_us) { return kT0 + static_cast<TimeNs>(std::llround(t_us * 1e3)); }

TEST(FrontEndPorts, OneRuleForDataAuxAndOtherPorts) {
  LidarConfig c;
  c.port = 2368;
  c.aux_port = 8308;
  EXPECT_EQ(classify_lidar_port(c, 2368), LidarPort::kData);
  EXPECT_EQ(classify_lidar_port(c, 0), LidarPort::kData);  // no UDP header information
  EXPECT_EQ(classify_lidar_port(c, 8308), LidarPort::kAux);
  EXPECT_EQ(classify_lidar_port(c, 6699), LidarPort::kOther);
  c.aux_port = c.port;  // one port for both: everything on it is data
  EXPECT_EQ(classify_lidar_port(c, 2368), LidarPort::kData);
}

TEST(FrontEndDriver, Vlp16DecodesDataAndChecksPositionPackets) {
  LidarConfig c;
  const auto driver = make_lidar_driver(c);
  EXPECT_EQ(driver->model(), LidarModel::kVlp16);
  EXPECT_EQ(driver->geometry().rings, 16);
  PacketPoints out;
  EXPECT_FALSE(driver->product_id().has_value());
  const auto data = vlp16_packet(3);
  ASSERT_TRUE(driver->decode(data, out));
  EXPECT_EQ(out.count, 384);
  EXPECT_EQ(driver->product_id(), std::optional<std::uint8_t>(vlp16_layout::kProductVlp16));
  EXPECT_FALSE(driver->decode(ByteSpan(data).first(600), out));
  EXPECT_TRUE(driver->process_aux(encode_vlp16_position_packet(1000, 2, "")));
  EXPECT_FALSE(driver->process_aux(encode_vlp16_position_packet(1000, 7, "")));  // PPS 0..3
  EXPECT_FALSE(driver->process_aux(encode_vlp16_position_packet(1000, 2, "GPRMC,no dollar")));
  EXPECT_FALSE(driver->process_aux(data));  // a data packet on the position port
}

TEST(FrontEndDriver, Rs16DecodesMsopAndAppliesDifop) {
  LidarConfig c;
  c.model = LidarModel::kRs16;
  const auto driver = make_lidar_driver(c);
  EXPECT_EQ(driver->model(), LidarModel::kRs16);
  EXPECT_FALSE(driver->product_id().has_value());
  Rs16DifopSpec difop;
  difop.vertical_angles_deg[15] = 1.25;
  ASSERT_TRUE(driver->process_aux(encode_rs16_difop(difop)));
  EXPECT_NEAR(driver->geometry().ring_elevation_rad[8], 1.25 * std::numbers::pi / 180.0, 1e-6);
  PacketPoints out;
  EXPECT_FALSE(driver->decode(vlp16_packet(0), out));  // a VLP-16 packet is no MSOP
}

TEST(FrontEndDriver, BadRs16FallbackTableIsAStartUpError) {
  LidarConfig c;
  c.model = LidarModel::kRs16;
  c.vertical_angles_deg = {1.0, 2.0};
  EXPECT_THROW((void)make_lidar_driver(c), std::invalid_argument);
}

TEST(LidarFrontEndTest, CountsEveryKindOfDatagram) {
  Config config;
  LidarFrontEnd fe(config);
  const auto data = vlp16_packet(0);
  const auto position = encode_vlp16_position_packet(1000, 2, "");
  const auto bad_position = encode_vlp16_position_packet(1000, 9, "");
  (void)fe.process(record(data, config.lidar.port, receive_time(0)));
  (void)fe.process(record(position, config.lidar.aux_port, receive_time(10)));
  (void)fe.process(record(bad_position, config.lidar.aux_port, receive_time(20)));
  (void)fe.process(record(data, 5555, receive_time(30)));
  (void)fe.process(record(ByteSpan(data).first(100), config.lidar.port, receive_time(40)));
  const LidarFrontEndStats& s = fe.stats();
  EXPECT_EQ(s.datagrams, 5U);
  EXPECT_EQ(s.decoded, 1U);
  EXPECT_EQ(s.aux_packets, 1U);
  EXPECT_EQ(s.aux_errors, 1U);
  EXPECT_EQ(s.other_ports, 1U);
  EXPECT_EQ(s.decode_errors, 1U);
}

// A crossing of the cut azimuth, then (inside the reorder window that holds the crossed scan)
// a gap longer than lidar.max_scan_duration_s: that one packet completes two scans. Both must
// come out at once (process() + poll()), not the second one a packet later.
TEST(LidarFrontEndTest, HandsOutBothScansOneDatagramCompletes) {
  Config config;
  LidarFrontEnd fe(config);
  const std::int64_t per_rev = std::llround(1e5 / kPacketUs);  // 0.1 s per revolution
  const std::int64_t crossing = 2 * per_rev;  // about where the second crossing is
  std::vector<Scan> scans;
  std::int64_t i = 0;
  for (; i < crossing + 3; ++i) {
    const auto p = vlp16_packet(i);
    for (auto s = fe.process(record(p, config.lidar.port, receive_time(i * kPacketUs))); s;
         s = fe.poll()) {
      scans.push_back(*s);
      fe.release(s->pool_index);
    }
  }
  const std::size_t before_gap = scans.size();
  const double gap_us = 0.5e6;  // 0.5 s > max_scan_duration_s
  const auto p = vlp16_packet(i, gap_us);
  std::size_t from_gap_packet = 0;
  for (auto s = fe.process(record(p, config.lidar.port, receive_time(i * kPacketUs + gap_us)));
       s; s = fe.poll()) {
    ++from_gap_packet;
    fe.release(s->pool_index);
  }
  EXPECT_GE(before_gap, 1U);
  EXPECT_EQ(fe.assembler().forced_cuts, 1U);
  EXPECT_EQ(from_gap_packet, 2U) << "the held scan and the open scan both complete";
  EXPECT_FALSE(fe.poll().has_value());
}

std::vector<std::uint8_t> mtdata2_frame(std::uint16_t counter, double t_s, bool status_byte) {
  xsens::MtData2Builder b;
  b.add_u16(xsens::xdi::kPacketCounter, counter);
  b.add_u32(xsens::xdi::kSampleTimeFine, static_cast<std::uint32_t>(std::llround(t_s * 1e4)));
  b.add_vec3(xsens::xdi::kAcceleration, 0.1, 0.2, 9.81);
  b.add_vec3(xsens::xdi::kRateOfTurn, 0.01, 0.02, 0.03);
  if (status_byte) b.add_u8(xsens::xdi::kStatusByte, 0x5A);
  std::vector<std::uint8_t> out(512);
  out.resize(b.write_frame(out));
  return out;
}

TEST(ImuFrontEndTest, UnwrapsThePacketCounterOverEveryMessageAndKeepsTheStatusByte) {
  Config config;
  ImuFrontEnd fe(config);
  fe.set_replay_anchor(kT0);
  std::vector<ImuSample> samples;
  // 65534, 65535, (0 lost), 1, 2: the wrap is forward, one message missing.
  const std::array<std::uint16_t, 4> counters{65534, 65535, 1, 2};
  for (std::size_t k = 0; k < counters.size(); ++k) {
    const auto frame = mtdata2_frame(counters[k], 0.0025 * static_cast<double>(k), true);
    io::SourceRecord r;
    r.kind = io::SourceRecord::Kind::kSerialBytes;
    r.data = frame;
    fe.process(r, [&](const ImuSample& s) { samples.push_back(s); });
  }
  ASSERT_EQ(samples.size(), 4U);
  EXPECT_EQ(samples[0].packet_counter, 65534U);
  EXPECT_EQ(samples[2].packet_counter, 65537U);
  EXPECT_EQ(samples[3].packet_counter, 65538U);
  EXPECT_EQ(samples[3].status_word, 0x5AU);
  EXPECT_EQ(fe.extractor().lost_messages, 1U);
  EXPECT_EQ(fe.stats().samples, 4U);
  EXPECT_DOUBLE_EQ(samples[1].accel[2], static_cast<double>(9.81F));
}

}  // namespace
}  // namespace lins
