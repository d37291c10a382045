// Fault injection for robustness tests: lost lidar packets, lidar blackouts, IMU gaps and
// corrupted bytes. The plan is drawn from its own random stream; the log records exactly what
// was applied (and lands in meta.json).
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "lins/common/time.hpp"
#include "tools/lins-sim/random.hpp"

namespace lins::sim {

struct TimeInterval {
  double start_s = 0.0;  ///< seconds after the simulation start
  double duration_s = 0.0;
  [[nodiscard]] bool contains(double t) const noexcept {
    return t >= start_s && t < start_s + duration_s;
  }
};

/// "START:DURATION" in seconds; throws std::invalid_argument.
[[nodiscard]] TimeInterval parse_interval(const std::string& text);

struct FaultOptions {
  double packet_loss = 0.0;                   ///< probability of losing each lidar data packet
  std::vector<TimeInterval> lidar_blackouts;  ///< no lidar packets at all (data and aux)
  std::vector<TimeInterval> imu_gaps;         ///< no IMU frames
  std::uint32_t corrupt_lidar_packets = 0;    ///< data packets with one flipped byte
  std::uint32_t corrupt_imu_frames = 0;       ///< IMU frames with one flipped byte
  [[nodiscard]] bool any() const noexcept {
    return packet_loss > 0.0 || !lidar_blackouts.empty() || !imu_gaps.empty() ||
           corrupt_lidar_packets > 0 || corrupt_imu_frames > 0;
  }
};

struct DroppedRecord {
  std::uint64_t index = 0;    ///< data packet index / IMU sample index
  TimeNs time = 0;            ///< first firing (lidar) or sample time (IMU)
  std::uint32_t counter = 0;  ///< IMU PacketCounter of the dropped frame
};

struct CorruptedByte {
  std::uint64_t index = 0;  ///< data packet index / IMU sample index
  TimeNs time = 0;
  std::uint32_t offset = 0;  ///< byte offset in the UDP payload / Xbus frame
  std::uint8_t before = 0;
  std::uint8_t after = 0;
  std::uint64_t file_offset = 0;  ///< IMU: byte offset in imu.mtb
};

struct FaultLog {
  std::vector<DroppedRecord> lost_packets;      ///< packet-loss draws
  std::vector<DroppedRecord> blackout_packets;  ///< data packets inside a blackout
  std::uint64_t blackout_aux_packets = 0;       ///< position / DIFOP packets inside a blackout
  std::vector<DroppedRecord> imu_dropped;       ///< frames inside an IMU gap
  std::vector<CorruptedByte> lidar_corruptions;
  std::vector<CorruptedByte> imu_corruptions;
};

/// Which records to corrupt, drawn up front so the choice does not depend on timing.
class FaultPlan {
 public:
  FaultPlan(const FaultOptions& options, std::uint64_t seed, std::uint64_t lidar_packets,
            std::uint64_t imu_samples);

  [[nodiscard]] const FaultOptions& options() const noexcept { return options_; }
  /// Packet-loss draw for data packet `index` (independent per packet).
  [[nodiscard]] bool lose_packet(std::uint64_t index) const noexcept;
  [[nodiscard]] bool in_lidar_blackout(double t) const noexcept;
  [[nodiscard]] bool in_imu_gap(double t) const noexcept;
  /// Flips one byte of `data` when `index` is selected; returns true and fills `out`.
  bool corrupt_lidar(std::uint64_t index, std::uint8_t* data, std::size_t size,
                     CorruptedByte& out) const noexcept;
  bool corrupt_imu(std::uint64_t index, std::uint8_t* data, std::size_t size,
                   CorruptedByte& out) const noexcept;

 private:
  bool corrupt(const std::set<std::uint64_t>& chosen, std::uint64_t stream, std::uint64_t index,
               std::uint8_t* data, std::size_t size, CorruptedByte& out) const noexcept;

  FaultOptions options_;
  std::uint64_t seed_;
  std::set<std::uint64_t> lidar_targets_;
  std::set<std::uint64_t> imu_targets_;
};

}  // namespace lins::sim
