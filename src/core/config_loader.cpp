// Strict YAML loading over the schema (config_keys.cpp): walks the document, maps each leaf to
// its ConfigKey, rejects unknown/duplicate keys, wrong types and out-of-range values with the
// file, dotted key and line; then applies --set overrides and cross-key checks.
#include "lins/core/config_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <map>
#include <set>

#include "lins/core/config_schema.hpp"

namespace lins {
namespace {

constexpr std::size_t kMaxConfigBytes = std::size_t{1} << 20;

using config::ConfigKey;

std::string format_error(const std::string& source, const std::string& key, int line, int column,
                         const std::string& reason) {
  std::string s = source;
  if (line > 0) {
    s += ":" + std::to_string(line);
    if (column > 0) {
      s += ":" + std::to_string(column);
    }
  }
  s += ": ";
  if (!key.empty()) {
    s += "key " + config::quoted_excerpt(key) + ": ";
  }
  return s + reason;
}

/// Where a value came from (for errors raised after the value was read).
struct Origin {
  std::string source;
  int line = 0;    // 1-based, 0 = unknown
  int column = 0;  // 1-based
};

Origin origin_of(const std::string& source, const YAML::Mark& mark) {
  if (mark.is_null()) {
    return Origin{source, 0, 0};
  }
  return Origin{source, mark.line + 1, mark.column + 1};
}

[[noreturn]] void fail(const Origin& where, const std::string& key, const std::string& reason) {
  throw ConfigError(where.source, key, where.line, where.column, reason);
}

struct LoadState {
  Config config;
  std::map<std::string, Origin> origins;  ///< key -> where it was last set
};

bool is_section(const std::string& prefix) {
  for (const ConfigKey& k : config::config_keys()) {
    if (k.name.size() > prefix.size() && k.name.substr(0, prefix.size()) == prefix &&
        k.name[prefix.size()] == '.') {
      return true;
    }
  }
  return false;
}

std::string section_keys(const std::string& prefix) {
  std::string names;
  for (const ConfigKey& k : config::config_keys()) {
    if (k.name.size() > prefix.size() && k.name.substr(0, prefix.size() + 1) == prefix + ".") {
      names += (names.empty() ? "" : ", ") + std::string(k.name.substr(prefix.size() + 1));
    }
  }
  return names;
}

void apply_leaf(const ConfigKey& key, const YAML::Node& value, const Origin& where, LoadState& st) {
  if (std::string err = key.apply(key, value, st.config); !err.empty()) {
    fail(where, std::string(key.name), err);
  }
  st.origins[std::string(key.name)] = where;
}

void walk_map(const YAML::Node& map, const std::string& prefix, const std::string& source,
              LoadState& st) {
  std::set<std::string> seen;
  for (const auto& kv : map) {
    const YAML::Node& k = kv.first;
    const YAML::Node& v = kv.second;
    const Origin key_at = origin_of(source, k.Mark());
    if (!k.IsScalar()) {
      fail(key_at, prefix, "keys must be plain names");
    }
    const std::string name = prefix.empty() ? k.Scalar() : prefix + "." + k.Scalar();
    if (!seen.insert(name).second) {
      fail(key_at, name, "duplicate key");
    }
    if (const ConfigKey* key = config::find_config_key(name)) {
      // A null value ("key:") has no position of its own: point at the key.
      const bool at_key = v.IsNull() || v.Mark().is_null();
      apply_leaf(*key, v, at_key ? key_at : origin_of(source, v.Mark()), st);
    } else if (is_section(name)) {
      if (v.IsNull()) {
        continue;  // an empty section keeps its defaults
      }
      if (!v.IsMap()) {
        fail(origin_of(source, v.Mark()), name,
             "is a section: expected a mapping of its keys (" + section_keys(name) + ")");
      }
      walk_map(v, name, source, st);
    } else {
      fail(key_at, name,
           "unknown key" + (prefix.empty() || !is_section(prefix)
                                ? std::string{}
                                : " (keys of '" + prefix + "': " + section_keys(prefix) + ")"));
    }
  }
}

/// yaml-cpp parses flow collections recursively: refuse absurd nesting before it recurses.
void check_flow_depth(std::string_view text, const std::string& source) {
  constexpr int kMaxDepth = 32;
  int depth = 0;
  int line = 1;
  for (char c : text) {
    line += c == '\n' ? 1 : 0;
    depth += (c == '[' || c == '{') ? 1 : 0;
    depth -= (c == ']' || c == '}') && depth > 0 ? 1 : 0;
    if (depth > kMaxDepth) {
      fail(Origin{source, line, 0}, "", "nesting deeper than 32 levels");
    }
  }
}

void apply_document(std::string_view text, const std::string& source, LoadState& st) {
  check_flow_depth(text, source);
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    fail(origin_of(source, e.mark), "", "YAML syntax error: " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull()) {
    return;  // empty document: defaults
  }
  if (!root.IsMap()) {
    fail(origin_of(source, root.Mark()), "", "expected a mapping of sections (lidar, imu, ...)");
  }
  walk_map(root, "", source, st);
}

void apply_override(const std::string& text, LoadState& st) {
  const std::string source = "--set " + config::quoted_excerpt(text);
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    fail(Origin{source}, "", "expected key=value");
  }
  const std::string name = text.substr(0, eq);
  YAML::Node value;
  check_flow_depth(text, source);
  try {
    value = YAML::Load(text.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    fail(Origin{source}, name, "value is not valid YAML: " + e.msg);
  }
  if (const ConfigKey* key = config::find_config_key(name)) {
    apply_leaf(*key, value, Origin{source}, st);
  } else if (is_section(name) && value.IsMap()) {
    walk_map(value, name, source, st);
  } else {
    fail(Origin{source}, name,
         is_section(name) ? "is a section: give a mapping or a leaf key" : "unknown key");
  }
}

const Origin& origin(const LoadState& st, const std::string& key) {
  static const Origin kDefaults{"(built-in defaults)"};
  const auto it = st.origins.find(key);
  return it == st.origins.end() ? kDefaults : it->second;
}

/// Checks that involve more than one key.
void check_consistency(const LoadState& st) {
  const LidarConfig& l = st.config.lidar;
  if (!(l.min_range < l.max_range)) {
    const std::string key =
        st.origins.count("lidar.max_range") ? "lidar.max_range" : "lidar.min_range";
    fail(origin(st, key), key,
         "lidar.min_range must be below lidar.max_range (" + std::to_string(l.min_range) +
             " >= " + std::to_string(l.max_range) + ")");
  }
}

/// The built-in ports and sensor address are the VLP-16's; a model chosen without them gets its
/// own factory defaults (RS-16: MSOP 6699, DIFOP 7788, sensor 192.168.1.200) unless they are given.
void apply_model_defaults(LoadState& st) {
  LidarConfig& l = st.config.lidar;
  if (l.model != LidarModel::kRs16) return;
  const LidarConfig rs16 = rs16_factory_defaults();
  if (st.origins.count("lidar.port") == 0) l.port = rs16.port;
  if (st.origins.count("lidar.aux_port") == 0) l.aux_port = rs16.aux_port;
  if (st.origins.count("lidar.sensor_address") == 0) l.sensor_address = rs16.sensor_address;
}

Config finish(LoadState& st, const std::vector<std::string>& set_overrides) {
  for (const std::string& o : set_overrides) {
    apply_override(o, st);
  }
  apply_model_defaults(st);
  check_consistency(st);
  return std::move(st.config);
}

}  // namespace

ConfigError::ConfigError(std::string source, std::string key, int line, int column,
                         const std::string& reason)
    : std::runtime_error(format_error(source, key, line, column, reason)),
      source_(std::move(source)),
      key_(std::move(key)),
      line_(line),
      column_(column) {}

namespace {

/// Only a regular file of at most kMaxConfigBytes is read: a directory, a device (/dev/zero)
/// or a FIFO is an error naming the path, never a hang or an unbounded read.
std::string read_config_file(const std::filesystem::path& path) {
  const auto fail_file = [&path](const std::string& why) {
    throw ConfigError(path.string(), "", 0, 0, why);
  };
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) fail_file("cannot open the configuration file");
  if (std::filesystem::is_directory(st)) fail_file("is a directory, not a configuration file");
  if (!std::filesystem::is_regular_file(st)) {
    fail_file("is not a regular file (a device, FIFO or socket); give a YAML file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) fail_file("cannot open the configuration file");
  std::string text(kMaxConfigBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) fail_file("read error");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxConfigBytes) {
    fail_file("larger than " + std::to_string(kMaxConfigBytes) +
              " bytes (1 MiB): not a configuration file");
  }
  return text;
}

}  // namespace

Config load_config(const std::filesystem::path& path,
                   const std::vector<std::string>& set_overrides) {
  return load_config_from_string(read_config_file(path), path.string(), set_overrides);
}

Config load_config_from_string(std::string_view text, std::string_view source_name,
                               const std::vector<std::string>& set_overrides) {
  LoadState st;
  apply_document(text, std::string(source_name), st);
  return finish(st, set_overrides);
}

Config default_config(const std::vector<std::string>& set_overrides) {
  LoadState st;
  return finish(st, set_overrides);
}

std::string dump_config(const Config& config) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  std::vector<std::string> open;  // currently open sections
  for (const ConfigKey& key : config::config_keys()) {
    std::vector<std::string> parts;
    std::string_view rest = key.name;
    for (auto dot = rest.find('.'); dot != std::string_view::npos; dot = rest.find('.')) {
      parts.emplace_back(rest.substr(0, dot));
      rest = rest.substr(dot + 1);
    }
    std::size_t common = 0;
    while (common < open.size() && common < parts.size() && open[common] == parts[common]) {
      ++common;
    }
    for (; open.size() > common; open.pop_back()) {
      out << YAML::EndMap;
    }
    for (std::size_t i = common; i < parts.size(); ++i) {
      out << YAML::Key << parts[i] << YAML::Value << YAML::BeginMap;
      open.push_back(parts[i]);
    }
    out << YAML::Key << std::string(rest) << YAML::Value;
    key.emit(key, config, out);
    out << YAML::Comment(std::string(key.doc));
  }
  for (; !open.empty(); open.pop_back()) {
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

namespace config {
const ConfigKey* find_config_key(std::string_view dotted) {
  for (const ConfigKey& k : config_keys()) {
    if (k.name == dotted) {
      return &k;
    }
  }
  return nullptr;
}
}  // namespace config

}  // namespace lins
