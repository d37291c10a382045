// Value codecs for the schema: strict YAML scalar parsing with range checks, and the emitters
// used by dump_config(). Numbers are written shortest-round-trip (std::to_chars).
#include "lins/core/config_schema.hpp"

#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

namespace lins::config {
namespace {

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) {
    return "nothing (null)";
  }
  if (node.IsSequence()) {
    return "a sequence";
  }
  if (node.IsMap()) {
    return "a mapping";
  }
  return quoted_excerpt(node.Scalar());
}

std::string expected(const ConfigKey& key, const YAML::Node& node) {
  return "expected " + std::string(key.type) + ", got " + describe(node);
}

/// Plain (unquoted) scalars only: `port: "2368"` is a string, not a number.
bool is_plain_scalar(const YAML::Node& node) {
  return node.IsScalar() && node.Tag() != "!";
}

/// Valid UTF-8 (no overlongs, surrogates or > U+10FFFF) without control characters: YAML
/// text that the dump reproduces exactly.
bool is_clean_utf8(const std::string& s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      if (c < 0x20 || c == 0x7F) {
        return false;
      }
      ++i;
      continue;
    }
    std::size_t extra = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (c >= 0xC2 && c <= 0xDF) {
      extra = 1;
    } else if (c >= 0xE0 && c <= 0xEF) {
      extra = 2;
      lo = c == 0xE0 ? 0xA0 : 0x80;
      hi = c == 0xED ? 0x9F : 0xBF;
    } else if (c >= 0xF0 && c <= 0xF4) {
      extra = 3;
      lo = c == 0xF0 ? 0x90 : 0x80;
      hi = c == 0xF4 ? 0x8F : 0xBF;
    } else {
      return false;
    }
    if (i + extra >= s.size()) {
      return false;
    }
    const auto second = static_cast<unsigned char>(s[i + 1]);
    if (second < lo || second > hi) {
      return false;
    }
    for (std::size_t k = 2; k <= extra; ++k) {
      if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) {
        return false;
      }
    }
    i += extra + 1;
  }
  return true;
}

std::string format_number(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, res.ptr);
}

/// A number as the file spelled it (parsed, so plain digits), bounded like any quoted value.
std::string number_text(const std::string& s) {
  return s.size() <= kQuotedValueBytes ? s : quoted_excerpt(s);
}

std::string range_text(const Limits& l) {
  std::string lo = std::isinf(l.min) ? "-inf" : format_number(l.min);
  std::string hi = std::isinf(l.max) ? "inf" : format_number(l.max);
  return std::string(l.min_open ? "(" : "[") + lo + ", " + hi + (l.max_open ? ")" : "]");
}

bool in_range(const Limits& l, double v) {
  const bool lo_ok = l.min_open ? v > l.min : v >= l.min;
  const bool hi_ok = l.max_open ? v < l.max : v <= l.max;
  return lo_ok && hi_ok;
}

std::string parse_double(const ConfigKey& key, const YAML::Node& node, double& out) {
  if (!is_plain_scalar(node)) {
    return expected(key, node);
  }
  const std::string& s = node.Scalar();
  const char* first = s.data();
  if (!s.empty() && s.front() == '+') {
    ++first;
  }
  double v = 0.0;
  const auto res = std::from_chars(first, s.data() + s.size(), v);
  if (res.ec != std::errc() || res.ptr != s.data() + s.size() || !std::isfinite(v)) {
    return "expected a finite number, got " + describe(node);
  }
  if (!in_range(key.limits, v)) {
    return "value " + number_text(s) + " out of range " + range_text(key.limits);
  }
  out = v;
  return {};
}

}  // namespace

std::string quoted_excerpt(std::string_view text) {
  if (text.size() <= kQuotedValueBytes) {
    return "'" + std::string(text) + "'";
  }
  std::size_t cut = kQuotedValueBytes;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) {
    --cut;  // never split a UTF-8 sequence
  }
  return "'" + std::string(text.substr(0, cut)) + "\u2026' (" + std::to_string(text.size()) +
         " bytes)";
}

std::string decode_value(const ConfigKey& /*key*/, const YAML::Node& node, bool& out) {
  if (is_plain_scalar(node)) {
    const std::string& s = node.Scalar();
    if (s == "true" || s == "True" || s == "TRUE") {
      out = true;
      return {};
    }
    if (s == "false" || s == "False" || s == "FALSE") {
      out = false;
      return {};
    }
  }
  return "expected true or false, got " + describe(node);
}

std::string decode_value(const ConfigKey& key, const YAML::Node& node, double& out) {
  return parse_double(key, node, out);
}

std::string decode_value(const ConfigKey& key, const YAML::Node& node, std::string& out) {
  if (!node.IsScalar()) {
    return expected(key, node);
  }
  if (!key.limits.choices.empty()) {
    int ignored = 0;
    if (std::string err = decode_choice(key, node, ignored); !err.empty()) {
      return err;
    }
  }
  if (!is_clean_utf8(node.Scalar())) {
    return "expected printable UTF-8 text (no control characters)";
  }
  out = node.Scalar();
  return {};
}

std::string decode_value(const ConfigKey& key, const YAML::Node& node, std::vector<double>& out) {
  if (!node.IsSequence()) {
    return expected(key, node);
  }
  if (node.size() > key.limits.max_items) {
    return "expected at most " + std::to_string(key.limits.max_items) + " values, got " +
           std::to_string(node.size());
  }
  std::vector<double> values(node.size());
  for (std::size_t i = 0; i < node.size(); ++i) {
    if (std::string err = parse_double(key, node[i], values[i]); !err.empty()) {
      return "element " + std::to_string(i) + ": " + err;
    }
  }
  out = std::move(values);
  return {};
}

