// mapping.enabled and mapping.map_path (issue 16): with mapping off no map refiner runs (no
// mapping thread, mapped.tum empty, no map, no mapping timings) and the pure odometry is the
// same; `linsd run` saves its map at mapping.map_path under the state directory.
#include <gtest/gtest.h>
#include <signal.h>

#include <thread>

#include "tests/reliability/daemon_process.hpp"
#include "tests/reliability/fixtures.hpp"
#include "tests/reliability/reliability_support.hpp"

namespace lins::reliability {
namespace {

using namespace std::chrono_literals;

void expect_no_mapping(const Replay& r, const std::string& what) {
  ASSERT_EQ(r.result.exit_code, 0) << what << "\n" << r.result.output;
  EXPECT_EQ(fs::file_size(r.mapped()), 0U) << what;
  EXPECT_FALSE(fs::exists(r.dir / "map.pcd")) << what;
  const std::string stats = read_text(r.stats());
  EXPECT_EQ(stats.find("\"mapping\":"), std::string::npos) << what << "\n" << stats;
  EXPECT_EQ(stats.find("\"scan_total\":"), std::string::npos) << what;
  EXPECT_EQ(stats.find("mapping.keyframes"), std::string::npos) << what;
  EXPECT_GT(fs::file_size(r.poses()), 0U) << what;
}

TEST(ReliabilityMappingSwitch, DisabledMappingRunsNoRefinerAndKeepsTheOdometry) {
  require_clean_baseline();
  const Replay off = replay(city_drive().config(), city_drive().pcap(), city_drive().xlog(),
                            fresh_dir("MappingOff"), {"mapping.enabled=false"});
  expect_no_mapping(off, "deterministic");
  // Odometry does not depend on the map stage: byte-identical to the clean run's.
  EXPECT_EQ(read_text(off.odometry()), read_text(city_clean().odometry()));
  // The clean run (mapping on) has all of it.
  EXPECT_GT(fs::file_size(city_clean().mapped()), 0U);
  EXPECT_TRUE(fs::exists(city_clean().dir / "map.pcd"));
  EXPECT_NE(read_text(city_clean().stats()).find("\"mapping\":"), std::string::npos);

  // The threaded wiring: no mapping thread, the run still ends (it used to wait for it).
  const fs::path out = fresh_dir("MappingOffThreaded");
  Replay threaded;
  threaded.dir = out;
  threaded.result = run_command(quote(LINSD_EXE) + " replay -c " +
                                quote(city_drive().config().string()) + " --lidar " +
                                quote(city_drive().pcap().string()) + " --imu " +
                                quote(city_drive().xlog().string()) + " --out " +
                                quote(out.string()) +
                                " --speed max --no-progress --set mapping.enabled=false");
  expect_no_mapping(threaded, "threaded");
}

TEST(ReliabilityMappingSwitch, RunSavesTheMapAtMapPathUnderTheStateDirectory) {
  const fs::path dir = fresh_dir("MapPath");
  const fs::path state = dir / "state";
  fs::create_directories(state);
  const fs::path cfg =
      write_loopback_run_config(dir, (dir / "no-tty").string(), free_loopback_port());
  const auto run = [&](const std::string& set, const std::string& name) {
    const fs::path log = dir / (name + ".log");
    ChildProcess child({LINSD_EXE, "run", "-c", cfg.string(), "--set", set}, log,
                       {"STATE_DIRECTORY=" + state.string()});
    EXPECT_TRUE(child.started());
    std::this_thread::sleep_for(1000ms);
    child.signal(SIGTERM);
    const ChildExit e = child.wait(3000ms);
    EXPECT_TRUE(e.exited && e.code == 0) << read_text(log);
    return read_text(log);
  };
  (void)run("mapping.map_path=maps/site.pcd", "map_path");
  EXPECT_TRUE(fs::exists(state / "maps" / "site.pcd"));
  EXPECT_FALSE(fs::exists(state / "map.pcd"));
  fs::remove_all(state / "maps");
  const std::string off = run("mapping.enabled=false", "disabled");
  EXPECT_FALSE(fs::exists(state / "map.pcd"));
  EXPECT_FALSE(fs::exists(state / "maps"));
  EXPECT_NE(off.find("mapping.enabled is false"), std::string::npos) << off;
}

}  // namespace
}  // namespace lins::reliability
