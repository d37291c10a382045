// Test helpers: hex strings to bytes, frames to vectors.
#pragma once

#include <cctype>
#include <cstdint>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "drivers/xsens/xbus_writer.hpp"

namespace lins::xsens::test {

/// "FA FF 30 00 D1" or "faff3000d1" -> bytes (spaces ignored).
inline std::vector<std::uint8_t> hex(std::string_view s) {
  std::vector<std::uint8_t> out;
  int hi = -1;
  for (char c : s) {
    if (std::isspace(static_cast<unsigned char>(c)) != 0) continue;
    const int v = std::isdigit(static_cast<unsigned char>(c)) != 0
                      ? c - '0'
                      : std::tolower(static_cast<unsigned char>(c)) - 'a' + 10;
    if (v < 0 || v > 15) throw std::invalid_argument("bad hex");
    if (hi < 0) {
      hi = v;
    } else {
      out.push_back(static_cast<std::uint8_t>(hi * 16 + v));
      hi = -1;
    }
  }
  if (hi >= 0) throw std::invalid_argument("odd hex length");
  return out;
}

inline std::vector<std::uint8_t> frame(std::uint8_t bid, std::uint8_t mid,
                                       const std::vector<std::uint8_t>& payload) {
  std::vector<std::uint8_t> out(xbus_frame_size(payload.size()));
  out.resize(write_xbus_frame(bid, mid, payload, out));
  return out;
}

inline std::vector<std::uint8_t> frame(std::uint8_t mid, const std::vector<std::uint8_t>& payload) {
  return frame(kBusMaster, mid, payload);
}

template <typename Fn>
std::vector<std::uint8_t> command(Fn writer) {
  std::vector<std::uint8_t> out(64);
  out.resize(writer(MutableByteSpan(out)));
  return out;
}

}  // namespace lins::xsens::test
