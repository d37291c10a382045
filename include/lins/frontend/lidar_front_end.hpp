// The lidar front end, a plain object (no threads, no I/O):
//   datagram -> LidarDriver (VLP-16 | RS-16) -> LidarStreamIntegrity -> LidarClock
//            -> ScanAssembler -> Scan (flagged `suspect` while packets are rejected)
// Bad input is counted, never thrown (docs/reliability.md, "Input sanity and stream integrity").
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "lins/common/scan.hpp"
#include "lins/core/config.hpp"
#include "lins/core/lidar_clock.hpp"
#include "lins/core/lidar_stream_integrity.hpp"
#include "lins/core/scan_assembler.hpp"
#include "lins/frontend/lidar_driver.hpp"
#include "lins/io/source.hpp"

namespace lins {

struct LidarFrontEndStats {
  std::uint64_t datagrams = 0;
  std::uint64_t decoded = 0;
  std::uint64_t decode_errors = 0;
  std::uint64_t aux_packets = 0;  ///< valid position (Velodyne) / DIFOP (RS-16) datagrams
  std::uint64_t aux_errors = 0;   ///< aux-port datagrams that are not a valid position / DIFOP
  std::uint64_t rejected_points = 0;  ///< decoded points non-finite or beyond lidar.max_range
  std::uint64_t flagged_scans = 0;    ///< scans handed out with Scan::suspect set
  std::uint64_t other_ports = 0;  ///< datagrams to neither port (ignored)
  std::uint64_t invalid_stamps = 0;
};

class LidarFrontEnd {
 public:
  explicit LidarFrontEnd(const Config& config);

  /// One datagram; returns a completed scan (its buffer is held until release()). Call poll()
  /// until it returns nullopt: one packet can complete two scans (a forced cut and a crossing).
  [[nodiscard]] std::optional<Scan> process(const io::SourceRecord& record);
  /// A further completed scan not yet handed out.
  [[nodiscard]] std::optional<Scan> poll() { return flag(assembler_.poll(), last_receive_); }
  /// At end of input: the partial last scans, one per call, then nullopt.
  [[nodiscard]] std::optional<Scan> flush() { return flag(assembler_.flush(), last_receive_); }
  void release(std::uint16_t pool_index) { assembler_.release(pool_index); }

  [[nodiscard]] const LidarGeometry& geometry() const noexcept { return geometry_; }
  [[nodiscard]] std::size_t assembler_pool_size() const noexcept { return assembler_.pool_size(); }
  [[nodiscard]] const LidarFrontEndStats& stats() const noexcept { return stats_; }
  [[nodiscard]] const ScanAssemblerCounters& assembler() const noexcept {
    return assembler_.counters();
  }
  [[nodiscard]] const LidarClockStats& clock() const noexcept { return clock_.stats(); }
  [[nodiscard]] const LidarStreamIntegrityStats& integrity() const noexcept {
    return integrity_.stats();
  }

 private:
  /// The stream-integrity verdict on the decoded packet; false = rejected (counted).
  bool passes_integrity(TimeNs receive_time);
  /// Drops decoded points that are non-finite or beyond max_range (counted).
  void drop_impossible_points();
  /// Marks a completed scan suspect when packets were rejected since the previous scan or
  /// within lidar.integrity_hold_s before `now`.
  std::optional<Scan> flag(std::optional<Scan> scan, TimeNs now);

  LidarConfig config_;
  std::unique_ptr<LidarDriver> driver_;
  LidarGeometry geometry_;
  LidarClock clock_;
  ScanAssembler assembler_;
  std::unique_ptr<PacketPoints> points_ = std::make_unique<PacketPoints>();
  LidarStreamIntegrity integrity_;
  TimeNs hold_ns_;
  bool rejected_since_scan_ = false;
  bool have_rejection_ = false;
  TimeNs last_rejection_ = 0;  ///< receive time of the newest rejected packet
  TimeNs last_receive_ = 0;
  LidarFrontEndStats stats_;
};

}  // namespace lins
