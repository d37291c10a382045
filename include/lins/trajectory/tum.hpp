// TUM trajectory files (`time x y z qx qy qz qw`), the one reader and writer of linsd, its tools
// and tests. Time is seconds since the UNIX epoch written from integer nanoseconds exactly
// ("1717229700.002500296", so it reads back to the same TimeNs); position (m) and quaternion with
// 9 decimals: 1 nm, far below any error of the chain, and fine enough that a 400 Hz ground truth
// can be differentiated twice (1 um steps would be 0.3 m/s^2 of noise). '#' starts a comment.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "lins/common/time.hpp"

namespace lins::trajectory {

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

/// Parses a decimal seconds string ("1717229700.123456789") to ns exactly; false on bad syntax.
[[nodiscard]] bool parse_seconds_ns(std::string_view text, TimeNs& out);

/// Room for one formatted line (time, 7 values, separators, newline).
inline constexpr std::size_t kLineCapacity = 256;
using LineBuffer = std::array<char, kLineCapacity>;

/// Writes "S.NNNNNNNNN" (exact) into `out`; returns its length. No allocation.
std::size_t format_seconds_ns(TimeNs t, LineBuffer& out);
[[nodiscard]] std::string format_seconds_ns(TimeNs t);

/// One TUM line with its newline into `out`; returns its length. No allocation (hot path).
std::size_t format_tum_line(TimeNs t, const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
                            LineBuffer& out);
/// One TUM line without the newline.
[[nodiscard]] std::string format_tum_line(const TumPose& pose);

enum class LineKind { kBlank, kPose, kBad };
/// One line: kBlank for empty / comment lines, kBad unless it is a seconds stamp and 7 numbers
/// (NaN and inf parse; the caller decides). `out.q` is as written, not normalised.
[[nodiscard]] LineKind parse_tum_line(std::string_view line, TumPose& out);

[[nodiscard]] bool finite(const TumPose& pose);

/// Every line of a file, judged instead of rejected (the tests' view of a possibly bad output).
struct TumScan {
  std::vector<TumPose> poses;     ///< the well-formed lines, in file order
  std::size_t bad_lines = 0;      ///< lines that are not a stamp and 7 numbers
  std::size_t non_finite = 0;     ///< poses holding NaN / inf
  std::size_t non_monotonic = 0;  ///< stamps not strictly after the previous pose's
};
/// An unreadable or missing file scans as empty.
[[nodiscard]] TumScan scan_tum(const std::filesystem::path& path);

/// Reads a TUM file strictly: throws std::runtime_error naming the file and line on a malformed
/// line, a non-finite value or a zero quaternion. Quaternions normalised; sorted by time.
[[nodiscard]] std::vector<TumPose> read_tum(const std::filesystem::path& path);

/// Writes poses as TUM; throws std::runtime_error naming the file when it cannot.
void write_tum(const std::filesystem::path& path, const std::vector<TumPose>& poses);

}  // namespace lins::trajectory
