#include "tools/lins-eval/tum.hpp"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace lins::eval {

bool parse_seconds_ns(const std::string& text, TimeNs& out) {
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

std::string format_seconds_ns(TimeNs t) {
  char buf[40];
  const char* sign = t < 0 ? "-" : "";
  const TimeNs a = t < 0 ? -t : t;
  std::snprintf(buf, sizeof buf, "%s%" PRId64 ".%09" PRId64, sign, a / kNsPerSec, a % kNsPerSec);
  return buf;
}

std::vector<TumPose> read_tum(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open trajectory '" + path.string() + "'");
  std::vector<TumPose> poses;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream ss(line);
    std::string stamp;
    if (!(ss >> stamp)) continue;  // blank
    TumPose pose;
    double v[7];
    bool ok = parse_seconds_ns(stamp, pose.time);
    for (double& x : v) ok = ok && static_cast<bool>(ss >> x);
    std::string extra;
    if (!ok || (ss >> extra)) {
      throw std::runtime_error(path.string() + ":" + std::to_string(lineno) +
                               ": expected 'time x y z qx qy qz qw'");
    }
    pose.p = Eigen::Vector3d(v[0], v[1], v[2]);
    pose.q = Eigen::Quaterniond(v[6], v[3], v[4], v[5]);
    if (pose.q.norm() < 1e-6) {
      throw std::runtime_error(path.string() + ":" + std::to_string(lineno) + ": zero quaternion");
    }
    pose.q.normalize();
    poses.push_back(pose);
  }
  std::stable_sort(poses.begin(), poses.end(),
                   [](const TumPose& a, const TumPose& b) { return a.time < b.time; });
  return poses;
}

std::string format_tum_line(const TumPose& pose) {
  char buf[256];
  const Eigen::Quaterniond q = pose.q.normalized();
  std::snprintf(buf, sizeof buf, "%s %.9f %.9f %.9f %.9f %.9f %.9f %.9f",
                format_seconds_ns(pose.time).c_str(), pose.p.x(), pose.p.y(), pose.p.z(), q.x(),
                q.y(), q.z(), q.w());
  return buf;
}

void write_tum(const std::filesystem::path& path, const std::vector<TumPose>& poses) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write trajectory '" + path.string() + "'");
  for (const TumPose& p : poses) out << format_tum_line(p) << '\n';
  if (!out) throw std::runtime_error("write failed for '" + path.string() + "'");
}

}  // namespace lins::eval
