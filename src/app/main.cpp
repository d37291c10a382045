// linsd: the real-time lidar-inertial pose daemon (run), its replay (replay) and the
// configuration check (--check-config). See docs/daemon.md.
#include <spdlog/spdlog.h>

#include <csignal>
#include <iostream>

#include "check_config.hpp"
#include "cli.hpp"
#include "live_runner.hpp"
#include "replay_driver.hpp"

int main(int argc, char** argv) {
  using namespace lins::app;
  // A closed stdout/stderr pipe (`linsd run ... | head`) is a failed write, never a silent
  // death: the daemon keeps estimating and publishing, and still saves its map at the stop.
  std::signal(SIGPIPE, SIG_IGN);
  CliOptions o;
  try {
    o = parse_cli(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "linsd: " << e.what() << "\n(linsd --help for usage)\n";
    return 2;
  }
  spdlog::set_level(spdlog::level::from_str(o.log_level));
  switch (o.command) {
    case Command::kHelp:
      std::cout << o.help_text;
      return 0;
    case Command::kVersion:
      std::cout << "linsd " << LINSD_VERSION << '\n';
      return 0;
    case Command::kCheckConfig:
      return check_config(o.config, o.set_overrides, std::cout, std::cerr);
    case Command::kRun:
    case Command::kReplay:
      break;
  }
  try {
    const lins::Config config = load_checked_config(o.config, o.set_overrides);
    o.realtime = lins::pipeline::merge_realtime(config.realtime, o.realtime);
    return o.command == Command::kRun ? run_live(o, config) : run_replay(o, config);
  } catch (const std::exception& e) {
    spdlog::error("linsd: {}", e.what());
    return 1;
  }
}
