// A small synthetic world for mapping tests: floor, walls, boxes (planar points) and vertical
// box corners / poles (edge points), sampled deterministically.
#pragma once

#include <Eigen/Geometry>
#include <random>
#include <vector>

namespace lins::mapping::test {

struct SceneFeatures {
  std::vector<Eigen::Vector3f> edges;   ///< world frame
  std::vector<Eigen::Vector3f> planes;  ///< world frame
};

/// A 60 m x 40 m yard with walls, boxes and poles. With `corridor` only two parallel walls and
/// a floor (translation along x is unobservable).
inline SceneFeatures make_scene(bool corridor, unsigned seed) {
  SceneFeatures s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.F, 1.F);
  auto plane_patch = [&](Eigen::Vector3f o, Eigen::Vector3f a, Eigen::Vector3f b, int n) {
    for (int i = 0; i < n; ++i) s.planes.push_back(o + a * u(rng) + b * u(rng));
  };
  plane_patch({-30, -20, 0}, {60, 0, 0}, {0, 40, 0}, 6000);  // floor
  plane_patch({-30, -4, 0}, {60, 0, 0}, {0, 0, 3}, 2000);    // wall y = -4
  plane_patch({-30, 4, 0}, {60, 0, 0}, {0, 0, 3}, 2000);     // wall y = +4
  if (corridor) return s;
  plane_patch({12, -4, 0}, {0, 8, 0}, {0, 0, 3}, 800);  // end wall x = 12
  for (int k = 0; k < 6; ++k) {                         // boxes with their faces and vertical edges
    const Eigen::Vector3f c(-20.F + 7.F * static_cast<float>(k), (k % 2 == 0) ? -2.5F : 2.5F, 0.F);
    plane_patch(c + Eigen::Vector3f(-0.5F, -0.5F, 0), {1, 0, 0}, {0, 0, 1.5F}, 150);
    plane_patch(c + Eigen::Vector3f(-0.5F, -0.5F, 0), {0, 1, 0}, {0, 0, 1.5F}, 150);
    for (int corner = 0; corner < 4; ++corner) {
      const Eigen::Vector3f e =
          c + Eigen::Vector3f((corner & 1) ? 0.5F : -0.5F, (corner & 2) ? 0.5F : -0.5F, 0.F);
      for (int i = 0; i < 30; ++i) s.edges.push_back(e + Eigen::Vector3f(0, 0, 1.5F * u(rng)));
    }
  }
  for (int k = 0; k < 8; ++k) {  // thin poles
    const Eigen::Vector3f base(-25.F + 6.5F * static_cast<float>(k), (k % 2 == 0) ? 3.5F : -3.5F,
                               0.F);
    for (int i = 0; i < 40; ++i) s.edges.push_back(base + Eigen::Vector3f(0, 0, 4.F * u(rng)));
  }
  return s;
}

/// Features of the scene as seen from `pose` (body in world) within `range`, in the body frame,
/// with Gaussian noise of `sigma` m; every `stride`-th point (offset `phase`) to vary samples.
inline void observe(const SceneFeatures& s, const Eigen::Isometry3d& pose, float range, float sigma,
                    unsigned seed, std::vector<Eigen::Vector3f>& edges,
                    std::vector<Eigen::Vector3f>& planes) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> n(0.F, sigma);
  const Eigen::Isometry3f inv = pose.inverse().cast<float>();
  const Eigen::Vector3f c = pose.translation().cast<float>();
  edges.clear();
  planes.clear();
  for (const auto& p : s.edges) {
    if ((p - c).norm() < range) edges.push_back(inv * p + Eigen::Vector3f(n(rng), n(rng), n(rng)));
  }
  for (std::size_t i = seed % 2; i < s.planes.size(); i += 2) {
    const auto& p = s.planes[i];
    if ((p - c).norm() < range) planes.push_back(inv * p + Eigen::Vector3f(n(rng), n(rng), n(rng)));
  }
}

}  // namespace lins::mapping::test

namespace lins::mapping::test {

/// A 3 x 3 grid of 10 m x 10 m x 8 m buildings, 25 m apart, on a 90 m x 90 m ground plane, with
/// a few poles: streets between blocks for a loop around the centre block.
inline SceneFeatures make_city_block(unsigned seed) {
  SceneFeatures s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.F, 1.F);
  auto patch = [&](Eigen::Vector3f o, Eigen::Vector3f a, Eigen::Vector3f b, int n) {
    for (int i = 0; i < n; ++i) s.planes.push_back(o + a * u(rng) + b * u(rng));
  };
  patch({-45, -45, 0}, {90, 0, 0}, {0, 90, 0}, 30000);
  for (int bx = -1; bx <= 1; ++bx) {
    for (int by = -1; by <= 1; ++by) {
      const Eigen::Vector3f c(25.F * bx, 25.F * by, 0.F);
      const float h = 6.F + 2.F * static_cast<float>((bx + 2 * by + 4) % 3);
      patch(c + Eigen::Vector3f(-5, -5, 0), {10, 0, 0}, {0, 0, h}, 1500);
      patch(c + Eigen::Vector3f(-5, 5, 0), {10, 0, 0}, {0, 0, h}, 1500);
      patch(c + Eigen::Vector3f(-5, -5, 0), {0, 10, 0}, {0, 0, h}, 1500);
      patch(c + Eigen::Vector3f(5, -5, 0), {0, 10, 0}, {0, 0, h}, 1500);
      for (int k = 0; k < 4; ++k) {
        const Eigen::Vector3f e =
            c + Eigen::Vector3f((k & 1) ? 5.F : -5.F, (k & 2) ? 5.F : -5.F, 0.F);
        for (int i = 0; i < 60; ++i) s.edges.push_back(e + Eigen::Vector3f(0, 0, h * u(rng)));
      }
    }
  }
  for (int k = 0; k < 16; ++k) {  // poles along the streets, irregular
    const float a = 0.4F * static_cast<float>(k) + 0.3F * u(rng);
    const Eigen::Vector3f base(12.5F * std::cos(a) + 2.F * u(rng),
                               12.5F * std::sin(a) + 2.F * u(rng), 0.F);
    for (int i = 0; i < 40; ++i) s.edges.push_back(base + Eigen::Vector3f(0, 0, 4.F * u(rng)));
  }
  return s;
}

}  // namespace lins::mapping::test
