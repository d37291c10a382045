// Small helpers shared by the end-to-end tests (files, and numbers of the tools' JSON through
// the one stats.json reader, lins/trajectory/stats_json.hpp).
#pragma once

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "lins/trajectory/stats_json.hpp"

namespace lins::e2e {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A number of a JSON document by its flattened key ("end_drift_m", "counters.poses.tracking");
/// NaN when the key is absent.
inline double json_number(const std::string& json, const std::string& key) {
  return trajectory::stat_or(trajectory::parse_flat_json(json), key, NAN);
}

}  // namespace lins::e2e
