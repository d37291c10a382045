// The independent MAVLink decoder of the pipeline tests: node-mavlink (npm registry, installed
// by tools/install-deps.sh into LINS_NODE_MODULES) run on a file of concatenated frames through
// mavlink_decode.cjs, one JSON line per packet and a last line {"invalid": N}.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace lins::pipeline::test {

/// Empty when the decoder can run, else why not (the test skips with it).
inline std::string node_mavlink_missing() {
  const std::filesystem::path modules = LINS_NODE_MODULES;
  if (std::system("node --version > /dev/null 2>&1") != 0 ||
      !std::filesystem::exists(modules / "node-mavlink")) {
    return "independent MAVLink decoder absent: needs node and " +
           (modules / "node-mavlink").string() + " (bash tools/install-deps.sh)";
  }
  return {};
}

/// The decoder's output lines for the frames in `file`.
inline std::vector<std::string> node_mavlink_decode(const std::filesystem::path& file) {
  const std::string cmd = "NODE_PATH='" + std::string(LINS_NODE_MODULES) + "' node '" +
                          LINS_MAVLINK_DECODER + "' '" + file.string() + "' 2>&1";
  std::string out;
  if (FILE* pipe = ::popen(cmd.c_str(), "r")) {
    char buf[4096];
    while (std::fgets(buf, sizeof buf, pipe) != nullptr) out += buf;
    ::pclose(pipe);
  }
  std::vector<std::string> lines;
  for (std::size_t b = 0, e = 0; (e = out.find('\n', b)) != std::string::npos; b = e + 1) {
    lines.push_back(out.substr(b, e - b));
  }
  return lines;
}

/// The value after "key": in one JSON line (numbers, "NaN" or an array of them).
inline std::vector<double> json_numbers(const std::string& line, const std::string& key) {
  std::vector<double> v;
  auto pos = line.find("\"" + key + "\":");
  if (pos == std::string::npos) return v;
  pos += key.size() + 3;
  const bool array = line[pos] == '[';
  if (array) ++pos;
  while (pos < line.size()) {
    if (line.compare(pos, 5, "\"NaN\"") == 0) {
      v.push_back(std::nan(""));
      pos += 5;
    } else if (line[pos] == '"') {  // bigint as string
      v.push_back(std::strtod(line.c_str() + pos + 1, nullptr));
      pos = line.find('"', pos + 1) + 1;
    } else {
      char* end = nullptr;
      v.push_back(std::strtod(line.c_str() + pos, &end));
      pos = static_cast<std::size_t>(end - line.c_str());
    }
    if (!array || pos >= line.size() || line[pos] != ',') break;
    ++pos;
  }
  return v;
}

/// json_numbers(line, key)[0], or NaN when absent.
inline double json_number(const std::string& line, const std::string& key) {
  const auto v = json_numbers(line, key);
  return v.empty() ? std::nan("") : v[0];
}

}  // namespace lins::pipeline::test
