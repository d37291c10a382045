#include "lins/trajectory/stats_json.hpp"

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace lins::trajectory {

namespace {

/// A minimal recursive walker over well-formed JSON (linsd writes it); numbers of nested objects
/// are kept under their joined keys.
class FlatJson {
 public:
  explicit FlatJson(std::string_view text) : s_(text) {}
  FlatStats parse() {
    value("");
    return out_;
  }

 private:
  void ws() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_])) != 0) ++i_;
  }
  std::string string() {
    std::string v;
    ++i_;  // opening quote
    while (i_ < s_.size() && s_[i_] != '"') {
      if (s_[i_] == '\\') ++i_;
      if (i_ < s_.size()) v += s_[i_++];
    }
    ++i_;
    return v;
  }
  void container(const std::string& key, char open) {
    ++i_;
    for (ws(); i_ < s_.size() && s_[i_] != '}' && s_[i_] != ']'; ws()) {
      std::string k = key;
      if (open == '{') {
        k = (key.empty() ? "" : key + ".") + string();
        ws();
        ++i_;  // ':'
      }
      value(open == '{' ? k : std::string("[]"));
      ws();
      if (i_ < s_.size() && s_[i_] == ',') ++i_;
    }
    ++i_;
  }
  void value(const std::string& key) {
    ws();
    if (i_ >= s_.size()) return;
    const char c = s_[i_];
    if (c == '{' || c == '[') {
      container(key, c);
    } else if (c == '"') {
      (void)string();
    } else {
      const std::size_t b = i_;
      while (i_ < s_.size() && s_[i_] != ',' && s_[i_] != '}' && s_[i_] != ']' &&
             std::isspace(static_cast<unsigned char>(s_[i_])) == 0) {
        ++i_;
      }
      if (key != "[]") out_[key] = std::strtod(std::string(s_.substr(b, i_ - b)).c_str(), nullptr);
    }
  }

  std::string_view s_;
  std::size_t i_ = 0;
  FlatStats out_;
};

}  // namespace

FlatStats parse_flat_json(std::string_view text) {
  return FlatJson(text).parse();
}

FlatStats read_stats_json(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return parse_flat_json(os.str());
}

double stat_or(const FlatStats& stats, const std::string& key, double missing) {
  const auto it = stats.find(key);
  return it == stats.end() ? missing : it->second;
}

}  // namespace lins::trajectory
