// linsd replay: a pcap capture + an IMU log through the same stage objects as linsd run.
//  --deterministic: one thread, records merged in timestamp order (bit-exact output);
//  otherwise: threads and rings as in linsd run, sources paced at --speed (0 = max).
// Writes DIR/odometry.tum (PO per scan), DIR/mapped.tum (MRO per scan), DIR/poses.tum (one
// pose per IMU sample from the output predictor), DIR/map.pcd and DIR/stats.json.
#pragma once

#include "cli.hpp"
#include "lins/core/config.hpp"

namespace lins::app {

/// Returns the process exit code.
int run_replay(const CliOptions& options, const Config& config);

}  // namespace lins::app
