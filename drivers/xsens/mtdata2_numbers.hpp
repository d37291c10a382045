// The four MTData2 number formats (wire-formats.md §3.6): float32, fixed 12.20, fixed 16.32
// (32-bit fraction first, then the 16-bit signed integer part) and float64, all big-endian.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "drivers/xsens/xbus_constants.hpp"
#include "lins/common/bytes.hpp"

namespace lins::xsens {

inline constexpr double kFp1220Scale = 1048576.0;     // 2^20
inline constexpr double kFp1632Scale = 4294967296.0;  // 2^32

/// Reads one value of format `f` at `offset`; the caller checked offset + bytes_per_value(f).
[[nodiscard]] inline double load_mtdata2_value(ByteSpan buf, std::size_t offset,
                                               NumberFormat f) noexcept {
  switch (f) {
    case NumberFormat::kFloat32:
      return static_cast<double>(load_be_f32(buf, offset));
    case NumberFormat::kFp1220:
      return static_cast<double>(load_be<std::int32_t>(buf, offset)) / kFp1220Scale;
    case NumberFormat::kFp1632: {
      const auto frac = load_be<std::uint32_t>(buf, offset);
      const auto whole = load_be<std::int16_t>(buf, offset + 4);
      const std::int64_t raw =
          static_cast<std::int64_t>(whole) * 4294967296LL + static_cast<std::int64_t>(frac);
      return static_cast<double>(raw) / kFp1632Scale;
    }
    case NumberFormat::kFloat64:
      return load_be_f64(buf, offset);
  }
  return 0.0;
}

/// Rounds v * scale to the nearest integer, saturating to [lo, hi] (NaN -> 0).
[[nodiscard]] inline std::int64_t to_fixed(double v, double scale, std::int64_t lo,
                                           std::int64_t hi) noexcept {
  if (std::isnan(v)) {
    return 0;
  }
  const double r = std::nearbyint(v * scale);
  if (r <= static_cast<double>(lo)) {
    return lo;
  }
  if (r >= static_cast<double>(hi)) {
    return hi;
  }
  return static_cast<std::int64_t>(r);
}

/// Writes one value of format `f` at `offset`; the caller checked the space. Values outside a
/// fixed-point range saturate.
inline void store_mtdata2_value(MutableByteSpan buf, std::size_t offset, NumberFormat f,
                                double v) noexcept {
  switch (f) {
    case NumberFormat::kFloat32:
      store_be_f32(buf, offset, static_cast<float>(v));
      return;
    case NumberFormat::kFp1220:
      store_be<std::int32_t>(
          buf, offset, static_cast<std::int32_t>(to_fixed(v, kFp1220Scale, INT32_MIN, INT32_MAX)));
      return;
    case NumberFormat::kFp1632: {
      constexpr std::int64_t kMax = (std::int64_t{1} << 47) - 1;
      const std::int64_t raw = to_fixed(v, kFp1632Scale, -kMax - 1, kMax);
      store_be<std::uint32_t>(buf, offset, static_cast<std::uint32_t>(raw & 0xFFFFFFFFLL));
      store_be<std::int16_t>(buf, offset + 4, static_cast<std::int16_t>(raw >> 32));
      return;
    }
    case NumberFormat::kFloat64:
      store_be_f64(buf, offset, v);
      return;
  }
}

}  // namespace lins::xsens
