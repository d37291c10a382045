// The IMU front end, a plain object (no threads, no I/O):
//   serial bytes -> XbusFramer -> decode_mtdata2 -> ImuSampleExtractor (packet counter, status)
//                -> range check -> ImuClock -> ImuSample
// Bad input is counted, never thrown (docs/reliability.md, "Input sanity and stream integrity").
#pragma once

#include <cstdint>
#include <optional>
#include <utility>

#include "drivers/xsens/imu_sample_extractor.hpp"
#include "drivers/xsens/mtdata2_decoder.hpp"
#include "drivers/xsens/xbus_framer.hpp"
#include "lins/common/imu_types.hpp"
#include "lins/core/config.hpp"
#include "lins/core/imu_clock.hpp"
#include "lins/io/source.hpp"

namespace lins {

struct ImuFrontEndStats {
  std::uint64_t frames = 0;
  std::uint64_t mtdata2 = 0;
  std::uint64_t other_frames = 0;
  std::uint64_t decode_errors = 0;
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
  /// Packet-counter gaps and repeats over every MTData2 message; `without_imu`: MTData2 without
  /// acceleration + rate of turn (imu.no_inertial_data).
  [[nodiscard]] const xsens::ImuExtractorStats& extractor() const noexcept {
    return extractor_.stats();
  }

 private:
  static constexpr std::uint8_t kMtData2Mid = 0x36;
  bool to_sample(const xsens::XbusFrame& f, std::optional<TimeNs> rx, ImuSample& out);
  /// False (and counted) for a reading no MTi can produce: non-finite or beyond its range.
  bool physical(const xsens::MtData2Message& m);

  double max_acceleration_;
  double max_angular_rate_;
  xsens::XbusFramer framer_;
  xsens::ImuSampleExtractor extractor_;
  ImuClock clock_;
  ImuFrontEndStats stats_;
};

}  // namespace lins
