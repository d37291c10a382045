// The lins-sim program: writes every output file, records injected faults in meta.json, and
// rejects bad arguments with a non-zero exit.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

int run(const std::string& args) {
  const std::string cmd = std::string(LINS_SIM_EXE) + " " + args + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(SimCli, WritesAllOutputsAndReportsFaults) {
  const fs::path d = fs::temp_directory_path() / ("lins_sim_cli_" + std::to_string(::getpid()));
  ASSERT_EQ(run("--scene parking --seconds 1.5 --seed 2 --lidar rs16 --imu-rate 200 --return dual"
                " --imu-gap 0.5:0.1 --lidar-blackout 1:0.2 --out " +
                d.string()),
            0);
  for (const char* f :
       {"lidar.pcap", "imu.mtb", "imu.xlog", "groundtruth.tum", "config.yaml", "meta.json"}) {
    EXPECT_TRUE(fs::exists(d / f)) << f;
    EXPECT_GT(fs::file_size(d / f), 100U) << f;
  }
  EXPECT_EQ(fs::file_size(d / "imu.mtb"), (300U - 20U) * 69U);  // 200 Hz, 0.1 s gap
  const std::string meta = slurp(d / "meta.json");
  EXPECT_NE(meta.find("\"model\": \"rs16\""), std::string::npos);
  EXPECT_NE(meta.find("\"return_mode\": \"dual\""), std::string::npos);
  EXPECT_NE(meta.find("\"imu_dropped_total\": 20"), std::string::npos);
  EXPECT_NE(meta.find("\"blackout_packets\": ["), std::string::npos);
  EXPECT_NE(slurp(d / "config.yaml").find("model: rs16"), std::string::npos);
  fs::remove_all(d);
}

TEST(SimCli, RejectsBadArguments) {
  EXPECT_EQ(run("--scene nowhere --seconds 1 --out /tmp/x"), 1);
  EXPECT_EQ(run("--scene city --seconds 1 --imu-rate 300 --out /tmp/x"), 1);
  EXPECT_EQ(run("--scene city --seconds 1"), 1);  // no --out
  EXPECT_EQ(run("--scene city --seconds 1 --imu-gap 5 --out /tmp/x"), 1);
  EXPECT_EQ(run("--scene city --seconds -1 --out /tmp/x"), 1);
}

}  // namespace
