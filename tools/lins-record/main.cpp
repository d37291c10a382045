// lins-record: records the live lidar UDP stream (lidar.port and lidar.aux_port, from
// lidar.sensor_address) into a pcap and the IMU serial port (imu.device at imu.baud) into an
// .xlog (docs/xlog-format.md), until SIGINT/SIGTERM; prints a summary on stderr.
//   lins-record [-c CONFIG] [--set key=value]... [--pcap FILE] [--xlog FILE]
//               [--no-lidar] [--no-imu] [--seconds S]
// The device is recorded as it is; lins-record sends no configuration to it.
#include <atomic>
#include <boost/program_options.hpp>
#include <csignal>
#include <ctime>
#include <iostream>
#include <string>
#include <vector>

#include "lins/core/config_loader.hpp"
#include "recorder.hpp"

namespace po = boost::program_options;

namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_signal(int /*sig*/) {
  g_stop.store(true);
}

void install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

std::string stamp_name(const char* prefix, const char* ext) {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y%m%dT%H%M%SZ", &tm);
  return std::string(prefix) + "-" + buf + ext;
}

int run(int argc, char** argv) {
  std::string config_path;
  std::vector<std::string> sets;
  std::string pcap;
  std::string xlog;
  double seconds = 0.0;
  po::options_description opts("lins-record options");
  opts.add_options()("help,h", "show this help")("config,c", po::value(&config_path),
                                                 "configuration file (default: built-in defaults)")(
      "set", po::value(&sets)->composing(),
      "override a configuration key: --set key=value (repeatable)")(
      "pcap", po::value(&pcap), "lidar output (default lidar-<UTC time>.pcap)")(
      "xlog", po::value(&xlog), "IMU output (default imu-<UTC time>.xlog)")(
      "no-lidar", "do not record the lidar")("no-imu", "do not record the IMU")(
      "seconds", po::value(&seconds),
      "stop after this many seconds (default: until SIGINT/SIGTERM)");
  po::variables_map vm;
  po::store(po::parse_command_line(argc, argv, opts), vm);
  po::notify(vm);
  if (vm.count("help") != 0) {
    std::cout << opts;
    return 0;
  }
  const lins::Config config =
      config_path.empty() ? lins::default_config(sets) : lins::load_config(config_path, sets);
  lins::tools::RecordOptions ro;
  if (vm.count("no-lidar") == 0) ro.pcap = pcap.empty() ? stamp_name("lidar", ".pcap") : pcap;
  if (vm.count("no-imu") == 0) ro.xlog = xlog.empty() ? stamp_name("imu", ".xlog") : xlog;
  if (!ro.pcap && !ro.xlog) {
    std::cerr << "lins-record: nothing to record (--no-lidar and --no-imu)\n";
    return 2;
  }
  ro.max_seconds = seconds;
  install_signal_handlers();
  return lins::tools::record(config, ro, g_stop, std::cerr);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "lins-record: " << e.what() << "\n";
    return 2;
  }
}
