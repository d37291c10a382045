// A static scene for ray casting: primitives indexed by a uniform 2D grid over the ground plane,
// a bilinear heightfield ground sampled on the same grid, and an optional ceiling plane (indoor).
// Rays walk the grid cell by cell (Amanatides-Woo DDA) and stop at the first cell whose exit is
// beyond the nearest hit, so a cast costs a few cells in a city and ~100 in open space.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tools/lins-sim/primitives.hpp"

namespace lins::sim {

inline constexpr std::uint32_t kGroundId = 0xFFFFFFFEU;
inline constexpr std::uint32_t kCeilingId = 0xFFFFFFFDU;
inline constexpr std::uint32_t kNoId = 0xFFFFFFFFU;

struct RayHit {
  double t = kNoHit;         ///< distance along the unit direction, m
  std::uint32_t id = kNoId;  ///< primitive index, kGroundId or kCeilingId
  Material material{};
  [[nodiscard]] bool hit() const noexcept { return id != kNoId; }
};

struct GridSpec {
  double x0 = 0.0, y0 = 0.0;  ///< lower-left corner, m
  double cell = 2.0;          ///< cell size, m
  int nx = 1, ny = 1;         ///< cells
};

class Scene {
 public:
  Scene(std::string name, GridSpec grid);

  /// Ground height at every grid vertex from `height(x, y)`.
  void set_ground(const std::function<double(double, double)>& height, Material material);
  void set_ceiling(double z, Material material);
  /// Adds a material, returns its index for primitives.
  std::uint16_t add_material(Material m);
  void add(const Primitive& p) { prims_.push_back(p); }
  /// Lets rays jump over blocks of `cells` x `cells` grid cells that lie wholly below them
  /// (one height bound per block: ground and primitive tops). Faster in open scenes; the first
  /// hit is the same, its distance may differ in the last bits from the plain walk (the walk
  /// restarts at the block edge), so the original five sites leave it off. Call before
  /// build_index; 0 = off.
  void set_block_skip(int cells) noexcept { block_cells_ = cells; }
  /// Builds the grid index; call once after adding everything.
  void build_index();

  /// First surface hit by o + t d within (0, max_range]; primitives listed in `ignore` are
  /// transparent (used to continue a ray through foliage).
  [[nodiscard]] RayHit raycast(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_range,
                               std::span<const std::uint32_t> ignore = {}) const;

  [[nodiscard]] double ground_height(double x, double y) const noexcept;
  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  [[nodiscard]] const std::vector<Primitive>& primitives() const noexcept { return prims_; }
  [[nodiscard]] const GridSpec& grid() const noexcept { return grid_; }
  [[nodiscard]] std::size_t primitive_count() const noexcept { return prims_.size(); }

 private:
  [[nodiscard]] double vertex_height(int ix, int iy) const noexcept {
    return heights_[static_cast<std::size_t>(iy) * static_cast<std::size_t>(grid_.nx + 1) +
                    static_cast<std::size_t>(ix)];
  }
  [[nodiscard]] double ground_in_cell(int ix, int iy, const Eigen::Vector3d& o,
                                      const Eigen::Vector3d& d, double t0,
                                      double t1) const noexcept;
  [[nodiscard]] std::size_t cell_index(int ix, int iy) const noexcept {
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(grid_.nx) +
           static_cast<std::size_t>(ix);
  }

  std::string name_;
  GridSpec grid_;
  std::vector<double> heights_;
  std::vector<float> cell_max_height_;
  double ground_min_ = 0.0;
  double ground_max_ = 0.0;
  Material ground_material_{};
  std::optional<double> ceiling_z_;
  Material ceiling_material_{};
  std::vector<Material> materials_;
  std::vector<Primitive> prims_;
  double prims_zmax_ = 0.0;
  [[nodiscard]] bool skip_block(int& ix, int& iy, double& t_cur, double& tmx, double& tmy,
                                const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                double t_end) const noexcept;
  int block_cells_ = 0;
  int block_nx_ = 0;
  std::vector<float> block_top_;  ///< highest surface in each block, m
  std::vector<std::uint32_t> cell_start_;
  std::vector<std::uint32_t> cell_items_;
  mutable std::vector<std::uint32_t> mailbox_;  ///< last ray id that tested each primitive
  mutable std::uint32_t ray_id_ = 0;
};

}  // namespace lins::sim
