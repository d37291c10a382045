// Small helpers shared by the end-to-end tests (files and lins-eval's flat JSON).
#pragma once

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace lins::e2e {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A number from a flat JSON object ("key": value); NaN when the key is absent.
inline double json_number(const std::string& json, const std::string& key) {
  const auto pos = json.find("\"" + key + "\"");
  if (pos == std::string::npos) return NAN;
  return std::strtod(json.c_str() + json.find(':', pos) + 1, nullptr);
}

}  // namespace lins::e2e
