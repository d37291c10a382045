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
#include <vector>

#include "drivers/velodyne/vlp16_decoder.hpp"
#include "drivers/xsens/mtdata2_decoder.hpp"
#include "drivers/xsens/xbus_framer.hpp"
#include "lins/io/pcap_source.hpp"
#include "lins/trajectory/tum.hpp"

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
  // Set-up options (issue 13): out of range or malformed values.
  const std::string c = "--scene city --seconds 1 --out /tmp/x ";
  for (const char* bad : {"--lidar hdl32",
                          "--extrinsic-rpy-deg 0,46,0",
                          "--extrinsic-rpy-deg 1,2",
                          "--extrinsic-translation 0,0,2.5",
                          "--extrinsic-xyz -3,0,0",
                          "--extrinsic-xyz 0,0,1 --extrinsic-translation 0,0,1",
                          "--config-extrinsic-error-deg 11,0,0",
                          "--config-extrinsic-error-m 0,1.5,0",
                          "--config-extrinsic-error-m 0:0:0",
                          "--imu-errors perfect",
                          "--imu-errors realistic --no-imu-noise",
                          "--imu-scale-error -0.1",
                          "--imu-scale-error 6",
                          "--imu-misalignment-deg 3",
                          "--still -1",
                          "--still 601",
                          "--start-speed 0",
                          "--start-speed 31",
                          "--lidar-time-offset 0.021",
                          "--lidar-time-offset -0.03",
                          "--world-seed x"}) {
    EXPECT_EQ(run(c + bad), 1) << bad;
  }
  // Valid but never reached by the drive: a clear run-time error.
  EXPECT_EQ(run(c + "--start-speed 25"), 2);
}

std::vector<std::string> files_of_a_run() {
  return {"lidar.pcap", "imu.mtb", "imu.xlog", "groundtruth.tum", "config.yaml"};
}

// The new options at their neutral values (and the old --extrinsic-xyz name) change no byte:
// the default drive stays what existing outputs and the change-indication trajectory hold.
TEST(SimCli, NeutralSetUpOptionsChangeNothing) {
  const fs::path d = fs::temp_directory_path() / ("lins_sim_neutral_" + std::to_string(::getpid()));
  const std::string base = "--scene city --seconds 1.2 --seed 7 --out ";
  ASSERT_EQ(run(base + (d / "a").string()), 0);
  ASSERT_EQ(run(base + (d / "b").string() +
                " --world-seed 7 --imu-errors ideal-bias --lidar-time-offset 0 --lidar vlp16"
                " --extrinsic-translation 0.3,-0.1,0.8 --extrinsic-rpy-deg 1.5,-2,3"
                " --config-extrinsic-error-deg 0,0,0 --config-extrinsic-error-m 0,0,0"),
            0);
  ASSERT_EQ(run(base + (d / "c").string() + " --extrinsic-xyz 0.3,-0.1,0.8 --still 3"), 0);
  for (const std::string& f : files_of_a_run()) {
    EXPECT_EQ(slurp(d / "a" / f), slurp(d / "b" / f)) << f;
    EXPECT_EQ(slurp(d / "a" / f), slurp(d / "c" / f)) << f;
  }
  ASSERT_EQ(run(base + (d / "e").string() + " --world-seed 8"), 0);
  EXPECT_NE(slurp(d / "a" / "lidar.pcap"), slurp(d / "e" / "lidar.pcap"));
  fs::remove_all(d);
}

TEST(SimCli, SetUpOptionsAreRecordedInMetaAndConfig) {
  const fs::path d = fs::temp_directory_path() / ("lins_sim_setup_" + std::to_string(::getpid()));
  ASSERT_EQ(run("--scene parking --seconds 1.5 --seed 3 --world-seed 9 --lidar puck-hires"
                " --extrinsic-translation 0.5,0,1 --extrinsic-rpy-deg 0,30,0"
                " --config-extrinsic-error-deg 1,-1,1.5 --config-extrinsic-error-m 0.05,-0.04,0.05"
                " --imu-errors realistic --imu-scale-error 0.2 --imu-misalignment-deg 0.05"
                " --still 0 --lidar-time-offset 0.01 --out " +
                d.string()),
            0);
  const std::string meta = slurp(d / "meta.json");
  for (const char* key :
       {"\"world_seed\": 9", "\"seed\": 3", "\"model\": \"vlp16_hires\"",
        "\"translation\": [0.5, 0, 1]", "\"rpy_deg\": [0, 30, 0]", "\"rpy_deg\": [1, -1, 1.5]",
        "\"translation_m\": [0.05, -0.04, 0.05]", "\"configured_lidar_in_imu\"",
        "\"mode\": \"realistic\"", "\"scale_error_max\": 0.002", "\"gauss_markov_tau_s\"",
        "\"drift_tau_s\"", "\"rest_s\": 0", "\"time_offset_s\": 0.01", "\"start_speed_mps\": 0"}) {
    EXPECT_NE(meta.find(key), std::string::npos) << key;
  }
  EXPECT_NE(meta.find("\"misalignment_max_rad\": 0.0008726646"), std::string::npos);
  const std::string config = slurp(d / "config.yaml");
  EXPECT_NE(config.find("model: vlp16_hires"), std::string::npos);
  EXPECT_EQ(config.find("translation: [0.5, 0, 1]"), std::string::npos);  // the wrong one
  EXPECT_NE(config.find("translation: [0.55, -0.04, 1.05]"), std::string::npos);
  fs::remove_all(d);
}

