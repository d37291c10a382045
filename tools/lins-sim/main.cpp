// lins-sim --scene NAME --seconds S --seed N --out DIR   (lins-sim --list-scenes: the names)
//          [--world-seed N] [--lidar vlp16|puck-hires|rs16] [--imu-rate 100|200|400]
//          [--return strongest|dual] [mount, IMU error, start and clock options: see --help]
//          [--live [--live-lidar-port P] [--live-aux-port P] [--live-speed F] [--live-lead S]
//                  [--live-config FILE]]
// Writes synthetic sensor data with ground truth (docs/simulator.md).
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "lins/common/angles.hpp"
#include "tools/lins-sim/file_sink.hpp"
#include "tools/lins-sim/live_sink.hpp"
#include "tools/lins-sim/metadata.hpp"
#include "tools/lins-sim/simulator.hpp"

namespace po = boost::program_options;
using lins::sim::SimOptions;

namespace {

Eigen::Vector3d parse_vec3(const std::string& text, const char* what) {
  std::stringstream ss(text);
  Eigen::Vector3d v;
  char c1 = 0;
  char c2 = 0;
  if (!(ss >> v.x() >> c1 >> v.y() >> c2 >> v.z()) || c1 != ',' || c2 != ',') {
    throw std::invalid_argument(std::string("--") + what + " wants x,y,z");
  }
  return v;
}

// Each component within +-limit, else an error naming the option.
Eigen::Vector3d parse_bounded_vec3(const po::variables_map& vm, const char* what, double limit,
                                   const char* unit) {
  const Eigen::Vector3d v = parse_vec3(vm[what].as<std::string>(), what);
  if (!(v.cwiseAbs().maxCoeff() <= limit)) {
    char msg[160];
    std::snprintf(msg, sizeof msg, "--%s %s: each component within +-%g %s", what,
                  vm[what].as<std::string>().c_str(), limit, unit);
    throw std::invalid_argument(msg);
  }
  return v;
}

double bounded(const po::variables_map& vm, const char* what, double lo, double hi,
               const char* range) {
  const double v = vm[what].as<double>();
  if (!(v >= lo && v <= hi)) {
    throw std::invalid_argument(std::string("--") + what + " " + std::to_string(v) + ": not in " +
                                range);
  }
  return v;
}

// Mount (true extrinsic; --extrinsic-xyz is the old name of --extrinsic-translation) and the
// error of the extrinsic written to config.yaml.
void parse_mount(const po::variables_map& vm, SimOptions& o) {
  const bool old_name = vm.count("extrinsic-xyz") != 0U;
  const bool new_name = vm.count("extrinsic-translation") != 0U;
  if (old_name && new_name) {
    throw std::invalid_argument("--extrinsic-xyz is --extrinsic-translation: give one");
  }
  if (old_name || new_name) {
    const char* key = old_name ? "extrinsic-xyz" : "extrinsic-translation";
    o.lidar_in_imu_translation = parse_bounded_vec3(vm, key, 2.0, "m");
  }
  o.lidar_in_imu_rpy_deg = parse_bounded_vec3(vm, "extrinsic-rpy-deg", 45.0, "deg");
  o.config_extrinsic_error_rpy_deg =
      parse_bounded_vec3(vm, "config-extrinsic-error-deg", 10.0, "deg");
  o.config_extrinsic_error_m = parse_bounded_vec3(vm, "config-extrinsic-error-m", 1.0, "m");
}

void parse_imu_errors(const po::variables_map& vm, SimOptions& o) {
  o.imu_errors = lins::sim::parse_imu_error_mode(vm["imu-errors"].as<std::string>());
  if (vm.count("no-imu-noise") != 0U) {
    if (!vm["imu-errors"].defaulted() && o.imu_errors != lins::sim::ImuErrorMode::kNone) {
      throw std::invalid_argument("--no-imu-noise means --imu-errors none");
    }
    o.imu_errors = lins::sim::ImuErrorMode::kNone;
  }
  o.imu_noise = o.imu_errors != lins::sim::ImuErrorMode::kNone;
  if (vm.count("imu-scale-error") != 0U) {
    o.imu_scale_error_max = bounded(vm, "imu-scale-error", 0.0, 5.0, "[0, 5] %") / 100.0;
  }
  if (vm.count("imu-misalignment-deg") != 0U) {
    o.imu_misalignment_max_rad =
        bounded(vm, "imu-misalignment-deg", 0.0, 2.0, "[0, 2] deg") * lins::kDegToRad;
  }
}

void parse_start_and_clock(const po::variables_map& vm, SimOptions& o) {
  if (vm.count("world-seed") != 0U) o.world_seed = vm["world-seed"].as<std::uint64_t>();
  if (vm.count("still") != 0U) o.still_s = bounded(vm, "still", 0.0, 600.0, "[0, 600] s");
  if (vm.count("start-speed") != 0U) {
    o.start_speed_mps = bounded(vm, "start-speed", 1e-3, 30.0, "(0, 30] m/s");
  }
  const double offset = bounded(vm, "lidar-time-offset", -0.02, 0.02, "[-0.02, 0.02] s");
  o.lidar_time_offset = static_cast<lins::TimeNs>(std::llround(offset * 1e9));
}

// The command line without the output directory, so meta.json does not depend on it.
std::string recorded_command(int argc, char** argv) {
  std::string s = "lins-sim";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out") {
      ++i;
      continue;
    }
    if (a.rfind("--out=", 0) == 0) continue;
    s += " " + a;
  }
  return s;
}

