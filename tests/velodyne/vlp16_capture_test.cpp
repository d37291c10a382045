// Golden regression tests on every real Velodyne capture in shared/data/velodyne (one ctest per
// capture). Facts checked against the folder README: packet counts, return mode, product byte,
// rotations (azimuth wraps), rpm, timestamp spacing, max range. Point counts and the digest are
// goldens: a change must be explained in review.
#include <gtest/gtest.h>

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <ostream>

#include "drivers/velodyne/vlp16_decoder.hpp"
#include "drivers/velodyne/vlp16_position.hpp"
#include "tests/support/shared_data.hpp"
#include "tests/velodyne/vlp16_capture_util.hpp"

namespace lins {
namespace {

struct CaptureCase {
  const char* name;
  const char* file;
  std::size_t data_packets;
  std::size_t position_packets;
  std::uint8_t mode_byte;
  std::uint8_t product_byte;
  int rotations;       ///< azimuth wraps (README)
  double rpm;          ///< README
  double max_range_m;  ///< README, 0.1 m rounding
  // Goldens (decoder defaults 0.4 .. 130 m, configured VLP-16).
  std::uint64_t points;
  std::uint64_t filtered;
  std::uint64_t bad_blocks;
  std::uint64_t digest;
  std::uint16_t min_packet_points;  ///< fewest / most points in one packet
  std::uint16_t max_packet_points;
};

void PrintTo(const CaptureCase& c, std::ostream* os) {
  *os << c.file;
}

class Vlp16Capture : public ::testing::TestWithParam<CaptureCase> {};

struct Summary {
  Vlp16DecoderStats stats;
  std::uint64_t digest = test::kFnvOffset;
  int wraps = 0;
  double azimuth_travel_cdeg = 0.0;
  float max_range = 0.F;
  std::uint16_t min_packet_points = 0xFFFF;
  std::uint16_t max_packet_points = 0;
  std::array<std::uint64_t, 16> per_ring{};
  std::uint64_t mismatches = 0;
  std::uint64_t legacy = 0;
  std::uint64_t bad_spacing = 0;
  std::uint64_t bad_times = 0;
};

Summary decode_capture(const test::CaptureFile& cap, const CaptureCase& c) {
  const Vlp16Decoder decoder(Vlp16DecoderOptions{});
  PacketPoints out;
  Summary s;
  int prev_azimuth = -1;
  std::int64_t prev_stamp = -1;
  const std::int64_t period = c.mode_byte == 0x39 ? 663 : 1327;
  for (const auto& bytes : cap.data) {
    const auto r = decoder.decode(bytes, out);
    s.stats.add(r, out);
    if (!r) continue;
    s.mismatches += r->product_mismatch ? 1U : 0U;
    s.legacy += r->legacy_product_id ? 1U : 0U;
    const std::int64_t stamp = out.stamp.us_past_hour;
    if (prev_stamp >= 0 && stamp - prev_stamp != period && stamp - prev_stamp != period + 1) {
      ++s.bad_spacing;
    }
    prev_stamp = stamp;
    for (std::size_t i = 0; i < out.count; ++i) {
      const LidarPoint& p = out.points[i];
      if (prev_azimuth >= 0) {
        const int step = (p.azimuth_cdeg - prev_azimuth + 36000) % 36000;
        s.wraps += p.azimuth_cdeg < prev_azimuth - 18000 ? 1 : 0;
        s.azimuth_travel_cdeg += step < 18000 ? step : 0;
      }
      prev_azimuth = p.azimuth_cdeg;
      s.max_range = std::max(s.max_range, p.range);
      ++s.per_ring[p.ring];
      s.bad_times += p.time_ns < 0 || static_cast<std::uint32_t>(p.time_ns) >= out.duration_ns;
    }
    s.min_packet_points = std::min(s.min_packet_points, out.count);
    s.max_packet_points = std::max(s.max_packet_points, out.count);
    s.digest = test::digest_points(s.digest, out);
  }
  return s;
}

TEST_P(Vlp16Capture, Golden) {
  const CaptureCase& c = GetParam();
  LINS_REQUIRE_SHARED_FILE(path, std::string("velodyne/") + c.file);
  const auto cap = test::load_velodyne_capture(path);
  ASSERT_EQ(cap.data.size(), c.data_packets);
  EXPECT_EQ(cap.position.size(), c.position_packets);
  for (const auto& d : cap.data) {
    ASSERT_EQ(d.size(), 1206U);
    ASSERT_EQ(d[1204], c.mode_byte);
    ASSERT_EQ(d[1205], c.product_byte);
  }
  const Summary s = decode_capture(cap, c);
  EXPECT_EQ(s.stats.packets, c.data_packets);  // no packet rejected
  EXPECT_EQ(s.mismatches,
            c.product_byte == 0x22 ? 0U : (c.product_byte == 0x21 ? 0U : c.data_packets));
  EXPECT_EQ(s.legacy, c.product_byte == 0x21 ? c.data_packets : 0U);
  EXPECT_EQ(s.bad_spacing, 0U);  // 1327/1328 us single, 663/664 us dual (README, §4.1.12)
  EXPECT_EQ(s.bad_times, 0U);
  EXPECT_EQ(s.wraps, c.rotations);
  // rpm from the azimuth travelled over the capture's sensor-time span.
  const double span_s = (c.data_packets - 1) * (c.mode_byte == 0x39 ? 663.552e-6 : 1327.104e-6);
  EXPECT_NEAR(s.azimuth_travel_cdeg / 36000.0 / span_s * 60.0, c.rpm, 0.02 * c.rpm);
  EXPECT_NEAR(s.max_range, c.max_range_m, 0.06);
  if (c.mode_byte != 0x39) {  // single return: every record is a point or a counted drop
    EXPECT_EQ(s.stats.points + s.stats.filtered_points + 32 * s.stats.bad_blocks,
              384U * c.data_packets);
  }
  std::printf("[ golden   ] %s points %" PRIu64 " filtered %" PRIu64 " bad_blocks %" PRIu64
              " digest 0x%016" PRIx64 "\n",
              c.name, s.stats.points, s.stats.filtered_points, s.stats.bad_blocks, s.digest);
  EXPECT_EQ(s.stats.points, c.points);
  EXPECT_EQ(s.stats.filtered_points, c.filtered);
  EXPECT_EQ(s.stats.bad_blocks, c.bad_blocks);
  EXPECT_EQ(s.digest, c.digest);
  std::printf("[ golden   ] %s points per packet %u..%u\n", c.name, s.min_packet_points,
              s.max_packet_points);
  EXPECT_EQ(s.min_packet_points, c.min_packet_points);
  EXPECT_EQ(s.max_packet_points, c.max_packet_points);
}

void expect_timestamp_only_position_packets(const char* file, std::size_t expected) {
  LINS_REQUIRE_SHARED_FILE(path, std::string("velodyne/") + file);
  const auto cap = test::load_velodyne_capture(path);
  ASSERT_EQ(cap.position.size(), expected);
  const auto first = load_le<std::uint32_t>(cap.data.front(), 1200);
  const auto last = load_le<std::uint32_t>(cap.data.back(), 1200);
  std::uint32_t prev = 0;
  for (const auto& bytes : cap.position) {
    const auto r = decode_vlp16_position_packet(bytes);
    ASSERT_TRUE(r.has_value());
    EXPECT_EQ(r->pps, Vlp16PpsStatus::kAbsent);  // README: no GPS, no NMEA
    EXPECT_EQ(r->nmea_status, NmeaStatus::kAbsent);
    EXPECT_GE(r->timestamp_us + 20'000U, first);  // within the data packets' time span
    EXPECT_LE(r->timestamp_us, last + 20'000U);
    EXPECT_GT(r->timestamp_us, prev);
    prev = r->timestamp_us;
  }
}

TEST(Vlp16CapturePosition, RustLidarUtils) {
  expect_timestamp_only_position_packets("rust-lidar-utils_vlp16_1rot.pcap", 16);
}

TEST(Vlp16CapturePosition, VeloView) {
  expect_timestamp_only_position_packets("veloview_vlp16_1200rpm_51rot.pcap", 367);
}

// Goldens measured by this decoder and cross-checked: README facts above; an independent reading
// of the raw bytes (a throwaway Python script, not committed) gave the same non-zero return counts
// (dual: identical pairs counted once) in total and per packet, wraps and stamp spacing; the
// VeloView capture's 700400 is that count + 32 because its one block at azimuth 36000 is read as 0
// deg, not rejected. Point positions are checked against Nebula and VeloView in
// vlp16_reference_test.cpp.
INSTANTIATE_TEST_SUITE_P(
    Real, Vlp16Capture,
    ::testing::Values(
        CaptureCase{"RustLidarUtils1Rot", "rust-lidar-utils_vlp16_1rot.pcap", 84, 16, 0x37, 0x21, 1,
                    600.0, 109.8, 19579, 12677, 0, 0x29fd8d8bfcd7170dULL, 119, 372},
        CaptureCase{"EinrideRaw13Rot", "einride_vlp16_13rot_raw.bin", 1000, 0, 0x37, 0x22, 13,
                    600.0, 12.3, 203034, 180966, 0, 0xa1fbc743334526e0ULL, 0, 335},
        CaptureCase{"EinridePcap13Rot", "einride_vlp16_13rot.CONVERTED.pcap", 1000, 0, 0x37, 0x22,
                    13, 600.0, 12.3, 203034, 180966, 0, 0xa1fbc743334526e0ULL, 0, 335},
        CaptureCase{"VeloView1200Rpm51Rot", "veloview_vlp16_1200rpm_51rot.pcap", 1902, 367, 0x37,
                    0x21, 51, 1200.0, 24.2, 700400, 29968, 0, 0x87532382ece6d8b2ULL, 147, 384},
        CaptureCase{"NebulaDual8Rot", "nebula_vlp16_dual_8rot.CONVERTED.pcap", 1206, 0, 0x39, 0x22,
                    8, 600.0, 14.6, 118863, 115279, 0, 0xf184d67f0e03092dULL, 2, 180},
        CaptureCase{"Mrpt1Rot", "mrpt_vlp16_1rot.CARVED.pcap", 75, 0, 0x37, 0x22, 1, 600.0, 108.3,
                    22591, 6209, 0, 0x986abb2a67b85dbcULL, 141, 384}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace lins