// --start-speed 5: the recording starts mid-drive; ground truth, IMU and lidar start together.
TEST(SimCli, StartSpeedStartsTheRecordingMidDrive) {
  const fs::path d = fs::temp_directory_path() / ("lins_sim_moving_" + std::to_string(::getpid()));
  ASSERT_EQ(run("--scene city --seconds 2 --seed 4 --start-speed 5 --out " + d.string()), 0);
  const auto gt = lins::trajectory::read_tum(d / "groundtruth.tum");
  ASSERT_EQ(gt.size(), 800U);
  EXPECT_EQ(gt[0].p.norm(), 0.0);  // anchored at the first pose, as from rest
  const double dt = 1.0 / 400.0;
  EXPECT_NEAR((gt[1].p - gt[0].p).norm() / dt, 5.0, 0.1);
  // Specific force and rate from the ground truth vs the first IMU frame (bias ~0.02 m/s^2,
  // 1.5e-3 rad/s; noise 0.012 m/s^2, 3.5e-3 rad/s at 400 Hz).
  const Eigen::Vector3d acc = (gt[2].p - 2.0 * gt[1].p + gt[0].p) / (dt * dt);
  const Eigen::Vector3d f =
      gt[0].q.toRotationMatrix().transpose() * (acc + Eigen::Vector3d(0.0, 0.0, 9.80665));
  EXPECT_GT(acc.head<2>().norm(), 0.3);  // still speeding up
  const Eigen::AngleAxisd step(gt[0].q.inverse() * gt[1].q);
  const Eigen::Vector3d omega = step.axis() * step.angle() / dt;
  std::ifstream mtb(d / "imu.mtb", std::ios::binary);
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(mtb)), {});
  lins::xsens::XbusFramer framer;
  bool first = true;
  framer.push(lins::ByteSpan(bytes.data(), bytes.size()), [&](const lins::xsens::XbusFrame& fr) {
    if (!first) return;
    first = false;
    const auto msg = lins::xsens::decode_mtdata2(fr.payload);
    ASSERT_TRUE(msg.has_value());
    EXPECT_EQ(msg->utc_time_ns, gt[0].time);
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(msg->acceleration[a], f[a], 0.15) << a;
      EXPECT_NEAR(msg->rate_of_turn[a], omega[a], 0.012) << a;
    }
  });
  EXPECT_FALSE(first);
  lins::io::PcapSource pcap(d / "lidar.pcap");
  lins::io::SourceRecord rec;
  do {  // the first position packet may come first
    ASSERT_EQ(pcap.read(rec, std::chrono::milliseconds(0)), lins::io::ReadStatus::kOk);
  } while (rec.data.size() != 1206U);
  const lins::Vlp16Decoder vlp({});
  lins::PacketPoints pts;
  ASSERT_TRUE(vlp.decode(lins::ByteSpan(rec.data.data(), rec.data.size()), pts).has_value());
  EXPECT_EQ(static_cast<std::int64_t>(pts.stamp.us_past_hour),
            (gt[0].time / 1000) % 3'600'000'000LL);
  const std::string meta = slurp(d / "meta.json");
  EXPECT_NE(meta.find("\"start_speed_mps\": 5"), std::string::npos);
  const std::string key = "\"first_speed_mps\": ";
  const std::size_t at = meta.find(key);
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(std::stod(meta.substr(at + key.size())), 5.0, 1e-3);  // 3D: with the road slope
  fs::remove_all(d);
}

}  // namespace
