#include "tools/lins-sim/live_sink.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <stdexcept>

#include "drivers/xsens/xsens_device_configurator.hpp"

namespace lins::sim {
namespace {

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "used from a signal handler");

extern "C" void on_stop_signal(int /*sig*/) {
  g_stop.store(true, std::memory_order_relaxed);
}

bool stopping() {
  return g_stop.load(std::memory_order_relaxed);
}

TimeNs realtime_ns() {
  timespec ts{};
  ::clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<TimeNs>(ts.tv_sec) * kNsPerSec + ts.tv_nsec;
}

constexpr TimeNs kMaxWaitSlice = 20 * kNsPerMs;  ///< longest sleep between host-command checks
constexpr TimeNs kLateThreshold = kNsPerMs;
constexpr TimeNs kLinger = 500 * kNsPerMs;  ///< after the last event, before the line closes

}  // namespace

void LiveSink::install_stop_handlers() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

LiveSink::LiveSink(const LiveOptions& live, const SimOptions& options)
    : live_(live),
      aux_port_(live.aux_port != 0 ? live.aux_port : options.lidar_spec().aux_port),
      start_time_(options.start_time),
      absolute_(live.speed == 1.0 && options.start_time > realtime_ns()),
      device_(xsens::default_imu_outputs(static_cast<std::uint16_t>(options.imu_rate_hz))) {
  if (!(live_.speed > 0.0)) live_.speed = 1.0;
  udp_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (udp_ < 0) throw std::runtime_error(std::string("UDP socket: ") + std::strerror(errno));
  pty_master_ = ::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (pty_master_ < 0 || ::grantpt(pty_master_) != 0 || ::unlockpt(pty_master_) != 0) {
    throw std::runtime_error(std::string("pseudo-terminal: ") + std::strerror(errno));
  }
  const char* name = ::ptsname(pty_master_);
  if (name == nullptr) throw std::runtime_error("ptsname failed");
  pty_path_ = name;
  // Keep the slave open in raw mode so bytes pass unchanged and writes never fail with EIO.
  pty_slave_ = ::open(pty_path_.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (pty_slave_ < 0) throw std::runtime_error("cannot open " + pty_path_);
  termios tio{};
  ::tcgetattr(pty_slave_, &tio);
  ::cfmakeraw(&tio);
  ::tcsetattr(pty_slave_, TCSANOW, &tio);
  ::fcntl(pty_master_, F_SETFL, ::fcntl(pty_master_, F_GETFL) | O_NONBLOCK);
  player_ = std::thread([this] { play(); });
}

LiveSink::~LiveSink() {
  abort_.store(true);
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    producer_done_ = true;
    queue_.clear();
  }
  if (player_.joinable()) player_.join();
  if (udp_ >= 0) ::close(udp_);
  if (pty_slave_ >= 0) ::close(pty_slave_);
  if (pty_master_ >= 0) ::close(pty_master_);
}

void LiveSink::push(Event&& e) {
  std::unique_lock<std::mutex> lock(mutex_);
  not_full_.wait(lock, [this] {
    return queue_.size() < live_.max_queued || stopping() || player_done_.load();
  });
  if (stopping()) throw std::runtime_error("interrupted");
  queue_.push_back(std::move(e));
}

void LiveSink::on_datagram(const Datagram& d) {
  push(Event(d));
}

void LiveSink::on_imu(const ImuFrame& f) {
  push(Event(f));
}

LiveStats LiveSink::finish() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    producer_done_ = true;
  }
  if (player_.joinable()) player_.join();
  return stats_;
}

bool LiveSink::pop(Event& e) {
  for (;;) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!queue_.empty()) {
        e = std::move(queue_.front());
        queue_.pop_front();
        not_full_.notify_one();
        return true;
      }
      if (producer_done_ || stopping() || abort_.load()) return false;
    }
    wait_until(realtime_ns() + kMaxWaitSlice / 4);  // the simulation is behind: keep serving
  }
}

void LiveSink::play() {
  Event e;
  while (!stopping() && pop(e)) {
    if (const auto* d = std::get_if<Datagram>(&e)) {
      send(*d);
    } else {
      send(std::get<ImuFrame>(e));
    }
  }
  // Keep the pseudo-terminal open a moment: closing it hangs the line up, and bytes the
  // daemon has not read yet would be lost with it.
  if (!stopping() && !abort_.load()) wait_until(realtime_ns() + kLinger);
  stats_.device = device_.stats();
  player_done_.store(true);
  not_full_.notify_all();
}

TimeNs LiveSink::due_time(TimeNs t) {
  if (absolute_) return t;
  if (!anchored_) {
    anchored_ = true;
    wall_anchor_ = realtime_ns();
    data_anchor_ = t;
  }
  return wall_anchor_ +
         static_cast<TimeNs>(static_cast<double>(t - data_anchor_) / live_.speed);
}

void LiveSink::wait_until(TimeNs due) {
  for (;;) {
    serve_host();
    const TimeNs now = realtime_ns();
    if (now >= due || stopping() || abort_.load(std::memory_order_relaxed)) return;
    const TimeNs slice = std::min(due - now, kMaxWaitSlice);
    timespec ts{static_cast<time_t>(slice / kNsPerSec), static_cast<long>(slice % kNsPerSec)};
    pollfd p{pty_master_, POLLIN, 0};
    (void)::ppoll(&p, 1, &ts, nullptr);
  }
}

void LiveSink::serve_host() {
  std::array<std::uint8_t, 512> buf{};
  for (;;) {
    const ssize_t n = ::read(pty_master_, buf.data(), buf.size());
    if (n <= 0) break;
    device_.on_host_bytes(ByteSpan(buf.data(), static_cast<std::size_t>(n)));
  }
  const ByteSpan reply = device_.take_output();
  if (!reply.empty()) (void)::write(pty_master_, reply.data(), reply.size());
}

void LiveSink::note_lateness(TimeNs due) {
  const TimeNs late = realtime_ns() - due;
  stats_.max_lateness = std::max(stats_.max_lateness, late);
  if (late > kLateThreshold) ++stats_.late_events;
}

void LiveSink::send(const Datagram& d) {
  const TimeNs due = due_time(d.receive_time);
  wait_until(due);
  note_lateness(due);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  to.sin_port = htons(d.is_data ? live_.data_port : aux_port_);
  const ssize_t n = ::sendto(udp_, d.bytes.data(), d.size, 0,
                             reinterpret_cast<const sockaddr*>(&to), sizeof to);
  if (n == static_cast<ssize_t>(d.size)) {
    ++stats_.datagrams_sent;
    if (live_.record != nullptr) live_.record->on_datagram(d);
  } else {
    ++stats_.datagram_errors;
  }
}

void LiveSink::send(const ImuFrame& f) {
  if (f.dropped) {  // an injected IMU gap: the ground truth is still recorded
    if (live_.record != nullptr) live_.record->on_imu(f);
    return;
  }
  const TimeNs due = due_time(f.receive_time);
  wait_until(due);
  note_lateness(due);
  bool sent = false;
  if (!device_.measuring()) {
    ++stats_.imu_frames_withheld;
  } else if (::write(pty_master_, f.bytes.data(), f.size) == static_cast<ssize_t>(f.size)) {
    ++stats_.imu_frames_sent;
    sent = true;
  } else {
    ++stats_.imu_frames_short;
  }
  if (live_.record == nullptr) return;
  if (sent) {
    live_.record->on_imu(f);
  } else {
    ImuFrame not_sent = f;
    not_sent.dropped = true;
    live_.record->on_imu(not_sent);
  }
}

}  // namespace lins::sim
