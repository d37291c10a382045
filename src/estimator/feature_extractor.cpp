// Range-image projection, ground extraction and the extract() orchestration.
#include "lins/estimator/feature_extractor.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace lins::estimator {
namespace {

constexpr float kDegToRad = std::numbers::pi_v<float> / 180.F;

std::uint32_t columns_from(const LidarGeometry& g, const FeatureParams& p) {
  if (p.columns > 0) return p.columns;
  if (g.firing_period_s <= 0.F || g.nominal_rpm <= 0.F) {
    throw std::invalid_argument("LidarGeometry: firing_period_s and nominal_rpm must be > 0");
  }
  const double rev_s = 60.0 / static_cast<double>(g.nominal_rpm);
  return static_cast<std::uint32_t>(std::lround(rev_s / static_cast<double>(g.firing_period_s)));
}

}  // namespace

FeatureExtractor::FeatureExtractor(const LidarGeometry& geometry, const FeatureParams& params,
                                   std::size_t max_scan_points)
    : params_(params),
      max_points_(max_scan_points),
      rows_(geometry.rings),
      cols_(columns_from(geometry, params)),
      less_flat_candidates_(static_cast<std::size_t>(rows_) * cols_),
      downsampler_(static_cast<std::size_t>(rows_) * cols_) {
  if (rows_ < 2 || rows_ > LidarGeometry::kMaxRings || cols_ < 16 || cols_ > 65535) {
    throw std::invalid_argument("FeatureExtractor: bad ring or column count");
  }
  for (std::uint32_t r = 0; r < rows_; ++r) {
    if (geometry.ring_elevation_rad[r] < params.ground_max_elevation_deg * kDegToRad) {
      ground_rings_ = r + 1;
    }
  }
  max_ground_slope_rad_ = params.ground_max_slope_deg * kDegToRad;
  tan_ground_slope_ = std::tan(max_ground_slope_rad_);
  tan2_ground_slope_ = tan_ground_slope_ * tan_ground_slope_;
  mount_rad_ = params.sensor_mount_angle_deg * kDegToRad;
  const float cot_theta = 1.F / std::tan(params.segment_theta_deg * kDegToRad);
  const float h_res = 2.F * std::numbers::pi_v<float> / static_cast<float>(cols_);
  h_cos_ = std::cos(h_res);
  h_sin_cot_ = std::sin(h_res) * cot_theta;
  v_cos_.assign(rows_, 1.F);
  v_sin_cot_.assign(rows_, 0.F);
  for (std::uint32_t r = 0; r + 1 < rows_; ++r) {
    const float a = std::fabs(geometry.ring_elevation_rad[r + 1] - geometry.ring_elevation_rad[r]);
    v_cos_[r] = std::cos(a);
    v_sin_cot_[r] = std::sin(a) * cot_theta;
  }
  const std::size_t cells = static_cast<std::size_t>(rows_) * cols_;
  range_.assign(cells, 0.F);
  index_.assign(cells, -1);
  label_.assign(cells, kNoSegment);
  ground_.assign(cells, 0);
  queue_.assign(cells, 0);
  seg_.assign(cells, SegPoint{});
  ring_start_.assign(rows_, 0);
  ring_end_.assign(rows_, 0);
  curvature_.assign(cells, 0.F);
  picked_.assign(cells, 0);
  kind_.assign(cells, 0);
  sort_keys_.assign(2 * cells, 0);
}

std::size_t FeatureExtractor::max_edges() const noexcept {
  return static_cast<std::size_t>(rows_) * params_.sectors * params_.max_less_sharp;
}

std::size_t FeatureExtractor::max_planes() const noexcept {
  return static_cast<std::size_t>(rows_) * cols_;
}

