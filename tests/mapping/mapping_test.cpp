// Tests of the mapping module: voxel map, scan-to-map registration, the refiner stage, PCD export.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>

#include "lins/mapping/map_refiner.hpp"
#include "lins/mapping/pcd_writer.hpp"
#include "lins/mapping/scan_to_map.hpp"
#include "lins/mapping/voxel_map.hpp"
#include "tests/mapping/synthetic_scene.hpp"
#include "tests/support/alloc_counter.hpp"

namespace lins::mapping {
namespace {

Eigen::Isometry3d make_pose(double x, double y, double z, double yaw, double pitch = 0,
                            double roll = 0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(x, y, z);
  return t;
}

double rot_err(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

TEST(MappingVoxelMap, NearestMatchesBruteForce) {
  VoxelMap map({1.0F, 0.0F, 10'000});
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-5.F, 5.F);
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 3000; ++i) {
    Eigen::Vector3f p(u(rng), u(rng), u(rng) * 0.2F);
    if (map.insert(p)) pts.push_back(p);
  }
  ASSERT_EQ(map.point_count(), pts.size());
  Neighbours nb;
  for (int q = 0; q < 200; ++q) {
    const Eigen::Vector3f query(u(rng), u(rng), u(rng) * 0.2F);
    map.nearest(query, 5, 0.5F, nb);
    std::vector<float> d;
    for (const auto& p : pts) {
      const float sq = (p - query).squaredNorm();
      if (sq <= 0.25F) d.push_back(sq);
    }
    std::sort(d.begin(), d.end());
    // Every true neighbour within 0.5 m lies in the 2x2x2 searched voxels (half a voxel margin).
    ASSERT_EQ(nb.count, static_cast<int>(std::min<std::size_t>(5, d.size())));
    for (int i = 0; i < nb.count; ++i) EXPECT_FLOAT_EQ(nb.sq_dist[i], d[i]);
  }
}

// Neighbour voxels are skipped when their nearest face is farther than the k-th neighbour
// found: the result must still equal a brute-force search, for k = 1, 5, 8, up to the full
// half-voxel margin, on a dense map (many skips) and a sparse one (few).
TEST(MappingVoxelMap, SkippedNeighbourVoxelsNeverHideANearerPoint) {
  for (const float spacing : {0.05F, 0.3F}) {
    VoxelMap map({1.0F, spacing, 20'000});
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-4.F, 4.F);
    std::vector<Eigen::Vector3f> pts;
    for (int i = 0; i < 20'000; ++i) {
      Eigen::Vector3f p(u(rng), u(rng), u(rng) * 0.25F);
      if (map.insert(p)) pts.push_back(p);
    }
    Neighbours nb;
    for (const int k : {1, 5, 8}) {
      for (int q = 0; q < 300; ++q) {
        const Eigen::Vector3f query(u(rng) * 0.9F, u(rng) * 0.9F, u(rng) * 0.2F);
        map.nearest(query, k, 0.5F, nb);
        std::vector<float> d;
        for (const auto& p : pts) {
          const float sq = (p - query).squaredNorm();
          if (sq <= 0.25F) d.push_back(sq);
        }
        std::sort(d.begin(), d.end());
        ASSERT_EQ(nb.count, static_cast<int>(std::min<std::size_t>(k, d.size())))
            << "spacing " << spacing << " k " << k;
        for (int i = 0; i < nb.count; ++i) {
          ASSERT_FLOAT_EQ(nb.sq_dist[i], d[i]) << "spacing " << spacing << " k " << k;
          ASSERT_FLOAT_EQ((nb.points[i] - query).squaredNorm(), d[i]);
        }
      }
    }
  }
}

TEST(MappingVoxelMap, SpacingCapAndFullPoolAreCounted) {
  VoxelMap map({1.0F, 0.2F, 2});
  EXPECT_TRUE(map.insert({0.1F, 0.1F, 0.1F}));
  EXPECT_FALSE(map.insert({0.15F, 0.1F, 0.1F}));  // closer than the spacing
  EXPECT_TRUE(map.insert({5.1F, 0.1F, 0.1F}));
  EXPECT_FALSE(map.insert({9.1F, 0.1F, 0.1F}));  // pool of 2 voxels is full
  EXPECT_EQ(map.rejected_full(), 1U);
  EXPECT_FALSE(map.insert({NAN, 0.F, 0.F}));
  EXPECT_EQ(map.voxel_count(), 2U);
}

TEST(MappingVoxelMap, EvictionKeepsRemainingVoxelsFindable) {
  VoxelMap map({0.5F, 0.0F, 20'000});
  std::vector<Eigen::Vector3f> pts;
  for (int x = -40; x < 40; ++x) {
    for (int y = -40; y < 40; ++y) {
      const Eigen::Vector3f p(0.5F * x + 0.25F, 0.5F * y + 0.25F, 0.25F);
      ASSERT_TRUE(map.insert(p));
      pts.push_back(p);
    }
  }
  const std::uint32_t removed = map.evict_outside({5.F, 0.F, 0.F}, 8.F);
  EXPECT_GT(removed, 0U);
  Neighbours nb;
  std::uint32_t kept = 0;
  for (const auto& p : pts) {
    map.nearest(p, 1, 0.01F, nb);
    const bool inside = (p - Eigen::Vector3f(5.F, 0.F, 0.F)).norm() <= 8.F + 0.5F;
    if (nb.count == 1) ++kept;
    if ((p - Eigen::Vector3f(5.F, 0.F, 0.F)).norm() < 7.5F) {
      EXPECT_EQ(nb.count, 1) << p.transpose();
    }
    if (!inside) {
      EXPECT_EQ(nb.count, 0);
    }
  }
  EXPECT_EQ(kept, map.voxel_count());
  EXPECT_EQ(removed + map.voxel_count(), pts.size());
  // Freed voxels are reusable.
  EXPECT_TRUE(map.insert({100.F, 100.F, 0.F}));
}

class MappingScanToMap : public ::testing::Test {
 protected:
  void build(bool corridor) {
    scene_ = test::make_scene(corridor, 7);
    for (const auto& p : scene_.edges) edge_map_.insert(p);
    for (const auto& p : scene_.planes) plane_map_.insert(p);
  }
  test::SceneFeatures scene_;
  VoxelMap edge_map_{{1.0F, 0.05F, 50'000}};
  VoxelMap plane_map_{{1.0F, 0.1F, 50'000}};
  std::vector<Eigen::Vector3f> edges_, planes_;
};

TEST_F(MappingScanToMap, RecoversAKnownOffset) {
  build(false);
  const Eigen::Isometry3d truth = make_pose(1.0, 0.3, 1.2, 0.2, 0.02, -0.01);
  test::observe(scene_, truth, 30.F, 0.01F, 11, edges_, planes_);
  const Eigen::Isometry3d guess = truth * make_pose(0.25, -0.2, 0.05, 0.04);
  ScanToMapParams params;
  params.max_iterations = 15;
  const ScanToMapResult r =
      ScanToMapMatcher(params).match(guess, edges_, planes_, edge_map_, plane_map_);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.degenerate_mask, 0);
  EXPECT_LT((r.pose.translation() - truth.translation()).norm(), 0.02);
  EXPECT_LT(rot_err(r.pose, truth), 0.002)
      << "iterations " << r.iterations << " t_err "
      << (r.pose.translation() - truth.translation()).transpose();
  EXPECT_GT(r.plane_matches, 1000);
  EXPECT_GT(r.edge_matches, 50);
}

TEST_F(MappingScanToMap, KeepTiltCorrectsYawAndTranslationButNotRollPitch) {
  build(false);
  const Eigen::Isometry3d truth = make_pose(1.0, 0.3, 1.2, 0.2, 0.02, -0.01);
  test::observe(scene_, truth, 30.F, 0.01F, 11, edges_, planes_);
  // Yaw and translation are off; the tilt is right (as from the filter's gravity).
  const Eigen::Isometry3d guess = make_pose(1.25, 0.1, 1.25, 0.24, 0.02, -0.01);
  ScanToMapParams params;
  params.max_iterations = 15;
  params.keep_tilt = true;
  const ScanToMapResult r =
      ScanToMapMatcher(params).match(guess, edges_, planes_, edge_map_, plane_map_);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.degenerate_mask, 0);
  // The world vertical seen in the body (gravity's direction: roll, pitch) is the guess's.
  EXPECT_LT((r.pose.linear().row(2) - guess.linear().row(2)).norm(), 1e-9);
  EXPECT_LT((r.pose.translation() - truth.translation()).norm(), 0.02);
  EXPECT_LT(rot_err(r.pose, truth), 0.002);
  EXPECT_LE(r.searches, 3) << "correspondences are reused between small steps";
}

TEST_F(MappingScanToMap, CorridorIsReportedDegenerateAndAlongAxisIsLeftAlone) {
  build(true);
  const Eigen::Isometry3d truth = make_pose(0.0, 0.5, 1.0, 0.0);
  test::observe(scene_, truth, 25.F, 0.01F, 5, edges_, planes_);
  const Eigen::Isometry3d guess = truth * make_pose(0.4, 0.2, 0.0, 0.0);
  const ScanToMapResult r =
      ScanToMapMatcher(ScanToMapParams{}).match(guess, edges_, planes_, edge_map_, plane_map_);
  ASSERT_TRUE(r.ok);
  EXPECT_NE(r.degenerate_mask, 0) << "translation along the corridor is unobservable";
  // The observable lateral offset is corrected; the along-corridor offset stays (no fake fix).
  EXPECT_LT(std::abs(r.pose.translation().y() - truth.translation().y()), 0.02);
  EXPECT_NEAR(r.pose.translation().x() - truth.translation().x(), 0.4, 0.05);
}

TEST_F(MappingScanToMap, TooFewFeaturesIsNotOk) {
  build(false);
  std::vector<Eigen::Vector3f> few(5, Eigen::Vector3f(0, 0, 0));
  const ScanToMapResult r =
      ScanToMapMatcher(ScanToMapParams{})
          .match(Eigen::Isometry3d::Identity(), few, few, edge_map_, plane_map_);
  EXPECT_FALSE(r.ok);
}

TEST(MappingRefiner, RefinedTrajectoryBeatsDriftingOdometryWithoutAllocating) {
  const auto scene = test::make_scene(false, 9);
  MapRefinerParams params;
  params.edge_map.max_voxels = 20'000;
  params.plane_map.max_voxels = 40'000;
  MapRefiner refiner(params);
  std::vector<Eigen::Vector3f> edges, planes;
  edges.reserve(20000);
  planes.reserve(20000);
  double odom_err = 0, mro_err = 0;
  std::uint64_t allocs_after_warmup = 0;
  for (int k = 0; k <= 60; ++k) {
    const double s = 0.3 * k;  // 0.3 m per scan along the yard, slowly turning
    const Eigen::Isometry3d truth =
        make_pose(-15.0 + s, 0.4 * std::sin(0.1 * k), 1.0, 0.05 * std::sin(0.07 * k));
    // Odometry drifts 2 % in distance and 0.1 deg/scan in yaw.
    const Eigen::Isometry3d odom = make_pose(-15.0 + 1.02 * s, 0.4 * std::sin(0.1 * k) + 0.01 * s,
                                             1.0, 0.05 * std::sin(0.07 * k) + 0.00175 * k);
    test::observe(scene, truth, 30.F, 0.01F, static_cast<unsigned>(k), edges, planes);
    MappingInput in{k * 100'000'000LL, odom, edges, planes};
    lins::test::AllocationScope scope;
    const MappingOutput out = refiner.process(in);
    if (k >= 5) allocs_after_warmup += scope.count();
    odom_err = (odom.translation() - truth.translation()).norm();
    mro_err = (out.pose.translation() - truth.translation()).norm();
    if (k > 0) {
      EXPECT_TRUE(out.refined) << "scan " << k;
    }
  }
  EXPECT_GT(odom_err, 0.35);
  EXPECT_LT(mro_err, 0.05);
  EXPECT_EQ(allocs_after_warmup, 0U);
  EXPECT_GT(refiner.keyframes(), 5U);
}

TEST(MappingLoopClosure, ClosesADriftedLoopAndCorrectsTheChain) {
  const auto scene = test::make_city_block(21);
  LoopClosureParams lp;
  lp.enabled = true;
  lp.min_age = 20.0;
  lp.min_travel = 40.0;
  KeyframeStore store(400, 150, 800);
  LoopCloser closer(lp);
  std::vector<Eigen::Vector3f> edges, planes;
  std::optional<LoopResult> loop;
  std::vector<Eigen::Isometry3d> truths;
  const double r = 12.5;  // a loop around the centre block, one keyframe per metre at 2 m/s
  const int n = static_cast<int>(2 * M_PI * r) + 3;
  Eigen::Isometry3d drifted = Eigen::Isometry3d::Identity();
  for (int k = 0; k <= n && !loop; ++k) {
    const double a = static_cast<double>(k) / r - M_PI / 2;
    const Eigen::Isometry3d truth = make_pose(r * std::cos(a), r * std::sin(a), 1.0, a + M_PI / 2);
    if (k <= 15) {
      drifted = truth;  // the first visit is mapped exactly, so the loop target is the truth
    } else {
      // Then odometry with 3 % scale error and 0.05 deg of extra yaw per metre.
      Eigen::Isometry3d rel = truths.back().inverse() * truth;
      rel.translation() *= 1.03;
      drifted = drifted * rel * make_pose(0, 0, 0, 0.00087);
    }
    truths.push_back(truth);
    test::observe(scene, truth, 30.F, 0.01F, static_cast<unsigned>(k), edges, planes);
    store.add(k * 500'000'000LL, drifted, edges, planes);
    loop = closer.try_close(store);
  }
  const LoopAttempt& la = closer.last_attempt();
  ASSERT_TRUE(loop.has_value()) << "attempts " << closer.attempts() << " ratio " << la.inlier_ratio
                                << " residual " << la.mean_residual << " degenerate "
                                << int(la.degenerate_mask) << " ok " << la.registration_ok
                                << " coarse shift " << la.coarse_shift;
  const Eigen::Isometry3d before = store.at(loop->current).pose;
  const Eigen::Isometry3d truth = truths[loop->current];
  EXPECT_GT((before.translation() - truth.translation()).norm(), 0.4) << "the test must drift";
  const Eigen::Isometry3d expected = truth;
  EXPECT_LT((loop->corrected_pose.translation() - expected.translation()).norm(), 0.05);
  EXPECT_LT(rot_err(loop->corrected_pose, expected), 0.005);
  LoopCloser::distribute(store, *loop);
  EXPECT_LT((store.at(loop->current).pose.translation() - expected.translation()).norm(), 0.05);
  // The chain is corrected in proportion: the middle keyframe's error shrinks too.
  const std::uint32_t mid = (loop->candidate + loop->current) / 2;
  const double mid_err = (store.at(mid).pose.translation() - truths[mid].translation()).norm();
  EXPECT_LT(mid_err, 0.6);
}

TEST(MappingLoopClosure, NoFalseLoopOnAFirstVisit) {
  const auto scene = test::make_city_block(22);
  LoopClosureParams lp;
  lp.enabled = true;
  lp.min_age = 5.0;
  lp.min_travel = 10.0;
  lp.search_radius = 3.0;
  KeyframeStore store(400, 150, 800);
  LoopCloser closer(lp);
  std::vector<Eigen::Vector3f> edges, planes;
  for (int k = 0; k < 60; ++k) {  // a straight street: never back at an old place
    const Eigen::Isometry3d truth = make_pose(-30.0 + k, -12.5, 1.0, 0.0);
    test::observe(scene, truth, 30.F, 0.01F, static_cast<unsigned>(k), edges, planes);
    store.add(k * 500'000'000LL, truth, edges, planes);
    EXPECT_FALSE(closer.try_close(store).has_value()) << k;
  }
}

TEST(MappingPcd, WritesBinaryPcdWithAllPoints) {
  VoxelMap map({1.0F, 0.0F, 100});
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(map.insert({1.5F * i, 0.5F, -2.F}));
  const auto path = std::filesystem::temp_directory_path() / "linsd_mapping_test.pcd";
  EXPECT_EQ(write_pcd(path, map), 10U);
  std::ifstream in(path, std::ios::binary);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto pos = all.find("DATA binary\n");
  ASSERT_NE(pos, std::string::npos);
  EXPECT_NE(all.find("POINTS 10\n"), std::string::npos);
  EXPECT_EQ(all.size() - (pos + 12), 10U * 12U);
  float xyz[3];
  std::memcpy(xyz, all.data() + pos + 12 + 12, sizeof(xyz));
  EXPECT_FLOAT_EQ(xyz[0], 1.5F);
  EXPECT_FLOAT_EQ(xyz[2], -2.F);
  std::filesystem::remove(path);
  EXPECT_THROW(write_pcd("/nonexistent-dir/x.pcd", map), std::runtime_error);
}

}  // namespace
}  // namespace lins::mapping
