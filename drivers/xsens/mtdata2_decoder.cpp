#include "drivers/xsens/mtdata2_decoder.hpp"

#include <numbers>

#include "drivers/xsens/earth_frames.hpp"
#include "drivers/xsens/mtdata2_numbers.hpp"
#include "drivers/xsens/utc_time.hpp"
#include "lins/common/angles.hpp"

namespace lins::xsens {
namespace {

constexpr std::size_t kPacketHeaderSize = 3;  // XDI u16 + size u8

enum class PacketResult : std::uint8_t { kDecoded, kUnknown, kSizeMismatch, kBadFrame };

struct Packet {
  std::uint16_t xdi;
  ByteSpan data;
  [[nodiscard]] NumberFormat format() const noexcept { return xdi_format(xdi); }
};

// Reads `N` values of the packet's number format; false on a size mismatch.
template <std::size_t N>
bool read_values(const Packet& p, std::array<double, N>& out) noexcept {
  const NumberFormat f = p.format();
  const std::size_t bpv = bytes_per_value(f);
  if (p.data.size() != N * bpv) {
    return false;
  }
  for (std::size_t i = 0; i < N; ++i) {
    out[i] = load_mtdata2_value(p.data, i * bpv, f);
  }
  return true;
}

void set(MtData2Message& m, MtData2Field f) noexcept {
  m.present |= static_cast<std::uint32_t>(f);
}

PacketResult decode_integer(const Packet& p, MtData2Message& m) noexcept {
  const std::size_t n = p.data.size();
  switch (xdi_type(p.xdi)) {
    case xdi::kPacketCounter:
      if (n != 2) return PacketResult::kSizeMismatch;
      m.packet_counter = load_be<std::uint16_t>(p.data, 0);
      set(m, MtData2Field::kPacketCounter);
      return PacketResult::kDecoded;
    case 0x1090:  // PacketCounter8
      if (n != 1) return PacketResult::kSizeMismatch;
      m.packet_counter8 = p.data[0];
      set(m, MtData2Field::kPacketCounter8);
      return PacketResult::kDecoded;
    case xdi::kSampleTimeFine:
      if (n != 4) return PacketResult::kSizeMismatch;
      m.sample_time_fine = load_be<std::uint32_t>(p.data, 0);
      set(m, MtData2Field::kSampleTimeFine);
      return PacketResult::kDecoded;
    case xdi::kSampleTimeCoarse:
      if (n != 4) return PacketResult::kSizeMismatch;
      m.sample_time_coarse = load_be<std::uint32_t>(p.data, 0);
      set(m, MtData2Field::kSampleTimeCoarse);
      return PacketResult::kDecoded;
    case 0x10A0:  // SampleTime64
      if (n != 8) return PacketResult::kSizeMismatch;
      m.sample_time64 = load_be<std::uint64_t>(p.data, 0);
      set(m, MtData2Field::kSampleTime64);
      return PacketResult::kDecoded;
    case xdi::kBaroPressure:
      if (n != 4) return PacketResult::kSizeMismatch;
      m.baro_pressure_pa = static_cast<double>(load_be<std::uint32_t>(p.data, 0));
      set(m, MtData2Field::kBaroPressure);
      return PacketResult::kDecoded;
    case xdi::kStatusWord:
      if (n != 4) return PacketResult::kSizeMismatch;
      m.status_word = load_be<std::uint32_t>(p.data, 0);
      set(m, MtData2Field::kStatusWord);
      return PacketResult::kDecoded;
    case xdi::kStatusByte:
      if (n != 1) return PacketResult::kSizeMismatch;
      m.status_byte = p.data[0];
      set(m, MtData2Field::kStatusByte);
      return PacketResult::kDecoded;
    case xdi::kGnssPvtData:
      if (n != kGnssPvtSize) return PacketResult::kSizeMismatch;
      m.gnss_pvt = decode_gnss_pvt(p.data);
      set(m, MtData2Field::kGnssPvtData);
      return PacketResult::kDecoded;
    default:
      return PacketResult::kUnknown;
  }
}

PacketResult decode_utc(const Packet& p, MtData2Message& m) noexcept {
  if (p.data.size() != kUtcTimeSize) {
    return PacketResult::kSizeMismatch;
  }
  const ByteSpan d = p.data;
  m.utc = UtcTimeFields{load_be<std::uint32_t>(d, 0),
                        load_be<std::uint16_t>(d, 4),
                        d[6],
                        d[7],
                        d[8],
                        d[9],
                        d[10],
                        d[11]};
  const auto t = utc_fields_to_time_ns(m.utc);
  m.utc_fields_in_range = t.has_value();
  m.utc_time_ns = t.value_or(0);
  set(m, MtData2Field::kUtcTime);
  return PacketResult::kDecoded;
}

// Orientation outputs: converted from the XDI's earth frame to the output frame.
PacketResult decode_orientation(const Packet& p, MtData2Message& m, CoordinateFrame to) noexcept {
  const std::uint8_t bits = xdi_coordinate_bits(p.xdi);
  if (bits > 2) {
    return PacketResult::kBadFrame;
  }
  const auto from = static_cast<CoordinateFrame>(bits);
  switch (xdi_type(p.xdi)) {
    case xdi::kQuaternion: {
      Quatd q{};
      if (!read_values(p, q)) return PacketResult::kSizeMismatch;
      m.quaternion = change_frame_quat(q, to, from);
      set(m, MtData2Field::kQuaternion);
      break;
    }
    case xdi::kEulerAngles: {
      Vec3d e{};
      if (!read_values(p, e)) return PacketResult::kSizeMismatch;
      m.euler_rad =
          change_frame_euler({e[0] * kDegToRad, e[1] * kDegToRad, e[2] * kDegToRad}, to, from);
      set(m, MtData2Field::kEulerAngles);
      break;
    }
    default: {  // RotationMatrix: sent column by column, [[a d g], [b e h], [c f i]]
      std::array<double, 9> v{};
      if (!read_values(p, v)) return PacketResult::kSizeMismatch;
      const Mat3d r{v[0], v[3], v[6], v[1], v[4], v[7], v[2], v[5], v[8]};
      m.rotation_matrix = change_frame_matrix(r, to, from);
      set(m, MtData2Field::kRotationMatrix);
      break;
    }
  }
  m.orientation_source_frame = from;
  return PacketResult::kDecoded;
}

// Vectors expressed in the local earth frame: converted to the output frame.
PacketResult decode_earth_vector(const Packet& p, Vec3d& out, MtData2Message& m, MtData2Field f,
                                 CoordinateFrame to) noexcept {
  const std::uint8_t bits = xdi_coordinate_bits(p.xdi);
  if (bits > 2) {
    return PacketResult::kBadFrame;
  }
  Vec3d v{};
  if (!read_values(p, v)) return PacketResult::kSizeMismatch;
  out = change_frame_vec3(v, to, static_cast<CoordinateFrame>(bits));
  set(m, f);
  return PacketResult::kDecoded;
}

// Outputs taken as sent (sensor frame or frame-free).
template <std::size_t N>
PacketResult decode_as_sent(const Packet& p, std::array<double, N>& out, MtData2Message& m,
                            MtData2Field f) noexcept {
  if (!read_values(p, out)) return PacketResult::kSizeMismatch;
  set(m, f);
  return PacketResult::kDecoded;
}

PacketResult decode_scalar(const Packet& p, double& out, MtData2Message& m,
                           MtData2Field f) noexcept {
  std::array<double, 1> v{};
  if (!read_values(p, v)) return PacketResult::kSizeMismatch;
  out = v[0];
  set(m, f);
  return PacketResult::kDecoded;
}

PacketResult decode_packet(const Packet& p, MtData2Message& m,
                           const MtData2DecodeOptions& o) noexcept {
  using F = MtData2Field;
  const CoordinateFrame to = o.output_frame;
  switch (xdi_type(p.xdi)) {
    case xdi::kUtcTime:
      return decode_utc(p, m);
    case xdi::kQuaternion:
    case xdi::kEulerAngles:
    case xdi::kRotationMatrix:
      return decode_orientation(p, m, to);
    case xdi::kFreeAcceleration:
      return decode_earth_vector(p, m.free_acceleration, m, F::kFreeAcceleration, to);
    case xdi::kVelocityXyz:
      return decode_earth_vector(p, m.velocity_xyz, m, F::kVelocityXyz, to);
    case xdi::kAcceleration:
      return decode_as_sent(p, m.acceleration, m, F::kAcceleration);
    case xdi::kRateOfTurn:
      return decode_as_sent(p, m.rate_of_turn, m, F::kRateOfTurn);
    case xdi::kDeltaV:
      return decode_as_sent(p, m.delta_v, m, F::kDeltaV);
    case xdi::kDeltaQ:
      return decode_as_sent(p, m.delta_q, m, F::kDeltaQ);
    case xdi::kMagneticField:
      return decode_as_sent(p, m.magnetic_field, m, F::kMagneticField);
    case xdi::kLatLon:
      return decode_as_sent(p, m.lat_lon_deg, m, F::kLatLon);
    case xdi::kPositionEcef:
      return decode_as_sent(p, m.position_ecef_m, m, F::kPositionEcef);
    case xdi::kTemperature:
      return decode_scalar(p, m.temperature_degc, m, F::kTemperature);
    case xdi::kAltitudeEllipsoid:
      return decode_scalar(p, m.altitude_ellipsoid_m, m, F::kAltitudeEllipsoid);
    default:
      return decode_integer(p, m);
  }
}

bool is_float_type(std::uint16_t type) noexcept {
  switch (type) {
    case xdi::kTemperature:
    case xdi::kQuaternion:
    case xdi::kEulerAngles:
    case xdi::kRotationMatrix:
    case xdi::kFreeAcceleration:
    case xdi::kVelocityXyz:
    case xdi::kAcceleration:
    case xdi::kRateOfTurn:
    case xdi::kDeltaV:
    case xdi::kDeltaQ:
    case xdi::kMagneticField:
    case xdi::kLatLon:
    case xdi::kPositionEcef:
    case xdi::kAltitudeEllipsoid:
      return true;
    default:
      return false;
  }
}

}  // namespace

Expected<MtData2Message, MtData2Error> decode_mtdata2(
    ByteSpan payload, const MtData2DecodeOptions& options) noexcept {
  MtData2Message m;
  std::size_t pos = 0;
  while (pos < payload.size()) {
    if (payload.size() - pos < kPacketHeaderSize) {
      return Unexpected{MtData2Error::kTruncatedPacketHeader};
    }
    const std::size_t n = payload[pos + 2];
    if (payload.size() - pos - kPacketHeaderSize < n) {
      return Unexpected{MtData2Error::kPacketOverrunsPayload};
    }
    const Packet packet{load_be<std::uint16_t>(payload, pos),
                        payload.subspan(pos + kPacketHeaderSize, n)};
    ++m.packets;
    switch (decode_packet(packet, m, options)) {
      case PacketResult::kDecoded:
        if (is_float_type(xdi_type(packet.xdi))) {
          m.number_format = packet.format();
        }
        break;
      case PacketResult::kUnknown:
        ++m.unknown_packets;
        break;
      case PacketResult::kSizeMismatch:
        ++m.size_mismatch_packets;
        break;
      case PacketResult::kBadFrame:
        ++m.bad_frame_packets;
        break;
    }
    pos += kPacketHeaderSize + n;
  }
  return m;
}

const char* to_string(MtData2Error e) noexcept {
  switch (e) {
    case MtData2Error::kTruncatedPacketHeader:
      return "MTData2 payload ends inside a packet header";
    case MtData2Error::kPacketOverrunsPayload:
      return "MTData2 packet runs past the end of the payload";
  }
  return "unknown MTData2 error";
}

}  // namespace lins::xsens
