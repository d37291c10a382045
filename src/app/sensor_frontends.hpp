// The sensor front ends of the daemon, as plain objects (no threads, no I/O):
//  LidarFrontEnd: datagram -> Vlp16Decoder | Rs16Decoder -> LidarStreamIntegrity -> LidarClock
//                 -> ScanAssembler -> Scan (flagged `suspect` while packets are rejected)
//  ImuFrontEnd:   serial bytes -> XbusFramer -> decode_mtdata2 -> range check -> ImuClock
//                 -> ImuSample
// Bad input is counted, never thrown (docs/reliability.md, "Input sanity and stream integrity").
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <utility>

#include "drivers/robosense/rs16_driver.hpp"
#include "drivers/velodyne/vlp16_decoder.hpp"
#include "drivers/xsens/mtdata2_decoder.hpp"
#include "drivers/xsens/xbus_framer.hpp"
#include "lins/common/imu_types.hpp"
#include "lins/common/scan.hpp"
#include "lins/core/config.hpp"
#include "lins/core/imu_clock.hpp"
#include "lins/core/lidar_clock.hpp"
#include "lins/core/lidar_stream_integrity.hpp"
#include "lins/core/scan_assembler.hpp"
#include "lins/io/source.hpp"

namespace lins::app {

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

  /// One datagram; returns a completed scan (its buffer is held until release()).
  [[nodiscard]] std::optional<Scan> process(const io::SourceRecord& record);
  /// At end of input: the partial last scan, if any.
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
  bool decode(const io::SourceRecord& record);
  /// Aux port: only a well-formed position packet (Velodyne) / DIFOP (RS-16) counts as one.
  void process_aux(const io::SourceRecord& record);
  /// The stream-integrity verdict on the decoded packet; false = rejected (counted).
  bool passes_integrity(TimeNs receive_time);
  /// Drops decoded points that are non-finite or beyond max_range (counted).
  void drop_impossible_points();
  /// Marks a completed scan suspect when packets were rejected since the previous scan or
  /// within lidar.integrity_hold_s before `now`.
  std::optional<Scan> flag(std::optional<Scan> scan, TimeNs now);

  LidarConfig config_;
  std::optional<Vlp16Decoder> vlp16_;
  std::optional<Rs16Decoder> rs16_;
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

struct ImuFrontEndStats {
  std::uint64_t frames = 0;
  std::uint64_t mtdata2 = 0;
  std::uint64_t other_frames = 0;
  std::uint64_t decode_errors = 0;
  std::uint64_t no_inertial_data = 0;  ///< MTData2 without acceleration + rate of turn
  std::uint64_t untimed = 0;
  std::uint64_t rejected_nonfinite = 0;     ///< NaN / inf acceleration or rate: dropped
  std::uint64_t rejected_out_of_range = 0;  ///< beyond imu.max_acceleration / max_angular_rate
  std::uint64_t samples = 0;
};

class ImuFrontEnd {
 public:
  explicit ImuFrontEnd(const Config& config);

  /// Logs without receive times (.mtb): the first SampleTimeFine maps to `anchor`.
  void set_replay_anchor(TimeNs anchor) noexcept { clock_.set_replay_anchor(anchor); }

  /// Feeds a chunk of serial bytes; calls on_sample(const ImuSample&) per decoded sample and
  /// on_frame(const xsens::XbusFrame&) for every other frame (device replies).
  template <typename OnSample, typename OnFrame>
  void process(const io::SourceRecord& record, OnSample&& on_sample, OnFrame&& on_frame) {
    const std::optional<TimeNs> rx =
        record.receive_time != 0 ? std::optional<TimeNs>(record.receive_time) : std::nullopt;
    framer_.push(record.data, [&](const xsens::XbusFrame& f) {
      ++stats_.frames;
      ImuSample s;
      if (to_sample(f, rx, s)) {
        on_sample(static_cast<const ImuSample&>(s));
      } else if (f.mid != kMtData2Mid) {
        on_frame(f);
      }
    });
  }
  template <typename OnSample>
  void process(const io::SourceRecord& record, OnSample&& on_sample) {
    process(record, std::forward<OnSample>(on_sample), [](const xsens::XbusFrame&) {});
  }

  [[nodiscard]] const ImuFrontEndStats& stats() const noexcept { return stats_; }
  [[nodiscard]] const xsens::XbusFramerStats& framer() const noexcept { return framer_.stats(); }
  [[nodiscard]] const ImuClockStats& clock() const noexcept { return clock_.stats(); }

 private:
  static constexpr std::uint8_t kMtData2Mid = 0x36;
  bool to_sample(const xsens::XbusFrame& f, std::optional<TimeNs> rx, ImuSample& out);
  /// False (and counted) for a reading no MTi can produce: non-finite or beyond its range.
  bool physical(const xsens::MtData2Message& m);

  double max_acceleration_;
  double max_angular_rate_;
  xsens::XbusFramer framer_;
  ImuClock clock_;
  std::uint32_t counter_high_ = 0;  ///< unwrapping of the 16-bit packet counter
  bool have_counter_ = false;
  std::uint16_t last_counter_ = 0;
  ImuFrontEndStats stats_;
};

}  // namespace lins::app
