#include "tools/lins-eval/metrics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "lins/common/angles.hpp"
#include "tools/lins-eval/alignment.hpp"

namespace lins::eval {
namespace {

Eigen::Isometry3d interpolate(const TumPose& a, const TumPose& b, TimeNs t) {
  const double u = b.time == a.time
                       ? 0.0
                       : static_cast<double>(t - a.time) / static_cast<double>(b.time - a.time);
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = a.p + u * (b.p - a.p);
  out.linear() = a.q.slerp(u, b.q).normalized().toRotationMatrix();
  return out;
}

double rotation_angle(const Eigen::Matrix3d& r) {
  return Eigen::AngleAxisd(r).angle();
}

double rmse_after(const Eigen::Isometry3d& t, const std::vector<Eigen::Vector3d>& src,
                  const std::vector<Eigen::Vector3d>& dst, double* max_err) {
  double sum = 0.0;
  double mx = 0.0;
  for (std::size_t i = 0; i < src.size(); ++i) {
    const double e = (t * src[i] - dst[i]).norm();
    sum += e * e;
    mx = std::max(mx, e);
  }
  if (max_err != nullptr) *max_err = mx;
  return std::sqrt(sum / static_cast<double>(src.size()));
}

std::vector<double> segment_lengths(double total) {
  std::vector<double> out;
  for (double l = 100.0; l <= 800.0; l += 100.0) {
    if (l < total) out.push_back(l);
  }
  if (out.empty()) {
    for (const double l : {5.0, 10.0, 20.0, 50.0}) {
      if (l < total) out.push_back(l);
    }
  }
  return out;
}

// KITTI devkit style: first frames about once a second, the segment ends at the first frame
// at least `length` metres further along the ground truth.
void relative_errors(const std::vector<PosePair>& pairs, const std::vector<double>& dist,
                     EvalResult& r) {
  const double span = to_seconds(pairs.back().time - pairs.front().time);
  const std::size_t step = std::max<std::size_t>(
      1, static_cast<std::size_t>(
             std::llround(static_cast<double>(pairs.size() - 1) / std::max(span, 1e-9))));
  double t_sum = 0.0;
  double r_sum = 0.0;
  std::size_t n_all = 0;
  for (const double len : segment_lengths(r.distance_m)) {
    RelativeError re;
    re.length_m = len;
    std::size_t j = 0;
    for (std::size_t i = 0; i < pairs.size(); i += step) {
      j = std::max(j, i);
      while (j < pairs.size() && dist[j] < dist[i] + len) ++j;
      if (j >= pairs.size()) break;
      const Eigen::Isometry3d dg = pairs[i].gt.inverse() * pairs[j].gt;
      const Eigen::Isometry3d de = pairs[i].est.inverse() * pairs[j].est;
      const Eigen::Isometry3d err = dg.inverse() * de;
      const double te = err.translation().norm() / len * 100.0;
      const double ra = rotation_angle(err.linear()) * kRadToDeg / len * 100.0;
      re.translation_pct += te;
      re.rotation_deg_per_100m += ra;
      ++re.segments;
    }
    if (re.segments == 0) continue;
    t_sum += re.translation_pct;
    r_sum += re.rotation_deg_per_100m;
    n_all += re.segments;
    re.translation_pct /= static_cast<double>(re.segments);
    re.rotation_deg_per_100m /= static_cast<double>(re.segments);
    r.relative.push_back(re);
  }
  if (n_all > 0) {
    r.rpe_translation_pct = t_sum / static_cast<double>(n_all);
    r.rpe_rotation_deg_per_100m = r_sum / static_cast<double>(n_all);
  }
}

}  // namespace

std::vector<PosePair> associate(const std::vector<TumPose>& gt, const std::vector<TumPose>& est,
                                TimeNs max_gap) {
  std::vector<PosePair> out;
  if (gt.empty()) return out;
  for (const TumPose& e : est) {
    if (e.time < gt.front().time || e.time > gt.back().time) continue;
    auto it = std::lower_bound(gt.begin(), gt.end(), e.time,
                               [](const TumPose& g, TimeNs t) { return g.time < t; });
    const TumPose& b = *it;
    const TumPose& a = (it == gt.begin() || b.time == e.time) ? b : *(it - 1);
    if (e.time - a.time > max_gap || b.time - e.time > max_gap) continue;
    out.push_back({e.time, interpolate(a, b, e.time), e.pose()});
  }
  return out;
}

EvalResult evaluate(const std::vector<PosePair>& pairs) {
  if (pairs.size() < 2) throw std::invalid_argument("fewer than 2 associated poses");
  EvalResult r;
  r.pairs = pairs.size();
  r.duration_s = to_seconds(pairs.back().time - pairs.front().time);
  std::vector<double> dist(pairs.size(), 0.0);
  for (std::size_t i = 1; i < pairs.size(); ++i) {
    dist[i] = dist[i - 1] + (pairs[i].gt.translation() - pairs[i - 1].gt.translation()).norm();
  }
  r.distance_m = dist.back();

  // (a) anchored at the shared start pose.
  const Eigen::Isometry3d anchor = pairs.front().gt * pairs.front().est.inverse();
  for (const PosePair& p : pairs) {
    const Eigen::Vector3d e = (anchor * p.est).translation() - p.gt.translation();
    r.max_error_anchored_m = std::max(r.max_error_anchored_m, e.norm());
    r.max_height_error_m = std::max(r.max_height_error_m, std::abs(e.z()));
  }
  const Eigen::Isometry3d end_est = anchor * pairs.back().est;
  r.end_drift_m = (end_est.translation() - pairs.back().gt.translation()).norm();
  r.end_drift_pct = r.distance_m > 0.0 ? 100.0 * r.end_drift_m / r.distance_m : 0.0;
  r.end_height_drift_m = end_est.translation().z() - pairs.back().gt.translation().z();
  r.end_height_drift_pct =
      r.distance_m > 0.0 ? 100.0 * std::abs(r.end_height_drift_m) / r.distance_m : 0.0;
  const Eigen::Vector3d fwd_est = end_est.linear().col(0);
  const Eigen::Vector3d fwd_gt = pairs.back().gt.linear().col(0);
  r.end_yaw_drift_deg = std::abs(std::remainder(std::atan2(fwd_est.y(), fwd_est.x()) -
                                                    std::atan2(fwd_gt.y(), fwd_gt.x()),
                                                2.0 * std::numbers::pi)) *
                        kRadToDeg;

  // (b) ATE after alignment.
  std::vector<Eigen::Vector3d> src;
  std::vector<Eigen::Vector3d> dst;
  for (const PosePair& p : pairs) {
    src.push_back(p.est.translation());
    dst.push_back(p.gt.translation());
  }
  r.ate_rmse_4dof_m = rmse_after(align_yaw_translation(src, dst), src, dst, nullptr);
  r.ate_rmse_se3_m = rmse_after(align_se3(src, dst), src, dst, &r.max_error_se3_m);

  // (c) relative errors.
  relative_errors(pairs, dist, r);
  return r;
}

}  // namespace lins::eval
