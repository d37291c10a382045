#include "lins/estimator/deskew.hpp"

#include <algorithm>
#include <cmath>

namespace lins::estimator {

Deskewer::Deskewer(std::size_t max_samples)
    : t_(max_samples + 2), r_(max_samples + 2), p_(max_samples + 2) {}

void Deskewer::begin(TimeNs t0) {
  t0_ = t0;
  n_ = 0;
  add(t0, Mat3::Identity(), Vec3::Zero());
}

void Deskewer::add(TimeNs t, const Mat3& r, const Vec3& p) {
  if (n_ >= t_.size()) {
    // Full: overwrite the last sample so the end pose stays exact.
    t_[n_ - 1] = t;
    r_[n_ - 1] = r;
    p_[n_ - 1] = p;
    return;
  }
  t_[n_] = t;
  r_[n_] = r;
  p_[n_] = p;
  ++n_;
}

void Deskewer::pose_at(TimeNs t, Mat3& r, Vec3& p) const {
  if (t <= t_[0] || n_ == 1) {
    r = r_[0];
    p = p_[0];
    return;
  }
  const auto it = std::lower_bound(t_.begin(), t_.begin() + static_cast<std::ptrdiff_t>(n_), t);
  const auto i = static_cast<std::size_t>(it - t_.begin());
  if (i >= n_) {
    r = r_[n_ - 1];
    p = p_[n_ - 1];
    return;
  }
  const double span = static_cast<double>(t_[i] - t_[i - 1]);
  const double s = span > 0.0 ? static_cast<double>(t - t_[i - 1]) / span : 1.0;
  r = r_[i - 1] * exp_so3(s * log_so3(r_[i - 1].transpose() * r_[i]));
  p = p_[i - 1] + s * (p_[i] - p_[i - 1]);
}

void Deskewer::build(const LidarExtrinsic& e, const Vec3& dtheta, const Vec3& dp) {
  const TimeNs t_end = end_time();
  const double total = static_cast<double>(t_end - t0_);
  grid_step_ns_ = total > 0.0 ? total / static_cast<double>(kGrid - 1) : 1.0;
  const Mat3 r_end = r_[n_ - 1] * exp_so3(dtheta);
  const Vec3 p_end = p_[n_ - 1] + dp;
  for (std::size_t k = 0; k < kGrid; ++k) {
    const double s = static_cast<double>(k) / static_cast<double>(kGrid - 1);
    Mat3 r;
    Vec3 p;
    pose_at(t0_ + static_cast<TimeNs>(std::llround(s * total)), r, p);
    r = r * exp_so3(s * dtheta);
    p += s * dp;
    // l_end <- b_end <- b_k <- b_t <- l_t
    const Mat3 r_bb = r_end.transpose() * r;
    const Vec3 t_bb = r_end.transpose() * (p - p_end);
    const Mat3 rr = e.r_bl.transpose() * r_bb * e.r_bl;
    const Vec3 tt = e.r_bl.transpose() * (r_bb * e.t_bl + t_bb - e.t_bl);
    grid_[k].r = rr.cast<float>();
    grid_[k].t = tt.cast<float>();
  }
}

void Deskewer::prepare(const LidarExtrinsic& e) {
  build(e, Vec3::Zero(), Vec3::Zero());
}

void Deskewer::prepare(const LidarExtrinsic& e, const Mat3& r_end, const Vec3& p_end) {
  const Vec3 dtheta = log_so3(r_[n_ - 1].transpose() * r_end);
  build(e, dtheta, p_end - p_[n_ - 1]);
}

void Deskewer::apply(std::span<const FeaturePoint> in, TimeNs scan_start,
                     FixedVector<FeaturePoint>& out) const {
  out.clear();
  const double offset = static_cast<double>(scan_start - t0_);
  const double inv_step = 1.0 / grid_step_ns_;
  constexpr float kLast = static_cast<float>(kGrid - 1);
  for (const FeaturePoint& f : in) {
    float u = static_cast<float>((offset + static_cast<double>(f.time_ns)) * inv_step);
    u = std::clamp(u, 0.F, kLast);
    const auto i = std::min<std::size_t>(static_cast<std::size_t>(u), kGrid - 2);
    const float s = u - static_cast<float>(i);
    const Node& a = grid_[i];
    const Node& b = grid_[i + 1];
    const Eigen::Vector3f x(f.x, f.y, f.z);
    // (1-s)(A x + a) + s(B x + b) with the blend of the two nodes formed first (one product).
    const Eigen::Matrix3f r = a.r + s * (b.r - a.r);
    const Eigen::Vector3f y = r * x + (a.t + s * (b.t - a.t));
    FeaturePoint g = f;
    g.x = y.x();
    g.y = y.y();
    g.z = y.z();
    out.push_back(g);
  }
}

}  // namespace lins::estimator
