// Assembles decoded packets into revolutions (lins::Scan) in buffers from a pool allocated once
// at construction; process() never allocates. Revolutions are cut at `lidar.cut_azimuth_deg`
// at point level (a packet that crosses the cut is split between the two scans); any rpm works
// (no fixed packet count). Lost packets are counted from time gaps against the measured packet
// period (initially the packet's duration). Reordering: a scan that has just been cut stays open
// for kReorderWindow more packets, so a packet that arrives a little out of order around the cut
// still reaches the revolution it belongs to; an out-of-order packet inside the current scan is
// merged; one older than both open scans is late and dropped. A packet more than
// max_scan_duration older than the latest is a clock step (the open scans are completed and
// assembly restarts). When every buffer is in use the whole next scan is dropped and counted
// (docs/time.md, "Scan assembly").
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "lins/common/lidar_types.hpp"
#include "lins/common/scan.hpp"
#include "lins/core/config.hpp"

namespace lins {

/// A completed scan: a view of pool buffer `pool_index`, valid until release(pool_index).
using ScanHandle = Scan;

struct ScanAssemblerCounters {
  std::uint64_t scans = 0;              ///< scans handed out
  std::uint64_t packets = 0;            ///< packets given to process()
  std::uint64_t missing_packets = 0;    ///< estimated lost packets (time gaps)
  std::uint64_t dropped_scans = 0;      ///< scans lost because no buffer was free
  std::uint64_t overflowed_points = 0;  ///< points that did not fit a buffer
  std::uint64_t late_packets = 0;       ///< older than every open scan: dropped
  std::uint64_t late_points = 0;        ///< previous revolution's points after its window: dropped
  std::uint64_t reordered_packets = 0;  ///< out of order but merged into the scan it belongs to
  std::uint64_t forced_cuts = 0;        ///< scans ended by max_scan_duration (no cut crossing)
  std::uint64_t time_steps = 0;  ///< packet time went back by more than max_scan_duration, or
                                 ///< forward by more than kMaxCountedGapNs (not counted missing)
  std::uint64_t duplicate_packets = 0;  ///< same time as the previous packet: dropped
};

class ScanAssembler {
 public:
  /// A forward gap longer than this between packets is a time step (clock step or outage),
  /// counted in time_steps, not as missing packets.
  static constexpr TimeNs kMaxCountedGapNs = 10 * kNsPerSec;

  /// Packets after a cut during which the cut scan still accepts out-of-order packets (VLP-16 at
  /// 600 rpm: 4 x 1.33 ms of extra scan latency; a swap of neighbours needs 1).
  static constexpr std::uint64_t kReorderWindow = 4;

  ScanAssembler(const LidarConfig& config, const LidarGeometry& geometry);

  /// Adds one packet (points' time_ns relative to `packet_time`). Returns a completed scan, if
  /// one completed; call poll() for a second one (rare: a forced cut and a crossing together).
  std::optional<ScanHandle> process(const PacketPoints& packet, TimeNs packet_time);
  /// Returns a completed scan not yet handed out.
  std::optional<ScanHandle> poll();
  /// Ends the open scans (end of stream) and returns the oldest ready one; poll() for the rest.
  std::optional<ScanHandle> flush();
  /// Returns a buffer to the pool; false if it was not handed out.
  bool release(std::uint16_t pool_index);

  [[nodiscard]] const ScanAssemblerCounters& counters() const noexcept { return counters_; }
  [[nodiscard]] std::size_t pool_size() const noexcept { return states_.size(); }
  [[nodiscard]] std::size_t buffer_capacity() const noexcept { return capacity_; }
  [[nodiscard]] std::size_t free_buffers() const noexcept;

 private:
  enum class BufferState : std::uint8_t { kFree, kFilling, kReady, kHandedOut };
  static constexpr int kNoBuffer = -1;

  struct Building {
    bool open = false;
    int buffer = kNoBuffer;  ///< kNoBuffer: dropping this scan (pool exhausted)
    std::uint32_t count = 0;
    TimeNs anchor = 0;  ///< absolute time of the first point; points store time - anchor
    std::int64_t min_rel = 0;
    std::int64_t max_rel = 0;
    int max_azimuth = -1;  ///< largest (azimuth - cut) mod 36000 seen, -1 = none
    std::uint32_t packets = 0;
    std::uint32_t missing = 0;
    TimeNs first_packet_time = 0;
  };

  void account_gap(const PacketPoints& packet, TimeNs packet_time);
  /// A reordered packet filled a gap counted earlier: un-count it in `first`, else `second`.
  void uncount_missing(Building& first, Building& second);
  /// Ends the held (just cut) scan once its reorder window is over; returns a ready scan.
  std::optional<ScanHandle> finish_packet();
  void open_scan(Building& b, TimeNs anchor, TimeNs packet_time);
  void append(Building& b, const LidarPoint& p, TimeNs abs_time);
  void complete(Building& b);
  void add_points(const PacketPoints& packet, TimeNs packet_time);

  std::size_t capacity_;
  int cut_cdeg_;
  TimeNs max_scan_duration_;
  std::vector<LidarPoint> points_;  ///< pool_size x capacity, allocated once
  std::vector<BufferState> states_;
  std::vector<Scan> ready_;  ///< FIFO ring of completed scans (pool_size slots)
  std::size_t ready_head_ = 0;
  std::size_t ready_count_ = 0;
  Building current_;
  Building held_;                  ///< the scan cut last, open for its reorder window
  std::uint64_t held_until_ = 0;  ///< counters_.packets at which held_ is completed
  std::uint64_t sequence_ = 0;
  bool have_last_ = false;
  TimeNs last_packet_time_ = 0;
  double period_ns_ = 0.0;             ///< measured packet period (0 = not yet)
  std::uint32_t pending_missing_ = 0;  ///< lost packets seen while no scan was open
  ScanAssemblerCounters counters_;
};

}  // namespace lins
