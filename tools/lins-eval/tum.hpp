// TUM trajectory files: one pose per line, `time x y z qx qy qz qw`, time in seconds since the
// UNIX epoch; '#' starts a comment. Times are parsed to integer nanoseconds exactly from the text.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "lins/common/time.hpp"

namespace lins::eval {

struct TumPose {
  TimeNs time = 0;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();

  [[nodiscard]] Eigen::Isometry3d pose() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = q.normalized().toRotationMatrix();
    t.translation() = p;
    return t;
  }
};

/// Parses a decimal seconds string ("1717229700.123456789") to ns; false on bad syntax.
[[nodiscard]] bool parse_seconds_ns(const std::string& text, TimeNs& out);
/// Formats ns as seconds with 9 decimals.
[[nodiscard]] std::string format_seconds_ns(TimeNs t);

/// Reads a TUM file; throws std::runtime_error naming the file and line on malformed input.
/// Poses are returned sorted by time.
[[nodiscard]] std::vector<TumPose> read_tum(const std::filesystem::path& path);

/// Writes poses as TUM (9 decimals for time and position, 9 for the quaternion).
void write_tum(const std::filesystem::path& path, const std::vector<TumPose>& poses);
/// One TUM line (no newline).
[[nodiscard]] std::string format_tum_line(const TumPose& pose);

}  // namespace lins::eval
