#include "tests/velodyne/vlp16_capture_util.hpp"

#include <cmath>

#include "tests/velodyne/udp_capture.hpp"

namespace lins::test {

CaptureFile load_velodyne_capture(const std::filesystem::path& file) {
  CaptureFile c;
  if (file.extension() == ".bin") {
    c.data = read_fixed_chunks(file, 1206);
    return c;
  }
  for (auto& d : read_udp_datagrams(file)) {
    if (d.dst_port == 2368) {
      c.data_record_us.push_back(d.record_time_us);
      c.data.push_back(std::move(d.payload));
    } else if (d.dst_port == 8308) {
      c.position.push_back(std::move(d.payload));
    }
  }
  return c;
}

std::uint64_t fnv1a(std::uint64_t h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h = (h ^ p[i]) * 1099511628211ULL;
  }
  return h;
}

std::uint64_t digest_points(std::uint64_t h, const PacketPoints& points) {
  for (std::size_t i = 0; i < points.count; ++i) {
    const LidarPoint& p = points.points[i];
    const std::int32_t q[4] = {
        static_cast<std::int32_t>(std::lround(static_cast<double>(p.x) * 1000.0)),
        static_cast<std::int32_t>(std::lround(static_cast<double>(p.y) * 1000.0)),
        static_cast<std::int32_t>(std::lround(static_cast<double>(p.z) * 1000.0)), p.time_ns};
    const std::uint8_t b[3] = {static_cast<std::uint8_t>(p.intensity), p.ring, p.return_flags};
    h = fnv1a(h, q, sizeof q);
    h = fnv1a(h, b, sizeof b);
  }
  return h;
}

}  // namespace lins::test
