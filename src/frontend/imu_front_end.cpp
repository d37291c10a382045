#include "lins/frontend/imu_front_end.hpp"

#include <cmath>

#include "drivers/xsens/xbus_constants.hpp"

namespace lins {

ImuFrontEnd::ImuFrontEnd(const Config& config)
    : max_acceleration_(config.imu.max_acceleration),
      max_angular_rate_(config.imu.max_angular_rate),
      clock_(config.imu) {}

bool ImuFrontEnd::physical(const xsens::MtData2Message& m) {
  bool finite = true;
  bool in_range = true;
  for (std::size_t i = 0; i < 3; ++i) {
    finite = finite && std::isfinite(m.acceleration[i]) && std::isfinite(m.rate_of_turn[i]);
    in_range = in_range && std::abs(m.acceleration[i]) <= max_acceleration_ &&
               std::abs(m.rate_of_turn[i]) <= max_angular_rate_;
  }
  if (!finite) {
    ++stats_.rejected_nonfinite;
  } else if (!in_range) {
    ++stats_.rejected_out_of_range;
  }
  return finite && in_range;
}

bool ImuFrontEnd::to_sample(const xsens::XbusFrame& f, std::optional<TimeNs> rx, ImuSample& out) {
  using xsens::MtData2Field;
  if (f.mid != xsens::mid::kMtData2) {
    ++stats_.other_frames;
    return false;
  }
  ++stats_.mtdata2;
  const auto m = xsens::decode_mtdata2(f.payload);
  if (!m) {
    ++stats_.decode_errors;
    return false;
  }
  // Every decoded message passes the extractor, so packet-counter gaps count dropped frames too.
  const auto sample = extractor_.process(*m, 0);  // counts the messages without IMU data
  if (!sample) return false;
  if (!physical(*m)) return false;  // before the clock: a bad frame must not move it either
  ImuTimeFields tf;
  if (m->has(MtData2Field::kUtcTime) && m->utc_fields_in_range) tf.utc_ns = m->utc_time_ns;
  tf.utc_flags = m->utc.flags;
  if (m->has(MtData2Field::kSampleTimeFine)) tf.sample_time_fine = m->sample_time_fine;
  const auto t = clock_.resolve(tf, rx);
  if (!t) {
    ++stats_.untimed;
    return false;
  }
  out = *sample;
  out.time = t->time;
  ++stats_.samples;
  return true;
}

}  // namespace lins
