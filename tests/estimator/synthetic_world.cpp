#include "tests/estimator/synthetic_world.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace lins::estimator::test {
namespace {

using Eigen::Vector3d;

double hit_box(const Box& b, const Vector3d& o, const Vector3d& d) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  // World -> box frame (rotation about z by -yaw).
  const Vector3d ro = o - b.center;
  const Vector3d lo(c * ro.x() + s * ro.y(), -s * ro.x() + c * ro.y(), ro.z());
  const Vector3d ld(c * d.x() + s * d.y(), -s * d.x() + c * d.y(), d.z());
  double tmin = -std::numeric_limits<double>::infinity();
  double tmax = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (std::fabs(ld(i)) < 1e-12) {
      if (std::fabs(lo(i)) > b.half(i)) return -1.0;
      continue;
    }
    double t1 = (-b.half(i) - lo(i)) / ld(i);
    double t2 = (b.half(i) - lo(i)) / ld(i);
    if (t1 > t2) std::swap(t1, t2);
    tmin = std::max(tmin, t1);
    tmax = std::min(tmax, t2);
    if (tmin > tmax) return -1.0;
  }
  if (tmin > 1e-6) return tmin;
  return -1.0;  // inside or behind
}

double hit_pole(const Pole& p, const Vector3d& o, const Vector3d& d) {
  const double ox = o.x() - p.x, oy = o.y() - p.y;
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a < 1e-12) return -1.0;
  const double b = 2.0 * (ox * d.x() + oy * d.y());
  const double c = ox * ox + oy * oy - p.radius * p.radius;
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return -1.0;
  const double t = (-b - std::sqrt(disc)) / (2.0 * a);
  if (t <= 1e-6) return -1.0;
  const double z = o.z() + t * d.z();
  return (z >= 0.0 && z <= p.height) ? t : -1.0;
}

}  // namespace

double Scene::raycast(const Vector3d& o, const Vector3d& d, double max_range) const {
  double best = max_range;
  bool hit = false;
  if (ground && d.z() < -1e-9) {
    const double t = -o.z() / d.z();
    if (t > 0.0 && t < best) {
      best = t;
      hit = true;
    }
  }
  for (const Box& b : boxes) {
    const double t = hit_box(b, o, d);
    if (t > 0.0 && t < best) {
      best = t;
      hit = true;
    }
  }
  for (const Pole& p : poles) {
    const double t = hit_pole(p, o, d);
    if (t > 0.0 && t < best) {
      best = t;
      hit = true;
    }
  }
  return hit ? best : -1.0;
}

Scene courtyard_scene() {
  Scene s;
  // Walls (thin boxes) of a 70 m x 40 m courtyard, one of them slanted.
  s.boxes.push_back({Vector3d(15.0, 20.0, 3.0), Vector3d(35.0, 0.3, 3.0), 0.0});
  s.boxes.push_back({Vector3d(15.0, -20.0, 3.0), Vector3d(35.0, 0.3, 3.0), 0.05});
  s.boxes.push_back({Vector3d(-18.0, 0.0, 3.0), Vector3d(0.3, 20.0, 3.0), 0.0});
  s.boxes.push_back({Vector3d(48.0, 0.0, 3.0), Vector3d(0.3, 20.0, 3.0), -0.1});
  // Buildings / containers.
  const double bx[] = {6.0, 12.0, -6.0, 20.0, 28.0, 3.0, 16.0, 35.0, -10.0};
  const double by[] = {8.0, -9.0, -7.0, 10.0, -6.0, -12.0, 2.5, 9.0, 10.0};
  const double byaw[] = {0.3, -0.2, 0.7, 0.0, 0.45, -0.6, 0.9, 0.2, -0.3};
  const double bsz[] = {2.0, 3.0, 1.5, 2.5, 2.0, 1.2, 0.8, 3.0, 2.0};
  for (int i = 0; i < 9; ++i) {
    s.boxes.push_back(
        {Vector3d(bx[i], by[i], bsz[i]), Vector3d(bsz[i], 0.7 * bsz[i] + 0.5, bsz[i]), byaw[i]});
  }
  // Poles (lamp posts, trees).
  for (int i = 0; i < 12; ++i) {
    const double x = -8.0 + 4.0 * i;
    const double y = (i % 2 == 0 ? 5.0 : -4.5) + 0.3 * (i % 3);
    s.poles.push_back({x, y, 0.15 + 0.02 * (i % 4), 4.0});
  }
  return s;
}

