#include "tools/lins-eval/report.hpp"

#include <cstdio>
#include <fstream>
#include <ostream>
#include <stdexcept>

namespace lins::eval {
namespace {

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

void print_report(std::ostream& out, const EvalResult& r) {
  char buf[384];
  std::snprintf(buf, sizeof buf,
                "poses %zu over %.2f s, %.2f m travelled\n"
                "end-point drift   %.4f m = %.4f %% of distance (heading %.3f deg)\n"
                "height drift      %+.4f m = %.4f %% of distance (max |z error| %.4f m)\n"
                "ATE RMSE 4-DoF    %.4f m\nATE RMSE SE(3)    %.4f m\n"
                "max error         %.4f m (anchored at start), %.4f m (SE(3) aligned)\n",
                r.pairs, r.duration_s, r.distance_m, r.end_drift_m, r.end_drift_pct,
                r.end_yaw_drift_deg, r.end_height_drift_m, r.end_height_drift_pct,
                r.max_height_error_m, r.ate_rmse_4dof_m, r.ate_rmse_se3_m, r.max_error_anchored_m,
                r.max_error_se3_m);
  out << buf;
  for (const RelativeError& e : r.relative) {
    std::snprintf(buf, sizeof buf, "RPE %5.0f m  %8.4f %%  %8.4f deg/100m  (%zu segments)\n",
                  e.length_m, e.translation_pct, e.rotation_deg_per_100m, e.segments);
    out << buf;
  }
  std::snprintf(buf, sizeof buf, "RPE mean       %8.4f %%  %8.4f deg/100m\n", r.rpe_translation_pct,
                r.rpe_rotation_deg_per_100m);
  out << buf;
}

std::string to_json(const EvalResult& r) {
  std::string s = "{\n";
  s += "  \"pairs\": " + std::to_string(r.pairs) + ",\n";
  s += "  \"duration_s\": " + num(r.duration_s) + ",\n";
  s += "  \"distance_m\": " + num(r.distance_m) + ",\n";
  s += "  \"end_drift_m\": " + num(r.end_drift_m) + ",\n";
  s += "  \"end_drift_pct\": " + num(r.end_drift_pct) + ",\n";
  s += "  \"end_yaw_drift_deg\": " + num(r.end_yaw_drift_deg) + ",\n";
  s += "  \"end_height_drift_m\": " + num(r.end_height_drift_m) + ",\n";
  s += "  \"end_height_drift_pct\": " + num(r.end_height_drift_pct) + ",\n";
  s += "  \"max_height_error_m\": " + num(r.max_height_error_m) + ",\n";
  s += "  \"ate_rmse_4dof_m\": " + num(r.ate_rmse_4dof_m) + ",\n";
  s += "  \"ate_rmse_se3_m\": " + num(r.ate_rmse_se3_m) + ",\n";
  s += "  \"max_error_anchored_m\": " + num(r.max_error_anchored_m) + ",\n";
  s += "  \"max_error_se3_m\": " + num(r.max_error_se3_m) + ",\n";
  s += "  \"rpe_translation_pct\": " + num(r.rpe_translation_pct) + ",\n";
  s += "  \"rpe_rotation_deg_per_100m\": " + num(r.rpe_rotation_deg_per_100m) + ",\n";
  s += "  \"relative\": [";
  for (std::size_t i = 0; i < r.relative.size(); ++i) {
    const RelativeError& e = r.relative[i];
    s += std::string(i ? ", " : "") + "{\"length_m\": " + num(e.length_m) +
         ", \"segments\": " + std::to_string(e.segments) +
         ", \"translation_pct\": " + num(e.translation_pct) +
         ", \"rotation_deg_per_100m\": " + num(e.rotation_deg_per_100m) + "}";
  }
  s += "]\n}\n";
  return s;
}

void write_json(const std::filesystem::path& path, const EvalResult& r) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
  out << to_json(r);
}

}  // namespace lins::eval
