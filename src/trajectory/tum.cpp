#include "lins/trajectory/tum.hpp"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "src/trajectory/line_reader.hpp"

namespace lins::trajectory {

namespace {

std::size_t clamp_length(int n, std::size_t capacity) {
  return static_cast<std::size_t>(std::clamp(n, 0, static_cast<int>(capacity) - 1));
}

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

/// The next whitespace-separated token of `line` from `pos` (empty at the end).
std::string_view next_token(std::string_view line, std::size_t& pos) {
  while (pos < line.size() && is_space(line[pos])) ++pos;
  const std::size_t begin = pos;
  while (pos < line.size() && !is_space(line[pos])) ++pos;
  return line.substr(begin, pos - begin);
}

/// A whole token as a double (NaN and inf included); false when it is not a number.
bool parse_number(std::string_view token, double& out) {
  char buf[64];
  if (token.empty() || token.size() >= sizeof buf) return false;
  std::copy(token.begin(), token.end(), buf);
  buf[token.size()] = '\0';
  char* end = nullptr;
  out = std::strtod(buf, &end);
  return end == buf + token.size();
}

}  // namespace

bool parse_seconds_ns(std::string_view text, TimeNs& out) {
  std::size_t i = 0;
  bool negative = false;
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) negative = text[i++] == '-';
  TimeNs whole = 0;
  std::size_t digits = 0;
  for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i, ++digits) {
    if (whole > INT64_MAX / 10 / kNsPerSec) return false;
    whole = whole * 10 + (text[i] - '0');
  }
  TimeNs frac = 0;
  if (i < text.size() && text[i] == '.') {
    ++i;
    TimeNs scale = kNsPerSec / 10;
    for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i, ++digits) {
      frac += (text[i] - '0') * scale;
      scale /= 10;
    }
  }
  if (digits == 0 || i != text.size()) return false;
  out = whole * kNsPerSec + frac;
  if (negative) out = -out;
  return true;
}

std::size_t format_seconds_ns(TimeNs t, LineBuffer& out) {
  const char* sign = t < 0 ? "-" : "";
  const TimeNs a = t < 0 ? -t : t;
  const int n = std::snprintf(out.data(), out.size(), "%s%" PRId64 ".%09" PRId64, sign,
                              a / kNsPerSec, a % kNsPerSec);
  return clamp_length(n, out.size());
}

std::string format_seconds_ns(TimeNs t) {
  LineBuffer buf;
  return {buf.data(), format_seconds_ns(t, buf)};
}

std::size_t format_tum_line(TimeNs t, const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
                            LineBuffer& out) {
  std::size_t len = format_seconds_ns(t, out);
  const int n =
      std::snprintf(out.data() + len, out.size() - len, " %.9f %.9f %.9f %.9f %.9f %.9f %.9f\n",
                    p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w());
  len += clamp_length(n, out.size() - len);
  return len;
}

std::string format_tum_line(const TumPose& pose) {
  LineBuffer buf;
  const std::size_t len = format_tum_line(pose.time, pose.p, pose.q, buf);
  return {buf.data(), len > 0 && buf[len - 1] == '\n' ? len - 1 : len};
}

LineKind parse_tum_line(std::string_view line, TumPose& out) {
  line = line.substr(0, line.find('#'));
  std::size_t pos = 0;
  const std::string_view stamp = next_token(line, pos);
  if (stamp.empty()) return LineKind::kBlank;
  if (!parse_seconds_ns(stamp, out.time)) return LineKind::kBad;
  double v[7];
  for (double& x : v) {
    if (!parse_number(next_token(line, pos), x)) return LineKind::kBad;
  }
  if (!next_token(line, pos).empty()) return LineKind::kBad;
  out.p = Eigen::Vector3d(v[0], v[1], v[2]);
  out.q = Eigen::Quaterniond(v[6], v[3], v[4], v[5]);
  return LineKind::kPose;
}

bool finite(const TumPose& pose) {
  return pose.p.allFinite() && pose.q.coeffs().allFinite();
}

TumScan scan_tum(const std::filesystem::path& path) {
  TumScan scan;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    TumPose pose;
    const LineKind kind = parse_tum_line(line, pose);
    if (kind == LineKind::kBlank) continue;
    if (kind == LineKind::kBad) {
      ++scan.bad_lines;
      continue;
    }
    if (!finite(pose)) ++scan.non_finite;
    if (!scan.poses.empty() && pose.time <= scan.poses.back().time) ++scan.non_monotonic;
    scan.poses.push_back(pose);
  }
  return scan;
}

std::vector<TumPose> read_tum(const std::filesystem::path& path) {
  using detail::line_error;
  std::vector<TumPose> poses;
  detail::for_each_line(path, "trajectory", [&](const std::string& line, int lineno) {
    TumPose pose;
    const LineKind kind = parse_tum_line(line, pose);
    if (kind == LineKind::kBlank) return;
    if (kind == LineKind::kBad) throw line_error(path, lineno, "expected 'time x y z qx qy qz qw'");
    if (!finite(pose)) throw line_error(path, lineno, "non-finite value");
    if (pose.q.norm() < 1e-6) throw line_error(path, lineno, "zero quaternion");
    pose.q.normalize();
    poses.push_back(pose);
  });
  std::stable_sort(poses.begin(), poses.end(),
                   [](const TumPose& a, const TumPose& b) { return a.time < b.time; });
  return poses;
}

void write_tum(const std::filesystem::path& path, const std::vector<TumPose>& poses) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write trajectory '" + path.string() + "'");
  LineBuffer buf;
  for (const TumPose& p : poses) {
    out.write(buf.data(), static_cast<std::streamsize>(format_tum_line(p.time, p.p, p.q, buf)));
  }
  if (!out) throw std::runtime_error("write failed for '" + path.string() + "'");
}

}  // namespace lins::trajectory
