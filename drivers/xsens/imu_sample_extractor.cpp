#include "drivers/xsens/imu_sample_extractor.hpp"

namespace lins::xsens {

std::uint64_t PacketCounterUnwrapper::unwrap(std::uint16_t counter) noexcept {
  if (!started_) {
    started_ = true;
    value_ = counter;
    last_step_ = 0;
    return value_;
  }
  const auto low = static_cast<std::uint16_t>(value_ & 0xFFFFU);
  std::int64_t d = static_cast<std::int64_t>(counter) - static_cast<std::int64_t>(low);
  if (d < -32768) {
    d += 65536;  // forward wrap (SDK rule); larger positive steps stay forward jumps
  }
  // Never go below zero (a backwards step right after start).
  if (d < 0 && static_cast<std::uint64_t>(-d) > value_) {
    d = -static_cast<std::int64_t>(value_);
  }
  value_ = static_cast<std::uint64_t>(static_cast<std::int64_t>(value_) + d);
  last_step_ = d;
  return value_;
}

std::int64_t SampleTimeUnwrapper::unwrap(std::uint32_t ticks) noexcept {
  if (!started_) {
    started_ = true;
    last_ = ticks;
    value_ = ticks;
    return value_;
  }
  // Signed 32-bit difference: steps of less than 2^31 ticks (2.5 days) either way.
  value_ += static_cast<std::int32_t>(ticks - last_);
  last_ = ticks;
  return value_;
}

std::optional<ImuSample> ImuSampleExtractor::process(const MtData2Message& m,
                                                     TimeNs time) noexcept {
  ++stats_.messages;
  if (m.has(MtData2Field::kPacketCounter)) {
    const bool first = stats_.messages == 1;
    last_counter_ = counter_.unwrap(m.packet_counter);
    const std::int64_t step = counter_.last_step();
    if (!first && step > 1) {
      stats_.lost_messages += static_cast<std::uint64_t>(step - 1);
    } else if (!first && step <= 0) {
      ++stats_.counter_repeats;
    }
  }
  if (m.has(MtData2Field::kSampleTimeFine)) {
    last_ticks_ = time_.unwrap(m.sample_time_fine);
  }
  if (!m.has(MtData2Field::kAcceleration) || !m.has(MtData2Field::kRateOfTurn)) {
    ++stats_.without_imu;
    return std::nullopt;
  }
  ++stats_.imu_samples;
  ImuSample s;
  s.time = time;
  s.accel = m.acceleration;
  s.gyro = m.rate_of_turn;
  s.packet_counter = static_cast<std::uint32_t>(last_counter_);
  // StatusByte is the low byte of the status word (sent instead of it by some configurations).
  s.status_word = m.has(MtData2Field::kStatusWord)   ? m.status_word
                  : m.has(MtData2Field::kStatusByte) ? m.status_byte
                                                     : 0U;
  return s;
}

}  // namespace lins::xsens
