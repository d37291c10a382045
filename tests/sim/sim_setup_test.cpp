// Set-up options of lins-sim (issue 13): a tilted lidar mount still sees the scene and the
// ground, a lidar clock offset shifts every lidar stamp but not the geometry, the world seed
// changes the scene but not the drive (and the drive seed the drive but not the scene), and the
// start options start at once or mid-drive.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "drivers/velodyne/vlp16_decoder.hpp"
#include "drivers/velodyne/vlp16_position.hpp"
#include "tools/lins-sim/lidar_stream.hpp"
#include "tools/lins-sim/sim_world.hpp"
#include "tools/lins-sim/simulator.hpp"

namespace lins::sim {
namespace {

constexpr TimeNs kStart = 1'717'229'700LL * kNsPerSec;

Eigen::Isometry3d mount(double pitch_deg) {
  SimOptions o;
  o.lidar_in_imu_rpy_deg = Eigen::Vector3d(1.0, pitch_deg, -2.0);
  o.lidar_in_imu_translation = Eigen::Vector3d(0.9, 0.2, 0.5);
  return o.lidar_in_imu();
}

LidarSensorSpec noise_free_vlp16() {
  LidarSensorSpec spec = vlp16_spec(false);
  spec.range_sigma_m = 0.0;
  spec.dropout_probability = 0.0;
  return spec;
}

struct MountCheck {
  std::size_t points = 0;
  std::size_t ground_points = 0;
  double worst_excess_m = -1.0;  ///< largest distance to the scene beyond the tolerance
};

// Decodes 1 s of VLP-16 data, takes every point into the world with the true pose at its
// firing time and the true extrinsic, and compares it with the scene hit of its beam.
MountCheck check_mount(const SimWorld& w, const Eigen::Isometry3d& ext) {
  const LidarSensorSpec spec = noise_free_vlp16();
  LidarScanner scanner(spec, *w.scene, *w.trajectory, ext, kStart, 4);
  const FaultPlan plan({}, 4, 0, 0);
  FaultLog log;
  LidarStream stream(scanner, *w.trajectory, kStart + 4 * kNsPerSec, kStart + 5 * kNsPerSec, plan,
                     log, 4);
  const Vlp16Decoder vlp({LidarModel::kVlp16, 0.4F, 130.F});
  MountCheck out;
  Datagram d;
  PacketPoints pts;
  while (stream.next(d)) {
    if (!d.is_data) continue;
    const TimeNs stamp = stream.last_packet().first_firing;
    EXPECT_TRUE(vlp.decode(ByteSpan(d.bytes.data(), d.size), pts).has_value());
    for (std::size_t i = 0; i < pts.count; ++i) {
      const LidarPoint& p = pts.points[i];
      const auto laser = static_cast<std::size_t>((p.time_ns % spec.sequence_ns) / spec.firing_ns);
      const TimeNs tf = stamp + p.time_ns;
      const TrajectoryState s = w.trajectory->at(to_seconds(tf - kStart));
      Eigen::Isometry3d imu = Eigen::Isometry3d::Identity();
      imu.linear() = s.R;
      imu.translation() = s.p;
      const Eigen::Isometry3d lidar = imu * ext;
      const double az = scanner.azimuth_deg(tf);
      const Eigen::Vector3d o = lidar * scanner.beam_origin(laser, az);
      const Eigen::Vector3d dir = lidar.linear() * scanner.beam_direction(laser, az);
      const Eigen::Vector3d world = lidar * Eigen::Vector3d(p.x, p.y, p.z);
      const RayHit hit = w.scene->raycast(o, dir, spec.max_range_m);
      EXPECT_TRUE(hit.hit()) << "a decoded point without a scene surface on its beam";
      if (!hit.hit()) continue;
      const double tol = spec.distance_unit_m + hit.t * 2.0e-4 + 1e-4;
      out.worst_excess_m = std::max(out.worst_excess_m, (world - (o + hit.t * dir)).norm() - tol);
      const double ground = w.scene->ground_height(world.x(), world.y());
      out.ground_points += std::abs(world.z() - ground) < 0.05 ? 1 : 0;
      ++out.points;
    }
  }
  return out;
}

TEST(SimMount, TiltedLidarStillSeesTheSceneAndTheGround) {
  // City: no foliage, so every beam's first surface is its return.
  const SimWorld w = make_world(SceneKind::kCity, 4, 8.0);
  const MountCheck level = check_mount(w, mount(-2.0));
  const MountCheck tilted = check_mount(w, mount(30.0));  // nose down: a forward-tilted mount
  for (const MountCheck* c : {&level, &tilted}) {
    EXPECT_LT(c->worst_excess_m, 0.0);  // every point lies on the scene surface its beam hits
    EXPECT_GT(c->points, 100'000U);
    EXPECT_GT(c->ground_points, c->points / 5);
  }
  // Tilted 30 deg down, the front half of every revolution is all ground.
  EXPECT_GT(tilted.ground_points, level.ground_points);
  RecordProperty("level_ground_share", std::to_string(static_cast<double>(level.ground_points) /
                                                      static_cast<double>(level.points)));
  RecordProperty("tilted_ground_share", std::to_string(static_cast<double>(tilted.ground_points) /
                                                       static_cast<double>(tilted.points)));
}

// --lidar-time-offset: the same packets with every lidar stamp 10 ms later, same points.
TEST(SimLidarClock, OffsetShiftsEveryLidarStampButNotTheGeometry) {
  const SimWorld w = make_world(SceneKind::kCity, 3, 6.0);
  const LidarSensorSpec spec = noise_free_vlp16();
  const Eigen::Isometry3d ext = mount(-2.0);
  LidarScanner scanner_a(spec, *w.scene, *w.trajectory, ext, kStart, 3);
  LidarScanner scanner_b(spec, *w.scene, *w.trajectory, ext, kStart, 3);
  const FaultPlan plan({}, 3, 0, 0);
  FaultLog log_a;
  FaultLog log_b;
  constexpr TimeNs kOffset = 10 * kNsPerMs;
  const TimeNs t0 = kStart + 2 * kNsPerSec;
  const TimeNs t1 = kStart + 4 * kNsPerSec;
  LidarStream synced(scanner_a, *w.trajectory, t0, t1, plan, log_a, 3);
  LidarStream late(scanner_b, *w.trajectory, t0, t1, plan, log_b, 3, {kOffset, {}});
  const Vlp16Decoder vlp({LidarModel::kVlp16, 0.4F, 130.F});
  Datagram a;
  Datagram b;
  PacketPoints pa;
  PacketPoints pb;
  std::size_t data = 0;
  std::size_t aux = 0;
  while (synced.next(a)) {
    ASSERT_TRUE(late.next(b));
    ASSERT_EQ(a.is_data, b.is_data);
    EXPECT_EQ(b.receive_time - a.receive_time, kOffset);
    if (!a.is_data) {
      const auto ia = decode_vlp16_position_packet(ByteSpan(a.bytes.data(), a.size));
      const auto ib = decode_vlp16_position_packet(ByteSpan(b.bytes.data(), b.size));
      ASSERT_TRUE(ia.has_value() && ib.has_value());
      EXPECT_EQ(ib->timestamp_us - ia->timestamp_us, 10'000U);
      ++aux;
      continue;
    }
    EXPECT_EQ(late.last_packet().first_firing, synced.last_packet().first_firing);
    ASSERT_TRUE(vlp.decode(ByteSpan(a.bytes.data(), a.size), pa).has_value());
    ASSERT_TRUE(vlp.decode(ByteSpan(b.bytes.data(), b.size), pb).has_value());
    EXPECT_EQ(pb.stamp.us_past_hour - pa.stamp.us_past_hour, 10'000U);
    ASSERT_EQ(pa.count, pb.count);
    for (std::size_t i = 0; i < pa.count; ++i) {
      EXPECT_EQ(pa.points[i].time_ns, pb.points[i].time_ns);
      EXPECT_EQ(pa.points[i].x, pb.points[i].x);
      EXPECT_EQ(pa.points[i].y, pb.points[i].y);
      EXPECT_EQ(pa.points[i].z, pb.points[i].z);
    }
    ++data;
  }
  EXPECT_FALSE(late.next(b));
  EXPECT_GT(data, 1400U);  // 2 s of 754 packets a second
  EXPECT_EQ(aux, 2U);
}

double first_difference(const SimWorld& a, const SimWorld& b) {
  double worst = 0.0;
  for (double t = 0.0; t < 20.0; t += 0.5) {
    worst = std::max(worst, (a.trajectory->at(t).p - b.trajectory->at(t).p).norm());
  }
  return worst;
}

// Ranges of a fixed fan of rays from above the start: the same scene gives the same ranges.
std::vector<double> probe(const SimWorld& w) {
  std::vector<double> out;
  const Eigen::Vector3d o(30.0, 10.0, 2.0);
  for (int i = 0; i < 720; ++i) {
    const double a = i * std::numbers::pi / 360.0;
    out.push_back(w.scene->raycast(o, Eigen::Vector3d(std::cos(a), std::sin(a), -0.02), 150.0).t);
  }
  return out;
}

TEST(SimWorldSeed, WorldSeedChangesTheSceneNotTheDrive) {
  WorldOptions o;
  o.kind = SceneKind::kCity;
  o.seconds = 20.0;
  const SimWorld base = make_world(o);
  o.world_seed = 2;
  const SimWorld other_world = make_world(o);
  o.world_seed = 1;
  o.drive_seed = 2;
  const SimWorld other_drive = make_world(o);
  const auto& sp = base.trajectory->speed().pieces();
  const auto& sw = other_world.trajectory->speed().pieces();
  const auto& sd = other_drive.trajectory->speed().pieces();
  ASSERT_EQ(sp.size(), sw.size());
  for (std::size_t i = 0; i < sp.size(); ++i) EXPECT_EQ(sp[i].v1, sw[i].v1);
  EXPECT_NE(probe(base), probe(other_world));
  EXPECT_EQ(probe(base), probe(other_drive));
  bool drive_differs = false;
  for (std::size_t i = 0; i < std::min(sp.size(), sd.size()); ++i) {
    drive_differs = drive_differs || sp[i].v1 != sd[i].v1;
  }
  EXPECT_TRUE(drive_differs);
  EXPECT_GT(first_difference(base, other_drive), 0.0);
  // One seed for both is the old make_world.
  const SimWorld old = make_world(SceneKind::kCity, 1, 20.0);
  EXPECT_EQ(probe(old), probe(base));
  EXPECT_EQ(first_difference(old, base), 0.0);
}

TEST(SimStart, StillZeroDrivesOffAtOnceAndStartSpeedStartsMidDrive) {
  WorldOptions o;
  o.kind = SceneKind::kCity;
  o.seconds = 20.0;
  const SimWorld rest = make_world(o);
  EXPECT_EQ(rest.trajectory->at(2.9).v.norm(), 0.0);  // the scene's 3 s at rest
  o.still_s = 0.0;
  const SimWorld now = make_world(o);
  EXPECT_EQ(now.trajectory->at(0.0).v.norm(), 0.0);
  EXPECT_GT(now.trajectory->at(0.1).v.norm(), 0.0);  // moving within 0.1 s
  EXPECT_GT(now.trajectory->at(1.0).v.norm(), 0.1);
  o.still_s = 5.0;
  EXPECT_EQ(make_world(o).trajectory->at(4.9).v.norm(), 0.0);
  EXPECT_GT(make_world(o).trajectory->at(5.1).v.norm(), 0.0);
  o.still_s.reset();
  o.start_speed_mps = 5.0;
  const SimWorld moving = make_world(o);
  EXPECT_GT(moving.start_time_s, 3.0);
  // Speed along the path (the 3D speed also has the road slope's share, ~1e-5 here).
  EXPECT_NEAR(moving.trajectory->speed().at(0.0).v, 5.0, 1e-8);
  EXPECT_NEAR(moving.trajectory->at(0.0).v.norm(), 5.0, 1e-3);
  // The same drive as from rest, shifted: the state at t is the rest drive's at t + start.
  const TrajectoryState r = rest.trajectory->at(moving.start_time_s + 1.0);
  EXPECT_NEAR((moving.trajectory->at(1.0).p - r.p).norm(), 0.0, 1e-9);
  o.start_speed_mps = 25.0;
  EXPECT_THROW((void)make_world(o), std::invalid_argument);
}

}  // namespace
}  // namespace lins::sim
