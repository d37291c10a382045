// poses.cov, beside poses.tum: one line per IMU-rate pose, `time status cxx cxy cxz cyy cyz czz`
// (time as in the TUM file, PoseStatus as its number, the published position covariance's upper
// triangle in m^2, world frame, %.9g).
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <string_view>
#include <vector>

#include "lins/common/pose_status.hpp"
#include "lins/common/time.hpp"
#include "lins/trajectory/tum.hpp"

namespace lins::trajectory {

struct PoseCovarianceLine {
  TimeNs time = 0;
  unsigned status = 0;               ///< PoseStatus as written
  std::array<double, 6> upper = {};  ///< xx xy xz yy yz zz, m^2
  [[nodiscard]] Eigen::Matrix3d matrix() const {
    Eigen::Matrix3d c;
    c << upper[0], upper[1], upper[2], upper[1], upper[3], upper[4], upper[2], upper[4], upper[5];
    return c;
  }
};

/// One line with its newline into `out`; returns its length. `covariance` is [p, theta]; its
/// position block is written. No allocation (hot path).
std::size_t format_covariance_line(TimeNs t, PoseStatus status,
                                   const Eigen::Matrix<double, 6, 6>& covariance, LineBuffer& out);

/// Parses one line; false unless it is a seconds stamp, a status and 6 numbers.
[[nodiscard]] bool parse_covariance_line(std::string_view line, PoseCovarianceLine& out);

/// Reads poses.cov; throws std::runtime_error naming the file and line on a malformed line.
[[nodiscard]] std::vector<PoseCovarianceLine> read_pose_covariance(
    const std::filesystem::path& path);

}  // namespace lins::trajectory
