// A tiny deterministic JSON writer (indentation, escaping, fixed number formatting) for
// meta.json. Not a general library: the caller keeps the structure valid.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace lins::sim {

class JsonWriter {
 public:
  JsonWriter& begin_object(std::string_view key = {});
  JsonWriter& end_object();
  JsonWriter& begin_array(std::string_view key = {});
  JsonWriter& end_array();
  JsonWriter& value(std::string_view key, std::string_view v);
  JsonWriter& value(std::string_view key, const char* v) { return value(key, std::string_view(v)); }
  JsonWriter& value(std::string_view key, double v);
  JsonWriter& value(std::string_view key, std::int64_t v);
  JsonWriter& value(std::string_view key, std::uint64_t v);
  JsonWriter& value(std::string_view key, int v) {
    return value(key, static_cast<std::int64_t>(v));
  }
  JsonWriter& value(std::string_view key, unsigned v) {
    return value(key, static_cast<std::uint64_t>(v));
  }
  JsonWriter& value(std::string_view key, bool v);
  JsonWriter& array(std::string_view key, const std::vector<double>& v);
  [[nodiscard]] const std::string& str() const noexcept { return out_; }

 private:
  void prefix(std::string_view key);
  static std::string quote(std::string_view s);

  std::string out_;
  std::vector<bool> first_;  ///< per open container: no element written yet
};

/// %.10g, finite numbers only (NaN/inf become null).
[[nodiscard]] std::string json_number(double v);

}  // namespace lins::sim
