// Writing Xbus frames, MTData2 payloads and the host commands (wire-formats.md §3.2, §3.5-3.7).
// Used by the device configurator, the simulator and the tests. No allocation.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "drivers/xsens/xbus_constants.hpp"
#include "lins/common/bytes.hpp"
#include "lins/common/time.hpp"

namespace lins::xsens {

/// Size of the frame that carries `payload_size` data bytes (standard form up to 254 bytes,
/// extended form from 255).
[[nodiscard]] constexpr std::size_t xbus_frame_size(std::size_t payload_size) noexcept {
  return payload_size +
         (payload_size <= kMaxStandardPayload ? kStandardHeaderSize : kExtendedHeaderSize) +
         kChecksumSize;
}

/// Writes PRE BID MID LEN [EXTLEN] DATA CS into `out`; returns the bytes written, or 0 when
/// `out` is too small or the payload exceeds 65535 bytes.
std::size_t write_xbus_frame(std::uint8_t bid, std::uint8_t mid, ByteSpan payload,
                             MutableByteSpan out);

/// Builds an MTData2 payload: packets of XDI (u16 BE), size (u8), data. Every add_* returns
/// false (and leaves the payload unchanged) when the packet does not fit.
class MtData2Builder {
 public:
  static constexpr std::size_t kCapacity = 2048;

  void clear() noexcept { size_ = 0; }
  bool add_u8(std::uint16_t xdi, std::uint8_t v) noexcept;
  bool add_u16(std::uint16_t xdi, std::uint16_t v) noexcept;
  bool add_u32(std::uint16_t xdi, std::uint32_t v) noexcept;
  bool add_u64(std::uint16_t xdi, std::uint64_t v) noexcept;
  bool add_utc_time(std::uint16_t xdi, const UtcTimeFields& t) noexcept;
  bool add_utc_time(const UtcTimeFields& t) noexcept { return add_utc_time(xdi::kUtcTime, t); }
  /// UtcTime packet of a UNIX time in ns (t >= 0) with the given validity flags.
  bool add_utc_time(TimeNs unix_time, std::uint8_t flags) noexcept;
  /// n values in the number format of the XDI's low bits (float32/fp12.20/fp16.32/float64).
  bool add_values(std::uint16_t xdi, std::span<const double> values) noexcept;
  bool add_scalar(std::uint16_t xdi, double v) noexcept { return add_values(xdi, {&v, 1}); }
  bool add_vec3(std::uint16_t xdi, double x, double y, double z) noexcept;
  bool add_quaternion(std::uint16_t xdi, double w, double x, double y, double z) noexcept;
  /// A packet with the given raw data bytes (any XDI; at most 255 bytes).
  bool add_raw(std::uint16_t xdi, ByteSpan data) noexcept;

  [[nodiscard]] ByteSpan payload() const noexcept { return {buf_.data(), size_}; }
  /// Writes the MTData2 frame (MID 0x36) into `out`; returns bytes written or 0.
  std::size_t write_frame(MutableByteSpan out, std::uint8_t bid = kBusMaster) const {
    return write_xbus_frame(bid, mid::kMtData2, payload(), out);
  }

 private:
  /// Reserves a packet header + `n` data bytes; returns the data offset or kNoSpace.
  std::size_t begin_packet(std::uint16_t xdi, std::size_t n) noexcept;
  static constexpr std::size_t kNoSpace = static_cast<std::size_t>(-1);

  std::array<std::uint8_t, kCapacity> buf_{};
  std::size_t size_ = 0;
};

// ---- Host commands (frames to the device, BID 0xFF). Each returns the bytes written or 0. ----
std::size_t write_go_to_config(MutableByteSpan out);
std::size_t write_go_to_measurement(MutableByteSpan out);
std::size_t write_req_did(MutableByteSpan out);
std::size_t write_req_fw_rev(MutableByteSpan out);
std::size_t write_req_product_code(MutableByteSpan out);
std::size_t write_req_output_configuration(MutableByteSpan out);
std::size_t write_wake_up_ack(MutableByteSpan out);
/// SetOutputConfiguration (0xC0) with up to 32 (XDI, rate) entries; 0 when more are given.
std::size_t write_set_output_configuration(std::span<const OutputConfigEntry> entries,
                                           MutableByteSpan out);
/// The payload of a SetOutputConfiguration / OutputConfiguration message (4 bytes per entry);
/// returns bytes written or 0.
std::size_t write_output_configuration_payload(std::span<const OutputConfigEntry> entries,
                                               MutableByteSpan out);

}  // namespace lins::xsens
