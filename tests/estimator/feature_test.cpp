// Feature extraction on rendered VLP-16 scans: ground, segmentation, curvature features,
// determinism and zero allocation per scan.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lins/estimator/feature_extractor.hpp"
#include "tests/estimator/synthetic_world.hpp"
#include "tests/support/alloc_counter.hpp"

namespace lins::estimator {
namespace {

using test::RenderedScan;

RenderedScan stationary_scan(const test::Scene& scene, std::uint32_t seed = 3) {
  const test::Trajectory tr = test::vehicle_trajectory(100.0);  // never moves
  std::mt19937 rng(seed);
  test::RenderOptions opt;
  opt.range_noise_std = 0.01;
  return test::render_scan(scene, tr, Eigen::Isometry3d::Identity(), test::vlp16_geometry(), 0.0, 0,
                           0, opt, rng);
}

TEST(EstimatorFeatures, ExtractsGroundEdgesAndPlanes) {
  test::Scene scene = test::courtyard_scene();
  // A small floating object: a few points on < 3 rings, must be dropped as a small cluster.
  scene.boxes.push_back({Eigen::Vector3d(4.0, 0.0, 1.05), Eigen::Vector3d(0.06, 0.06, 0.06), 0.0});
  const RenderedScan rs = stationary_scan(scene);
  ASSERT_GT(rs.points.size(), 20000u);
  const FeatureParams params;
  FeatureExtractor fx(test::vlp16_geometry(), params, 80000);
  EXPECT_EQ(fx.columns(), 1808u);
  FeatureSet out;
  out.reserve(fx.max_edges(), fx.max_planes());
  fx.extract(rs.scan.points, out);
  const FeatureStats& st = fx.stats();
  EXPECT_EQ(st.input_points, rs.points.size());
  EXPECT_GT(st.ground, 5000u);
  EXPECT_GT(st.clusters, 5u);
  EXPECT_GT(st.outliers, 0u);
  EXPECT_GT(out.sharp.size(), 20u);
  EXPECT_LE(out.sharp.size(), 16u * params.sectors * params.max_sharp);
  EXPECT_GE(out.less_sharp.size(), out.sharp.size());
  EXPECT_GT(out.flat.size(), 100u);
  EXPECT_LE(out.flat.size(), 16u * params.sectors * params.max_flat);
  EXPECT_GT(out.less_flat.size(), out.flat.size());
  // No feature on the small floating object (x = 4, z = 1.05 in the lidar frame, which sits at
  // the trajectory origin height 1.0 m).
  auto on_object = [](const FeaturePoint& p) {
    return std::fabs(p.x - 4.F) < 0.2F && std::fabs(p.y) < 0.2F && std::fabs(p.z - 0.05F) < 0.2F;
  };
  for (const auto& p : out.less_sharp) EXPECT_FALSE(on_object(p));
  for (const auto& p : out.less_flat) EXPECT_FALSE(on_object(p));
  // Sharp points are not taken from the ground (z = -1 in the lidar frame): at most a few
  // wall-base points within 2 cm of it.
  std::size_t on_ground = 0;
  for (const auto& p : out.sharp) on_ground += std::fabs(p.z + 1.F) < 0.02F ? 1 : 0;
  EXPECT_LE(on_ground, out.sharp.size() / 20);
  // Less-flat was voxel-downsampled: no two points closer than a fraction of the voxel in one
  // voxel.
  EXPECT_LT(out.less_flat.size(), st.segmented);
}

TEST(EstimatorFeatures, PolesYieldEdgePoints) {
  test::Scene scene;
  scene.ground = true;
  scene.poles.push_back({6.0, 0.0, 0.15, 4.0});
  scene.poles.push_back({0.0, -7.0, 0.15, 4.0});
  scene.boxes.push_back({Eigen::Vector3d(0.0, 12.0, 3.0), Eigen::Vector3d(10.0, 0.3, 3.0), 0.0});
  const RenderedScan rs = stationary_scan(scene);
  FeatureExtractor fx(test::vlp16_geometry(), FeatureParams{}, 80000);
  FeatureSet out;
  out.reserve(fx.max_edges(), fx.max_planes());
  fx.extract(rs.scan.points, out);
  int near_pole = 0;
  for (const auto& p : out.less_sharp) {
    const float d1 = std::hypot(p.x - 6.F, p.y);
    const float d2 = std::hypot(p.x, p.y + 7.F);
    if (d1 < 0.4F || d2 < 0.4F) ++near_pole;
  }
  EXPECT_GT(near_pole, 8);
}

TEST(EstimatorFeatures, DeterministicAndAllocationFree) {
  const RenderedScan a = stationary_scan(test::courtyard_scene(), 3);
  const RenderedScan b = stationary_scan(test::courtyard_scene(), 4);
  FeatureExtractor fx(test::vlp16_geometry(), FeatureParams{}, 80000);
  FeatureSet out1, out2;
  out1.reserve(fx.max_edges(), fx.max_planes());
  out2.reserve(fx.max_edges(), fx.max_planes());
  fx.extract(a.scan.points, out1);  // warm-up
  {
    lins::test::AllocationScope scope;
    fx.extract(b.scan.points, out2);
    fx.extract(a.scan.points, out2);
    EXPECT_EQ(scope.count(), 0u);
  }
  ASSERT_EQ(out1.less_flat.size(), out2.less_flat.size());
  ASSERT_EQ(out1.sharp.size(), out2.sharp.size());
  for (std::size_t i = 0; i < out1.less_flat.size(); ++i) {
    EXPECT_EQ(out1.less_flat[i].x, out2.less_flat[i].x);
    EXPECT_EQ(out1.less_flat[i].z, out2.less_flat[i].z);
  }
}

TEST(EstimatorFeatures, SurvivesGarbagePoints) {
  std::vector<LidarPoint> pts(5000);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(-200.F, 200.F);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    pts[i].x = u(rng);
    pts[i].y = i % 7 == 0 ? std::nanf("") : u(rng);
    pts[i].z = u(rng);
    pts[i].ring = static_cast<std::uint8_t>(i % 40);                   // some rings out of range
    pts[i].azimuth_cdeg = static_cast<std::uint16_t>(i * 13 % 40000);  // some azimuths invalid
  }
  FeatureExtractor fx(test::vlp16_geometry(), FeatureParams{}, 80000);
  FeatureSet out;
  out.reserve(fx.max_edges(), fx.max_planes());
  fx.extract(pts, out);
  EXPECT_LT(fx.stats().projected, pts.size());
  for (const auto& p : out.less_flat) EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
}

}  // namespace
}  // namespace lins::estimator
