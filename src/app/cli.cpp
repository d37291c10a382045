#include "cli.hpp"

#include <boost/program_options.hpp>
#include <sstream>
#include <stdexcept>

namespace po = boost::program_options;

namespace lins::app {
namespace {

po::options_description common_options(CliOptions& o) {
  po::options_description d("Common options");
  d.add_options()("config,c", po::value(&o.config), "configuration file (YAML)")(
      "set", po::value(&o.set_overrides)->composing(),
      "override a key: --set lidar.port=2369 (repeatable)")(
      "log-level", po::value(&o.log_level)->default_value("info"), "trace|debug|info|warn|error");
  return d;
}

po::options_description replay_options(CliOptions& o, std::string& speed) {
  po::options_description d("replay options");
  d.add_options()("lidar", po::value(&o.lidar), "lidar capture (.pcap)")(
      "imu", po::value(&o.imu), "IMU log (.mtb raw Xbus or .xlog timestamped)")(
      "out", po::value(&o.out_dir),
      "output directory (odometry.tum, mapped.tum, poses.tum, map.pcd, stats.json)")(
      "speed", po::value(&speed)->default_value("max"), "realtime | N (x real time) | max")(
      "deterministic", po::bool_switch(&o.deterministic),
      "one thread, timestamp order (bit-exact output)")("no-progress", "no progress bar")(
      "publish", "also send the IMU-rate poses to the output streams (output.streams, or output.destination / output.format)");
  return d;
}

po::options_description run_options(CliOptions& o, std::string& threads) {
  po::options_description d("run options (override the config file's realtime.* keys)");
  d.add_options()(
      "threads", po::value(&threads),
      "CPU/priority per thread: lidar_rx=0:80,imu_rx=0:80,estimator=1:60,mapping=1,output=0:70")(
      "mlockall", po::bool_switch(&o.realtime.mlockall), "lock all memory (mlockall)");
  return d;
}

std::string usage(const po::options_description& all) {
  std::ostringstream os;
  os << "usage:\n"
        "  linsd run -c FILE.yaml [--set k=v]...\n"
        "  linsd replay -c FILE.yaml --lidar CAPTURE.pcap --imu LOG.mtb|LOG.xlog --out DIR\n"
        "               [--speed realtime|N|max] [--deterministic] [--set k=v]...\n"
        "  linsd --check-config FILE [--set k=v]...\n\n"
     << all;
  return os.str();
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

double parse_speed(const std::string& text) {
  if (text == "realtime") return 1.0;
  if (text == "max") return 0.0;
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(v > 0.0) || v > 1e6) {
    throw std::invalid_argument("--speed must be 'realtime', 'max' or a positive factor, got '" +
                                text + "'");
  }
  return v;
}

CliOptions parse_cli(int argc, const char* const* argv) {
  CliOptions o;
  std::string speed = "max";
  std::string threads;
  std::string check;
  std::string command;
  po::options_description top("General");
  top.add_options()("help,h", "this help")("version", "print the version")(
      "check-config", po::value(&check), "validate FILE and print the effective configuration");
  po::options_description all;
  all.add(top).add(common_options(o)).add(replay_options(o, speed)).add(run_options(o, threads));
  po::options_description hidden;
  hidden.add_options()("command", po::value(&command));
  po::options_description parse_set;
  parse_set.add(all).add(hidden);
  po::positional_options_description pos;
  pos.add("command", 1);
  po::variables_map vm;
  po::store(po::command_line_parser(argc, argv).options(parse_set).positional(pos).run(), vm);
  po::notify(vm);
  o.help_text = usage(all);
  o.progress = vm.count("no-progress") == 0;
  if (vm.count("publish") != 0U) o.publish = std::string("output");
  if (vm.count("help") != 0U) return o;
  if (vm.count("version") != 0U) {
    o.command = Command::kVersion;
    return o;
  }
  if (vm.count("check-config") != 0U) {
    require(command.empty(), "--check-config takes no command");
    o.command = Command::kCheckConfig;
    o.config = check;
    return o;
  }
  if (command == "run") {
    o.command = Command::kRun;
    require(!o.config.empty(), "linsd run: -c FILE.yaml is required");
    if (!threads.empty()) pipeline::parse_thread_settings(threads, o.realtime);
  } else if (command == "replay") {
    o.command = Command::kReplay;
    require(!o.config.empty(), "linsd replay: -c FILE.yaml is required");
    require(!o.lidar.empty(), "linsd replay: --lidar CAPTURE.pcap is required");
    require(!o.imu.empty(), "linsd replay: --imu LOG.mtb|LOG.xlog is required");
    require(!o.out_dir.empty(), "linsd replay: --out DIR is required");
    o.speed = parse_speed(speed);
    require(!(o.deterministic && o.speed > 0.0),
            "linsd replay: --deterministic runs as fast as possible (no --speed)");
  } else if (command.empty()) {
    o.command = Command::kHelp;
  } else {
    throw std::invalid_argument("unknown command '" + command +
                                "' (run | replay | --check-config)");
  }
  return o;
}

}  // namespace lins::app
