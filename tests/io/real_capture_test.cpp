// The real Velodyne captures in shared/data read with the record counts their README states.
#include <gtest/gtest.h>

#include "lins/io/pcap_source.hpp"
#include "tests/support/shared_data.hpp"

namespace lins::io {
namespace {

using namespace std::chrono_literals;

struct Counts {
  std::uint64_t data = 0;      // 1206-byte payloads to port 2368
  std::uint64_t position = 0;  // 512-byte payloads to port 8308
  TimeNs first = 0;
  TimeNs last = 0;
};

Counts count(const std::filesystem::path& path) {
  PcapSource src(path, PcapFilter{{2368, 8308}, std::nullopt});
  Counts c;
  SourceRecord rec;
  while (src.read(rec, 0ms) == ReadStatus::kOk) {
    if (rec.dst_port == 2368 && rec.data.size() == 1206) ++c.data;
    if (rec.dst_port == 8308 && rec.data.size() == 512) ++c.position;
    if (c.first == 0) c.first = rec.receive_time;
    EXPECT_GE(rec.receive_time, c.last);
    c.last = rec.receive_time;
  }
  EXPECT_EQ(src.stats().truncated, 0U);
  EXPECT_EQ(src.stats().errors, 0U);
  EXPECT_EQ(src.stats().filtered, 0U);
  return c;
}

TEST(RealCapture, RustLidarUtils) {
  LINS_REQUIRE_SHARED_FILE(path, "velodyne/rust-lidar-utils_vlp16_1rot.pcap");
  const auto c = count(path);
  EXPECT_EQ(c.data, 84U);
  EXPECT_EQ(c.position, 16U);
  EXPECT_NEAR(to_seconds(c.last - c.first), 0.11, 0.02);
}

TEST(RealCapture, EinrideConverted) {
  LINS_REQUIRE_SHARED_FILE(path, "velodyne/einride_vlp16_13rot.CONVERTED.pcap");
  const auto c = count(path);
  EXPECT_EQ(c.data, 1000U);
  EXPECT_EQ(c.position, 0U);
}

TEST(RealCapture, Veloview1200Rpm) {
  LINS_REQUIRE_SHARED_FILE(path, "velodyne/veloview_vlp16_1200rpm_51rot.pcap");
  const auto c = count(path);
  EXPECT_EQ(c.data, 1902U);
  EXPECT_EQ(c.position, 367U);
  EXPECT_NEAR(to_seconds(c.last - c.first), 2.52, 0.05);
}

TEST(RealCapture, NebulaDual) {
  LINS_REQUIRE_SHARED_FILE(path, "velodyne/nebula_vlp16_dual_8rot.CONVERTED.pcap");
  EXPECT_EQ(count(path).data, 1206U);
}

TEST(RealCapture, MrptCarved) {
  LINS_REQUIRE_SHARED_FILE(path, "velodyne/mrpt_vlp16_1rot.CARVED.pcap");
  EXPECT_EQ(count(path).data, 75U);
}

TEST(RealCapture, SourceFilterDropsOtherSensors) {
  LINS_REQUIRE_SHARED_FILE(path, "velodyne/rust-lidar-utils_vlp16_1rot.pcap");
  PcapSource src(path, PcapFilter{{}, 0xC0A801C9});  // .201, but this capture is from .200
  SourceRecord rec;
  EXPECT_EQ(src.read(rec, 0ms), ReadStatus::kEndOfStream);
  EXPECT_EQ(src.stats().filtered, 100U);
}

}  // namespace
}  // namespace lins::io
