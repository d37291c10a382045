// Firing timing (wire-formats.md §1.6) and calibration tables (§1.3).
#include "drivers/velodyne/vlp16_timing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "drivers/velodyne/vlp16_calibration.hpp"

namespace lins {
namespace {

TEST(Vlp16Timing, WorkedExamplesSingleReturn) {
  EXPECT_EQ(kVlp16Timing.offset_ns(0, 0, false), 0);
  EXPECT_EQ(kVlp16Timing.offset_ns(0, 15, false), 34'560);
  EXPECT_EQ(kVlp16Timing.offset_ns(0, 16, false), 55'296);
  EXPECT_EQ(kVlp16Timing.offset_ns(5, 20, false), 617'472);
  EXPECT_EQ(kVlp16Timing.offset_ns(11, 31, false), 1'306'368);
}

TEST(Vlp16Timing, WorkedExamplesDualReturn) {
  EXPECT_EQ(kVlp16Timing.offset_ns(5, 20, true), 285'696);
  EXPECT_EQ(kVlp16Timing.offset_ns(11, 31, true), 642'816);
  // Blocks 2k and 2k+1 are the same firings.
  for (std::size_t k = 0; k < 6; ++k) {
    for (std::size_t r = 0; r < 32; ++r) {
      EXPECT_EQ(kVlp16Timing.offset_ns(2 * k, r, true), kVlp16Timing.offset_ns(2 * k + 1, r, true));
    }
  }
}

TEST(Vlp16Timing, SequencesAreEvenlySpacedAndIncreasing) {
  for (std::size_t b = 0; b < 12; ++b) {
    for (std::size_t r = 1; r < 32; ++r) {
      const auto gap =
          kVlp16Timing.offset_ns(b, r, false) - kVlp16Timing.offset_ns(b, r - 1, false);
      // 2.304 us between firings, 18.432 us recharge + 2.304 at the sequence boundary.
      EXPECT_EQ(gap, r == 16 ? 55'296 - 15 * 2'304 : 2'304) << b << " " << r;
    }
  }
  EXPECT_EQ(kVlp16SinglePacketPeriodNs, 1'327'104U);
  EXPECT_EQ(kVlp16DualPacketPeriodNs, 663'552U);
}

TEST(Vlp16Calibration, Vlp16AnglesOffsetsAndRings) {
  const auto cal = vlp16_factory_calibration(LidarModel::kVlp16);
  EXPECT_NEAR(cal.lasers[0].elevation_rad * 180.0 / std::numbers::pi, -15.0, 1e-12);
  EXPECT_NEAR(cal.lasers[7].elevation_rad * 180.0 / std::numbers::pi, 7.0, 1e-12);
  EXPECT_NEAR(cal.lasers[15].elevation_rad * 180.0 / std::numbers::pi, 15.0, 1e-12);
  EXPECT_DOUBLE_EQ(cal.lasers[0].vertical_offset_m, 0.0112);
  EXPECT_DOUBLE_EQ(cal.lasers[15].vertical_offset_m, -0.0112);
  // Offsets follow 41.91 mm * tan(-elevation) to the manual's 0.1 mm rounding.
  for (const auto& laser : cal.lasers) {
    EXPECT_NEAR(laser.vertical_offset_m, 0.04191 * std::tan(-laser.elevation_rad), 0.00006);
  }
  // Ring = rank of elevation, 0 lowest.
  for (std::size_t a = 0; a < 16; ++a) {
    for (std::size_t b = 0; b < 16; ++b) {
      EXPECT_EQ(cal.lasers[a].ring < cal.lasers[b].ring,
                cal.lasers[a].elevation_rad < cal.lasers[b].elevation_rad);
    }
  }
  EXPECT_EQ(cal.lasers[1].ring, 8);
  EXPECT_EQ(cal.lasers[14].ring, 7);
}

TEST(Vlp16Calibration, HiResThirdsOfADegree) {
  const auto cal = vlp16_factory_calibration(LidarModel::kVlp16HiRes);
  EXPECT_EQ(cal.model, LidarModel::kVlp16HiRes);
  // Manual prints two decimals: tolerate +-0.005 deg.
  const double manual[16] = {-10.00, 0.67, -8.67, 2.00, -7.33, 3.33, -6.00, 4.67,
                             -4.67,  6.00, -3.33, 7.33, -2.00, 8.67, -0.67, 10.00};
  for (std::size_t id = 0; id < 16; ++id) {
    EXPECT_NEAR(cal.lasers[id].elevation_rad * 180.0 / std::numbers::pi, manual[id], 0.005) << id;
    EXPECT_EQ(cal.lasers[id].ring, kVlp16LaserToRing[id]);
  }
  EXPECT_DOUBLE_EQ(cal.lasers[0].vertical_offset_m, 0.0074);
}

TEST(Vlp16Calibration, GeometryIsAscendingByRing) {
  for (const auto model : {LidarModel::kVlp16, LidarModel::kVlp16HiRes}) {
    const auto g = vlp16_geometry(vlp16_factory_calibration(model), 1200.F);
    EXPECT_EQ(g.rings, 16);
    EXPECT_EQ(g.model, model);
    EXPECT_FLOAT_EQ(g.nominal_rpm, 1200.F);
    EXPECT_NEAR(g.firing_period_s, 55.296e-6, 1e-10);
    for (std::size_t r = 1; r < 16; ++r) {
      EXPECT_GT(g.ring_elevation_rad[r], g.ring_elevation_rad[r - 1]);
    }
  }
}

TEST(Vlp16Calibration, CustomCalibrationRanksAndRejectsDuplicates) {
  std::array<double, 16> elevation{};
  std::array<double, 16> offsets{};
  for (std::size_t i = 0; i < 16; ++i) {
    elevation[i] = (15.0 - 2.0 * static_cast<double>(i)) * std::numbers::pi / 180.0;  // descending
  }
  const auto cal = vlp16_custom_calibration(LidarModel::kVlp16, elevation, offsets);
  ASSERT_TRUE(cal.has_value());
  EXPECT_EQ(cal->lasers[0].ring, 15);
  EXPECT_EQ(cal->lasers[15].ring, 0);
  elevation[3] = elevation[4];
  EXPECT_FALSE(vlp16_custom_calibration(LidarModel::kVlp16, elevation, offsets).has_value());
}

}  // namespace
}  // namespace lins
