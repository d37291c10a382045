// GnssPvtData (XDI 0x7010): a 94-byte u-blox NAV-PVT-like record (wire-formats.md §3.7, field
// list per the ethz driver; confirmed against xsens-go's decoding of the einride captures).
// Raw integer fields as sent; helpers give SI values.
#pragma once

#include <cstddef>
#include <cstdint>

#include "lins/common/bytes.hpp"

namespace lins::xsens {

inline constexpr std::size_t kGnssPvtSize = 94;

struct GnssPvt {
  std::uint32_t itow_ms = 0;  ///< GPS time of week
  std::uint16_t year = 0;
  std::uint8_t month = 0, day = 0, hour = 0, minute = 0, second = 0;
  std::uint8_t valid = 0;      ///< validity flags
  std::uint32_t t_acc_ns = 0;  ///< time accuracy
  std::int32_t nano = 0;       ///< fraction of second, ns (may be negative)
  std::uint8_t fix_type = 0;   ///< 0 none, 2 2D, 3 3D, ...
  std::uint8_t flags = 0;
  std::uint8_t num_sv = 0;
  std::uint8_t reserved1 = 0;
  std::int32_t lon_1e7deg = 0, lat_1e7deg = 0;
  std::int32_t height_mm = 0, hmsl_mm = 0;  ///< above ellipsoid / mean sea level
  std::uint32_t h_acc_mm = 0, v_acc_mm = 0;
  std::int32_t vel_n_mm_s = 0, vel_e_mm_s = 0, vel_d_mm_s = 0;
  std::int32_t ground_speed_mm_s = 0;
  std::int32_t head_mot_1e5deg = 0;
  std::uint32_t s_acc_mm_s = 0;
  std::uint32_t head_acc_1e5deg = 0;
  std::int32_t head_veh_1e5deg = 0;
  std::uint16_t gdop = 0, pdop = 0, tdop = 0, vdop = 0, hdop = 0, ndop = 0, edop = 0;  ///< x0.01

  [[nodiscard]] double lat_deg() const noexcept { return lat_1e7deg * 1e-7; }
  [[nodiscard]] double lon_deg() const noexcept { return lon_1e7deg * 1e-7; }
  [[nodiscard]] double height_m() const noexcept { return height_mm * 1e-3; }
};

/// Decodes the 94 data bytes; the caller checked data.size() == kGnssPvtSize.
[[nodiscard]] GnssPvt decode_gnss_pvt(ByteSpan data) noexcept;

}  // namespace lins::xsens