Scene open_ground_scene() {
  Scene s;
  s.ground = true;
  return s;
}

void Signal::eval(double t, double& f, double& df, double& ddf) const {
  double g = c0 + c1 * (t - t0), dg = c1, ddg = 0.0;
  for (const Eigen::Vector3d& s : sines) {
    const double arg = s(1) * t + s(2);
    g += s(0) * std::sin(arg);
    dg += s(0) * s(1) * std::cos(arg);
    ddg -= s(0) * s(1) * s(1) * std::sin(arg);
  }
  double w = 1.0, dw = 0.0, ddw = 0.0;
  const double u = (t - t0) / ramp;
  if (u <= 0.0) {
    w = 0.0;
  } else if (u < 1.0) {
    w = u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
    dw = 30.0 * u * u * (1.0 - 2.0 * u + u * u) / ramp;
    ddw = 60.0 * u * (1.0 - 3.0 * u + 2.0 * u * u) / (ramp * ramp);
  }
  f = w * g;
  df = dw * g + w * dg;
  ddf = ddw * g + 2.0 * dw * dg + w * ddg;
}

Eigen::Isometry3d Trajectory::pose(double t) const {
  double v[6], d1, d2;
  const Signal* s[6] = {&x, &y, &z, &roll, &pitch, &yaw};
  for (int i = 0; i < 6; ++i) s[i]->eval(t, v[i], d1, d2);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() =
      (Eigen::AngleAxisd(v[5], Vector3d::UnitZ()) * Eigen::AngleAxisd(v[4], Vector3d::UnitY()) *
       Eigen::AngleAxisd(v[3], Vector3d::UnitX()))
          .toRotationMatrix();
  T.translation() = origin + Vector3d(v[0], v[1], v[2]);
  return T;
}

Eigen::Vector3d Trajectory::velocity(double t) const {
  double f, d1[3], d2;
  x.eval(t, f, d1[0], d2);
  y.eval(t, f, d1[1], d2);
  z.eval(t, f, d1[2], d2);
  return Vector3d(d1[0], d1[1], d1[2]);
}

ImuSample Trajectory::imu(double t, std::int64_t base_ns) const {
  double p[3], dp[3], ddp[3], e[3], de[3], dde[3];
  x.eval(t, p[0], dp[0], ddp[0]);
  y.eval(t, p[1], dp[1], ddp[1]);
  z.eval(t, p[2], dp[2], ddp[2]);
  roll.eval(t, e[0], de[0], dde[0]);
  pitch.eval(t, e[1], de[1], dde[1]);
  yaw.eval(t, e[2], de[2], dde[2]);
  const Eigen::Matrix3d r = pose(t).linear();
  const Vector3d acc_world(ddp[0], ddp[1], ddp[2]);
  const Vector3d f_body = r.transpose() * (acc_world - Vector3d(0.0, 0.0, -9.81));
  // ZYX Euler rates to body rates.
  const double cr = std::cos(e[0]), sr = std::sin(e[0]), cp = std::cos(e[1]), sp = std::sin(e[1]);
  const Vector3d w(de[0] - de[2] * sp, de[1] * cr + de[2] * sr * cp, -de[1] * sr + de[2] * cr * cp);
  ImuSample s;
  s.time = base_ns + static_cast<std::int64_t>(std::llround(t * 1e9));
  for (int i = 0; i < 3; ++i) {
    s.accel[static_cast<std::size_t>(i)] = f_body(i);
    s.gyro[static_cast<std::size_t>(i)] = w(i);
  }
  return s;
}

