#include "drivers/xsens/xsens_device_configurator.hpp"

#include <algorithm>
#include <cstdio>

#include "drivers/xsens/xbus_writer.hpp"

namespace lins::xsens {

OutputConfiguration default_imu_outputs(std::uint16_t rate_hz, NumberFormat format) {
  OutputConfiguration c;
  const std::array<OutputConfigEntry, 6> list{{
      {xdi::kPacketCounter, kRateEveryPacket},
      {xdi::kSampleTimeFine, kRateEveryPacket},
      {xdi::kUtcTime, kRateEveryPacket},
      {make_xdi(xdi::kAcceleration, format), rate_hz},
      {make_xdi(xdi::kRateOfTurn, format), rate_hz},
      {xdi::kStatusWord, kRateEveryPacket},
  }};
  for (const auto& e : list) {
    c.entries[c.count++] = e;
  }
  return c;
}

MtiConfigurator::MtiConfigurator(const MtiConfiguratorSettings& settings) : settings_(settings) {
  if (settings_.max_attempts == 0) {
    settings_.max_attempts = 1;
  }
}

bool MtiConfigurator::waiting() const noexcept {
  return state_ == ConfiguratorState::kWaitConfigAck ||
         state_ == ConfiguratorState::kWaitOutputConfigAck ||
         state_ == ConfiguratorState::kWaitMeasurementAck;
}

void MtiConfigurator::start(TimeNs now) noexcept {
  failure_ = ConfiguratorFailure::kNone;
  reason_len_ = 0;
  rates_adjusted_ = false;
  applied_ = {};
  if (settings_.outputs.count == 0 || settings_.outputs.count > kMaxOutputConfigEntries) {
    fail(ConfiguratorFailure::kBadSettings, "output list has %u entries (1..32 allowed)",
         settings_.outputs.count);
    return;
  }
  advance(ConfiguratorState::kWaitConfigAck, now);
}

ByteSpan MtiConfigurator::take_output() noexcept {
  const ByteSpan s(out_.data(), out_len_);
  out_len_ = 0;
  return s;
}

void MtiConfigurator::append(std::size_t (*writer)(MutableByteSpan)) noexcept {
  out_len_ += writer(MutableByteSpan(out_).subspan(out_len_));
}

void MtiConfigurator::advance(ConfiguratorState next, TimeNs now) noexcept {
  state_ = next;
  attempts_ = 0;
  if (waiting()) {
    send_step(now);
  }
}

void MtiConfigurator::send_step(TimeNs now) noexcept {
  switch (state_) {
    case ConfiguratorState::kWaitConfigAck:
      append(write_go_to_config);
      break;
    case ConfiguratorState::kWaitOutputConfigAck:
      out_len_ += write_set_output_configuration(settings_.outputs.view(),
                                                 MutableByteSpan(out_).subspan(out_len_));
      break;
    case ConfiguratorState::kWaitMeasurementAck:
      append(write_go_to_measurement);
      break;
    default:
      return;
  }
  ++attempts_;
  ++commands_sent_;
  last_attempt_error_ = false;
  deadline_ = now + settings_.reply_timeout;
}

std::uint8_t MtiConfigurator::expected_reply_mid() const noexcept {
  switch (state_) {
    case ConfiguratorState::kWaitConfigAck:
      return ack_mid(mid::kGoToConfig);
    case ConfiguratorState::kWaitOutputConfigAck:
      return ack_mid(mid::kSetOutputConfiguration);
    case ConfiguratorState::kWaitMeasurementAck:
      return ack_mid(mid::kGoToMeasurement);
    default:
      return 0;
  }
}

const char* MtiConfigurator::step_name() const noexcept {
  switch (state_) {
    case ConfiguratorState::kWaitConfigAck:
      return "GoToConfig";
    case ConfiguratorState::kWaitOutputConfigAck:
      return "SetOutputConfiguration";
    case ConfiguratorState::kWaitMeasurementAck:
      return "GoToMeasurement";
    default:
      return "idle";
  }
}

void MtiConfigurator::fail(ConfiguratorFailure why, const char* fmt, unsigned a,
                           unsigned b) noexcept {
  state_ = ConfiguratorState::kFailed;
  failure_ = why;
  const int n = std::snprintf(reason_.data(), reason_.size(), fmt, a, b);
  reason_len_ = n < 0 ? 0 : std::min<std::size_t>(static_cast<std::size_t>(n), reason_.size() - 1);
}

void MtiConfigurator::retry_or_fail(TimeNs now, ConfiguratorFailure why) noexcept {
  if (attempts_ < settings_.max_attempts) {
    send_step(now);
    return;
  }
  char text[96];
  if (why == ConfiguratorFailure::kDeviceError) {
    std::snprintf(text, sizeof text, "%s: device Error %%u (%s) after %%u attempts", step_name(),
                  xbus_error_text(last_error_code_).data());
    fail(why, text, last_error_code_, attempts_);
  } else {
    std::snprintf(text, sizeof text, "%s: no reply (MID 0x%%02X) after %%u attempts", step_name());
    fail(why, text, expected_reply_mid(), attempts_);
  }
}

void MtiConfigurator::on_time(TimeNs now) noexcept {
  if (waiting() && now >= deadline_) {
    retry_or_fail(now, last_attempt_error_ ? ConfiguratorFailure::kDeviceError
                                           : ConfiguratorFailure::kTimeout);
  }
}

void MtiConfigurator::on_output_config_ack(ByteSpan payload, TimeNs now) noexcept {
  const auto ack = decode_output_configuration(payload);
  if (!ack) {
    fail(ConfiguratorFailure::kMalformedReply,
         "OutputConfiguration ack of %u bytes does not decode (%u entries max)",
         static_cast<unsigned>(payload.size()), static_cast<unsigned>(kMaxOutputConfigEntries));
    return;
  }
  applied_ = *ack;
  for (const OutputConfigEntry& want : settings_.outputs.view()) {
    bool found = false;
    for (const OutputConfigEntry& got : applied_.view()) {
      if (got.xdi == want.xdi) {
        found = true;
        rates_adjusted_ = rates_adjusted_ || got.rate_hz != want.rate_hz;
      }
    }
    if (!found) {
      fail(ConfiguratorFailure::kConfigurationMismatch,
           "device did not apply XDI 0x%04X (ack lists %u entries)", want.xdi, applied_.count);
      return;
    }
  }
  advance(ConfiguratorState::kWaitMeasurementAck, now);
}

void MtiConfigurator::on_frame(const XbusFrame& frame, TimeNs now) noexcept {
  if (frame.mid == mid::kWakeUp && settings_.acknowledge_wake_up &&
      state_ != ConfiguratorState::kFailed && state_ != ConfiguratorState::kIdle) {
    append(write_wake_up_ack);
    if (++restarts_ > settings_.max_wake_up_restarts) {
      fail(ConfiguratorFailure::kTooManyRestarts, "device sent WakeUp %u times", restarts_);
      return;
    }
    advance(ConfiguratorState::kWaitConfigAck, now);
    return;
  }
  if (!waiting()) {
    return;
  }
  if (frame.mid == mid::kError) {
    const auto e = decode_error_message(frame.payload);
    last_error_code_ = e ? e->code : 0;
    last_attempt_error_ = true;
    retry_or_fail(now, ConfiguratorFailure::kDeviceError);
    return;
  }
  if (frame.mid != expected_reply_mid()) {
    return;  // MTData2 still streaming, other replies: not ours
  }
  switch (state_) {
    case ConfiguratorState::kWaitConfigAck:
      advance(ConfiguratorState::kWaitOutputConfigAck, now);
      break;
    case ConfiguratorState::kWaitOutputConfigAck:
      on_output_config_ack(frame.payload, now);
      break;
    default:
      advance(ConfiguratorState::kDone, now);
      break;
  }
}

}  // namespace lins::xsens
