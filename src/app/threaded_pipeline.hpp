// The threaded wiring of linsd run (and of linsd replay without --deterministic): threads only
// move data between the stage objects through SPSC rings (ARCHITECTURE.md "Threads are wiring").
//
//   lidar_rx ──scan index──▶ estimator ──OdometryUpdate (PO)──────────▶ output ──▶ PosePublisher
//      ▲  └──────pool index returned◀────┘ │                               ▲ ▲
//   imu_rx ──ImuSample──▶ estimator        └─job index─▶ mapping ─MRO──────┘ │
//      └─────ImuSample (stamped when complete)───────────────────────────────┘
// Mapping has its own thread: the odometry never waits for a refinement, and the output fuses
// the newest PO with the newest map correction (EstimateFuser). Live, a scan that finds every
// mapping job busy is not mapped (counted: mapping.skipped_busy); replay waits for a job.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>

#include "cli.hpp"
#include "lins/core/config.hpp"
#include "lins/io/source.hpp"
#include "lins/pipeline/realtime.hpp"
#include "lins/pipeline/sd_notify.hpp"
#include "lins/pipeline/spsc_ring.hpp"
#include "memory_budget.hpp"
#include "processing_chain.hpp"
#include "run_outputs.hpp"

namespace lins::app {

struct PipelineSinks {
  pipeline::PosePublisher* publisher = nullptr;   ///< optional
  TumWriter* poses = nullptr;                     ///< optional (replay)
  PoseCovarianceWriter* poses_covariance = nullptr;  ///< optional (replay)
  TumWriter* odometry = nullptr;                  ///< optional (replay)
  TumWriter* mapped = nullptr;                    ///< optional (replay)
  pipeline::SystemdNotifier* notifier = nullptr;  ///< optional (run): WATCHDOG=1 from output
};

struct PipelineOptions {
  double speed = 0.0;  ///< replay pacing: 0 = none, 1 = real time, N = N x
  bool live = false;   ///< run until stop is requested (sources never end)
  pipeline::RealtimeConfig realtime;
  std::size_t imu_ring = 4096;
  std::size_t scan_ring = 4;
  std::size_t update_ring = 16;
  std::size_t mapping_jobs = kMappingJobsInFlight;  ///< scans in flight between the estimator and mapping threads
  /// IMU bytes back to the device (Xsens configurator); called on the imu_rx thread.
  std::function<void(io::SourceRecord&, ImuFrontEnd&)> on_imu_record;
  io::Source* lidar_aux = nullptr;  ///< live: second socket (position / DIFOP port)
  /// Called on the estimator thread after each scan with the number of scans so far
  /// (instrumentation, e.g. the steady-state allocation test).
  std::function<void(std::uint64_t)> on_scan_processed;
  /// Live: when *save_request becomes true (SIGUSR1), the mapping thread clears it and calls
  /// on_save_request between two mapping jobs (the refiner is not in use then).
  std::atomic<bool>* save_request = nullptr;
  std::function<void(const EstimationChain&)> on_save_request;
};

/// Runs the pipeline until both sources end (replay) or `stop` becomes true (live).
void run_threaded_pipeline(const Config& config, const PipelineOptions& options, io::Source& lidar,
                           io::Source& imu, const PipelineSinks& sinks,
                           const std::atomic<bool>& stop, RunStats& stats,
                           const std::function<void(const EstimationChain&)>& at_end = {});


}  // namespace lins::app
