#include "live_runner.hpp"

#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "drivers/xsens/xsens_device_configurator.hpp"
#include "lins/io/serial_source.hpp"
#include "lins/io/udp_source.hpp"
#include "lins/pipeline/sd_notify.hpp"
#include "threaded_pipeline.hpp"

namespace lins::app {
namespace {

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "used from a signal handler");

extern "C" void on_stop_signal(int /*sig*/) {
  g_stop.store(true, std::memory_order_release);
}

TimeNs steady_now() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

io::UdpSourceOptions udp_options(const LidarConfig& l, std::uint16_t port) {
  io::UdpSourceOptions u;
  u.bind_address = l.bind_address;
  u.port = port;
  if (!l.sensor_address.empty()) u.accept_src_ip = io::parse_ipv4(l.sensor_address);
  u.receive_buffer_bytes = l.receive_buffer_bytes;
  return u;
}

/// Drives the Xsens configurator (GoToConfig, SetOutputConfiguration, GoToMeasurement) from the
/// imu_rx thread: device replies in, commands out through the serial port.
class DeviceSetup {
 public:
  DeviceSetup(const ImuConfig& imu, io::SerialSource& serial)
      : serial_(serial), enabled_(imu.configure_device), configurator_(settings(imu)) {
    if (enabled_) configurator_.start(steady_now());
    flush();
  }

  void on_record(io::SourceRecord& r, ImuFrontEnd& /*fe*/) {
    if (!enabled_ || configurator_.done() || configurator_.failed()) return;
    framer_.push(r.data,
                 [this](const xsens::XbusFrame& f) { configurator_.on_frame(f, steady_now()); });
    configurator_.on_time(steady_now());
    flush();
    if (configurator_.done())
      spdlog::info("xsens: device configured ({} commands)", configurator_.commands_sent());
    if (configurator_.failed()) {
      spdlog::warn("xsens: configuration failed: {}; using the device's current outputs",
                   configurator_.failure_reason());
    }
  }

 private:
  static xsens::MtiConfiguratorSettings settings(const ImuConfig& imu) {
    xsens::MtiConfiguratorSettings s;
    s.outputs = xsens::default_imu_outputs(static_cast<std::uint16_t>(imu.rate_hz));
    return s;
  }
  void flush() {
    const ByteSpan out = configurator_.take_output();
    if (!out.empty() && !serial_.write(out)) spdlog::warn("xsens: cannot write to the device");
  }

  io::SerialSource& serial_;
  bool enabled_;
  xsens::MtiConfigurator configurator_;
  xsens::XbusFramer framer_;  // a second framer: replies are parsed apart from the sample path
};

}  // namespace

int run_live(const CliOptions& o, const Config& c) {
  std::signal(SIGTERM, on_stop_signal);
  std::signal(SIGINT, on_stop_signal);
  pipeline::SystemdNotifier notifier;
  pipeline::PosePublisher publisher(publisher_config(c.output));
  io::UdpSource lidar(udp_options(c.lidar, c.lidar.port));
  io::UdpSource aux(udp_options(c.lidar, c.lidar.aux_port));
  io::SerialSourceOptions so;
  so.device = c.imu.device;
  so.baud = c.imu.baud;
  so.require_at_start = false;  // a device that appears later is picked up (reconnects)
  io::SerialSource serial(so);
  DeviceSetup setup(c.imu, serial);

  PipelineOptions po;
  po.live = true;
  po.realtime = o.realtime;
  po.lidar_aux = &aux;
  po.on_imu_record = [&setup](io::SourceRecord& r, ImuFrontEnd& fe) { setup.on_record(r, fe); };
  PipelineSinks sinks;
  sinks.publisher = &publisher;
  sinks.notifier = &notifier;
  RunStats stats;
  spdlog::info("linsd: lidar udp {}:{} (+{}), imu {} @ {} baud, poses -> {} ({})",
               c.lidar.bind_address, c.lidar.port, c.lidar.aux_port, c.imu.device, c.imu.baud,
               c.output.destination, c.output.format);
  notifier.ready();
  std::filesystem::path state_dir;
  if (const char* d = std::getenv("STATE_DIRECTORY")) state_dir = d;
  run_threaded_pipeline(
      c, po, lidar, serial, sinks, g_stop, stats, [&state_dir](const EstimationChain& chain) {
        if (state_dir.empty()) return;
        const auto n = chain.mapper().save_map(state_dir / "map.pcd");
        spdlog::info("linsd: saved {} map points to {}", n, (state_dir / "map.pcd").string());
      });
  notifier.stopping();
  spdlog::info("linsd: stopped: {}", stats.summary());
  return 0;
}

}  // namespace lins::app
