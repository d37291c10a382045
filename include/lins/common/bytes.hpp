// Byte-order helpers: read and write integers at named offsets of a byte buffer.
// Never lay a packed struct over a packet buffer; use these instead (STYLE.md practice 2).
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <type_traits>

namespace lins {

using ByteSpan = std::span<const std::uint8_t>;
using MutableByteSpan = std::span<std::uint8_t>;

/// Reads an unsigned or signed integer of type T stored little-endian at `offset`.
/// The caller has checked that `offset + sizeof(T) <= buf.size()`.
template <typename T>
[[nodiscard]] constexpr T load_le(ByteSpan buf, std::size_t offset) noexcept {
  static_assert(std::is_integral_v<T>);
  using U = std::make_unsigned_t<T>;
  U v = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    v = static_cast<U>(v | (static_cast<U>(buf[offset + i]) << (8U * i)));
  }
  return static_cast<T>(v);
}

/// Reads an integer of type T stored big-endian at `offset`.
template <typename T>
[[nodiscard]] constexpr T load_be(ByteSpan buf, std::size_t offset) noexcept {
  static_assert(std::is_integral_v<T>);
  using U = std::make_unsigned_t<T>;
  U v = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    v = static_cast<U>((v << 8U) | static_cast<U>(buf[offset + i]));
  }
  return static_cast<T>(v);
}

/// Reads an unsigned 24-bit big-endian value.
[[nodiscard]] constexpr std::uint32_t load_be_u24(ByteSpan buf, std::size_t offset) noexcept {
  return (static_cast<std::uint32_t>(buf[offset]) << 16U) |
         (static_cast<std::uint32_t>(buf[offset + 1]) << 8U) |
         static_cast<std::uint32_t>(buf[offset + 2]);
}

[[nodiscard]] inline float load_be_f32(ByteSpan buf, std::size_t offset) noexcept {
  return std::bit_cast<float>(load_be<std::uint32_t>(buf, offset));
}

[[nodiscard]] inline double load_be_f64(ByteSpan buf, std::size_t offset) noexcept {
  return std::bit_cast<double>(load_be<std::uint64_t>(buf, offset));
}

template <typename T>
constexpr void store_le(MutableByteSpan buf, std::size_t offset, T value) noexcept {
  static_assert(std::is_integral_v<T>);
  using U = std::make_unsigned_t<T>;
  const auto u = static_cast<U>(value);
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    buf[offset + i] = static_cast<std::uint8_t>(u >> (8U * i));
  }
}

template <typename T>
constexpr void store_be(MutableByteSpan buf, std::size_t offset, T value) noexcept {
  static_assert(std::is_integral_v<T>);
  using U = std::make_unsigned_t<T>;
  const auto u = static_cast<U>(value);
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    buf[offset + i] = static_cast<std::uint8_t>(u >> (8U * (sizeof(T) - 1 - i)));
  }
}

inline void store_be_f32(MutableByteSpan buf, std::size_t offset, float v) noexcept {
  store_be<std::uint32_t>(buf, offset, std::bit_cast<std::uint32_t>(v));
}

inline void store_be_f64(MutableByteSpan buf, std::size_t offset, double v) noexcept {
  store_be<std::uint64_t>(buf, offset, std::bit_cast<std::uint64_t>(v));
}

}  // namespace lins
