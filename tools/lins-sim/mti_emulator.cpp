#include "tools/lins-sim/mti_emulator.hpp"

#include <algorithm>
#include <string_view>

#include "drivers/xsens/xbus_writer.hpp"

namespace lins::sim {
namespace {

namespace mid = xsens::mid;

constexpr std::uint8_t kErrorInvalidMessage = 4;  ///< Error 0x42 code: not valid now / unknown
constexpr std::array<std::uint8_t, 4> kDeviceId{0x03, 0x78, 0x0A, 0x21};  ///< MTi-G-710 class
constexpr std::array<std::uint8_t, 3> kFirmware{1, 8, 2};
constexpr std::string_view kProductCode = "MTi-G-710-2A8G4";

/// The same (XDI, rate) entries in any order.
bool same_outputs(const xsens::OutputConfiguration& a, const xsens::OutputConfiguration& b) {
  const auto in_b = [&b](const xsens::OutputConfigEntry& e) {
    return std::find(b.view().begin(), b.view().end(), e) != b.view().end();
  };
  return a.count == b.count && std::all_of(a.view().begin(), a.view().end(), in_b);
}

}  // namespace

MtiEmulator::MtiEmulator(const xsens::OutputConfiguration& streamed)
    : streamed_(streamed), config_(streamed) {}

void MtiEmulator::on_host_bytes(ByteSpan bytes) noexcept {
  framer_.push(bytes, [this](const xsens::XbusFrame& f) { on_frame(f); });
}

ByteSpan MtiEmulator::take_output() noexcept {
  const ByteSpan s(out_.data(), out_len_);
  out_len_ = 0;
  return s;
}

void MtiEmulator::reply(std::uint8_t message_id, ByteSpan payload) noexcept {
  out_len_ += xsens::write_xbus_frame(xsens::kBusMaster, message_id, payload,
                                      MutableByteSpan(out_).subspan(out_len_));
}

void MtiEmulator::error(std::uint8_t code) noexcept {
  ++stats_.errors_sent;
  const std::array<std::uint8_t, 1> payload{code};
  reply(mid::kError, payload);
}

void MtiEmulator::on_frame(const xsens::XbusFrame& f) noexcept {
  ++stats_.commands;
  switch (f.mid) {
    case mid::kGoToConfig:
      measuring_ = false;
      ++stats_.to_config;
      reply(xsens::ack_mid(f.mid));
      return;
    case mid::kGoToMeasurement:
      measuring_ = true;
      ++stats_.to_measurement;
      reply(xsens::ack_mid(f.mid));
      return;
    case mid::kSetOutputConfiguration:
      on_set_output_configuration(f.payload);
      return;
    case mid::kReqDid:
      reply(mid::kDeviceId, kDeviceId);
      return;
    case mid::kReqFwRev:
      reply(mid::kFirmwareRev, kFirmware);
      return;
    case mid::kReqProductCode:
      reply(mid::kProductCode,
            ByteSpan(reinterpret_cast<const std::uint8_t*>(kProductCode.data()),
                     kProductCode.size()));
      return;
    case mid::kWakeUpAck:
      return;  // the host's answer to a WakeUp (never sent by this device): no reply
    default:
      error(kErrorInvalidMessage);
      return;
  }
}

void MtiEmulator::on_set_output_configuration(ByteSpan payload) noexcept {
  std::array<std::uint8_t, 4 * xsens::kMaxOutputConfigEntries> ack{};
  if (!payload.empty()) {  // an empty payload only requests the current list
    const auto requested = xsens::decode_output_configuration(payload);
    if (measuring_ || !requested || requested->count == 0) {
      error(kErrorInvalidMessage);  // only valid in config mode, with a well-formed list
      return;
    }
    config_ = *requested;
    if (!same_outputs(config_, streamed_)) ++stats_.output_config_mismatches;
  }
  const std::size_t n = xsens::write_output_configuration_payload(config_.view(), ack);
  reply(xsens::ack_mid(mid::kSetOutputConfiguration), ByteSpan(ack.data(), n));
}

}  // namespace lins::sim