std::string decode_integer(const ConfigKey& key, const YAML::Node& node, std::int64_t lo,
                           std::int64_t hi, std::int64_t& out) {
  if (!is_plain_scalar(node)) {
    return expected(key, node);
  }
  const std::string& s = node.Scalar();
  const char* first = s.data();
  if (!s.empty() && s.front() == '+') {
    ++first;
  }
  std::int64_t v = 0;
  const auto res = std::from_chars(first, s.data() + s.size(), v);
  if (res.ec != std::errc() || res.ptr != s.data() + s.size() || v < lo || v > hi) {
    return "expected " + std::string(key.type) + " (an integer in [" + std::to_string(lo) + ", " +
           std::to_string(hi) + "]), got " + describe(node);
  }
  if (!in_range(key.limits, static_cast<double>(v))) {
    return "value " + number_text(s) + " out of range " + range_text(key.limits);
  }
  out = v;
  return {};
}

std::string decode_doubles(const ConfigKey& key, const YAML::Node& node, std::span<double> out) {
  if (!node.IsSequence() || node.size() != out.size()) {
    return "expected a sequence of " + std::to_string(out.size()) + " numbers, got " +
           (node.IsSequence() ? std::to_string(node.size()) + " elements" : describe(node));
  }
  std::array<double, 16> tmp{};
  for (std::size_t i = 0; i < out.size() && i < tmp.size(); ++i) {
    if (std::string err = parse_double(key, node[i], tmp[i]); !err.empty()) {
      return "element " + std::to_string(i) + ": " + err;
    }
  }
  for (std::size_t i = 0; i < out.size() && i < tmp.size(); ++i) {
    out[i] = tmp[i];
  }
  return {};
}

std::string decode_choice(const ConfigKey& key, const YAML::Node& node, int& out) {
  if (node.IsScalar()) {
    for (const EnumName& e : key.limits.choices) {
      if (node.Scalar() == e.name) {
        out = e.value;
        return {};
      }
    }
  }
  std::string names;
  for (const EnumName& e : key.limits.choices) {
    names += (names.empty() ? "" : " | ") + std::string(e.name);
  }
  return "expected one of " + names + ", got " + describe(node);
}

void emit_value(const ConfigKey& /*key*/, bool v, YAML::Emitter& out) {
  out << (v ? "true" : "false");
}

void emit_value(const ConfigKey& /*key*/, double v, YAML::Emitter& out) {
  out << format_number(v);
}

void emit_value(const ConfigKey& /*key*/, const std::string& v, YAML::Emitter& out) {
  out << YAML::DoubleQuoted << v;
}

void emit_value(const ConfigKey& /*key*/, std::span<const double> v, YAML::Emitter& out) {
  out << YAML::Flow << YAML::BeginSeq;
  for (double d : v) {
    out << format_number(d);
  }
  out << YAML::EndSeq;
}

void emit_integer(std::int64_t v, YAML::Emitter& out) {
  out << std::to_string(v);
}

void emit_choice(const ConfigKey& key, int v, YAML::Emitter& out) {
  for (const EnumName& e : key.limits.choices) {
    if (e.value == v) {
      out << std::string(e.name);
      return;
    }
  }
  out << std::to_string(v);
}

std::string check_host_port(std::string& value) {
  const auto colon = value.rfind(':');
  if (colon == std::string::npos || colon == 0) {
    return "expected host:port, got " + quoted_excerpt(value);
  }
  std::string host = value.substr(0, colon);
  if (host.front() == '[' && host.back() == ']' && host.size() > 2) {
    host = host.substr(1, host.size() - 2);  // [ipv6]:port
  } else {
    for (char c : host) {
      const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '.' || c == '-' || c == '_';
      if (!ok) {
        return "invalid host " + quoted_excerpt(host) + " in " + quoted_excerpt(value);
      }
    }
  }
  const std::string port = value.substr(colon + 1);
  unsigned p = 0;
  const auto res = std::from_chars(port.data(), port.data() + port.size(), p);
  if (port.empty() || res.ec != std::errc() || res.ptr != port.data() + port.size() || p == 0 ||
      p > 65535) {
    return "invalid port " + quoted_excerpt(port) + " in " + quoted_excerpt(value) +
           " (expected 1..65535)";
  }
  return {};
}

std::string check_ipv4_or_empty(std::string& value) {
  if (value.empty()) {
    return {};
  }
  const char* p = value.data();
  const char* end = value.data() + value.size();
  for (int i = 0; i < 4; ++i) {
    unsigned octet = 0;
    const auto res = std::from_chars(p, end, octet);
    if (res.ec != std::errc() || res.ptr == p || octet > 255 || res.ptr - p > 3) {
      return "expected an IPv4 address (a.b.c.d) or \"\", got " + quoted_excerpt(value);
    }
    p = res.ptr;
    if (i < 3) {
      if (p == end || *p != '.') {
        return "expected an IPv4 address (a.b.c.d) or \"\", got " + quoted_excerpt(value);
      }
      ++p;
    }
  }
  if (p != end) {
    return "expected an IPv4 address (a.b.c.d) or \"\", got " + quoted_excerpt(value);
  }
  return {};
}

std::string check_unit_quaternion(std::array<double, 4>& q) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (std::abs(n - 1.0) > 1e-3) {
    return "quaternion [x,y,z,w] must have unit norm (|q| = " + format_number(n) +
           ", tolerance 1e-3)";
  }
  if (std::abs(n - 1.0) > 1e-12) {  // already-unit input is kept bit for bit (dump round trips)
    for (double& c : q) {
      c /= n;
    }
  }
  return {};
}

}  // namespace lins::config
