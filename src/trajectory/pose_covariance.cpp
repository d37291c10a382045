#include "lins/trajectory/pose_covariance.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "src/trajectory/line_reader.hpp"

namespace lins::trajectory {

std::size_t format_covariance_line(TimeNs t, PoseStatus status,
                                   const Eigen::Matrix<double, 6, 6>& c, LineBuffer& out) {
  std::size_t len = format_seconds_ns(t, out);
  const int n = std::snprintf(out.data() + len, out.size() - len,
                              " %u %.9g %.9g %.9g %.9g %.9g %.9g\n", static_cast<unsigned>(status),
                              c(0, 0), c(0, 1), c(0, 2), c(1, 1), c(1, 2), c(2, 2));
  len += static_cast<std::size_t>(std::clamp(n, 0, static_cast<int>(out.size() - len) - 1));
  return len;
}

bool parse_covariance_line(std::string_view line, PoseCovarianceLine& out) {
  std::istringstream ls{std::string(line)};
  std::string stamp;
  if (!(ls >> stamp) || !parse_seconds_ns(stamp, out.time) || !(ls >> out.status)) return false;
  for (double& v : out.upper) {
    if (!(ls >> v)) return false;
  }
  std::string extra;
  return !(ls >> extra);
}

std::vector<PoseCovarianceLine> read_pose_covariance(const std::filesystem::path& path) {
  std::vector<PoseCovarianceLine> lines;
  detail::for_each_line(path, "covariance file", [&](const std::string& line, int lineno) {
    PoseCovarianceLine c;
    if (!parse_covariance_line(line, c)) {
      throw detail::line_error(path, lineno, "expected 'time status cxx cxy cxz cyy cyz czz'");
    }
    lines.push_back(c);
  });
  return lines;
}

}  // namespace lins::trajectory
