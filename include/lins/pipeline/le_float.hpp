// Little-endian IEEE-754 helpers (bytes.hpp has the integer and big-endian float ones).
#pragma once

#include <bit>
#include <cstdint>

#include "lins/common/bytes.hpp"

namespace lins::pipeline {

inline void store_le_f32(MutableByteSpan buf, std::size_t offset, float v) noexcept {
  store_le<std::uint32_t>(buf, offset, std::bit_cast<std::uint32_t>(v));
}
inline void store_le_f64(MutableByteSpan buf, std::size_t offset, double v) noexcept {
  store_le<std::uint64_t>(buf, offset, std::bit_cast<std::uint64_t>(v));
}
[[nodiscard]] inline float load_le_f32(ByteSpan buf, std::size_t offset) noexcept {
  return std::bit_cast<float>(load_le<std::uint32_t>(buf, offset));
}
[[nodiscard]] inline double load_le_f64(ByteSpan buf, std::size_t offset) noexcept {
  return std::bit_cast<double>(load_le<std::uint64_t>(buf, offset));
}

}  // namespace lins::pipeline
