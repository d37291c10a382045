// The device end of `lins-sim --live`'s IMU link: answers the host's Xbus commands the way an
// MTi does (wire-formats.md §3.3-3.5), so linsd's configurator (GoToConfig ->
// SetOutputConfiguration -> GoToMeasurement) runs against the simulator as against the sensor.
// While in config mode the device measures nothing: the caller withholds the MTData2 frames.
// Pure state machine: host bytes in, reply bytes out; no I/O, no clocks.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "drivers/xsens/xbus_framer.hpp"
#include "drivers/xsens/xbus_messages.hpp"
#include "lins/common/bytes.hpp"

namespace lins::sim {

struct MtiEmulatorStats {
  std::uint64_t commands = 0;       ///< frames received from the host
  std::uint64_t to_config = 0;      ///< GoToConfig handled
  std::uint64_t to_measurement = 0; ///< GoToMeasurement handled
  std::uint64_t errors_sent = 0;    ///< Error 0x42 replies (unknown / invalid in this state)
  std::uint64_t output_config_mismatches = 0;  ///< SetOutputConfiguration unlike the stream
};

class MtiEmulator {
 public:
  /// `streamed` is what the simulated frames carry; a SetOutputConfiguration is acknowledged
  /// with the requested list (as the device applies it) and counted when it differs.
  explicit MtiEmulator(const xsens::OutputConfiguration& streamed);

  /// Bytes written by the host; the replies are appended to the output (take_output()).
  void on_host_bytes(ByteSpan bytes) noexcept;
  /// Reply bytes to send to the host now (then consumed); valid until the next call.
  [[nodiscard]] ByteSpan take_output() noexcept;

  /// False in config mode: MTData2 frames are not sent.
  [[nodiscard]] bool measuring() const noexcept { return measuring_; }
  [[nodiscard]] const MtiEmulatorStats& stats() const noexcept { return stats_; }
  [[nodiscard]] const xsens::OutputConfiguration& output_configuration() const noexcept {
    return config_;
  }

 private:
  void on_frame(const xsens::XbusFrame& f) noexcept;
  void on_set_output_configuration(ByteSpan payload) noexcept;
  void reply(std::uint8_t mid, ByteSpan payload = {}) noexcept;
  void error(std::uint8_t code) noexcept;

  xsens::XbusFramer framer_;
  xsens::OutputConfiguration streamed_;
  xsens::OutputConfiguration config_;
  bool measuring_ = true;  ///< an MTi powers up into measurement mode
  MtiEmulatorStats stats_;
  std::array<std::uint8_t, 1024> out_{};
  std::size_t out_len_ = 0;
};

}  // namespace lins::sim
