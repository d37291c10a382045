// Range-image projection, ground extraction and the extract() orchestration.
#include "lins/estimator/feature_extractor.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "lins/common/angles.hpp"

namespace lins::estimator {
namespace {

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
      cols_(columns_from(geometry, params)) {
  if (rows_ < 2 || rows_ > LidarGeometry::kMaxRings || cols_ < 16 || cols_ > 65535) {
    throw std::invalid_argument("FeatureExtractor: bad ring or column count");
  }
  for (std::uint32_t r = 0; r < rows_; ++r) {
    if (geometry.ring_elevation_rad[r] < params.ground_max_elevation_deg * kDegToRadF) {
      ground_rings_ = r + 1;
    }
  }
  max_ground_slope_rad_ = params.ground_max_slope_deg * kDegToRadF;
  tan_ground_slope_ = std::tan(max_ground_slope_rad_);
  mount_rad_ = params.sensor_mount_angle_deg * kDegToRadF;
  const float cot_theta = 1.F / std::tan(params.segment_theta_deg * kDegToRadF);
  const float h_res = 2.F * std::numbers::pi_v<float> / static_cast<float>(cols_);
  h_cos_ = std::cos(h_res);
  h_sin_cot_ = std::sin(h_res) * cot_theta;
  v_cos_.assign(rows_ + 1, 1.F);
  v_sin_cot_.assign(rows_ + 1, 0.F);
  for (std::uint32_t r = 1; r < rows_; ++r) {
    const float a = std::fabs(geometry.ring_elevation_rad[r] - geometry.ring_elevation_rad[r - 1]);
    v_cos_[r] = std::cos(a);
    v_sin_cot_[r] = std::sin(a) * cot_theta;
  }
  const std::uint32_t stride = std::max<std::uint32_t>(1, params_.ground_column_stride);
  ground_kept_.assign(cols_, 0);
  for (std::uint32_t c = 0; c < cols_; ++c) {
    ground_kept_[c] = static_cast<std::uint8_t>(c % stride == 0 || c <= 5 || c + 5 >= cols_);
  }
  stride_ = cols_ + 2;
  const std::size_t padded = static_cast<std::size_t>(rows_ + 2) * stride_;
  range_.assign(padded, 0.F);
  index_.assign(padded, -1);
  label_.assign(padded, kNoSegment);
  for (std::uint32_t r = 0; r < rows_; ++r) {
    label_[cell_of(r, 0) - 1] = kWrap;
    label_[cell_of(r, cols_ - 1) + 1] = kWrap;
  }
  const std::size_t cells = static_cast<std::size_t>(rows_) * cols_;
  queue_.assign(cells, 0);
  seg_range_.assign(cells, 0.F);
  seg_point_.assign(cells, 0);
  seg_col_.assign(cells, 0);
  seg_ground_.assign(cells, 0);
  ring_start_.assign(rows_, 0);
  ring_end_.assign(rows_, 0);
  curvature_.assign(cells, 0.F);
  picked_.assign(cells, 0);
  kind_.assign(cells, 0);
  candidate_keys_.assign(2 * cells, 0);
  less_flat_.assign(cols_, 0);
}

std::size_t FeatureExtractor::max_edges() const noexcept {
  return static_cast<std::size_t>(rows_) * params_.sectors * params_.max_less_sharp;
}

std::size_t FeatureExtractor::max_planes() const noexcept {
  return static_cast<std::size_t>(rows_) * cols_;
}

void FeatureExtractor::project(std::span<const LidarPoint> points) {
  float* const range = range_.data();
  std::int32_t* const index = index_.data();
  Label* const label = label_.data();
  const std::uint32_t rows = rows_;
  const std::uint32_t cols = cols_;
  const std::size_t stride = stride_;
  // Only the labels are reset (range / index are read where a label says the cell is filled).
  for (std::uint32_t r = 0; r < rows; ++r) {
    std::fill_n(label + cell_of(r, 0), cols, kNoSegment);
  }
  const float min_r2 = params_.min_range * params_.min_range;
  const float max_r2 = params_.max_range * params_.max_range;
  const std::size_t n = std::min(points.size(), max_points_);
  std::uint32_t projected = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const LidarPoint& p = points[i];
    if (p.ring >= rows || p.azimuth_cdeg >= 36000) continue;
    const std::uint32_t col = static_cast<std::uint32_t>(p.azimuth_cdeg) * cols / 36000U;
    const std::size_t cell = (p.ring + std::size_t{1}) * stride + col + 1;
    if (label[cell] != kNoSegment) continue;  // keep the first (in-range) return of a cell
    const float r2 = p.x * p.x + p.y * p.y + p.z * p.z;
    if (!(r2 >= min_r2 && r2 <= max_r2)) continue;  // also rejects NaN
    label[cell] = kUnlabelled;
    range[cell] = std::sqrt(r2);
    index[cell] = static_cast<std::int32_t>(i);
    ++projected;
  }
  stats_.projected = projected;
}

void FeatureExtractor::mark_ground(std::span<const LidarPoint> points) {
  if (ground_rings_ < 2) return;
  const std::int32_t* const index = index_.data();
  Label* const label = label_.data();
  const std::size_t stride = stride_;
  const float tan_slope = tan_ground_slope_;
  std::uint32_t ground = 0;
  const auto mark = [&](std::size_t cell) {
    ground += label[cell] != kGround ? 1U : 0U;
    label[cell] = kGround;
  };
  // Column by column, so that the upper point of one ring pair is the lower of the next.
  for (std::uint32_t c = 0; c < cols_; ++c) {
    std::size_t lo = cell_of(0, c);
    const LidarPoint* a = label[lo] != kNoSegment ? &points[static_cast<std::size_t>(index[lo])] : nullptr;
    for (std::uint32_t r = 0; r + 1 < ground_rings_; ++r) {
      const std::size_t hi = lo + stride;
      const LidarPoint* b =
          label[hi] != kNoSegment ? &points[static_cast<std::size_t>(index[hi])] : nullptr;
      if (a != nullptr && b != nullptr) {
        const float dx = b->x - a->x, dy = b->y - a->y, dz = b->z - a->z;
        const float horizontal = std::sqrt(dx * dx + dy * dy);
        // |atan2(dz, horizontal) - mount| <= slope; without a mount angle as a tangent compare.
        const bool flat = mount_rad_ == 0.F ? std::fabs(dz) <= tan_slope * horizontal
                                            : std::fabs(std::atan2(dz, horizontal) - mount_rad_) <=
                                                  max_ground_slope_rad_;
        if (flat) {
          mark(lo);
          mark(hi);
        }
      }
      a = b;
      lo = hi;
    }
  }
  stats_.ground = ground;
}

FeaturePoint FeatureExtractor::to_feature(const LidarPoint& p) const {
  FeaturePoint f;
  f.x = p.x;
  f.y = p.y;
  f.z = p.z;
  f.intensity = p.intensity;
  f.time_ns = p.time_ns;
  f.ring = p.ring;
  return f;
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
  out.less_flat.clear();
  for (std::uint32_t r = 0; r < rows_; ++r) {
    select_ring(r, points, out);
  }
}

}  // namespace lins::estimator
