// EstimateFuser: the newest pure odometry under the newest map correction (issue 5: the
// odometry keeps the pose between map updates; a late map result re-issues the newest PO).
#include <gtest/gtest.h>

#include "src/app/processing_chain.hpp"

namespace lins::app {
namespace {

OdometryUpdate odometry(TimeNs t, double x) {
  OdometryUpdate o;
  o.time = t;
  o.pose.translation() = Eigen::Vector3d(x, 0, 0);
  o.velocity = Eigen::Vector3d(1, 0, 0);
  o.gravity_body = Eigen::Vector3d(0, 0, -9.81);
  return o;
}

mapping::MappingOutput correction(TimeNs t, const Eigen::Isometry3d& c) {
  mapping::MappingOutput m;
  m.time = t;
  m.correction = c;
  return m;
}

TEST(EstimateFuser, OdometryCarriesThePoseUnderTheNewestCorrection) {
  EstimateFuser f;
  const EstimateUpdate u0 = f.on_odometry(odometry(100, 1.0));
  EXPECT_FALSE(u0.mapped);
  EXPECT_DOUBLE_EQ(u0.state.p.x(), 1.0);

  Eigen::Isometry3d c = Eigen::Isometry3d::Identity();
  c.linear() = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  c.translation() = Eigen::Vector3d(0, 2, 0);
  // The refinement of the scan at t=100 finishes after the odometry of t=200 arrived.
  (void)f.on_odometry(odometry(200, 2.0));
  const auto re = f.on_mapping(correction(100, c));
  ASSERT_TRUE(re.has_value());
  EXPECT_EQ(re->time, 200);  // the newest odometry, re-issued
  EXPECT_TRUE(re->mapped);
  EXPECT_TRUE(re->state.p.isApprox(c * Eigen::Vector3d(2, 0, 0)));
  EXPECT_TRUE(re->state.v.isApprox(c.linear() * Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(re->state.g.isApprox(c.linear() * Eigen::Vector3d(0, 0, -9.81)));
  EXPECT_TRUE(re->odometry_pose.translation().isApprox(Eigen::Vector3d(2, 0, 0)));

  // Later odometry uses the correction without a map update.
  const EstimateUpdate u3 = f.on_odometry(odometry(300, 3.0));
  EXPECT_TRUE(u3.state.p.isApprox(c * Eigen::Vector3d(3, 0, 0)));
}

TEST(EstimateFuser, ACorrectionNewerThanTheOdometryWaitsAndResetsAreReportedOnce) {
  EstimateFuser f;
  EXPECT_FALSE(f.on_mapping(correction(100, Eigen::Isometry3d::Identity())).has_value());
  OdometryUpdate o = odometry(100, 1.0);
  o.reset = true;
  o.status = PoseStatus::kReset;
  const EstimateUpdate u = f.on_odometry(o);
  EXPECT_TRUE(u.reset);
  EXPECT_EQ(u.status, PoseStatus::kReset);
  EXPECT_FALSE(f.on_mapping(correction(200, Eigen::Isometry3d::Identity())).has_value());
  const auto re = f.on_mapping(correction(100, Eigen::Isometry3d::Identity()));
  ASSERT_TRUE(re.has_value());
  EXPECT_FALSE(re->reset);  // the reset went out with the odometry already
  EXPECT_EQ(re->status, PoseStatus::kTracking);
}

}  // namespace
}  // namespace lins::app
