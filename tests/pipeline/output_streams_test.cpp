// output.streams and mavlink.* from the configuration to the publisher: YAML lists, errors that
// name the stream, the one-stream shorthand, --set, the baud check's numbers; and MAVLink's
// reset_counter stepping on every jump of the published pose (output stage).
#include <gtest/gtest.h>

#include <string>

#include "lins/core/config_loader.hpp"
#include "src/app/processing_chain.hpp"
#include "src/app/run_outputs.hpp"

namespace lins::app {
namespace {

Config from_yaml(const std::string& text, const std::vector<std::string>& set = {}) {
  return load_config_from_string(text, "test.yaml", set);
}

std::string error_of(const std::string& text, const std::vector<std::string>& set = {}) {
  try {
    (void)from_yaml(text, set);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

constexpr const char* kTwoStreams = R"(
output:
  streams:
    - destination: "127.0.0.1:14550"
      format: mavlink
      rate_hz: 30
    - serial: /dev/ttyS1
      baud: 921600
      format: mavlink
mavlink:
  system_id: 7
  component_id: 191
)";

TEST(OutputStreamsConfig, ListOfStreamsWithIds) {
  const Config c = from_yaml(kTwoStreams);
  ASSERT_EQ(c.output.streams.size(), 2U);
  EXPECT_EQ(c.output.streams[0].destination, "127.0.0.1:14550");
  EXPECT_EQ(c.output.streams[0].rate_hz, 30.0);
  EXPECT_EQ(c.output.streams[1].serial, "/dev/ttyS1");
  EXPECT_EQ(c.output.streams[1].baud, 921600U);
  EXPECT_EQ(c.output.streams[1].rate_hz, 0.0);
  const pipeline::PublisherConfig p = publisher_config(c);
  ASSERT_EQ(p.streams.size(), 2U);
  for (const auto& s : p.streams) {
    EXPECT_EQ(s.format, pipeline::PoseFormat::kMavlink);
    EXPECT_EQ(s.system_id, 7);
    EXPECT_EQ(s.component_id, 191);
  }
  // The dump (with the unused shorthand keys in it) reads back to the same configuration.
  EXPECT_EQ(from_yaml(dump_config(c)), c);
  // Beside a list, the shorthand is not a stream.
  const Config both = from_yaml(std::string(kTwoStreams) + "\n",
                                {"output.destination=\"10.1.1.1:9\"", "output.format=linsd"});
  EXPECT_EQ(publisher_config(both).streams.size(), 2U);
  EXPECT_EQ(publisher_config(both).streams[0].destination, "127.0.0.1:14550");
}

TEST(OutputStreamsConfig, ShorthandIsOneStreamAtEveryImuSample) {
  const Config c = from_yaml("output:\n  destination: \"[::1]:9000\"\n  format: mavlink\n");
  const pipeline::PublisherConfig p = publisher_config(c);
  ASSERT_EQ(p.streams.size(), 1U);
  EXPECT_EQ(p.streams[0].destination, "[::1]:9000");
  EXPECT_EQ(p.streams[0].format, pipeline::PoseFormat::kMavlink);
  EXPECT_EQ(p.streams[0].rate_hz, 0.0);
  EXPECT_EQ(p.streams[0].system_id, 1) << "default: ArduPilot's and PX4's default vehicle id";
  EXPECT_EQ(p.streams[0].component_id, 197);
}

TEST(OutputStreamsConfig, SetReplacesTheWholeList) {
  const Config c = from_yaml(
      "output:\n  destination: \"127.0.0.1:9870\"\n",
      {"output.streams=[{serial: /dev/ttyUSB1, baud: 57600, format: mavlink, rate_hz: 10}]",
       "mavlink.system_id=3"});
  ASSERT_EQ(c.output.streams.size(), 1U) << "--set output.streams over a file's shorthand";
  EXPECT_EQ(c.output.streams[0].serial, "/dev/ttyUSB1");
  EXPECT_EQ(c.mavlink.system_id, 3);
  EXPECT_EQ(from_yaml(kTwoStreams, {"output.streams=[]"}).output.streams.size(), 0U);
}

TEST(OutputStreamsConfig, ErrorsNameTheStreamAndTheField) {
  const auto has = [](const std::string& what, const std::string& part) {
    EXPECT_NE(what.find(part), std::string::npos) << what;
  };
  has(error_of("output:\n  streams:\n    - destination: \"a:1\"\n      serial: /dev/x\n"),
      "stream 0 (line 3): give exactly one of destination");
  has(error_of("output:\n  streams:\n    - {destination: \"a:1\"}\n    - {serial: /dev/x, baud: "
               "1234}\n"),
      "stream 1 (line 4): 'baud': not a standard serial baud rate");
  has(error_of("output:\n  streams:\n    - {destination: \"a:1\", baud: 57600}\n"),
      "'baud' applies to serial streams only");
  has(error_of("output:\n  streams:\n    - {destination: \"a:1\", speed: 3}\n"),
      "'speed': unknown key");
  has(error_of("output:\n  streams:\n    - {destination: \"a:1\", rate_hz: -1}\n"),
      "'rate_hz': value -1 out of range");
  has(error_of("output:\n  streams:\n    - {destination: \"a:1\", format: json}\n"), "'format'");
  has(error_of("output:\n  streams:\n    - {destination: \"a\"}\n"), "expected host:port");
  has(error_of("output:\n  streams: {destination: \"a:1\"}\n"), "expected a list of streams");
  has(error_of("mavlink:\n  system_id: 0\n"), "mavlink.system_id");
  has(error_of("mavlink:\n  component_id: 256\n"), "mavlink.component_id");
  std::string many = "output:\n  streams:\n";
  for (int i = 0; i < 9; ++i) many += "    - {destination: \"a:1\"}\n";
  has(error_of(many), "at most 8 streams, got 9");
}

TEST(OutputStreamsConfig, BaudCheckWarnsWithTheNumbers) {
  Config c = from_yaml(
      "imu:\n  rate_hz: 400\noutput:\n  streams:\n"
      "    - {serial: /dev/ttyS1, baud: 57600, format: mavlink}\n"
      "    - {serial: /dev/ttyS2, baud: 57600, format: mavlink, rate_hz: 20}\n"
      "    - {serial: /dev/ttyS3, baud: 115200, format: linsd, rate_hz: 100}\n"
      "    - {destination: \"127.0.0.1:1\", rate_hz: 1000}\n");
  const auto w = output_stream_warnings(c);
  ASSERT_EQ(w.size(), 3U) << (w.empty() ? "" : w[0]);
  // 245 B x 400 Hz + 21 B/s = 98021 B/s vs 5760 B/s; (5760 - 21) / 245 = 23.4.
  EXPECT_NE(w[0].find("output stream 0 (serial /dev/ttyS1 @ 57600 baud)"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("245 B x 400 Hz + 21 B/s heartbeat = 98021 B/s"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("carries 5760 B/s"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("rate_hz <= 23"), std::string::npos) << w[0];
  // 20 Hz fits (4921 B/s); linsd 188 B x 100 Hz = 18800 B/s > 11520 B/s.
  EXPECT_NE(w[1].find("output stream 2"), std::string::npos) << w[1];
  EXPECT_NE(w[1].find("188 B x 100 Hz = 18800 B/s"), std::string::npos) << w[1];
  EXPECT_NE(w[2].find("rate_hz 1000 is above imu.rate_hz 400"), std::string::npos) << w[2];
}

// ---- reset_counter through the output stage -------------------------------------------------

EstimateUpdate estimate_at(TimeNs t, double x, bool reset) {
  EstimateUpdate u;
  u.time = t;
  u.state.time = t;
  u.state.p = Eigen::Vector3d(x, 0, 0);
  u.state.g = Eigen::Vector3d(0, 0, -9.81);
  u.covariance = Eigen::Matrix<double, 6, 6>::Identity() * 1e-4;
  u.reset = reset;
  u.status = reset ? PoseStatus::kReset : PoseStatus::kTracking;
  return u;
}

TEST(OutputStageMavlink, ResetCounterStepsOnEveryJumpOfThePublishedPose) {
  OutputStage out(nullptr, nullptr);
  ImuSample s;
  s.accel = {0.0, 0.0, 9.81};
  TimeNs t = 1'700'000'000LL * kNsPerSec;
  const auto step = [&] {
    t += 2'500'000;
    s.time = t;
    return pipeline::odometry_from_pose(out.process_imu(s, t));
  };
  EXPECT_EQ(step().quality, -1) << "initializing: no estimate";
  out.process_estimate(estimate_at(t, 0.0, false));
  const auto first = step();
  EXPECT_EQ(first.quality, 100);
  const std::uint8_t c0 = first.reset_counter;
  out.process_estimate(estimate_at(t, 0.5, false));  // a small correction: blended, no jump
  EXPECT_EQ(step().reset_counter, c0);
  out.process_estimate(estimate_at(t, 20.0, false));  // a large correction: applied at once
  const auto snapped = step();
  EXPECT_EQ(snapped.reset_counter, static_cast<std::uint8_t>(c0 + 1));
  EXPECT_NEAR(snapped.position[0], 20.0, 0.1);
  out.process_estimate(estimate_at(t, 20.0, true));  // a filter reset
  const auto after_reset = step();
  EXPECT_EQ(after_reset.reset_counter, static_cast<std::uint8_t>(c0 + 2));
  EXPECT_EQ(after_reset.quality, 50) << "valid, lower confidence; the counter tells the jump";
  EXPECT_EQ(step().reset_counter, static_cast<std::uint8_t>(c0 + 2));
}

}  // namespace
}  // namespace lins::app
