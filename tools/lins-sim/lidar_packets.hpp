// Turns fired sequences into the bytes a real sensor sends: VLP-16 data (1206 B) and position
// packets (512 B, $GPRMC + PPS locked), RS-16 MSOP and DIFOP (1248 B), through the drivers' own
// encoders. The fired sequences are kept as the ground truth of each packet.
#pragma once

#include <array>
#include <cstdint>

#include "lins/common/time.hpp"
#include "tools/lins-sim/lidar_scanner.hpp"

namespace lins::sim {

inline constexpr std::size_t kMaxLidarPayload = 1248;

struct LidarPacket {
  std::uint64_t index = 0;
  TimeNs first_firing = 0;  ///< true time of the first firing (whole microseconds)
  TimeNs stamp = 0;         ///< the packet's own timestamp: first_firing + the lidar clock offset
  std::array<std::uint8_t, kMaxLidarPayload> bytes{};
  std::size_t size = 0;
  std::array<FiringSequence, 24> sequences{};  ///< truth, in firing order
  std::size_t sequence_count = 0;
};

/// Fires the sequences of data packet `index` at the true time `first_firing` and encodes them
/// with the timestamp `first_firing + clock_offset` (a lidar clock off the IMU's).
void build_data_packet(LidarScanner& scanner, std::uint64_t index, TimeNs first_firing,
                       LidarPacket& out, TimeNs clock_offset = 0);

/// Raw distance for a measured range: round(range / unit), 0 for no return, saturating.
[[nodiscard]] std::uint16_t quantize_range(double range, double unit) noexcept;

/// VLP-16 position packet sent at `send_time` for the PPS second `utc_second` (UNIX seconds),
/// with a $GPRMC at the given position, speed and course.
[[nodiscard]] std::array<std::uint8_t, 512> build_position_packet(TimeNs send_time,
                                                                  std::int64_t utc_second,
                                                                  double lat_deg, double lon_deg,
                                                                  double speed_mps,
                                                                  double course_deg);
/// The $GPRMC sentence used in position packets.
[[nodiscard]] std::string gprmc_sentence(std::int64_t utc_second, double lat_deg, double lon_deg,
                                         double speed_mps, double course_deg);

/// RS-16 DIFOP at UTC `t` for the given sensor spec.
[[nodiscard]] std::array<std::uint8_t, 1248> build_difop_packet(const LidarSensorSpec& spec,
                                                                TimeNs t);

/// Microseconds past the UTC hour of a UNIX time in ns.
[[nodiscard]] std::uint32_t micros_past_hour(TimeNs t) noexcept;

}  // namespace lins::sim
