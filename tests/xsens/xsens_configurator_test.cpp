// MtiConfigurator: a scripted device answers (or not) and the state machine is checked.
#include <gtest/gtest.h>

#include <string>

#include "drivers/xsens/xbus_framer.hpp"
#include "drivers/xsens/xsens_device_configurator.hpp"
#include "tests/xsens/test_bytes.hpp"

namespace lins::xsens {
namespace {

using Bytes = std::vector<std::uint8_t>;
constexpr TimeNs kMs = kNsPerMs;

// Frames the configurator sent, decoded by our own framer.
std::vector<std::pair<std::uint8_t, Bytes>> sent(MtiConfigurator& c) {
  const ByteSpan out = c.take_output();
  XbusFramer f;
  f.push(out);
  f.finish();
  std::vector<std::pair<std::uint8_t, Bytes>> r;
  XbusFrame fr;
  while (f.next(fr)) r.emplace_back(fr.mid, Bytes(fr.payload.begin(), fr.payload.end()));
  EXPECT_EQ(f.stats().garbage_bytes, 0U);
  return r;
}

XbusFrame reply(std::uint8_t mid, const Bytes& payload) {
  return {kBusMaster, mid, payload};
}

Bytes output_payload(const OutputConfiguration& c) {
  Bytes p(4 * c.count);
  p.resize(write_output_configuration_payload(c.view(), p));
  return p;
}

TEST(XsensConfigurator, DefaultOutputsAreTheImuSet) {
  const auto c = default_imu_outputs(400, NumberFormat::kFp1220);
  ASSERT_EQ(c.count, 6);
  EXPECT_EQ(c.entries[0], (OutputConfigEntry{0x1020, 0xFFFF}));
  EXPECT_EQ(c.entries[1], (OutputConfigEntry{0x1060, 0xFFFF}));
  EXPECT_EQ(c.entries[2], (OutputConfigEntry{0x1010, 0xFFFF}));
  EXPECT_EQ(c.entries[3], (OutputConfigEntry{0x4021, 400}));
  EXPECT_EQ(c.entries[4], (OutputConfigEntry{0x8021, 400}));
  EXPECT_EQ(c.entries[5], (OutputConfigEntry{0xE020, 0xFFFF}));
}

TEST(XsensConfigurator, HappySequence) {
  MtiConfiguratorSettings s;
  s.outputs = default_imu_outputs(200);
  MtiConfigurator c(s);
  c.start(0);
  auto f = sent(c);
  ASSERT_EQ(f.size(), 1U);
  EXPECT_EQ(f[0].first, mid::kGoToConfig);
  EXPECT_EQ(c.state(), ConfiguratorState::kWaitConfigAck);
  // MTData2 still streaming before the ack: ignored.
  c.on_frame(reply(mid::kMtData2, test::hex("10 20 02 00 01")), 1 * kMs);
  EXPECT_TRUE(sent(c).empty());
  c.on_frame(reply(mid::kGoToConfigAck, {}), 2 * kMs);
  f = sent(c);
  ASSERT_EQ(f.size(), 1U);
  EXPECT_EQ(f[0].first, mid::kSetOutputConfiguration);
  EXPECT_EQ(f[0].second, output_payload(s.outputs));
  c.on_frame(reply(mid::kOutputConfiguration, output_payload(s.outputs)), 3 * kMs);
  f = sent(c);
  ASSERT_EQ(f.size(), 1U);
  EXPECT_EQ(f[0].first, mid::kGoToMeasurement);
  EXPECT_FALSE(c.done());
  c.on_frame(reply(mid::kGoToMeasurementAck, {}), 4 * kMs);
  EXPECT_TRUE(c.done());
  EXPECT_FALSE(c.rates_adjusted());
  EXPECT_EQ(c.applied().count, 6);
  EXPECT_EQ(c.commands_sent(), 3U);
  EXPECT_TRUE(c.failure_reason().empty());
}

TEST(XsensConfigurator, TimeoutRetriesThenFails) {
  MtiConfiguratorSettings s;
  s.reply_timeout = 100 * kMs;
  s.max_attempts = 3;
  MtiConfigurator c(s);
  c.start(0);
  EXPECT_EQ(sent(c).size(), 1U);
  c.on_time(99 * kMs);
  EXPECT_TRUE(sent(c).empty());
  EXPECT_EQ(c.deadline(), 100 * kMs);
  c.on_time(100 * kMs);
  auto f = sent(c);
  ASSERT_EQ(f.size(), 1U);
  EXPECT_EQ(f[0].first, mid::kGoToConfig);
  c.on_time(200 * kMs);
  EXPECT_EQ(sent(c).size(), 1U);
  EXPECT_FALSE(c.failed());
  c.on_time(300 * kMs);
  EXPECT_TRUE(c.failed());
  EXPECT_EQ(c.failure(), ConfiguratorFailure::kTimeout);
  EXPECT_NE(std::string(c.failure_reason()).find("GoToConfig"), std::string::npos);
  EXPECT_NE(std::string(c.failure_reason()).find("0x31"), std::string::npos);
  EXPECT_EQ(c.commands_sent(), 3U);
}

TEST(XsensConfigurator, ErrorRepliesRetryThenFailWithCodeText) {
  MtiConfiguratorSettings s;
  s.max_attempts = 2;
  MtiConfigurator c(s);
  c.start(0);
  (void)sent(c);
  c.on_frame(reply(mid::kGoToConfigAck, {}), 1 * kMs);
  (void)sent(c);
  c.on_frame(reply(mid::kError, {33}), 2 * kMs);  // invalid parameter
  auto f = sent(c);
  ASSERT_EQ(f.size(), 1U);
  EXPECT_EQ(f[0].first, mid::kSetOutputConfiguration);  // resent
  c.on_frame(reply(mid::kError, {33}), 3 * kMs);
  EXPECT_TRUE(c.failed());
  EXPECT_EQ(c.failure(), ConfiguratorFailure::kDeviceError);
  EXPECT_EQ(c.last_error_code(), 33);
  const std::string why(c.failure_reason());
  EXPECT_NE(why.find("SetOutputConfiguration"), std::string::npos) << why;
  EXPECT_NE(why.find("invalid parameter"), std::string::npos) << why;
}

TEST(XsensConfigurator, ErrorThenAckSucceeds) {
  MtiConfigurator c(MtiConfiguratorSettings{});
  c.start(0);
  (void)sent(c);
  c.on_frame(reply(mid::kError, {4}), 1 * kMs);
  EXPECT_EQ(sent(c).size(), 1U);
  c.on_frame(reply(mid::kGoToConfigAck, {}), 2 * kMs);
  EXPECT_EQ(c.state(), ConfiguratorState::kWaitOutputConfigAck);
}

TEST(XsensConfigurator, MissingXdiInAckFails) {
  MtiConfiguratorSettings s;
  MtiConfigurator c(s);
  c.start(0);
  c.on_frame(reply(mid::kGoToConfigAck, {}), 1 * kMs);
  OutputConfiguration partial = s.outputs;
  partial.count = 5;  // StatusWord dropped by the device
  c.on_frame(reply(mid::kOutputConfiguration, output_payload(partial)), 2 * kMs);
  EXPECT_TRUE(c.failed());
  EXPECT_EQ(c.failure(), ConfiguratorFailure::kConfigurationMismatch);
  EXPECT_NE(std::string(c.failure_reason()).find("0xE020"), std::string::npos);
}

TEST(XsensConfigurator, RoundedRatesAcceptedAndReported) {
  MtiConfiguratorSettings s;
  s.outputs = default_imu_outputs(300);
  MtiConfigurator c(s);
  c.start(0);
  c.on_frame(reply(mid::kGoToConfigAck, {}), 1 * kMs);
  OutputConfiguration rounded = s.outputs;
  rounded.entries[3].rate_hz = 400;
  rounded.entries[4].rate_hz = 400;
  c.on_frame(reply(mid::kOutputConfiguration, output_payload(rounded)), 2 * kMs);
  EXPECT_EQ(c.state(), ConfiguratorState::kWaitMeasurementAck);
  EXPECT_TRUE(c.rates_adjusted());
  EXPECT_EQ(c.applied().entries[3].rate_hz, 400);
}

TEST(XsensConfigurator, MalformedAckFails) {
  MtiConfigurator c(MtiConfiguratorSettings{});
  c.start(0);
  c.on_frame(reply(mid::kGoToConfigAck, {}), 1 * kMs);
  c.on_frame(reply(mid::kOutputConfiguration, {1, 2, 3}), 2 * kMs);
  EXPECT_EQ(c.failure(), ConfiguratorFailure::kMalformedReply);
}

TEST(XsensConfigurator, WakeUpIsAcknowledgedAndSequenceRestarts) {
  MtiConfigurator c(MtiConfiguratorSettings{});
  c.start(0);
  (void)sent(c);
  c.on_frame(reply(mid::kGoToConfigAck, {}), 1 * kMs);
  (void)sent(c);
  c.on_frame(reply(mid::kWakeUp, {}), 2 * kMs);  // device rebooted
  const auto f = sent(c);
  ASSERT_EQ(f.size(), 2U);
  EXPECT_EQ(f[0].first, mid::kWakeUpAck);
  EXPECT_EQ(f[1].first, mid::kGoToConfig);
  EXPECT_EQ(c.state(), ConfiguratorState::kWaitConfigAck);
}

TEST(XsensConfigurator, EmptyOutputListIsBadSettings) {
  MtiConfiguratorSettings s;
  s.outputs.count = 0;
  MtiConfigurator c(s);
  c.start(0);
  EXPECT_EQ(c.failure(), ConfiguratorFailure::kBadSettings);
  EXPECT_TRUE(c.take_output().empty());
}

}  // namespace
}  // namespace lins::xsens