SimOptions to_options(const po::variables_map& vm) {
  SimOptions o;
  o.scene = lins::sim::parse_scene_kind(vm["scene"].as<std::string>());
  o.seconds = vm["seconds"].as<double>();
  if (!(o.seconds > 0.0 && o.seconds <= 3600.0))
    throw std::invalid_argument("--seconds in (0, 3600]");
  o.seed = vm["seed"].as<std::uint64_t>();
  const std::string lidar = vm["lidar"].as<std::string>();
  if (lidar == "vlp16") {
    o.lidar = lins::LidarModel::kVlp16;
  } else if (lidar == "puck-hires") {
    o.lidar = lins::LidarModel::kVlp16HiRes;
  } else if (lidar == "rs16") {
    o.lidar = lins::LidarModel::kRs16;
  } else {
    throw std::invalid_argument("--lidar vlp16|puck-hires|rs16");
  }
  const std::string ret = vm["return"].as<std::string>();
  if (ret != "strongest" && ret != "dual") throw std::invalid_argument("--return strongest|dual");
  o.dual_return = ret == "dual";
  o.imu_rate_hz = vm["imu-rate"].as<double>();
  if (o.imu_rate_hz != 100.0 && o.imu_rate_hz != 200.0 && o.imu_rate_hz != 400.0) {
    throw std::invalid_argument("--imu-rate 100|200|400");
  }
  o.start_time = vm["start-utc"].as<std::int64_t>() * lins::kNsPerSec;
  parse_mount(vm, o);
  parse_imu_errors(vm, o);
  parse_start_and_clock(vm, o);
  o.lidar_noise = vm.count("no-lidar-noise") == 0U;
  o.faults.packet_loss = vm["packet-loss"].as<double>();
  if (o.faults.packet_loss < 0.0 || o.faults.packet_loss > 1.0) {
    throw std::invalid_argument("--packet-loss in [0, 1]");
  }
  for (const auto& s : vm["lidar-blackout"].as<std::vector<std::string>>()) {
    o.faults.lidar_blackouts.push_back(lins::sim::parse_interval(s));
  }
  for (const auto& s : vm["imu-gap"].as<std::vector<std::string>>()) {
    o.faults.imu_gaps.push_back(lins::sim::parse_interval(s));
  }
  o.faults.corrupt_lidar_packets = vm["corrupt-lidar"].as<std::uint32_t>();
  o.faults.corrupt_imu_frames = vm["corrupt-imu"].as<std::uint32_t>();
  return o;
}

unsigned long long ull(std::uint64_t v) {
  return v;
}

void print_summary(const SimOptions& o, const lins::sim::SimSummary& s, const std::string& out) {
  std::printf("lins-sim: %s, %.1f s, seed %llu -> %s\n",
              lins::sim::scene_kind_name(o.scene).c_str(), o.seconds,
              static_cast<unsigned long long>(o.seed), out.c_str());
  std::printf("  lidar: %llu data + %llu aux packets, %llu rays, %llu returns\n",
              static_cast<unsigned long long>(s.lidar.data_packets_sent),
              static_cast<unsigned long long>(s.lidar.aux_packets_sent),
              static_cast<unsigned long long>(s.rays),
              static_cast<unsigned long long>(s.lidar.returns));
  std::printf("  imu: %llu samples (%llu frames sent)\n",
              static_cast<unsigned long long>(s.imu_samples),
              static_cast<unsigned long long>(s.imu_frames_sent));
  std::printf("  trajectory: %.1f m, max %.1f m/s, end %.1f m from start (closest return %.1f m)\n",
              s.distance_m, s.max_speed_mps, s.start_end_distance_m, s.closest_return_m);
  std::printf("  scene: %zu primitives; simulated in %.2f s wall (%.2fx real time)\n", s.primitives,
              s.wall_seconds, o.seconds / std::max(s.wall_seconds, 1e-9));
}


lins::TimeNs realtime_ns() {
  timespec ts{};
  ::clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<lins::TimeNs>(ts.tv_sec) * lins::kNsPerSec + ts.tv_nsec;
}

