#include "lins/fusion/imu_rate_predictor.hpp"

#include <algorithm>
#include <cmath>

#include "lins/nav/so3.hpp"

namespace lins::fusion {

namespace {

/// Shrinks `offset` toward zero by the exponential decay over dt, at most `max_step` in norm.
/// Returns the change applied.
Eigen::Vector3d decay(Eigen::Vector3d& offset, double dt, double tau, double max_step) {
  Eigen::Vector3d step = offset * (1.0 - std::exp(-dt / tau));
  const double n = step.norm();
  if (n > max_step) step *= max_step / n;
  offset -= step;
  return -step;
}

ImuSample interpolate(const ImuSample& a, const ImuSample& b, TimeNs t) {
  ImuSample s = a;
  const double span = static_cast<double>(b.time - a.time);
  const double f = span > 0 ? static_cast<double>(t - a.time) / span : 0.0;
  for (int i = 0; i < 3; ++i) {
    s.accel[i] = a.accel[i] + f * (b.accel[i] - a.accel[i]);
    s.gyro[i] = a.gyro[i] + f * (b.gyro[i] - a.gyro[i]);
  }
  s.time = t;
  return s;
}

bool finite_sample(const ImuSample& s) {
  for (std::size_t i = 0; i < 3; ++i) {
    if (!std::isfinite(s.accel[i]) || !std::isfinite(s.gyro[i])) return false;
  }
  return true;
}

bool finite_pose(const PublishedPose& p) {
  return p.p.allFinite() && p.q.coeffs().allFinite() && p.v.allFinite() && p.omega.allFinite() &&
         p.covariance.allFinite();
}

bool finite_state(const NavState& n) {
  return n.p.allFinite() && n.q.coeffs().allFinite() && n.v.allFinite() && n.ba.allFinite() &&
         n.bg.allFinite() && n.g.allFinite();
}

}  // namespace

ImuRatePredictor::ImuRatePredictor(const PredictorParams& params)
    : params_(params), ring_(std::max<std::uint32_t>(params.ring_capacity, 2U)) {}

void ImuRatePredictor::blend_step(double dt) {
  if (!(dt > 0.0)) return;
  const Eigen::Vector3d dp =
      decay(offset_p_, dt, params_.blend_time_constant, params_.max_correction_speed * dt);
  offset_velocity_ = dp / dt;
  decay(offset_rot_, dt, params_.blend_time_constant, params_.max_correction_rate * dt);
}

PublishedPose ImuRatePredictor::process_imu(const ImuSample& s) {
  if (!finite_sample(s)) {
    ++rejected_samples_;
    if (ring_.empty()) return finite_or_last_good(PublishedPose{});
    ImuSample held = ring_.back();  // republish at the sample's time, do not integrate
    held.time = std::max(held.time, s.time);
    return finite_or_last_good(make_output(held));
  }
  if (!ring_.empty() && s.time <= ring_.back().time) {
    return finite_or_last_good(make_output(ring_.back()));  // out of order: do not integrate
  }
  const bool has_prev = !ring_.empty();
  const ImuSample prev = has_prev ? ring_.back() : s;
  ring_.push(s);  // when full, the oldest sample is dropped
  if (have_estimate_ && has_prev && current_.time < s.time) {
    propagate(current_, current_.time > prev.time ? interpolate(prev, s, current_.time) : prev, s);
    blend_step(to_seconds(s.time - prev.time));
  }
  PublishedPose out = finite_or_last_good(make_output(s));
  reset_pending_ = false;  // kReset is reported on exactly one published pose
  return out;
}

PublishedPose ImuRatePredictor::finite_or_last_good(const PublishedPose& out) {
  if (finite_pose(out)) {
    last_good_ = out;
    return out;
  }
  ++nonfinite_outputs_;
  PublishedPose held = last_good_;
  held.time = out.time;
  held.reset_counter = out.reset_counter;
  held.status = have_estimate_ ? PoseStatus::kDegraded : PoseStatus::kInitializing;
  return held;
}

void ImuRatePredictor::process_estimate(const NavState& state,
                                        const Eigen::Matrix<double, 6, 6>& covariance,
                                        PoseStatus status, bool reset) {
  if (!finite_state(state) || !covariance.allFinite()) {
    ++rejected_estimates_;  // never let a non-finite estimate into the published stream
    return;
  }
  NavState n = state;
  // Re-propagate with every buffered sample after the estimate's time.
  std::size_t i = 0;
  while (i < ring_.size() && ring_[i].time <= state.time) ++i;
  if (i == 0 && !ring_.empty()) {
    ++too_old_;  // older than the ring: propagate from the oldest sample we still have
    n.time = ring_.front().time;
  }
  for (; i < ring_.size(); ++i) {
    const ImuSample& b = ring_[i];
    const ImuSample a =
        (i > 0 && ring_[i - 1].time <= n.time) ? interpolate(ring_[i - 1], b, n.time) : b;
    if (a.time < b.time) propagate(n, a, b);
  }
  const bool finite_now = finite_state(current_) && offset_p_.allFinite() && offset_rot_.allFinite();
  const bool snap = !have_estimate_ || reset || !finite_now ||
                    (current_.p + offset_p_ - n.p).norm() > params_.snap_distance;
  if (snap) {
    offset_p_.setZero();
    offset_rot_.setZero();
  } else {
    // Keep the published pose where it is: the difference becomes an offset blended out later.
    const Eigen::Vector3d published_p = current_.p + offset_p_;
    const Eigen::Matrix3d published_r = nav::exp_so3(offset_rot_) * current_.q.toRotationMatrix();
    offset_p_ = published_p - n.p;
    offset_rot_ = nav::log_so3(published_r * n.q.toRotationMatrix().transpose());
  }
  offset_velocity_.setZero();
  if (reset || (snap && have_estimate_)) ++reset_counter_;  // every jump of the published pose
  if (reset) reset_pending_ = true;
  current_ = n;
  covariance_ = covariance;
  estimate_time_ = state.time;
  status_ = status;
  have_estimate_ = true;
}

PublishedPose ImuRatePredictor::make_output(const ImuSample& s) const {
  PublishedPose out;
  out.time = s.time;
  out.reset_counter = reset_counter_;
  if (!have_estimate_) {
    out.status = PoseStatus::kInitializing;
    return out;
  }
  out.p = current_.p + offset_p_;
  out.q =
      Eigen::Quaterniond(nav::exp_so3(offset_rot_) * current_.q.toRotationMatrix()).normalized();
  out.v = current_.v + offset_velocity_;
  out.omega = Eigen::Vector3d(s.gyro[0], s.gyro[1], s.gyro[2]) - current_.bg;
  const double age = std::max(0.0, to_seconds(s.time - estimate_time_));
  out.covariance = covariance_;
  for (int k = 0; k < 3; ++k) {
    out.covariance(k, k) += params_.position_random_walk * age;
    out.covariance(k + 3, k + 3) += params_.attitude_random_walk * age;
  }
  if (reset_pending_) {
    out.status = PoseStatus::kReset;
  } else if (age > params_.imu_only_after) {
    out.status = PoseStatus::kImuOnly;
  } else {
    out.status = status_;
  }
  return out;
}

}  // namespace lins::fusion
