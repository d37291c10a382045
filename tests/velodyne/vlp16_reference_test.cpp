// Comparisons against independent decoders' results on the same real captures:
// - Nebula (TIER IV) decoded point cloud of one dual-return scan (PCD, 14,831 points);
// - VeloView's expected frame count, frame sizes and first/last point of frame 16.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "drivers/velodyne/vlp16_decoder.hpp"
#include "drivers/velodyne/vlp16_timing.hpp"
#include "lins/common/bytes.hpp"
#include "tests/support/shared_data.hpp"
#include "tests/velodyne/udp_capture.hpp"
#include "tests/velodyne/vlp16_capture_util.hpp"

namespace lins {
namespace {

struct RefPoint {
  float x, y, z;
  std::uint8_t intensity, return_type;
  std::uint16_t channel;
  float azimuth, elevation, distance;
  std::uint32_t time_stamp;
};

/// Nebula's binary PCD (fields x y z intensity return_type channel azimuth elevation distance
/// time_stamp, sizes 4 4 4 1 1 2 4 4 4 4).
std::vector<RefPoint> read_nebula_pcd(const std::filesystem::path& path) {
  const std::string bytes = test::read_file(path);
  const std::string fields =
      "FIELDS x y z intensity return_type channel azimuth elevation distance time_stamp\n";
  const std::string data_tag = "DATA binary\n";
  const auto data_at = bytes.find(data_tag);
  if (bytes.find(fields) == std::string::npos ||
      bytes.find("SIZE 4 4 4 1 1 2 4 4 4 4\n") == std::string::npos ||
      data_at == std::string::npos) {
    throw std::runtime_error(path.string() + ": unexpected PCD layout");
  }
  constexpr std::size_t kStride = 32;
  const std::size_t begin = data_at + data_tag.size();
  std::vector<RefPoint> out((bytes.size() - begin) / kStride);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const char* p = bytes.data() + begin + i * kStride;
    RefPoint& r = out[i];
    std::memcpy(&r.x, p, 4);
    std::memcpy(&r.y, p + 4, 4);
    std::memcpy(&r.z, p + 8, 4);
    std::memcpy(&r.intensity, p + 12, 1);
    std::memcpy(&r.return_type, p + 13, 1);
    std::memcpy(&r.channel, p + 14, 2);
    std::memcpy(&r.azimuth, p + 16, 4);
    std::memcpy(&r.elevation, p + 20, 4);
    std::memcpy(&r.distance, p + 24, 4);
    std::memcpy(&r.time_stamp, p + 28, 4);
  }
  return out;
}

/// Nebula / ROS calibration YAML: lasers[].{laser_id, vert_correction (rad), vert_offset_correction
/// (m)}.
Vlp16Calibration read_ros_calibration(const std::filesystem::path& path) {
  const YAML::Node root = YAML::LoadFile(path.string());
  std::array<double, 16> elevation{};
  std::array<double, 16> offset{};
  for (const auto& laser : root["lasers"]) {
    const auto id = laser["laser_id"].as<std::size_t>();
    elevation.at(id) = laser["vert_correction"].as<double>();
    offset.at(id) = laser["vert_offset_correction"].as<double>();
  }
  const auto cal = vlp16_custom_calibration(LidarModel::kVlp16, elevation, offset);
  if (!cal) throw std::runtime_error(path.string() + ": duplicate elevations");
  return *cal;
}

struct StreamPoint {
  LidarPoint p;
  std::size_t packet;
};

/// Every point of a capture in order, tagged with its packet index.
std::vector<StreamPoint> decode_stream(const test::CaptureFile& cap, const Vlp16Decoder& dec) {
  std::vector<StreamPoint> out;
  PacketPoints pts;
  for (std::size_t i = 0; i < cap.data.size(); ++i) {
    if (!dec.decode(cap.data[i], pts)) continue;
    for (std::size_t k = 0; k < pts.count; ++k) out.push_back({pts.points[k], i});
  }
  return out;
}

double distance3(const LidarPoint& a, const RefPoint& b) {
  return std::hypot(static_cast<double>(a.x) - static_cast<double>(b.x),
                    static_cast<double>(a.y) - static_cast<double>(b.y),
                    static_cast<double>(a.z) - static_cast<double>(b.z));
}

/// Our points of the Nebula reference scan: it ends at the azimuth wrap in the packet recorded
/// nearest the scan stamp (measured: the reference holds packets 452..602 of the capture).
std::pair<std::size_t, std::size_t> reference_scan(const std::vector<StreamPoint>& stream,
                                                   const test::CaptureFile& cap) {
  constexpr std::int64_t kStampUs = 1'673'400'472'138'017;
  std::vector<std::size_t> wraps;
  for (std::size_t i = 1; i < stream.size(); ++i) {
    if (stream[i].p.azimuth_cdeg + 18000 < stream[i - 1].p.azimuth_cdeg) wraps.push_back(i);
  }
  std::pair<std::size_t, std::size_t> scan{0, 0};
  std::int64_t best = 2'000;  // the wrap must lie within 2 ms of the stamp
  for (std::size_t w = 1; w < wraps.size(); ++w) {
    const auto dt = std::abs(cap.data_record_us[stream[wraps[w]].packet] - kStampUs);
    if (dt < best) {
      best = dt;
      scan = {wraps[w - 1], wraps[w]};
    }
  }
  return scan;
}

/// True when a reference azimuth equals (to 0.6 cdeg) a raw block azimuth of the packet or the
/// first block of the next one: the point was not interpolated to its firing time.
bool at_raw_block_azimuth(const RefPoint& r, const test::CaptureFile& cap, std::size_t packet) {
  const double cdeg = static_cast<double>(r.azimuth) * 18000.0 / std::numbers::pi;
  for (std::size_t b = 0; b < 13; ++b) {
    const std::size_t k = packet + b / 12;
    if (k >= cap.data.size()) break;
    const double raw = load_le<std::uint16_t>(cap.data[k], (b % 12) * 100 + 2);
    if (std::abs(raw - cdeg) < 0.6) return true;
  }
  return false;
}

struct Match {
  const StreamPoint* ours = nullptr;
  double error_m = 1e9;
};

/// Our scan's points grouped by ring and sorted by range, for matching.
using RingIndex = std::array<std::vector<const StreamPoint*>, 16>;
RingIndex index_by_ring(const std::vector<StreamPoint>& stream,
                        std::pair<std::size_t, std::size_t> scan) {
  RingIndex idx;
  for (std::size_t i = scan.first; i < scan.second; ++i)
    idx[stream[i].p.ring].push_back(&stream[i]);
  for (auto& v : idx) {
    std::sort(v.begin(), v.end(), [](auto* a, auto* b) { return a->p.range < b->p.range; });
  }
  return idx;
}

/// Nearest of our points with the reference point's ring and distance (to 1 mm), within 1 deg.
Match match_point(const RefPoint& r, const RingIndex& idx) {
  Match m;
  if (r.channel >= idx.size()) return m;
  const auto& v = idx[r.channel];
  const double ref_cdeg = static_cast<double>(r.azimuth) * 18000.0 / std::numbers::pi;
  auto it = std::lower_bound(v.begin(), v.end(), r.distance - 0.001F,
                             [](const StreamPoint* a, float d) { return a->p.range < d; });
  for (; it != v.end() && (*it)->p.range < r.distance + 0.001F; ++it) {
    const LidarPoint& p = (*it)->p;
    const double daz = std::abs(p.azimuth_cdeg - ref_cdeg);
    if (std::min(daz, 36000.0 - daz) > 100.0) continue;
    if (const double e = distance3(p, r); e < m.error_m) m = {*it, e};
  }
  return m;
}

TEST(Vlp16Reference, NebulaDualScanMatchesWithin2cm) {
  LINS_REQUIRE_SHARED_FILE(pcap, "velodyne/nebula_vlp16_dual_8rot.CONVERTED.pcap");
  LINS_REQUIRE_SHARED_FILE(pcd,
                           "velodyne/nebula_vlp16_dual_reference_scan_1673400472138016708.pcd");
  LINS_REQUIRE_SHARED_FILE(yaml, "velodyne/nebula_VLP16_calibration.yaml");
  const auto ref = read_nebula_pcd(pcd);
  ASSERT_EQ(ref.size(), 14'831U);
  Vlp16DecoderOptions options;  // Nebula's settings for this reference: 0.3 .. 300 m
  options.min_range_m = 0.3F;
  options.max_range_m = 300.F;
  const Vlp16Decoder decoder(options, read_ros_calibration(yaml));
  const auto cap = test::load_velodyne_capture(pcap);
  const auto stream = decode_stream(cap, decoder);
  const auto scan = reference_scan(stream, cap);
  ASSERT_GT(scan.second, scan.first);

  // Nebula does not interpolate the azimuth of the last block pair of a dual packet (rate 0)
  // and places odd-block (second) returns at the next pair's raw azimuth. A reference point
  // beyond 2 cm must be one of those: at a raw block azimuth, same z and horizontal range.
  std::vector<double> errors;
  std::size_t quirk = 0;
  const RingIndex idx = index_by_ring(stream, scan);
  for (const RefPoint& r : ref) {
    const Match m = match_point(r, idx);
    ASSERT_NE(m.ours, nullptr) << "no counterpart for ring " << r.channel << " at " << r.distance;
    errors.push_back(m.error_m);
    if (m.error_m <= 0.02) continue;
    ++quirk;
    EXPECT_TRUE(at_raw_block_azimuth(r, cap, m.ours->packet)) << r.azimuth << " " << r.distance;
    EXPECT_NEAR(m.ours->p.z, r.z, 0.02);
    EXPECT_NEAR(std::hypot(m.ours->p.x, m.ours->p.y), std::hypot(r.x, r.y), 0.02);
  }
  std::sort(errors.begin(), errors.end());
  const double median = errors[errors.size() / 2];
  const double p99 = errors[errors.size() * 99 / 100];
  std::printf(
      "[ nebula   ] %zu points: median %.5f m, p99 %.5f m, max %.5f m; beyond 2 cm %zu, "
      "all at a raw block azimuth (Nebula's uninterpolated blocks)\n",
      errors.size(), median, p99, errors.back(), quirk);
  EXPECT_LT(median, 0.001);
  EXPECT_LT(quirk, ref.size() / 20);

  // Same point count over the reference's azimuth span; Nebula's IDENTICAL (6) also covers a
  // pair with one zero return, so our last|strongest points are a subset of it.
  const auto by_azimuth = [](const RefPoint& a, const RefPoint& b) {
    return a.azimuth < b.azimuth;
  };
  constexpr double kRadToCdeg = 18000.0 / std::numbers::pi;
  const double lo =
      static_cast<double>(std::min_element(ref.begin(), ref.end(), by_azimuth)->azimuth) *
      kRadToCdeg;
  const double hi =
      static_cast<double>(std::max_element(ref.begin(), ref.end(), by_azimuth)->azimuth) *
      kRadToCdeg;
  std::size_t ours = 0;
  std::size_t ours_both = 0;
  for (std::size_t i = scan.first; i < scan.second; ++i) {
    const LidarPoint& p = stream[i].p;
    if (p.azimuth_cdeg >= lo - 0.5 && p.azimuth_cdeg <= hi + 0.5) {
      ++ours;
      ours_both += p.return_flags == (kReturnLast | kReturnStrongest) ? 1U : 0U;
    }
  }
  const auto identical = static_cast<std::size_t>(
      std::count_if(ref.begin(), ref.end(), [](const RefPoint& r) { return r.return_type == 6; }));
  EXPECT_EQ(ours, ref.size());
  EXPECT_LE(ours_both, identical);
  EXPECT_EQ(ref.size() - identical, 2 * (ref.size() - identical) / 2);  // distinct returns in pairs
}

/// VeloView's expectations: "frame_count N", "frame K" + "point_count M", and
/// "point_values index x y z intensity laser" lines (VeloView frame: x right, y forward).
struct VeloViewExpected {
  std::size_t frame_count = 0;
  std::vector<std::pair<std::size_t, std::size_t>> frame_points;  // (frame, points)
  struct Value {
    std::size_t frame, index;
    double x, y, z, intensity;
  };
  std::vector<Value> values;
};

VeloViewExpected read_veloview_expected(const std::filesystem::path& path) {
  std::istringstream in(test::read_file(path));
  VeloViewExpected e;
  std::string key;
  std::size_t frame = 0;
  while (in >> key) {
    if (key == "frame_count") {
      in >> e.frame_count;
    } else if (key == "frame") {
      in >> frame;
    } else if (key == "point_count") {
      std::size_t n = 0;
      in >> n;
      e.frame_points.emplace_back(frame, n);
    } else if (key == "point_values") {
      VeloViewExpected::Value v{frame, 0, 0, 0, 0, 0};
      double laser = 0;
      in >> v.index >> v.x >> v.y >> v.z >> v.intensity >> laser;
      e.values.push_back(v);
    }
  }
  return e;
}

/// Frames split VeloView's way: at the block whose raw azimuth is below the previous block's.
std::vector<std::vector<LidarPoint>> veloview_frames(const test::CaptureFile& cap,
                                                     const Vlp16Decoder& decoder) {
  std::vector<std::vector<LidarPoint>> frames(1);
  PacketPoints pts;
  int prev = -1;
  for (const auto& bytes : cap.data) {
    if (!decoder.decode(bytes, pts)) continue;
    std::array<bool, 12> starts{};
    for (std::size_t b = 0; b < 12; ++b) {
      const int az = load_le<std::uint16_t>(bytes, b * 100 + 2);
      starts[b] = prev >= 0 && az < prev;
      prev = az;
    }
    std::size_t block = 12;
    for (std::size_t i = 0; i < pts.count; ++i) {
      const auto b = static_cast<std::size_t>(pts.points[i].time_ns / kVlp16BlockPeriodNs);
      if (b != block && starts[b]) frames.emplace_back();
      block = b;
      frames.back().push_back(pts.points[i]);
    }
  }
  return frames;
}

TEST(Vlp16Reference, VeloViewFramesAndPoints) {
  LINS_REQUIRE_SHARED_FILE(pcap, "velodyne/veloview_vlp16_1200rpm_51rot.pcap");
  LINS_REQUIRE_SHARED_FILE(expected, "velodyne/veloview_vlp16_1200rpm_51rot.expected.txt");
  const auto e = read_veloview_expected(expected);
  ASSERT_EQ(e.frame_points.size(), 5U);
  ASSERT_EQ(e.values.size(), 2U);
  // VeloView's VLP-16.xml: nominal angles, no vertical offsets; it keeps every non-zero return.
  std::array<double, 16> elevation{};
  for (std::size_t id = 0; id < 16; ++id) {
    elevation[id] = vlp16_nominal_elevation_deg(LidarModel::kVlp16, id) * std::numbers::pi / 180.0;
  }
  Vlp16DecoderOptions options;
  options.min_range_m = 0.002F;
  options.max_range_m = 131.F;
  const Vlp16Decoder decoder(options, *vlp16_custom_calibration(LidarModel::kVlp16, elevation, {}));
  const auto frames = veloview_frames(test::load_velodyne_capture(pcap), decoder);
  EXPECT_EQ(frames.size(), e.frame_count);
  for (const auto& [frame, count] : e.frame_points) {
    ASSERT_LT(frame, frames.size());
    EXPECT_EQ(frames[frame].size(), count) << "frame " << frame;
  }
  for (const auto& v : e.values) {
    ASSERT_LT(v.index, frames[v.frame].size());
    const LidarPoint& p = frames[v.frame][v.index];
    // ROS frame from VeloView's: x = Y, y = -X.
    EXPECT_NEAR(p.x, v.y, 0.002) << "frame " << v.frame << " point " << v.index;
    EXPECT_NEAR(p.y, -v.x, 0.002);
    EXPECT_NEAR(p.z, v.z, 0.002);
    EXPECT_EQ(p.intensity, v.intensity);
  }
}

}  // namespace
}  // namespace lins
