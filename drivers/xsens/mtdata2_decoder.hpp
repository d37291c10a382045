// Pure MTData2 (MID 0x36) payload decoder (wire-formats.md §3.6, §3.7, §4.3 items 7-12).
//
// Output: a fixed-size MtData2Message with presence bits and SI values (double):
// angles in rad, rates in rad/s, accelerations in m/s^2, velocities in m/s, pressure in Pa,
// temperature in degC (as sent), magnetic field in a.u. (normalised to the calibration field).
//
// Coordinate frames. XDI bits 2-3 name the local earth frame (ENU, NED, NWU) an output refers
// to. The decoder converts to one output frame (MtData2DecodeOptions::output_frame, ENU by
// default) for these outputs only:
//   * orientation: Quaternion, EulerAngles, RotationMatrix (the earth side of the
//     sensor-to-earth rotation is re-expressed; the sensor frame is unchanged);
//   * earth-frame vectors: FreeAcceleration, VelocityXYZ.
// Not converted (sensor frame, or frame-free): Acceleration, RateOfTurn, DeltaV, DeltaQ,
// MagneticField, LatLon, AltitudeEllipsoid, PositionEcef.
//
// Why: the MTi User Manual (MT0605P.E, "NWU and NED reference coordinate frames") makes NED and
// NWU by applying a RotLocal matrix to the local frame only, the sensor frame S is unchanged:
//   NED: [0 1 0; 1 0 0; 0 0 -1]      NWU: [0 1 0; -1 0 0; 0 0 1]
// wire-formats.md §3.6 and §5 item 14: LLCP rev W limits the bits to orientation; later revisions
// and the ethz driver apply them more widely. We take "orientation + local-earth-frame vectors";
// sensor-frame outputs stay exactly as sent.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "drivers/xsens/gnss_pvt.hpp"
#include "drivers/xsens/xbus_constants.hpp"
#include "lins/common/bytes.hpp"
#include "lins/common/expected.hpp"
#include "lins/common/time.hpp"

namespace lins::xsens {

/// Presence bits of MtData2Message::present.
enum class MtData2Field : std::uint32_t {
  kPacketCounter = 1U << 0,
  kSampleTimeFine = 1U << 1,
  kSampleTimeCoarse = 1U << 2,
  kUtcTime = 1U << 3,
  kQuaternion = 1U << 4,
  kEulerAngles = 1U << 5,
  kRotationMatrix = 1U << 6,
  kAcceleration = 1U << 7,
  kFreeAcceleration = 1U << 8,
  kRateOfTurn = 1U << 9,
  kDeltaV = 1U << 10,
  kDeltaQ = 1U << 11,
  kMagneticField = 1U << 12,
  kStatusWord = 1U << 13,
  kStatusByte = 1U << 14,
  kTemperature = 1U << 15,
  kBaroPressure = 1U << 16,
  kLatLon = 1U << 17,
  kAltitudeEllipsoid = 1U << 18,
  kPositionEcef = 1U << 19,
  kVelocityXyz = 1U << 20,
  kGnssPvtData = 1U << 21,
  kPacketCounter8 = 1U << 22,
  kSampleTime64 = 1U << 23,
};

using Vec3d = std::array<double, 3>;
using Quatd = std::array<double, 4>;  ///< w, x, y, z (scalar first, as sent)

struct MtData2Message {
  std::uint32_t present = 0;

  std::uint16_t packet_counter = 0;
  std::uint8_t packet_counter8 = 0;
  std::uint32_t sample_time_fine = 0;    ///< 10 kHz ticks
  std::uint32_t sample_time_coarse = 0;  ///< s
  std::uint64_t sample_time64 = 0;
  UtcTimeFields utc;       ///< as sent
  TimeNs utc_time_ns = 0;  ///< UNIX ns of `utc` (0 when the fields are out of range)
  bool utc_fields_in_range = false;

  Quatd quaternion{1.0, 0.0, 0.0, 0.0};     ///< sensor -> output earth frame
  Vec3d euler_rad{};                        ///< roll, pitch, yaw (Z-Y'-X''), output earth frame
  std::array<double, 9> rotation_matrix{};  ///< row-major R (earth <- sensor), output frame
  Vec3d acceleration{};                     ///< m/s^2, sensor frame, includes gravity
  Vec3d free_acceleration{};                ///< m/s^2, output earth frame, gravity removed
  Vec3d rate_of_turn{};                     ///< rad/s, sensor frame
  Vec3d delta_v{};                          ///< m/s, sensor frame
  Quatd delta_q{1.0, 0.0, 0.0, 0.0};        ///< sensor frame
  Vec3d magnetic_field{};                   ///< a.u., sensor frame
  std::uint32_t status_word = 0;
  std::uint8_t status_byte = 0;
  double temperature_degc = 0.0;
  double baro_pressure_pa = 0.0;
  std::array<double, 2> lat_lon_deg{};
  double altitude_ellipsoid_m = 0.0;
  Vec3d position_ecef_m{};
  Vec3d velocity_xyz{};  ///< m/s, output earth frame
  GnssPvt gnss_pvt;      ///< GnssPvtData record (raw fields)

  /// Number format and source frame of the last float packet decoded (for diagnostics).
  NumberFormat number_format = NumberFormat::kFloat32;
  CoordinateFrame orientation_source_frame = CoordinateFrame::kEnu;

  std::uint16_t packets = 0;                ///< packets in the payload
  std::uint16_t unknown_packets = 0;        ///< unknown XDI, skipped by size
  std::uint16_t size_mismatch_packets = 0;  ///< known XDI with a size != type x format, skipped
  std::uint16_t bad_frame_packets = 0;      ///< coordinate bits 0xC (reserved), skipped

  [[nodiscard]] bool has(MtData2Field f) const noexcept {
    return (present & static_cast<std::uint32_t>(f)) != 0;
  }
  /// UtcTime present and flagged valid-UTC (flag 0x04) with fields in range.
  [[nodiscard]] bool utc_valid() const noexcept {
    return has(MtData2Field::kUtcTime) && (utc.flags & kUtcFlagValidUtc) != 0 &&
           utc_fields_in_range;
  }
};

enum class MtData2Error : std::uint8_t {
  kTruncatedPacketHeader,  ///< 1 or 2 bytes left: not enough for XDI + size
  kPacketOverrunsPayload,  ///< a packet's size runs past the end of the payload
};

struct MtData2DecodeOptions {
  CoordinateFrame output_frame = CoordinateFrame::kEnu;
};

/// Decodes one MTData2 payload (the data of a MID 0x36 frame).
[[nodiscard]] Expected<MtData2Message, MtData2Error> decode_mtdata2(
    ByteSpan payload, const MtData2DecodeOptions& options = {}) noexcept;

[[nodiscard]] const char* to_string(MtData2Error e) noexcept;

}  // namespace lins::xsens
