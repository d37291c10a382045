// Issue 6: zero heap allocations in steady state across the whole daemon. A simulated city
// drive is replayed through the threaded pipeline (lidar rx, IMU rx, estimator, mapping and
// output threads, pose datagrams to loopback, TUM sinks) in this process, with a counting
// global operator new; after a warm-up of 30 scans no thread may allocate until scan 150.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "lins/core/config_loader.hpp"
#include "lins/io/mtb_source.hpp"
#include "lins/pipeline/pose_publisher.hpp"
#include "src/app/replay_sources.hpp"
#include "src/app/run_outputs.hpp"
#include "src/app/threaded_pipeline.hpp"
#include "tests/support/alloc_counter.hpp"

namespace lins::app {
namespace {

namespace fs = std::filesystem;

constexpr std::uint64_t kWarmupScans = 30;
constexpr std::uint64_t kLastCountedScan = 150;

fs::path simulate_drive() {
  const fs::path dir = fs::path(LINS_DAEMON_TEST_WORK) / "city_20s_seed3";
  if (!fs::exists(dir / "meta.json")) {
    const std::string cmd = std::string(LINS_SIM_EXE) +
                            " --scene city --seconds 20 --seed 3 --out " + dir.string() +
                            " > " + (dir.parent_path() / "sim.log").string() + " 2>&1";
    fs::create_directories(dir.parent_path());
    if (std::system(cmd.c_str()) != 0) return {};
  }
  return dir;
}

TEST(DaemonAllocations, NoneInSteadyStateAcrossAllThreads) {
  const fs::path sim = simulate_drive();
  ASSERT_FALSE(sim.empty()) << "lins-sim failed (see its log beside " << LINS_DAEMON_TEST_WORK
                            << ")";
  Config config = load_config(sim / "config.yaml");
  config.output.destination = "127.0.0.1:39871";  // nobody listens: datagrams are dropped
  auto lidar = open_lidar_capture(sim / "lidar.pcap", config.lidar);
  auto imu = io::open_serial_log(sim / "imu.xlog");
  const fs::path out = fs::path(LINS_DAEMON_TEST_WORK) / "run";
  fs::create_directories(out);
  TumWriter poses((out / "poses.tum").string());
  TumWriter odometry((out / "odometry.tum").string());
  TumWriter mapped((out / "mapped.tum").string());
  pipeline::PosePublisher publisher(publisher_config(config));
  PipelineSinks sinks;
  sinks.publisher = &publisher;
  sinks.poses = &poses;
  sinks.odometry = &odometry;
  sinks.mapped = &mapped;

  std::atomic<std::uint64_t> at_warmup{0};
  std::atomic<std::uint64_t> at_end{0};
  PipelineOptions po;
  po.speed = 0.0;  // as fast as possible: every thread busy
  po.on_scan_processed = [&](std::uint64_t scans) {
    if (scans == kWarmupScans) at_warmup.store(test::allocation_count());
    if (scans == kLastCountedScan) at_end.store(test::allocation_count());
  };
  RunStats stats;
  const std::atomic<bool> never{false};
  run_threaded_pipeline(config, po, *lidar, *imu, sinks, never, stats);

  ASSERT_GE(stats.scans(), kLastCountedScan) << "the drive is too short for the window";
  ASSERT_GT(at_warmup.load(), 0U);
  ASSERT_GT(at_end.load(), 0U);
  EXPECT_EQ(at_end.load() - at_warmup.load(), 0U)
      << "heap allocations between scan " << kWarmupScans << " and scan " << kLastCountedScan;
  // The window saw real work on every thread.
  EXPECT_GT(stats.counter("output.published"), 4000U);
  EXPECT_GT(stats.counter("mapping.keyframes"), 10U);
  std::cout << "[measured] allocations in steady state (scans " << kWarmupScans << ".."
            << kLastCountedScan << ", 5 threads): " << at_end.load() - at_warmup.load() << "\n";
}

}  // namespace
}  // namespace lins::app
