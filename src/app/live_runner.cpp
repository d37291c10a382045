#include "live_runner.hpp"

#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <thread>

#include "atomic_file.hpp"
#include "drivers/xsens/xsens_device_configurator.hpp"
#include "lins/common/steady_clock.hpp"
#include "lins/io/serial_source.hpp"
#include "lins/io/udp_source.hpp"
#include "lins/pipeline/sd_notify.hpp"
#include "threaded_pipeline.hpp"

namespace lins::app {
namespace {

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "used from a signal handler");

std::atomic<int> g_stop_signal{0};  ///< the signal that asked for the stop (for the log)

extern "C" void on_stop_signal(int sig) {
  g_stop_signal.store(sig, std::memory_order_relaxed);
  g_stop.store(true, std::memory_order_release);
}

std::atomic<bool> g_save{false};  ///< SIGUSR1: save the map now (the mapping thread does it)

extern "C" void on_save_signal(int /*sig*/) {
  g_save.store(true, std::memory_order_release);
}

io::UdpSourceOptions udp_options(const LidarConfig& l, std::uint16_t port) {
  io::UdpSourceOptions u;
  u.bind_address = l.bind_address;
  u.port = port;
  if (!l.sensor_address.empty()) u.accept_src_ip = io::parse_ipv4(l.sensor_address);
  u.receive_buffer_bytes = l.receive_buffer_bytes;
  return u;
}

/// The serial port with the Xsens configurator (GoToConfig, SetOutputConfiguration,
/// GoToMeasurement) in front: each time the port (re)opens the device is configured; replies
/// come from the bytes read, commands go out through the port, and reply timeouts advance on
/// every read, also when nothing arrives (a device in config mode sends no data).
class ConfiguredSerial final : public io::Source {
 public:
  ConfiguredSerial(const ImuConfig& imu, io::SerialSource& serial)
      : serial_(serial), enabled_(imu.configure_device), configurator_(settings(imu)) {}

  io::ReadStatus read(io::SourceRecord& out, std::chrono::milliseconds timeout) override {
    const io::ReadStatus st = serial_.read(out, timeout);
    if (!enabled_) return st;
    const bool open = serial_.is_open();
    if (open && !was_open_) {
      framer_.reset();
      configurator_.start(steady_ns());
      spdlog::info("xsens: configuring the device on {}", serial_.name());
      reported_ = false;
    }
    was_open_ = open;
    if (!open || reported_) return st;
    if (st == io::ReadStatus::kOk) {
      framer_.push(out.data,
                   [this](const xsens::XbusFrame& f) { configurator_.on_frame(f, steady_ns()); });
    }
    configurator_.on_time(steady_ns());
    const ByteSpan cmd = configurator_.take_output();
    if (!cmd.empty() && !serial_.write(cmd)) spdlog::warn("xsens: cannot write to the device");
    if (configurator_.done()) {
      spdlog::info("xsens: device configured ({} commands)", configurator_.commands_sent());
      reported_ = true;
    } else if (configurator_.failed()) {
      spdlog::warn("xsens: configuration failed: {}; using the device's current outputs",
                   configurator_.failure_reason());
      reported_ = true;
    }
    return st;
  }
  [[nodiscard]] std::string_view name() const override { return serial_.name(); }
  [[nodiscard]] const io::SourceStats& stats() const override { return serial_.stats(); }

 private:
  static xsens::MtiConfiguratorSettings settings(const ImuConfig& imu) {
    xsens::MtiConfiguratorSettings s;
    s.outputs = xsens::default_imu_outputs(static_cast<std::uint16_t>(imu.rate_hz));
    return s;
  }

