// The lidar's UDP traffic in receive-time order: data packets at the sensor's packet rate
// (stamped with the GPS-locked sensor clock, received one packet duration plus network latency
// later) and once a second an auxiliary packet (VLP-16 position packet / RS-16 DIFOP), with
// packet loss, blackouts and corrupted bytes injected as planned.
#pragma once

#include <array>
#include <cstdint>

#include "lins/common/time.hpp"
#include "tools/lins-sim/faults.hpp"
#include "tools/lins-sim/lidar_packets.hpp"
#include "tools/lins-sim/lidar_scanner.hpp"

namespace lins::sim {

/// Reference for the $GPRMC position (the map origin's latitude / longitude).
struct GeoOrigin {
  double lat_deg = 22.3364;  ///< HKUST, where the LINS paper's data were recorded
  double lon_deg = 114.2655;
};

struct LidarStreamOptions {
  /// Lidar clock minus IMU clock: every lidar stamp (data and aux packet timestamps and the
  /// receive / capture time) is the true time + clock_offset; the geometry stays the one at
  /// the true firing time (an unsynchronised lidar, or latency the stamps do not see).
  TimeNs clock_offset = 0;
  GeoOrigin geo;
};

struct Datagram {
  TimeNs receive_time = 0;
  std::uint32_t src_ip = 0;
  std::uint16_t src_port = 0;
  std::uint32_t dst_ip = 0;
  std::uint16_t dst_port = 0;
  std::array<std::uint8_t, kMaxLidarPayload> bytes{};
  std::size_t size = 0;
  bool is_data = false;
  std::uint64_t data_index = 0;
};

struct LidarStreamStats {
  std::uint64_t data_packets_sent = 0;
  std::uint64_t aux_packets_sent = 0;
  std::uint64_t returns = 0;  ///< non-zero distances in sent data packets
};

class LidarStream {
 public:
  LidarStream(LidarScanner& scanner, const Trajectory& trajectory, TimeNs start, TimeNs end,
              const FaultPlan& faults, FaultLog& log, std::uint64_t seed,
              LidarStreamOptions options = {});

  /// Next datagram in receive order; false when the run is over.
  bool next(Datagram& out);
  /// Ground truth of the most recent data packet produced (sent or dropped).
  [[nodiscard]] const LidarPacket& last_packet() const noexcept { return packet_; }
  [[nodiscard]] const LidarStreamStats& stats() const noexcept { return stats_; }
  /// True first-firing time of data packet k: start + k packet periods, floored to whole
  /// microseconds (its stamp is this + the clock offset).
  [[nodiscard]] TimeNs packet_time(std::uint64_t k) const noexcept;
  /// Number of data packets the run holds.
  [[nodiscard]] std::uint64_t packet_count() const noexcept;

 private:
  [[nodiscard]] TimeNs data_receive_time(std::uint64_t k) const noexcept;
  [[nodiscard]] TimeNs aux_send_time(std::int64_t second) const noexcept;
  bool emit_data(Datagram& out);
  void emit_aux(Datagram& out);

  LidarScanner& scanner_;
  const Trajectory& trajectory_;
  TimeNs start_;
  TimeNs end_;
  const FaultPlan& faults_;
  FaultLog& log_;
  std::uint64_t seed_;
  LidarStreamOptions options_;
  std::uint64_t next_data_ = 0;
  std::int64_t next_aux_second_ = 0;
  LidarPacket packet_;
  LidarStreamStats stats_;
};

}  // namespace lins::sim
