// linsd run: live UDP lidar + serial Xsens through the threaded pipeline, publishing poses;
// SIGTERM / SIGINT end it cleanly (exit 0 within a second, the map saved to
// $STATE_DIRECTORY/map.pcd when systemd provides one); sd_notify READY=1 / WATCHDOG=1.
#pragma once

#include "cli.hpp"
#include "lins/core/config.hpp"

namespace lins::app {

/// Returns the process exit code.
int run_live(const CliOptions& options, const Config& config);

}  // namespace lins::app
