// Loads the run configuration from YAML with strict checking (unknown keys, wrong types and
// out-of-range values are errors naming the file, the dotted key and the line), applies
// `--set key=value` overrides (value parsed as YAML) and dumps a Config back to YAML.
// Start-up only: throws ConfigError. Keys and their types: docs/config.md.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "lins/core/config.hpp"

namespace lins {

/// A configuration error. what() reads "SOURCE:LINE:COLUMN: key 'a.b': reason"
/// (SOURCE is the file name or "--set 'a.b=v'"; line/column omitted when unknown).
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string source, std::string key, int line, int column, const std::string& reason);

  [[nodiscard]] const std::string& source() const noexcept { return source_; }
  [[nodiscard]] const std::string& key() const noexcept { return key_; }
  [[nodiscard]] int line() const noexcept { return line_; }      ///< 1-based, 0 = unknown
  [[nodiscard]] int column() const noexcept { return column_; }  ///< 1-based, 0 = unknown

 private:
  std::string source_;
  std::string key_;
  int line_ = 0;
  int column_ = 0;
};

/// Reads `path` (YAML) over the built-in defaults, then applies `set_overrides`
/// ("dotted.key=yaml-value", applied in order, later wins).
Config load_config(const std::filesystem::path& path,
                   const std::vector<std::string>& set_overrides = {});

/// The same from text; `source_name` stands for the file name in error messages.
Config load_config_from_string(std::string_view text, std::string_view source_name,
                               const std::vector<std::string>& set_overrides = {});

/// The built-in defaults with `set_overrides` applied.
Config default_config(const std::vector<std::string>& set_overrides = {});

/// Every key with its current value, as YAML that load_config() reads back to an equal Config.
std::string dump_config(const Config& config);

}  // namespace lins
