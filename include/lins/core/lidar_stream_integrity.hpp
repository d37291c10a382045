// Per-packet integrity of a lidar data stream (issue 17): rejects packets that cannot come from
// the one real, spinning sensor, before they reach the clock or the scan assembler. The stream
// is anchored on the last accepted packet (sensor stamp, first azimuth, receive time) and a new
// packet must continue it the way a real sensor does (docs/reliability.md, "Stream integrity"):
//  - time: its stamp is a whole number of packet periods after the anchor (a real sensor fires
//    on a fixed grid; lost packets leave whole periods; checked up to kGridPackets periods
//    away, beyond which the measured period is not exact enough), or a little before it
//    (reordering, up to kReorderPackets periods: the scan assembler merges those). Further
//    back = rejected (backwards); off the grid, or a jump ahead stamped later than the receive
//    clock allows (latency below the stream's minimum) = interleaved. The period is measured on the stream (initially the packet's duration).
//  - azimuth: where the measured rotation rate puts the sensor at that stamp; elsewhere =
//    interleaved (a second stream, or a copy of another packet).
//  - rate: accepted packets at most max_rate_factor x the physical rate (1 / packet duration),
//    a token bucket in sensor time; beyond = rejected (rate).
// A forgery that passes all of this moves the anchor; a real packet that then fails against
// the anchor but continues the one before it rewinds the anchor (counted in `rewinds`).
// A real discontinuity (clock step, sensor restart) is followed: when the anchored stream has
// been silent while kSwitchPackets rejected packets formed a coherent stream of their own
// (junk in between ignored), that stream becomes the anchor (counted in `switches`). No
// allocation, no I/O.
#pragma once

#include <cstdint>

#include "lins/common/lidar_types.hpp"
#include "lins/common/time.hpp"

namespace lins {

struct LidarStreamIntegrityParams {
  double max_rate_factor = 1.5;  ///< lidar.max_packet_rate_factor
  /// Allowed deviation from the firing grid, as a fraction of the packet period.
  double grid_tolerance = 0.05;
  /// Allowed azimuth error, centidegrees, plus `azimuth_rate_tolerance` x the predicted turn.
  double azimuth_tolerance_cdeg = 50.0;
  double azimuth_rate_tolerance = 0.02;
  /// A packet two or more periods ahead of the anchor may have a latency (receive - stamp) at
  /// most this many packet periods below the stream's minimum: a real one has less only when
  /// it overtook its predecessor (one period). Further ahead of the receive clock = forged.
  double receive_slack_periods = 1.5;
};

enum class IntegrityVerdict : std::uint8_t {
  kAccepted,
  kRejectedRate,         ///< more packets than the sensor can produce
  kRejectedInterleaved,  ///< off the stream's firing grid or azimuth: a second stream
  kRejectedBackwards,    ///< stamped before the stream by more than the reorder allowance
};

struct LidarStreamIntegrityStats {
  std::uint64_t accepted = 0;
  std::uint64_t rejected_rate = 0;
  std::uint64_t rejected_interleaved = 0;
  std::uint64_t rejected_backwards = 0;
  std::uint64_t switches = 0;  ///< the anchored stream was replaced by a coherent new one
  std::uint64_t rewinds = 0;   ///< the anchor went back over a forgery that had got through
  [[nodiscard]] std::uint64_t rejected() const noexcept {
    return rejected_rate + rejected_interleaved + rejected_backwards;
  }
};

/// What the check needs of one decoded data packet.
struct PacketSummary {
  LidarStamp stamp{};
  std::uint16_t azimuth_cdeg = 0;  ///< first block
  std::uint32_t duration_ns = 0;   ///< the packet's firing time = the physical packet period
  TimeNs receive_time = 0;
};

class LidarStreamIntegrity {
 public:
  static constexpr int kReorderPackets = 8;
  static constexpr int kSwitchPackets = 16;
  static constexpr int kGridPackets = 32;
  static constexpr int kCandidateSilencePackets = 8;

  explicit LidarStreamIntegrity(const LidarStreamIntegrityParams& params = {});

  IntegrityVerdict check(const PacketSummary& packet);

  [[nodiscard]] const LidarStreamIntegrityStats& stats() const noexcept { return stats_; }

 private:
  struct Anchor {
    bool valid = false;
    TimeNs sensor = 0;  ///< unwrapped sensor time, ns
    double azimuth = 0.0;
    TimeNs receive = 0;
  };
  [[nodiscard]] TimeNs sensor_ns(const LidarStamp& s, const Anchor& reference) const noexcept;
  /// `check_azimuth` false for the candidate stream: its rate is not known.
  [[nodiscard]] IntegrityVerdict continues(const Anchor& a, TimeNs t, double azimuth,
                                           const PacketSummary& p,
                                           bool check_azimuth) const noexcept;
  [[nodiscard]] bool take_token(TimeNs t, std::uint32_t duration_ns) noexcept;
  /// Moves `a` onto an accepted packet; `learn`: the main stream's rate, period and latency.
  void follow(Anchor& a, TimeNs t, double azimuth, const PacketSummary& p, bool learn) noexcept;
  void track_candidate(TimeNs t, double azimuth, const PacketSummary& p) noexcept;
  IntegrityVerdict reject(IntegrityVerdict v) noexcept;

  LidarStreamIntegrityParams params_;
  Anchor stream_;
  Anchor previous_;        ///< the anchor before its last step forward
  Anchor candidate_;       ///< the latest rejected packets, if they form a stream of their own
  int candidate_run_ = 0;  ///< coherent packets in the candidate stream
  std::uint64_t accepted_at_candidate_ = 0;  ///< stats_.accepted when the candidate began
  double period_ns_ = 0.0;                   ///< measured packet period (0 = not yet)
  TimeNs min_latency_ns_ = 0;  ///< floor of receive - stamp over the stream (drift allowed)
  bool have_latency_ = false;
  double rate_cdeg_per_ns_ = 0.0;
  bool have_rate_ = false;
  double tokens_ = 0.0;
  TimeNs token_time_ = 0;
  LidarStreamIntegrityStats stats_;
};

}  // namespace lins
