#include "drivers/xsens/xbus_writer.hpp"

#include "drivers/xsens/mtdata2_numbers.hpp"
#include "drivers/xsens/utc_time.hpp"

namespace lins::xsens {

std::size_t write_xbus_frame(std::uint8_t bid, std::uint8_t mid, ByteSpan payload,
                             MutableByteSpan out) {
  const std::size_t n = payload.size();
  const std::size_t total = xbus_frame_size(n);
  if (n > 0xFFFF || out.size() < total) {
    return 0;
  }
  out[0] = kPreamble;
  out[1] = bid;
  out[2] = mid;
  std::size_t pos = 3;
  if (n <= kMaxStandardPayload) {
    out[pos++] = static_cast<std::uint8_t>(n);
  } else {
    out[pos++] = kExtendedLengthMarker;
    store_be<std::uint16_t>(out, pos, static_cast<std::uint16_t>(n));
    pos += 2;
  }
  for (std::size_t i = 0; i < n; ++i) {
    out[pos + i] = payload[i];
  }
  pos += n;
  unsigned sum = 0;
  for (std::size_t i = 1; i < pos; ++i) {
    sum += out[i];
  }
  out[pos++] = static_cast<std::uint8_t>((256U - (sum & 0xFFU)) & 0xFFU);
  return pos;
}

std::size_t MtData2Builder::begin_packet(std::uint16_t xdi, std::size_t n) noexcept {
  if (n > 255 || size_ + 3 + n > kCapacity) {
    return kNoSpace;
  }
  MutableByteSpan b(buf_);
  store_be<std::uint16_t>(b, size_, xdi);
  b[size_ + 2] = static_cast<std::uint8_t>(n);
  const std::size_t data = size_ + 3;
  size_ = data + n;
  return data;
}

bool MtData2Builder::add_u8(std::uint16_t xdi, std::uint8_t v) noexcept {
  const std::size_t at = begin_packet(xdi, 1);
  if (at == kNoSpace) {
    return false;
  }
  buf_[at] = v;
  return true;
}

bool MtData2Builder::add_u16(std::uint16_t xdi, std::uint16_t v) noexcept {
  const std::size_t at = begin_packet(xdi, 2);
  if (at == kNoSpace) {
    return false;
  }
  store_be<std::uint16_t>(buf_, at, v);
  return true;
}

bool MtData2Builder::add_u32(std::uint16_t xdi, std::uint32_t v) noexcept {
  const std::size_t at = begin_packet(xdi, 4);
  if (at == kNoSpace) {
    return false;
  }
  store_be<std::uint32_t>(buf_, at, v);
  return true;
}

bool MtData2Builder::add_u64(std::uint16_t xdi, std::uint64_t v) noexcept {
  const std::size_t at = begin_packet(xdi, 8);
  if (at == kNoSpace) {
    return false;
  }
  store_be<std::uint64_t>(buf_, at, v);
  return true;
}

bool MtData2Builder::add_utc_time(std::uint16_t xdi, const UtcTimeFields& t) noexcept {
  const std::size_t at = begin_packet(xdi, kUtcTimeSize);
  if (at == kNoSpace) {
    return false;
  }
  MutableByteSpan b(buf_);
  store_be<std::uint32_t>(b, at, t.nanoseconds);
  store_be<std::uint16_t>(b, at + 4, t.year);
  b[at + 6] = t.month;
  b[at + 7] = t.day;
  b[at + 8] = t.hour;
  b[at + 9] = t.minute;
  b[at + 10] = t.second;
  b[at + 11] = t.flags;
  return true;
}

bool MtData2Builder::add_utc_time(TimeNs unix_time, std::uint8_t flags) noexcept {
  return add_utc_time(xdi::kUtcTime, time_ns_to_utc_fields(unix_time, flags));
}

bool MtData2Builder::add_values(std::uint16_t xdi, std::span<const double> values) noexcept {
  const NumberFormat f = xdi_format(xdi);
  const std::size_t bpv = bytes_per_value(f);
  const std::size_t at = begin_packet(xdi, values.size() * bpv);
  if (at == kNoSpace) {
    return false;
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    store_mtdata2_value(buf_, at + i * bpv, f, values[i]);
  }
  return true;
}

bool MtData2Builder::add_vec3(std::uint16_t xdi, double x, double y, double z) noexcept {
  const std::array<double, 3> v{x, y, z};
  return add_values(xdi, v);
}

bool MtData2Builder::add_quaternion(std::uint16_t xdi, double w, double x, double y,
                                    double z) noexcept {
  const std::array<double, 4> v{w, x, y, z};
  return add_values(xdi, v);
}

bool MtData2Builder::add_raw(std::uint16_t xdi, ByteSpan data) noexcept {
  const std::size_t at = begin_packet(xdi, data.size());
  if (at == kNoSpace) {
    return false;
  }
  for (std::size_t i = 0; i < data.size(); ++i) {
    buf_[at + i] = data[i];
  }
  return true;
}

namespace {
std::size_t write_empty(std::uint8_t mid, MutableByteSpan out) {
  return write_xbus_frame(kBusMaster, mid, {}, out);
}
}  // namespace

std::size_t write_go_to_config(MutableByteSpan out) {
  return write_empty(mid::kGoToConfig, out);
}
std::size_t write_go_to_measurement(MutableByteSpan out) {
  return write_empty(mid::kGoToMeasurement, out);
}
std::size_t write_req_did(MutableByteSpan out) {
  return write_empty(mid::kReqDid, out);
}
std::size_t write_req_fw_rev(MutableByteSpan out) {
  return write_empty(mid::kReqFwRev, out);
}
std::size_t write_req_product_code(MutableByteSpan out) {
  return write_empty(mid::kReqProductCode, out);
}
std::size_t write_req_output_configuration(MutableByteSpan out) {
  return write_empty(mid::kSetOutputConfiguration, out);
}
std::size_t write_wake_up_ack(MutableByteSpan out) {
  return write_empty(mid::kWakeUpAck, out);
}

std::size_t write_output_configuration_payload(std::span<const OutputConfigEntry> entries,
                                               MutableByteSpan out) {
  const std::size_t n = entries.size() * 4;
  if (entries.size() > kMaxOutputConfigEntries || out.size() < n) {
    return 0;
  }
  for (std::size_t i = 0; i < entries.size(); ++i) {
    store_be<std::uint16_t>(out, 4 * i, entries[i].xdi);
    store_be<std::uint16_t>(out, 4 * i + 2, entries[i].rate_hz);
  }
  return n;
}

std::size_t write_set_output_configuration(std::span<const OutputConfigEntry> entries,
                                           MutableByteSpan out) {
  std::array<std::uint8_t, kMaxOutputConfigEntries * 4> payload{};
  if (entries.size() > kMaxOutputConfigEntries) {
    return 0;
  }
  const std::size_t n = write_output_configuration_payload(entries, payload);
  return write_xbus_frame(kBusMaster, mid::kSetOutputConfiguration, {payload.data(), n}, out);
}

}  // namespace lins::xsens