Trajectory vehicle_trajectory(double t_move, double speed, double wiggle) {
  Trajectory tr;
  const double ramp = 1.5;
  auto sig = [&](double c1, std::vector<Eigen::Vector3d> sines) {
    Signal s;
    s.c1 = c1;
    s.sines = std::move(sines);
    s.t0 = t_move;
    s.ramp = ramp;
    return s;
  };
  tr.x = sig(speed, {Eigen::Vector3d(wiggle * 0.3, 0.8, 0.0)});
  tr.y = sig(0.0, {Eigen::Vector3d(wiggle * 1.0, 0.5, 0.3)});
  tr.z = sig(0.0, {Eigen::Vector3d(wiggle * 0.05, 1.3, 0.0)});
  tr.roll = sig(0.0, {Eigen::Vector3d(wiggle * 0.03, 1.1, 0.2)});
  tr.pitch = sig(0.0, {Eigen::Vector3d(wiggle * 0.02, 0.9, 0.5)});
  tr.yaw = sig(0.0, {Eigen::Vector3d(wiggle * 0.35, 0.4, 0.1)});
  return tr;
}

LidarGeometry vlp16_geometry() {
  LidarGeometry g;
  g.model = LidarModel::kVlp16;
  g.rings = 16;
  for (int r = 0; r < 16; ++r) {
    g.ring_elevation_rad[static_cast<std::size_t>(r)] =
        static_cast<float>((-15.0 + 2.0 * r) * std::numbers::pi / 180.0);
  }
  return g;
}

RenderedScan render_scan(const Scene& scene, const Trajectory& traj,
                         const Eigen::Isometry3d& lidar_in_body, const LidarGeometry& geometry,
                         double t_start, std::int64_t base_ns, std::uint64_t sequence,
                         const RenderOptions& options, std::mt19937& rng) {
  RenderedScan out;
  out.points.reserve(static_cast<std::size_t>(options.columns) * geometry.rings);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::int32_t max_time = 0;
  for (std::uint32_t c = 0; c < options.columns; ++c) {
    const double az = 2.0 * std::numbers::pi * c / options.columns;
    const double t_col = options.firing_period_s * c;
    const Eigen::Isometry3d T_wl = traj.pose(t_start + t_col) * lidar_in_body;
    for (std::uint32_t r = 0; r < geometry.rings; ++r) {
      const double el = static_cast<double>(geometry.ring_elevation_rad[r]);
      const Vector3d d_l(std::cos(el) * std::cos(az), -std::cos(el) * std::sin(az), std::sin(el));
      const Vector3d d_w = T_wl.linear() * d_l;
      double range = scene.raycast(T_wl.translation(), d_w, options.max_range);
      if (range <= 0.0) continue;
      if (options.range_noise_std > 0.0) range += options.range_noise_std * noise(rng);
      const Vector3d p = range * d_l;
      LidarPoint lp;
      lp.x = static_cast<float>(p.x());
      lp.y = static_cast<float>(p.y());
      lp.z = static_cast<float>(p.z());
      lp.range = static_cast<float>(range);
      lp.intensity = 50.F;
      lp.time_ns = static_cast<std::int32_t>(std::llround(t_col * 1e9)) +
                   static_cast<std::int32_t>(r) * 2304;
      lp.azimuth_cdeg =
          static_cast<std::uint16_t>(std::llround(az * 18000.0 / std::numbers::pi) % 36000);
      lp.ring = static_cast<std::uint8_t>(r);
      lp.return_flags = kReturnStrongest;
      max_time = std::max(max_time, lp.time_ns);
      out.points.push_back(lp);
    }
  }
  out.scan.sequence = sequence;
  out.scan.start_time = base_ns + static_cast<std::int64_t>(std::llround(t_start * 1e9));
  out.scan.end_time = out.scan.start_time + max_time;
  out.scan.packets = 75;
  out.rebind();
  return out;
}

}  // namespace lins::estimator::test
