// --live playback: sends each lidar datagram to 127.0.0.1 over UDP and writes each IMU frame
// into a pseudo-terminal (raw mode) at its receive time, so the daemon runs against the
// simulator as against real sensors. The simulation (the caller's thread) runs ahead into a
// bounded queue; a player thread sends at the due times on CLOCK_REALTIME and meanwhile answers
// the host's Xbus commands like an MTi (MtiEmulator; no MTData2 while in config mode).
// When the data starts in the future (the default live start time), due time = data time, so
// the GPS-locked sensor stamps are real UTC; otherwise playback starts at once.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <variant>

#include "tools/lins-sim/mti_emulator.hpp"
#include "tools/lins-sim/simulator.hpp"

namespace lins::sim {

struct LiveOptions {
  std::uint16_t data_port = 2368;
  std::uint16_t aux_port = 0;  ///< 0: the model's own (8308 / DIFOP 7788)
  double speed = 1.0;          ///< playback speed factor
  /// Receives what went on the wire, in order (IMU frames withheld in config mode or not
  /// written whole arrive as dropped), e.g. a FileSink for --out. Player thread only.
  SimSink* record = nullptr;
  std::size_t max_queued = 32768;  ///< events the simulation may run ahead (~28 s of VLP-16)
};

struct LiveStats {
  std::uint64_t datagrams_sent = 0;
  std::uint64_t datagram_errors = 0;
  std::uint64_t imu_frames_sent = 0;
  std::uint64_t imu_frames_withheld = 0;  ///< device in config mode
  std::uint64_t imu_frames_short = 0;     ///< the pseudo-terminal took only part of the frame
  std::uint64_t late_events = 0;          ///< sent more than 1 ms after the due time
  TimeNs max_lateness = 0;
  MtiEmulatorStats device;
};

class LiveSink final : public SimSink {
 public:
  /// Opens the UDP socket and the pseudo-terminal and starts the player; throws
  /// std::runtime_error on failure.
  LiveSink(const LiveOptions& live, const SimOptions& options);
  ~LiveSink() override;
  LiveSink(const LiveSink&) = delete;
  LiveSink& operator=(const LiveSink&) = delete;

  /// Queue one event (simulation thread); blocks while the queue is full. Throws
  /// std::runtime_error("interrupted") once SIGINT / SIGTERM arrived.
  void on_datagram(const Datagram& d) override;
  void on_imu(const ImuFrame& frame) override;
  /// Waits until everything queued has been played (or a stop signal); returns the counters.
  LiveStats finish();

  /// The slave side to open as the IMU serial device.
  [[nodiscard]] const std::string& pty_path() const noexcept { return pty_path_; }
  /// SIGINT / SIGTERM end the playback (and make on_* throw).
  static void install_stop_handlers();

 private:
  using Event = std::variant<Datagram, ImuFrame>;

  void push(Event&& e);
  void play();
  [[nodiscard]] bool pop(Event& e);
  void wait_until(TimeNs due);
  void serve_host();
  [[nodiscard]] TimeNs due_time(TimeNs t);
  void send(const Datagram& d);
  void send(const ImuFrame& f);
  void note_lateness(TimeNs due);

  LiveOptions live_;
  std::uint16_t aux_port_;
  TimeNs start_time_;
  bool absolute_;         ///< due time = data time (the data starts in the future at speed 1)
  bool anchored_ = false; ///< relative pacing: anchor set at the first event
  TimeNs wall_anchor_ = 0;
  TimeNs data_anchor_ = 0;
  int udp_ = -1;
  int pty_master_ = -1;
  int pty_slave_ = -1;
  std::string pty_path_;
  MtiEmulator device_;
  LiveStats stats_;  // player thread until finish() joined it

  std::mutex mutex_;
  std::condition_variable not_full_;
  std::deque<Event> queue_;
  bool producer_done_ = false;
  std::atomic<bool> player_done_{false};
  std::atomic<bool> abort_{false};  ///< destructor: stop waiting
  std::thread player_;
};

}  // namespace lins::sim
