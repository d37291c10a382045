// A serial IMU for the live daemon tests: a pseudo-terminal the test writes MTData2 frames into
// (counter, SampleTimeFine, acceleration, rate of turn), that can be unplugged (both ends closed:
// the daemon's reads fail as on a USB adapter pulled out) and plugged in again (a new
// pseudo-terminal; point the daemon's device symlink at path() to bring it back), or that only
// acknowledges the daemon's configuration commands.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace lins::reliability {

class FakeImu {
 public:
  FakeImu() { plug(); }
  ~FakeImu() { unplug(); }
  FakeImu(const FakeImu&) = delete;
  FakeImu& operator=(const FakeImu&) = delete;

  /// The slave device (/dev/pts/N); empty when no pseudo-terminal could be opened.
  [[nodiscard]] const std::string& path() const { return path_; }
  /// 100 Hz frames for `d` of wall time (the sample clock continues across unplugs).
  void stream(std::chrono::steady_clock::duration d);
  /// For `d` of wall time: answers the host's Xbus commands like an MTi (lins-sim's
  /// MtiEmulator: GoToConfig, SetOutputConfiguration, GoToMeasurement acknowledged) and sends
  /// no data: a device that acknowledges its configuration and then stays silent.
  /// Returns the commands answered.
  std::uint64_t acknowledge_only(std::chrono::steady_clock::duration d);
  /// Closes both ends: the device is gone.
  void unplug();
  /// A new pseudo-terminal (after unplug()); false when none could be opened.
  bool plug();

 private:
  int master_ = -1;
  int slave_ = -1;
  std::string path_;
  std::uint16_t counter_ = 0;
  std::uint32_t fine_ = 0;
};

}  // namespace lins::reliability
