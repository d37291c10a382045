// The configuration schema: one ConfigKey per leaf key (dotted name, type, range/enum, the Config
// member it sets, a doc string). The table itself is in src/core/config_keys.cpp; adding a key
// is one `make_key(...)` line there (docs/config.md).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "lins/core/config.hpp"

namespace lins::config {

/// One accepted spelling of an enumerated value.
struct EnumName {
  std::string_view name;
  int value = 0;
};

/// Constraints of a key. Numeric bounds apply to each element of a list.
struct Limits {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;                ///< true: value must be > min
  bool max_open = false;                ///< true: value must be < max
  std::span<const EnumName> choices{};  ///< non-empty: the value must be one of these names
  std::size_t max_items = std::numeric_limits<std::size_t>::max();  ///< lists only
};

[[nodiscard]] constexpr Limits any_value() {
  return {};
}
[[nodiscard]] constexpr Limits range(double lo, double hi) {
  return Limits{lo, hi};
}
/// (lo, hi]: strictly greater than lo.
[[nodiscard]] constexpr Limits above(double lo, double hi) {
  return Limits{lo, hi, true, false};
}
/// [lo, hi): strictly below hi.
[[nodiscard]] constexpr Limits below(double lo, double hi) {
  return Limits{lo, hi, false, true};
}
[[nodiscard]] constexpr Limits one_of(std::span<const EnumName> names) {
  Limits l;
  l.choices = names;
  return l;
}

struct ConfigKey;
/// Parses `node` into the key's Config member; returns "" on success, else the reason.
using ApplyFn = std::string (*)(const ConfigKey&, const YAML::Node&, Config&);
/// Writes the key's current value.
using EmitFn = void (*)(const ConfigKey&, const Config&, YAML::Emitter&);

struct ConfigKey {
  std::string_view name;  ///< dotted, e.g. "lidar.min_range"
  std::string_view type;  ///< human-readable type, e.g. "double", "uint16", "[double x3]"
  std::string_view doc;   ///< unit and meaning
  Limits limits;
  ApplyFn apply = nullptr;
  EmitFn emit = nullptr;
};

// --- value codecs (src/core/config_schema.cpp); each returns "" or the reason ----------------
std::string decode_value(const ConfigKey& key, const YAML::Node& node, bool& out);
std::string decode_value(const ConfigKey& key, const YAML::Node& node, double& out);
std::string decode_value(const ConfigKey& key, const YAML::Node& node, std::string& out);
std::string decode_value(const ConfigKey& key, const YAML::Node& node, std::vector<double>& out);
std::string decode_integer(const ConfigKey& key, const YAML::Node& node, std::int64_t lo,
                           std::int64_t hi, std::int64_t& out);
std::string decode_doubles(const ConfigKey& key, const YAML::Node& node, std::span<double> out);
std::string decode_choice(const ConfigKey& key, const YAML::Node& node, int& out);

/// Bytes of a value an error message quotes; longer values are cut (kept whole UTF-8).
inline constexpr std::size_t kQuotedValueBytes = 80;
/// `text` in single quotes, or its first kQuotedValueBytes bytes + "…' (N bytes)" when longer:
/// a huge value never makes a huge message.
[[nodiscard]] std::string quoted_excerpt(std::string_view text);

void emit_value(const ConfigKey& key, bool v, YAML::Emitter& out);
void emit_value(const ConfigKey& key, double v, YAML::Emitter& out);
void emit_value(const ConfigKey& key, const std::string& v, YAML::Emitter& out);
void emit_value(const ConfigKey& key, std::span<const double> v, YAML::Emitter& out);
void emit_integer(std::int64_t v, YAML::Emitter& out);
void emit_choice(const ConfigKey& key, int v, YAML::Emitter& out);

template <typename T>
requires std::is_integral_v<T> &&(!std::is_same_v<T, bool>)std::string
    decode_value(const ConfigKey& key, const YAML::Node& node, T& out) {
  std::int64_t v = 0;
  static_assert(sizeof(T) < 8 || std::is_signed_v<T>, "uint64 keys are not supported");
  std::string err =
      decode_integer(key, node, static_cast<std::int64_t>(std::numeric_limits<T>::min()),
                     static_cast<std::int64_t>(std::numeric_limits<T>::max()), v);
  if (err.empty()) {
    out = static_cast<T>(v);
  }
  return err;
}

template <typename E>
requires std::is_enum_v<E> std::string decode_value(const ConfigKey& key, const YAML::Node& node,
                                                    E& out) {
  int v = 0;
  std::string err = decode_choice(key, node, v);
  if (err.empty()) {
    out = static_cast<E>(v);
  }
  return err;
}

template <std::size_t N>
std::string decode_value(const ConfigKey& key, const YAML::Node& node, std::array<double, N>& out) {
  return decode_doubles(key, node, std::span<double>(out));
}

template <typename T>
requires std::is_integral_v<T> &&
    (!std::is_same_v<T, bool>)void emit_value(const ConfigKey& /*key*/, T v, YAML::Emitter& out) {
  emit_integer(static_cast<std::int64_t>(v), out);
}

template <typename E>
requires std::is_enum_v<E>
void emit_value(const ConfigKey& key, E v, YAML::Emitter& out) {
  emit_choice(key, static_cast<int>(v), out);
}

template <std::size_t N>
void emit_value(const ConfigKey& key, const std::array<double, N>& v, YAML::Emitter& out) {
  emit_value(key, std::span<const double>(v), out);
}

/// No extra check beyond type and Limits.
struct NoCheck {
  template <typename T>
  std::string operator()(T& /*value*/) const {
    return {};
  }
};

namespace detail {
template <typename F>
using FieldType = std::remove_pointer_t<std::invoke_result_t<F, Config&>>;

template <typename F, typename Check>
std::string apply_field(const ConfigKey& key, const YAML::Node& node, Config& config) {
  FieldType<F> value{};
  if (std::string err = decode_value(key, node, value); !err.empty()) {
    return err;
  }
  if (std::string err = Check{}(value); !err.empty()) {
    return err;
  }
  *F{}(config) = std::move(value);
  return {};
}

template <typename F>
void emit_field(const ConfigKey& key, const Config& config, YAML::Emitter& out) {
  // F only returns the member's address; nothing is written through it here.
  emit_value(key, *F{}(const_cast<Config&>(config)),
             out);  // NOLINT(cppcoreguidelines-pro-type-const-cast)
}

template <typename T>
constexpr std::string_view type_name() {
  if constexpr (std::is_same_v<T, bool>) {
    return "bool";
  } else if constexpr (std::is_enum_v<T>) {
    return "enum";
  } else if constexpr (std::is_same_v<T, std::uint8_t>) {
    return "uint8";
  } else if constexpr (std::is_same_v<T, std::uint16_t>) {
    return "uint16";
  } else if constexpr (std::is_same_v<T, std::uint32_t>) {
    return "uint32";
  } else if constexpr (std::is_integral_v<T>) {
    return "integer";
  } else if constexpr (std::is_same_v<T, double>) {
    return "double";
  } else if constexpr (std::is_same_v<T, std::string>) {
    return "string";
  } else if constexpr (std::is_same_v<T, std::array<double, 3>>) {
    return "[double x3]";
  } else if constexpr (std::is_same_v<T, std::array<double, 4>>) {
    return "[double x4]";
  } else {
    return "[double...]";
  }
}
}  // namespace detail

/// One schema line. `field` is a captureless lambda returning the member's address,
/// e.g. `[](Config& c) { return &c.lidar.min_range; }`; `check` (optional) is a captureless
/// lambda or functor `std::string(T&)` for checks beyond Limits (it may normalise the value).
template <typename F, typename Check = NoCheck>
ConfigKey make_key(std::string_view name, F /*field*/, Limits limits, std::string_view doc,
                   Check /*check*/ = {}) {
  using T = detail::FieldType<F>;
  return ConfigKey{name,   detail::type_name<T>(),         doc,
                   limits, &detail::apply_field<F, Check>, &detail::emit_field<F>};
}

/// The schema, in dump order (keys of one section are contiguous).
std::span<const ConfigKey> config_keys();

/// The key named `dotted`, or nullptr.
const ConfigKey* find_config_key(std::string_view dotted);

// --- reusable checks (src/core/config_schema.cpp) ---------------------------------------------
std::string check_host_port(std::string& value);              ///< "host:port", port 1..65535
std::string check_ipv4_or_empty(std::string& value);          ///< dotted quad or ""
std::string check_unit_quaternion(std::array<double, 4>& q);  ///< |q| within 1e-3 of 1, normalised

}  // namespace lins::config
