// IMU errors beyond the estimator's model (issue 13): scale factors and misalignment show in
// the measured signals by exactly the drawn amounts (also through the float32 MTData2 frames),
// the Gauss-Markov bias has its stationary sigma and correlation time at 100 / 200 / 400 Hz, the
// warm-up drift follows its curve, and realistic draws stay within their stated bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "drivers/xsens/mtdata2_decoder.hpp"
#include "drivers/xsens/xbus_framer.hpp"
#include "lins/common/angles.hpp"
#include "tools/lins-sim/imu_model.hpp"
#include "tools/lins-sim/metadata.hpp"
#include "tools/lins-sim/simulator.hpp"

namespace lins::sim {
namespace {

const ImuNoiseModel kNoNoise{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};

TEST(SimImuErrors, RealisticDrawsStayWithinTheirBoundsAndFollowTheSeed) {
  const ImuErrorSpec spec = imu_error_spec(ImuErrorMode::kRealistic);
  EXPECT_EQ(spec.scale_max, 0.003);
  EXPECT_NEAR(spec.misalignment_max_rad, 0.1 * kDegToRad, 1e-15);
  const ImuErrorModel a = draw_imu_errors(spec, 1);
  const ImuErrorModel b = draw_imu_errors(spec, 1);
  const ImuErrorModel c = draw_imu_errors(spec, 2);
  EXPECT_EQ(a.accel.matrix(), b.accel.matrix());
  EXPECT_NE(a.accel.matrix(), c.accel.matrix());
  for (const TriadErrors* e : {&a.accel, &a.gyro, &c.accel, &c.gyro}) {
    EXPECT_LE(e->scale.cwiseAbs().maxCoeff(), 0.003);
    EXPECT_GT(e->scale.cwiseAbs().maxCoeff(), 0.0003);
    EXPECT_LE(e->misalignment.cwiseAbs().maxCoeff(), 0.1 * kDegToRad);
    EXPECT_GT(e->misalignment.cwiseAbs().maxCoeff(), 0.01 * kDegToRad);
    EXPECT_EQ(e->misalignment.diagonal().norm(), 0.0);
    EXPECT_GE(e->gauss_markov_tau_s, 60.0);
    EXPECT_LE(e->gauss_markov_tau_s, 300.0);
    EXPECT_GE(e->drift_tau_s, 120.0);
    EXPECT_LE(e->drift_tau_s, 600.0);
    EXPECT_GT(e->gauss_markov_sigma, 0.0);
    EXPECT_GT(e->drift_amplitude.norm(), 0.0);
  }
  // Only the scale/misalignment override: no bias terms.
  ImuErrorSpec only_scale;
  only_scale.scale_max = 0.003;
  const ImuErrorModel s = draw_imu_errors(only_scale, 1);
  EXPECT_EQ(s.accel.scale, a.accel.scale);  // same draw, whatever else is on
  EXPECT_FALSE(s.accel.has_bias_terms());
  EXPECT_FALSE(draw_imu_errors(imu_error_spec(ImuErrorMode::kIdealBias), 1).any());
}

TEST(SimImuErrors, ScaleAndMisalignmentMultiplyTheTrueSignals) {
  ImuErrorSpec spec;
  spec.scale_max = 0.003;
  spec.misalignment_max_rad = 0.1 * kDegToRad;
  const ImuErrorModel e = draw_imu_errors(spec, 9);
  ImuModel imu(kNoNoise, 400.0, 9, e);
  TrajectoryState s;
  s.R = rotation_from_euler(0.3, -0.2, 1.0);
  s.a = Eigen::Vector3d(1.5, -0.7, 0.2);
  s.omega_body = Eigen::Vector3d(0.2, -0.1, 0.5);
  const ImuReading r = imu.sample(s);
  EXPECT_LT((r.accel - e.accel.matrix() * s.specific_force()).norm(), 1e-12);
  EXPECT_LT((r.gyro - e.gyro.matrix() * s.omega_body).norm(), 1e-15);
  // Per axis: the diagonal is the scale error, the rest the misalignment (small angles).
  const Eigen::Vector3d f = s.specific_force();
  for (int i = 0; i < 3; ++i) {
    const double expected = (1.0 + e.accel.scale[i]) * f[i] + e.accel.misalignment.row(i).dot(f);
    EXPECT_NEAR(r.accel[i], expected, 1e-12);
  }
  EXPECT_GT((r.accel - f).norm(), 1e-3);  // 0.3 % of ~10 m/s^2 is visible
}

class SimGaussMarkov : public ::testing::TestWithParam<double> {};

TEST_P(SimGaussMarkov, HasItsSigmaAndCorrelationTimeAtEveryRate) {
  const double rate = GetParam();
  ImuErrorModel e;
  e.gyro.gauss_markov_sigma = 1e-3;
  e.gyro.gauss_markov_tau_s = 1.0;
  ImuModel imu(kNoNoise, rate, 3, e);
  const TrajectoryState rest;
  const auto n = static_cast<std::size_t>(rate * 4000.0);  // 4000 correlation times
  std::vector<double> b(n);
  for (std::size_t k = 0; k < n; ++k) b[k] = imu.sample(rest).gyro.x();
  double var = 0.0;
  double lag = 0.0;
  const auto one_tau = static_cast<std::size_t>(rate);
  for (std::size_t k = 0; k + one_tau < n; ++k) {
    var += b[k] * b[k];
    lag += b[k] * b[k + one_tau];
  }
  EXPECT_NEAR(std::sqrt(var / static_cast<double>(n - one_tau)), 1e-3, 0.05e-3);
  EXPECT_NEAR(lag / var, std::exp(-1.0), 0.05);
}

INSTANTIATE_TEST_SUITE_P(Rates, SimGaussMarkov, ::testing::Values(100.0, 200.0, 400.0));

TEST(SimImuErrors, WarmUpDriftFollowsItsCurve) {
  ImuErrorModel e;
  e.accel.drift_amplitude = Eigen::Vector3d(0.01, -0.005, 0.002);
  e.accel.drift_tau_s = 200.0;
  ImuModel imu(kNoNoise, 100.0, 3, e);
  const TrajectoryState rest;
  for (int k = 0; k <= 60'000; ++k) {  // 10 minutes
    const ImuReading r = imu.sample(rest);
    if (k % 6000 != 0) continue;
    const double t = k / 100.0;
    const Eigen::Vector3d drift = e.accel.drift_amplitude * (1.0 - std::exp(-t / 200.0));
    EXPECT_LT((r.accel_bias - drift).norm(), 1e-15) << t;
    EXPECT_LT((r.accel - rest.specific_force() - drift).norm(), 1e-12) << t;
  }
}

// A whole run: the decoded float32 frames equal the drawn matrices times the truth.
class FrameSink final : public SimSink {
 public:
  void on_datagram(const Datagram& /*d*/) override {}
  void on_imu(const ImuFrame& f) override { frames.push_back(f); }
  std::vector<ImuFrame> frames;
};

TEST(SimImuErrors, DecodedFramesCarryTheDrawnScaleAndMisalignment) {
  SimOptions o;
  o.scene = SceneKind::kCity;
  o.seconds = 8.0;
  o.seed = 5;
  o.imu_rate_hz = 200.0;
  o.imu_errors = ImuErrorMode::kNone;
  o.imu_scale_error_max = 0.003;
  o.imu_misalignment_max_rad = 0.1 * kDegToRad;
  FrameSink sink;
  (void)run_simulation(o, sink);
  const ImuErrorModel e = o.imu_error_model();
  ASSERT_EQ(sink.frames.size(), 1600U);
  double excess = -1.0;  // largest deviation from M * truth beyond float32 rounding
  double seen = 0.0;
  for (const ImuFrame& f : sink.frames) {
    xsens::XbusFramer framer;
    framer.push(ByteSpan(f.bytes.data(), f.size), [&](const xsens::XbusFrame& fr) {
      const auto msg = xsens::decode_mtdata2(fr.payload);
      ASSERT_TRUE(msg.has_value());
      const Eigen::Vector3d accel(msg->acceleration[0], msg->acceleration[1], msg->acceleration[2]);
      const Eigen::Vector3d gyro(msg->rate_of_turn[0], msg->rate_of_turn[1], msg->rate_of_turn[2]);
      const Eigen::Vector3d fa = e.accel.matrix() * f.truth.specific_force();
      const Eigen::Vector3d fg = e.gyro.matrix() * f.truth.omega_body;
      excess = std::max(excess, (accel - fa).norm() - 2e-6 * fa.norm());  // float32
      excess = std::max(excess, (gyro - fg).norm() - 2e-6 * fg.norm() - 1e-9);
      seen = std::max(seen, (accel - f.truth.specific_force()).norm());
    });
  }
  EXPECT_LT(excess, 0.0);
  EXPECT_GT(seen, 0.01);  // the errors are there: 0.3 % of gravity is 0.03 m/s^2
  const std::string meta = make_meta_json(o, SimSummary{});
  EXPECT_NE(meta.find("\"mode\": \"none\""), std::string::npos);
  EXPECT_NE(meta.find("\"scale_error_max\": 0.003"), std::string::npos);
  char scale[64];
  std::snprintf(scale, sizeof scale, "\"scale_error\": [%.10g", e.accel.scale.x());
  EXPECT_NE(meta.find(scale), std::string::npos) << scale;
}

}  // namespace
}  // namespace lins::sim
