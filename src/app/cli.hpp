// linsd command line (Boost.program_options):
//   linsd run -c FILE.yaml [--set k=v]... [--threads name=cpu[:prio],...] [--mlockall]
//   linsd replay -c FILE.yaml --lidar CAPTURE.pcap --imu LOG.mtb|LOG.xlog --out DIR
//                [--speed realtime|N|max] [--deterministic] [--set k=v]...
//   linsd --check-config FILE [--set k=v]...
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "lins/pipeline/realtime.hpp"

namespace lins::app {

enum class Command { kHelp, kVersion, kCheckConfig, kRun, kReplay };

struct CliOptions {
  Command command = Command::kHelp;
  std::filesystem::path config;
  std::vector<std::string> set_overrides;
  // replay
  std::filesystem::path lidar;
  std::filesystem::path imu;
  std::filesystem::path out_dir;
  double speed = 0.0;  ///< 0 = as fast as possible ("max"), 1 = real time, N = N x real time
  bool deterministic = false;
  bool progress = true;
  std::optional<std::string> publish;  ///< replay: also publish the IMU-rate poses (output.*)
  // run
  pipeline::RealtimeConfig realtime;
  std::string log_level = "info";
  std::string help_text;
};

/// Parses argv; throws std::invalid_argument (or a program_options error) with a message for
/// the user on bad usage.
[[nodiscard]] CliOptions parse_cli(int argc, const char* const* argv);

/// "realtime" -> 1, "max" -> 0, "N" -> N (> 0); throws std::invalid_argument.
[[nodiscard]] double parse_speed(const std::string& text);

}  // namespace lins::app