/// --live [--out DIR]: plays the run on loopback UDP + a pseudo-terminal (and records what was
/// sent). Returns the exit code.
int run_live(const po::variables_map& vm, SimOptions options) {
  const double lead = vm["live-lead"].as<double>();
  if (!(lead >= 0.0 && lead <= 600.0)) throw std::invalid_argument("--live-lead in [0, 600] s");
  if (vm["start-utc"].defaulted()) {  // real UTC, so the daemon's clocks see GPS-locked sensors
    const lins::TimeNs now = realtime_ns();
    options.start_time = (now / lins::kNsPerSec + 1) * lins::kNsPerSec + lins::from_seconds(lead);
  }
  std::unique_ptr<lins::sim::FileSink> record;
  if (vm.count("out") != 0U) record = std::make_unique<lins::sim::FileSink>(vm["out"].as<std::string>());
  lins::sim::LiveOptions live;
  live.data_port = vm["live-lidar-port"].as<std::uint16_t>();
  live.aux_port = vm["live-aux-port"].as<std::uint16_t>();
  if (live.aux_port == 0) live.aux_port = options.lidar_spec().aux_port;
  live.speed = vm["live-speed"].as<double>();
  if (!(live.speed > 0.0 && live.speed <= 1000.0)) throw std::invalid_argument("--live-speed in (0, 1000]");
  live.record = record.get();
  lins::sim::LiveSink::install_stop_handlers();
  lins::sim::LiveSink sink(live, options);
  if (vm.count("live-config") != 0U) {
    const std::string file = vm["live-config"].as<std::string>();
    const std::string tmp = file + ".tmp";  // renamed: a reader never sees half a file
    lins::sim::write_text_file(
        tmp, lins::sim::make_live_config_yaml(options, live.data_port, live.aux_port, sink.pty_path()));
    std::filesystem::rename(tmp, file);
  }
  std::printf("lins-sim: IMU pseudo-terminal %s, lidar UDP 127.0.0.1:%u (+%u), data from %.3f\n",
              sink.pty_path().c_str(), static_cast<unsigned>(live.data_port),
              static_cast<unsigned>(live.aux_port), lins::to_seconds(options.start_time));
  std::fflush(stdout);
  lins::sim::SimSummary summary;
  bool interrupted = false;
  try {
    summary = lins::sim::run_simulation(options, sink);
  } catch (const std::runtime_error& e) {
    if (std::string_view(e.what()) != "interrupted") throw;
    interrupted = true;
  }
  const lins::sim::LiveStats st = sink.finish();
  std::printf(
      "  live: %llu datagrams (%llu send errors), %llu IMU frames sent, %llu withheld in config "
      "mode, %llu cut short; %llu events late > 1 ms (max %.3f ms); device: %llu commands, "
      "%llu errors, %llu output configurations unlike the stream\n",
      ull(st.datagrams_sent), ull(st.datagram_errors), ull(st.imu_frames_sent),
      ull(st.imu_frames_withheld), ull(st.imu_frames_short), ull(st.late_events),
      static_cast<double>(st.max_lateness) * 1e-6, ull(st.device.commands),
      ull(st.device.errors_sent), ull(st.device.output_config_mismatches));
  if (interrupted) {
    std::printf("lins-sim: interrupted\n");
    return 0;
  }
  const std::string out = record ? vm["out"].as<std::string>() : std::string("live");
  if (record) {
    record->close();
    lins::sim::write_metadata(out, options, summary);
  }
  print_summary(options, summary, out);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description opts("lins-sim options");
  opts.add_options()("help,h", "show this help")(
      "list-scenes", "print the scene names, one a line, and exit")(
      "scene", po::value<std::string>()->required(), "scene name (see --list-scenes)")(
      "seconds", po::value<double>()->required(), "duration, s")(
      "seed", po::value<std::uint64_t>()->default_value(1),
      "random seed of the drive: speeds, suspension, sensor noise, faults")(
      "world-seed", po::value<std::uint64_t>(),
      "random seed of the scene layout and road (default: --seed)")(
      "out", po::value<std::string>(),
      "output directory (with --live optional: records what was sent)")(
      "lidar", po::value<std::string>()->default_value("vlp16"), "vlp16 | puck-hires | rs16")(
      "imu-rate", po::value<double>()->default_value(400.0), "100 | 200 | 400 Hz")(
      "return", po::value<std::string>()->default_value("strongest"), "strongest | dual")(
      "start-utc",
      po::value<std::int64_t>()->default_value(lins::sim::kDefaultStartTime / lins::kNsPerSec),
      "start time, UNIX seconds (UTC)")(
      "extrinsic-translation", po::value<std::string>(),
      "lidar origin in the IMU frame X,Y,Z, m, each within +-2 (default 0.3,-0.1,0.8)")(
      "extrinsic-xyz", po::value<std::string>(), "old name of --extrinsic-translation")(
      "extrinsic-rpy-deg", po::value<std::string>()->default_value("1.5,-2,3"),
      "lidar-to-IMU roll,pitch,yaw, deg, each within +-45 (R = Rz Ry Rx; pitch > 0 tilts the "
      "lidar forward, nose down)")(
      "config-extrinsic-error-deg", po::value<std::string>()->default_value("0,0,0"),
      "config.yaml rotation = Rz Ry Rx(R,P,Y) * true, deg, each within +-10")(
      "config-extrinsic-error-m", po::value<std::string>()->default_value("0,0,0"),
      "config.yaml translation = true + X,Y,Z, m, each within +-1")(
      "still", po::value<double>(),
      "seconds at rest before driving off, [0, 600] (default: the scene's, 3)")(
      "start-speed", po::value<double>(),
      "start mid-drive: the recording begins when the vehicle first reaches V m/s, (0, 30]")(
      "lidar-time-offset", po::value<double>()->default_value(0.0),
      "lidar stamps = true time + S, |S| <= 0.02 s (geometry at the true time)")(
      "no-lidar-noise", "no range noise and no random dropouts")(
      "no-imu-noise", "no IMU noise and no biases (= --imu-errors none)")(
      "imu-errors", po::value<std::string>()->default_value("ideal-bias"),
      "none | ideal-bias (white noise, turn-on bias, random walk) | realistic (also scale, "
      "misalignment, Gauss-Markov bias, warm-up drift, drawn from --seed)")(
      "imu-scale-error", po::value<double>(),
      "max abs scale-factor error per axis, % [0, 5] (realistic: 0.3)")(
      "imu-misalignment-deg", po::value<double>(),
      "max abs axis misalignment per axis pair, deg [0, 2] (realistic: 0.1)")(
      "packet-loss", po::value<double>()->default_value(0.0),
      "fault: lidar packet loss probability")(
      "lidar-blackout", po::value<std::vector<std::string>>()->default_value({}, ""),
      "fault: START:DURATION s without lidar packets (repeatable)")(
      "imu-gap", po::value<std::vector<std::string>>()->default_value({}, ""),
      "fault: START:DURATION s without IMU frames (repeatable)")(
      "corrupt-lidar", po::value<std::uint32_t>()->default_value(0),
      "fault: data packets with a flipped byte")("corrupt-imu",
                                                 po::value<std::uint32_t>()->default_value(0),
                                                 "fault: IMU frames with a flipped byte")(
      "live", "play in real time: lidar to UDP on loopback, IMU into a pseudo-terminal")(
      "live-lidar-port", po::value<std::uint16_t>()->default_value(2368),
      "--live: UDP port on 127.0.0.1 for data packets")(
      "live-aux-port", po::value<std::uint16_t>()->default_value(0),
      "--live: UDP port for position / DIFOP packets (0 = the model's own, 8308 / 7788)")(
      "live-speed", po::value<double>()->default_value(1.0), "--live: playback speed factor")(
      "live-lead", po::value<double>()->default_value(2.0),
      "--live: the data starts this many seconds after the next full second (time to start "
      "linsd; the simulation runs ahead meanwhile), unless --start-utc is given")(
      "live-config", po::value<std::string>(),
      "--live: write a linsd configuration for this playback to FILE (before the data starts)");
  po::variables_map vm;
  SimOptions options;
  try {
    po::store(po::parse_command_line(argc, argv, opts), vm);
    if (vm.count("help") != 0U) {
      std::cout << opts << '\n';
      return 0;
    }
    if (vm.count("list-scenes") != 0U) {  // before notify: --scene and --seconds not needed
      for (const auto kind : lins::sim::all_scene_kinds()) {
        std::cout << lins::sim::scene_kind_name(kind) << '\n';
      }
      return 0;
    }
    po::notify(vm);
    options = to_options(vm);
    if (vm.count("live") == 0U && vm.count("out") == 0U)
      throw std::invalid_argument("--out DIR is required");
  } catch (const std::exception& e) {
    std::cerr << "lins-sim: " << e.what() << "\n" << opts << '\n';
    return 1;
  }
  options.command_line = recorded_command(argc, argv);
  try {
    if (vm.count("live") != 0U) return run_live(vm, options);
    const std::string out = vm["out"].as<std::string>();
    lins::sim::FileSink sink(out);
    const auto summary = lins::sim::run_simulation(options, sink);
    sink.close();
    lins::sim::write_metadata(out, options, summary);
    print_summary(options, summary, out);
  } catch (const std::exception& e) {
    std::cerr << "lins-sim: " << e.what() << '\n';
    return 2;
  }
  return 0;
}
