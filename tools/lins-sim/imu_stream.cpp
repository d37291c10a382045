#include "tools/lins-sim/imu_stream.hpp"

#include <algorithm>
#include <cmath>

#include "drivers/xsens/xbus_constants.hpp"
#include "drivers/xsens/xbus_writer.hpp"

namespace lins::sim {

ImuStream::ImuStream(ImuModel& model, const Trajectory& trajectory, double rate_hz,
                     std::uint32_t baud, TimeNs start, TimeNs end, const FaultPlan& faults,
                     FaultLog& log, std::uint64_t seed)
    : model_(model),
      trajectory_(trajectory),
      period_(static_cast<TimeNs>(std::llround(1e9 / rate_hz))),
      byte_time_ns_(10.0e9 / baud),  // 8N1: 10 bits per byte
      start_(start),
      end_(end),
      faults_(faults),
      log_(log),
      seed_(seed) {}

std::uint64_t ImuStream::sample_count() const noexcept {
  return static_cast<std::uint64_t>((end_ - start_ + period_ - 1) / period_);
}

TimeNs ImuStream::sample_time(std::uint64_t k) const noexcept {
  return start_ + static_cast<TimeNs>(k) * period_;
}

void ImuStream::encode(ImuFrame& f) const {
  xsens::MtData2Builder b;
  b.add_u16(xsens::xdi::kPacketCounter, f.counter);
  b.add_u32(xsens::xdi::kSampleTimeFine, f.sample_time_fine);
  b.add_utc_time(f.sample_time, static_cast<std::uint8_t>(xsens::kUtcFlagValidTimeOfWeek |
                                                          xsens::kUtcFlagValidWeekNumber |
                                                          xsens::kUtcFlagValidUtc));
  b.add_u32(xsens::xdi::kStatusWord, kStatusWord);
  b.add_vec3(xsens::xdi::kAcceleration, f.reading.accel.x(), f.reading.accel.y(),
             f.reading.accel.z());
  b.add_vec3(xsens::xdi::kRateOfTurn, f.reading.gyro.x(), f.reading.gyro.y(), f.reading.gyro.z());
  f.size = b.write_frame(f.bytes);
}

bool ImuStream::next(ImuFrame& out) {
  if (next_ >= sample_count()) return false;
  const std::uint64_t k = next_++;
  out.index = k;
  out.sample_time = sample_time(k);
  out.truth = trajectory_.at(to_seconds(out.sample_time - start_));
  out.reading = model_.sample(out.truth);
  out.counter = static_cast<std::uint16_t>(kFirstPacketCounter + k);
  // SampleTimeFine: 10 kHz ticks of the device clock since power-up.
  out.sample_time_fine = static_cast<std::uint32_t>(
      (kDeviceUptimeAtStart + (out.sample_time - start_)) / (100 * kNsPerUs));
  encode(out);
  out.dropped = faults_.in_imu_gap(to_seconds(out.sample_time - start_));
  if (out.dropped) {
    log_.imu_dropped.push_back({k, out.sample_time, out.counter});
    return true;
  }
  CorruptedByte c;
  if (faults_.corrupt_imu(k, out.bytes.data(), out.size, c)) {
    c.time = out.sample_time;
    c.file_offset = mtb_offset_ + c.offset;
    log_.imu_corruptions.push_back(c);
  }
  // Received when the last byte has arrived, plus 0.2..0.5 ms of USB/driver latency.
  SimRng rng(mix_seed(seed_, k), RngStream::kTiming);
  const TimeNs wire = static_cast<TimeNs>(byte_time_ns_ * static_cast<double>(out.size));
  out.receive_time =
      std::max(out.sample_time + wire + 200'000 + static_cast<TimeNs>(rng.uniform() * 300'000.0),
               last_receive_ + wire);
  last_receive_ = out.receive_time;
  mtb_offset_ += out.size;
  return true;
}

}  // namespace lins::sim