  io::SerialSource& serial_;
  bool enabled_;
  bool was_open_ = false;
  bool reported_ = false;  ///< done or failed for this connection
  xsens::MtiConfigurator configurator_;
  xsens::XbusFramer framer_;  // a second framer: replies are parsed apart from the sample path
};

/// Writes the map next to `path` and renames it over `path`, so a crash while writing never
/// leaves a truncated map behind. False (logged) on failure.
bool save_map(const EstimationChain& chain, const std::filesystem::path& path) {
  const std::filesystem::path tmp = staging_path(path);
  try {
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
    const auto n = chain.mapper().save_map(tmp);
    commit_staged(tmp, path);
    spdlog::info("linsd: saved {} map points to {}", n, path.string());
    return true;
  } catch (const std::exception& e) {
    spdlog::error("linsd: saving the map failed: {}", e.what());
    return false;
  }
}

/// The run's counters as `path` (written to NAME.tmp and renamed). False (logged) on failure.
bool save_stats(const RunStats& stats, const std::filesystem::path& path) {
  try {
    AtomicFile f(path);
    const std::string json = stats.to_json();
    f.write(json.data(), json.size());
    f.commit();
    return true;
  } catch (const std::exception& e) {
    spdlog::error("linsd: writing the run's counters failed: {}", e.what());
    return false;
  }
}

}  // namespace

int run_live(const CliOptions& o, const Config& c) {
  // SIGHUP (terminal hang-up, a closed ssh session) stops cleanly like SIGTERM: the map is
  // saved. Nothing is reloaded (the unit has no ExecReload). SIGPIPE is ignored in main().
  std::signal(SIGTERM, on_stop_signal);
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGHUP, on_stop_signal);
  std::signal(SIGUSR1, on_save_signal);
  pipeline::SystemdNotifier notifier;
  log_output_streams(c);
  pipeline::PosePublisher publisher(publisher_config(c));
  io::UdpSource lidar(udp_options(c.lidar, c.lidar.port));
  io::UdpSource aux(udp_options(c.lidar, c.lidar.aux_port));
  io::SerialSourceOptions so;
  so.device = c.imu.device;
  so.baud = c.imu.baud;
  so.require_at_start = false;  // a device that appears later is picked up (reconnects)
  io::SerialSource serial(so);
  ConfiguredSerial imu(c.imu, serial);

  PipelineOptions po;
  po.live = true;
  po.realtime = o.realtime;
  po.lidar_aux = &aux;
  PipelineSinks sinks;
  sinks.publisher = &publisher;
  sinks.notifier = &notifier;
  RunStats stats;
  spdlog::info("linsd: lidar udp {}:{} (+{}), imu {} @ {} baud, poses -> {} output stream(s)",
               c.lidar.bind_address, c.lidar.port, c.lidar.aux_port, c.imu.device, c.imu.baud,
               publisher.size());
  notifier.ready();
  // mapping.map_path, relative to the state directory (an absolute path is taken as it is).
  std::filesystem::path state_dir;
  if (const char* d = std::getenv("STATE_DIRECTORY")) state_dir = d;
  std::filesystem::path map_file;
  if (!state_dir.empty()) map_file = state_dir / c.mapping.map_path;
  if (!c.mapping.enabled) {
    spdlog::info("linsd: mapping.enabled is false: no map-refined odometry, no map to save");
  } else if (map_file.empty()) {
    spdlog::info("linsd: no STATE_DIRECTORY: the map is not saved at exit");
  }
  bool saved = true;
  po.save_request = &g_save;
  po.on_save_request = [&map_file](const EstimationChain& chain) {
    if (map_file.empty()) {
      spdlog::warn("linsd: map save requested (SIGUSR1), but there is no STATE_DIRECTORY");
      return;
    }
    (void)save_map(chain, map_file);
  };
  run_threaded_pipeline(c, po, lidar, imu, sinks, g_stop, stats,
                        [&map_file, &saved](const EstimationChain& chain) {
                          if (!map_file.empty() && chain.mapping_enabled())
                            saved = save_map(chain, map_file);
                        });
  notifier.stopping();
  add_publisher_counters(stats, publisher);
  if (const int sig = g_stop_signal.load(std::memory_order_relaxed); sig != 0) {
    spdlog::info("linsd: stop requested by signal {} ({})", sig, sigabbrev_np(sig));
  }
  spdlog::info("linsd: stopped: {}", stats.summary());
  // The same counters as a replay's stats.json (drops, reconnects, statuses), for the record.
  if (!state_dir.empty()) saved = save_stats(stats, state_dir / "stats.json") && saved;
  return saved ? 0 : 1;
}

}  // namespace lins::app