void FeatureExtractor::project(std::span<const LidarPoint> points) {
  std::fill(range_.begin(), range_.end(), 0.F);
  std::fill(label_.begin(), label_.end(), kNoSegment);
  std::fill(ground_.begin(), ground_.end(), std::uint8_t{0});
  // Locals so that the int32 stores below cannot alias them (no reloads per point).
  float* const range = range_.data();
  std::int32_t* const index = index_.data();
  std::int32_t* const label = label_.data();
  const std::uint32_t rows = rows_;
  const std::uint32_t cols = cols_;
  const float min_r2 = params_.min_range * params_.min_range;
  const float max_r2 = params_.max_range * params_.max_range;
  const std::size_t n = std::min(points.size(), max_points_);
  std::uint32_t projected = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const LidarPoint& p = points[i];
    if (p.ring >= rows || p.azimuth_cdeg >= 36000) continue;
    const float r2 = p.x * p.x + p.y * p.y + p.z * p.z;
    if (!(r2 >= min_r2 && r2 <= max_r2)) continue;  // also rejects NaN
    const std::uint32_t col = static_cast<std::uint32_t>(p.azimuth_cdeg) * cols / 36000U;
    const std::size_t cell = static_cast<std::size_t>(p.ring) * cols + col;
    if (range[cell] > 0.F) continue;  // keep the first return of a cell
    range[cell] = std::sqrt(r2);
    index[cell] = static_cast<std::int32_t>(i);
    label[cell] = kUnlabelled;
    ++projected;
  }
  stats_.projected = projected;
}

void FeatureExtractor::mark_ground(std::span<const LidarPoint> points) {
  // Ring-major (sequential) walk; locals because the uint8 stores may alias any member.
  const float* const range = range_.data();
  const std::int32_t* const index = index_.data();
  std::uint8_t* const ground = ground_.data();
  const std::size_t cols = cols_;
  const float mount = mount_rad_;
  const float tan2 = tan2_ground_slope_;
  const float max_slope = max_ground_slope_rad_;
  for (std::uint32_t r = 0; r + 1 < ground_rings_; ++r) {
    for (std::size_t lo = r * cols, hi = lo + cols, end = lo + cols; lo < end; ++lo, ++hi) {
      if (range[lo] <= 0.F || range[hi] <= 0.F) continue;
      const LidarPoint& a = points[static_cast<std::size_t>(index[lo])];
      const LidarPoint& b = points[static_cast<std::size_t>(index[hi])];
      const float dx = b.x - a.x, dy = b.y - a.y, dz = b.z - a.z;
      const float h2 = dx * dx + dy * dy;
      // |atan2(dz, horizontal) - mount| <= slope; without a mount angle as a squared tangent
      // compare (dz^2 <= tan^2 * horizontal^2), no sqrt.
      const bool flat = mount == 0.F
                            ? dz * dz <= tan2 * h2
                            : std::fabs(std::atan2(dz, std::sqrt(h2)) - mount) <= max_slope;
      if (flat) {
        ground[lo] = 1;
        ground[hi] = 1;
      }
    }
  }
  // Only the cells of the ground rings can be marked.
  const std::size_t ground_cells = static_cast<std::size_t>(ground_rings_) * cols_;
  for (std::size_t cell = 0; cell < ground_cells; ++cell) {
    if (ground_[cell] != 0) {
      label_[cell] = kNoSegment;
      ++stats_.ground;
    }
  }
}

void FeatureExtractor::extract(std::span<const LidarPoint> points, FeatureSet& out) {
  out.clear();
  stats_ = FeatureStats{};
  stats_.input_points = static_cast<std::uint32_t>(points.size());
  project(points);
  mark_ground(points);
  segment();
  build_segmented_cloud();
  compute_curvature();
  reject_unreliable();
  less_flat_candidates_.clear();
  for (std::uint32_t r = 0; r < rows_; ++r) {
    select_ring(r, points, out);
  }
  downsampler_.downsample(less_flat_candidates_.span(), params_.less_flat_voxel, out.less_flat);
}

}  // namespace lins::estimator
