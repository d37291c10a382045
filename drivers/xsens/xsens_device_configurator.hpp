// MtiConfigurator: the pure state machine that configures an MTi (wire-formats.md §3.3-3.5):
//   GoToConfig -> (GoToConfigAck) -> SetOutputConfiguration -> (OutputConfiguration ack, checked
//   against the request) -> GoToMeasurement -> (GoToMeasurementAck) -> done.
// It only produces bytes to send and consumes received frames; time is passed in (no clocks).
// Error 0x42 replies and reply timeouts resend the step, up to max_attempts; then it fails with
// a reason. A WakeUp (device restart) is answered with WakeUpAck and the sequence restarts.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "drivers/xsens/xbus_constants.hpp"
#include "drivers/xsens/xbus_framer.hpp"
#include "drivers/xsens/xbus_messages.hpp"
#include "lins/common/bytes.hpp"
#include "lins/common/time.hpp"

namespace lins::xsens {

/// PacketCounter, SampleTimeFine, UtcTime and StatusWord every packet; Acceleration and
/// RateOfTurn at `rate_hz` in `format`.
[[nodiscard]] OutputConfiguration default_imu_outputs(std::uint16_t rate_hz,
                                                      NumberFormat format = NumberFormat::kFloat32);

struct MtiConfiguratorSettings {
  OutputConfiguration outputs = default_imu_outputs(400);
  TimeNs reply_timeout = 500 * kNsPerMs;  ///< per attempt
  std::uint8_t max_attempts = 3;          ///< per step
  bool acknowledge_wake_up = true;        ///< answer WakeUp with WakeUpAck and restart
  std::uint8_t max_wake_up_restarts = 3;
};

enum class ConfiguratorState : std::uint8_t {
  kIdle,
  kWaitConfigAck,
  kWaitOutputConfigAck,
  kWaitMeasurementAck,
  kDone,
  kFailed,
};

enum class ConfiguratorFailure : std::uint8_t {
  kNone,
  kTimeout,                ///< no reply after max_attempts
  kDeviceError,            ///< Error 0x42 on every attempt
  kConfigurationMismatch,  ///< the acknowledged output list lacks a requested XDI
  kMalformedReply,         ///< OutputConfiguration ack that does not decode
  kTooManyRestarts,        ///< the device kept sending WakeUp
  kBadSettings,            ///< empty or oversized output list
};

class MtiConfigurator {
 public:
  explicit MtiConfigurator(const MtiConfiguratorSettings& settings);

  /// Starts (or restarts) the sequence at `now`; the first command is then in take_output().
  void start(TimeNs now) noexcept;
  /// Feeds one frame received from the device.
  void on_frame(const XbusFrame& frame, TimeNs now) noexcept;
  /// Advances time: resends a step whose reply is overdue, or fails.
  void on_time(TimeNs now) noexcept;
  /// Bytes to write to the device now (then consumed); valid until the next call.
  [[nodiscard]] ByteSpan take_output() noexcept;

  [[nodiscard]] ConfiguratorState state() const noexcept { return state_; }
  [[nodiscard]] bool done() const noexcept { return state_ == ConfiguratorState::kDone; }
  [[nodiscard]] bool failed() const noexcept { return state_ == ConfiguratorState::kFailed; }
  [[nodiscard]] ConfiguratorFailure failure() const noexcept { return failure_; }
  /// Human-readable reason of the failure (empty while not failed).
  [[nodiscard]] std::string_view failure_reason() const noexcept {
    return {reason_.data(), reason_len_};
  }
  /// The output list the device acknowledged (valid once past kWaitOutputConfigAck).
  [[nodiscard]] const OutputConfiguration& applied() const noexcept { return applied_; }
  /// True when the device changed a requested rate (e.g. rounded it).
  [[nodiscard]] bool rates_adjusted() const noexcept { return rates_adjusted_; }
  [[nodiscard]] std::uint8_t last_error_code() const noexcept { return last_error_code_; }
  [[nodiscard]] std::uint32_t commands_sent() const noexcept { return commands_sent_; }
  /// When on_time() next needs to be called (0 when nothing is pending).
  [[nodiscard]] TimeNs deadline() const noexcept { return waiting() ? deadline_ : 0; }

 private:
  [[nodiscard]] bool waiting() const noexcept;
  void send_step(TimeNs now) noexcept;
  void retry_or_fail(TimeNs now, ConfiguratorFailure why) noexcept;
  void advance(ConfiguratorState next, TimeNs now) noexcept;
  void on_output_config_ack(ByteSpan payload, TimeNs now) noexcept;
  void fail(ConfiguratorFailure why, const char* fmt, unsigned a = 0, unsigned b = 0) noexcept;
  void append(std::size_t (*writer)(MutableByteSpan)) noexcept;
  [[nodiscard]] std::uint8_t expected_reply_mid() const noexcept;
  [[nodiscard]] const char* step_name() const noexcept;

  MtiConfiguratorSettings settings_;
  ConfiguratorState state_ = ConfiguratorState::kIdle;
  ConfiguratorFailure failure_ = ConfiguratorFailure::kNone;
  std::uint8_t attempts_ = 0;
  std::uint8_t restarts_ = 0;
  std::uint8_t last_error_code_ = 0;
  bool last_attempt_error_ = false;
  TimeNs deadline_ = 0;
  OutputConfiguration applied_{};
  bool rates_adjusted_ = false;
  std::uint32_t commands_sent_ = 0;
  std::array<std::uint8_t, 256> out_{};
  std::size_t out_len_ = 0;
  std::array<char, 160> reason_{};
  std::size_t reason_len_ = 0;
};

}  // namespace lins::xsens
