#include "drivers/xsens/earth_frames.hpp"

#include <cmath>

namespace lins::xsens {
namespace {

// R_ENU_from for each source frame: NED (x north, y east, z down) and NWU (x north, y west, z up).
constexpr Mat3d kEnuFromEnu{1, 0, 0, 0, 1, 0, 0, 0, 1};
constexpr Mat3d kEnuFromNed{0, 1, 0, 1, 0, 0, 0, 0, -1};
constexpr Mat3d kEnuFromNwu{0, -1, 0, 1, 0, 0, 0, 0, 1};

constexpr const Mat3d& enu_from(CoordinateFrame f) noexcept {
  switch (f) {
    case CoordinateFrame::kNed:
      return kEnuFromNed;
    case CoordinateFrame::kNwu:
      return kEnuFromNwu;
    case CoordinateFrame::kEnu:
      break;
  }
  return kEnuFromEnu;
}

Mat3d multiply(const Mat3d& a, const Mat3d& b) noexcept {
  Mat3d c{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double s = 0.0;
      for (int k = 0; k < 3; ++k) {
        s += a[3 * i + k] * b[3 * k + j];
      }
      c[3 * i + j] = s;
    }
  }
  return c;
}

Mat3d transpose(const Mat3d& a) noexcept {
  return {a[0], a[3], a[6], a[1], a[4], a[7], a[2], a[5], a[8]};
}

// Quaternion (w, x, y, z) of a proper rotation matrix (Shepperd's method).
std::array<double, 4> matrix_to_quat(const Mat3d& r) noexcept {
  const double tr = r[0] + r[4] + r[8];
  std::array<double, 4> q{};
  if (tr > 0.0) {
    const double s = std::sqrt(tr + 1.0) * 2.0;
    q = {0.25 * s, (r[7] - r[5]) / s, (r[2] - r[6]) / s, (r[3] - r[1]) / s};
  } else if (r[0] > r[4] && r[0] > r[8]) {
    const double s = std::sqrt(1.0 + r[0] - r[4] - r[8]) * 2.0;
    q = {(r[7] - r[5]) / s, 0.25 * s, (r[1] + r[3]) / s, (r[2] + r[6]) / s};
  } else if (r[4] > r[8]) {
    const double s = std::sqrt(1.0 + r[4] - r[0] - r[8]) * 2.0;
    q = {(r[2] - r[6]) / s, (r[1] + r[3]) / s, 0.25 * s, (r[5] + r[7]) / s};
  } else {
    const double s = std::sqrt(1.0 + r[8] - r[0] - r[4]) * 2.0;
    q = {(r[3] - r[1]) / s, (r[2] + r[6]) / s, (r[5] + r[7]) / s, 0.25 * s};
  }
  return q;
}

std::array<double, 4> quat_multiply(const std::array<double, 4>& a,
                                    const std::array<double, 4>& b) noexcept {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

}  // namespace

Mat3d earth_frame_rotation(CoordinateFrame to, CoordinateFrame from) noexcept {
  return multiply(transpose(enu_from(to)), enu_from(from));
}

std::array<double, 3> change_frame_vec3(const std::array<double, 3>& v, CoordinateFrame to,
                                        CoordinateFrame from) noexcept {
  if (to == from) {
    return v;
  }
  const Mat3d r = earth_frame_rotation(to, from);
  return {r[0] * v[0] + r[1] * v[1] + r[2] * v[2], r[3] * v[0] + r[4] * v[1] + r[5] * v[2],
          r[6] * v[0] + r[7] * v[1] + r[8] * v[2]};
}

std::array<double, 4> change_frame_quat(const std::array<double, 4>& q, CoordinateFrame to,
                                        CoordinateFrame from) noexcept {
  if (to == from) {
    return q;
  }
  return quat_multiply(matrix_to_quat(earth_frame_rotation(to, from)), q);
}

Mat3d change_frame_matrix(const Mat3d& r, CoordinateFrame to, CoordinateFrame from) noexcept {
  if (to == from) {
    return r;
  }
  return multiply(earth_frame_rotation(to, from), r);
}

Mat3d euler_to_matrix(const std::array<double, 3>& rpy) noexcept {
  const double cr = std::cos(rpy[0]), sr = std::sin(rpy[0]);
  const double cp = std::cos(rpy[1]), sp = std::sin(rpy[1]);
  const double cy = std::cos(rpy[2]), sy = std::sin(rpy[2]);
  return {cy * cp,
          cy * sp * sr - sy * cr,
          cy * sp * cr + sy * sr,
          sy * cp,
          sy * sp * sr + cy * cr,
          sy * sp * cr - cy * sr,
          -sp,
          cp * sr,
          cp * cr};
}

std::array<double, 3> matrix_to_euler(const Mat3d& r) noexcept {
  const double sp = std::fmax(-1.0, std::fmin(1.0, -r[6]));
  return {std::atan2(r[7], r[8]), std::asin(sp), std::atan2(r[3], r[0])};
}

std::array<double, 3> change_frame_euler(const std::array<double, 3>& rpy, CoordinateFrame to,
                                         CoordinateFrame from) noexcept {
  if (to == from) {
    return rpy;
  }
  return matrix_to_euler(change_frame_matrix(euler_to_matrix(rpy), to, from));
}

}  // namespace lins::xsens
