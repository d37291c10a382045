#include "tools/lins-sim/scene.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace lins::sim {

Scene::Scene(std::string name, GridSpec grid) : name_(std::move(name)), grid_(grid) {
  if (grid_.nx <= 0 || grid_.ny <= 0 || grid_.cell <= 0.0) {
    throw std::invalid_argument("Scene: empty grid");
  }
  heights_.assign(static_cast<std::size_t>(grid_.nx + 1) * static_cast<std::size_t>(grid_.ny + 1),
                  0.0);
}

void Scene::set_ground(const std::function<double(double, double)>& height, Material material) {
  ground_material_ = material;
  for (int iy = 0; iy <= grid_.ny; ++iy) {
    for (int ix = 0; ix <= grid_.nx; ++ix) {
      heights_[static_cast<std::size_t>(iy) * static_cast<std::size_t>(grid_.nx + 1) +
               static_cast<std::size_t>(ix)] =
          height(grid_.x0 + ix * grid_.cell, grid_.y0 + iy * grid_.cell);
    }
  }
}

void Scene::set_ceiling(double z, Material material) {
  ceiling_z_ = z;
  ceiling_material_ = material;
}

std::uint16_t Scene::add_material(Material m) {
  materials_.push_back(m);
  return static_cast<std::uint16_t>(materials_.size() - 1);
}

void Scene::build_index() {
  const auto ncells = static_cast<std::size_t>(grid_.nx) * static_cast<std::size_t>(grid_.ny);
  cell_max_height_.assign(ncells, 0.F);
  ground_min_ = *std::min_element(heights_.begin(), heights_.end());
  ground_max_ = *std::max_element(heights_.begin(), heights_.end());
  for (int iy = 0; iy < grid_.ny; ++iy) {
    for (int ix = 0; ix < grid_.nx; ++ix) {
      const double m = std::max({vertex_height(ix, iy), vertex_height(ix + 1, iy),
                                 vertex_height(ix, iy + 1), vertex_height(ix + 1, iy + 1)});
      cell_max_height_[cell_index(ix, iy)] = static_cast<float>(m);
    }
  }
  // Counting pass, then fill (CSR layout: one flat item array).
  std::vector<std::uint32_t> counts(ncells + 1, 0);
  auto for_cells = [&](const Primitive& p, auto&& fn) {
    const Eigen::Vector4d f = footprint(p);
    const int x0 = std::max(0, static_cast<int>(std::floor((f[0] - grid_.x0) / grid_.cell)));
    const int y0 = std::max(0, static_cast<int>(std::floor((f[1] - grid_.y0) / grid_.cell)));
    const int x1 =
        std::min(grid_.nx - 1, static_cast<int>(std::floor((f[2] - grid_.x0) / grid_.cell)));
    const int y1 =
        std::min(grid_.ny - 1, static_cast<int>(std::floor((f[3] - grid_.y0) / grid_.cell)));
    for (int iy = y0; iy <= y1; ++iy) {
      for (int ix = x0; ix <= x1; ++ix) fn(cell_index(ix, iy));
    }
  };
  prims_zmax_ = ground_max_;
  for (const Primitive& p : prims_) {
    prims_zmax_ = std::max(prims_zmax_, p.zmax);
    for_cells(p, [&](std::size_t c) { ++counts[c + 1]; });
  }
  for (std::size_t c = 0; c < ncells; ++c) counts[c + 1] += counts[c];
  cell_start_ = counts;
  cell_items_.assign(counts.back(), 0);
  std::vector<std::uint32_t> fill(counts.begin(), counts.end() - 1);
  for (std::uint32_t i = 0; i < prims_.size(); ++i) {
    for_cells(prims_[i], [&](std::size_t c) { cell_items_[fill[c]++] = i; });
  }
  mailbox_.assign(prims_.size(), 0);
  ray_id_ = 0;
  if (block_cells_ <= 0) return;
  block_nx_ = (grid_.nx + block_cells_ - 1) / block_cells_;
  const int block_ny = (grid_.ny + block_cells_ - 1) / block_cells_;
  block_top_.assign(static_cast<std::size_t>(block_nx_) * static_cast<std::size_t>(block_ny),
                    -1e30F);
  for (int iy = 0; iy < grid_.ny; ++iy) {
    for (int ix = 0; ix < grid_.nx; ++ix) {
      const std::size_t c = cell_index(ix, iy);
      double top = cell_max_height_[c];
      for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
        top = std::max(top, prims_[cell_items_[k]].zmax);
      }
      float& b = block_top_[static_cast<std::size_t>(iy / block_cells_) *
                                static_cast<std::size_t>(block_nx_) +
                            static_cast<std::size_t>(ix / block_cells_)];
      b = std::max(b, std::nextafter(static_cast<float>(top), 1e30F));  // rounded up
    }
  }
}

// If the ray stays above everything in the block of cell (ix, iy) until it leaves the block,
// moves the walk to the first cell beyond the block (false when that is past t_end).
bool Scene::skip_block(int& ix, int& iy, double& t_cur, double& tmx, double& tmy,
                       const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                       double t_end) const noexcept {
  const int bx = ix / block_cells_;
  const int by = iy / block_cells_;
  const double top = block_top_[static_cast<std::size_t>(by) * static_cast<std::size_t>(block_nx_) +
                                static_cast<std::size_t>(bx)];
  if (o.z() + t_cur * d.z() <= top) return false;  // already at or below the block's top
  const double inv = 1.0 / grid_.cell;
  const double ex =
      grid_.x0 + (d.x() > 0 ? (bx + 1) * block_cells_ : bx * block_cells_) * grid_.cell;
  const double ey =
      grid_.y0 + (d.y() > 0 ? (by + 1) * block_cells_ : by * block_cells_) * grid_.cell;
  const double tx = std::abs(d.x()) > 1e-12 ? (ex - o.x()) / d.x() : kNoHit;
  const double ty = std::abs(d.y()) > 1e-12 ? (ey - o.y()) / d.y() : kNoHit;
  const double t_next = std::min(tx, ty);
  if (t_next >= t_end) return false;
  if (d.z() < 0.0 && o.z() + t_next * d.z() <= top) return false;  // dips below it inside
  // Restart the walk in the neighbouring block at t_next.
  const double px = (o.x() + t_next * d.x() - grid_.x0) * inv;
  const double py = (o.y() + t_next * d.y() - grid_.y0) * inv;
  if (tx <= ty) {
    ix = d.x() > 0 ? (bx + 1) * block_cells_ : bx * block_cells_ - 1;
    iy = static_cast<int>(std::floor(py));
  } else {
    iy = d.y() > 0 ? (by + 1) * block_cells_ : by * block_cells_ - 1;
    ix = static_cast<int>(std::floor(px));
  }
  t_cur = t_next;
  const double cx = grid_.x0 + (d.x() > 0 ? ix + 1 : ix) * grid_.cell;
  const double cy = grid_.y0 + (d.y() > 0 ? iy + 1 : iy) * grid_.cell;
  tmx = std::abs(d.x()) > 1e-12 ? std::max(t_cur, (cx - o.x()) / d.x()) : kNoHit;
  tmy = std::abs(d.y()) > 1e-12 ? std::max(t_cur, (cy - o.y()) / d.y()) : kNoHit;
  return true;
}

double Scene::ground_height(double x, double y) const noexcept {
  const double fx = std::clamp((x - grid_.x0) / grid_.cell, 0.0, grid_.nx - 1e-9);
  const double fy = std::clamp((y - grid_.y0) / grid_.cell, 0.0, grid_.ny - 1e-9);
  const int ix = static_cast<int>(fx);
  const int iy = static_cast<int>(fy);
  const double u = fx - ix;
  const double v = fy - iy;
  return vertex_height(ix, iy) * (1 - u) * (1 - v) + vertex_height(ix + 1, iy) * u * (1 - v) +
         vertex_height(ix, iy + 1) * (1 - u) * v + vertex_height(ix + 1, iy + 1) * u * v;
}

// First crossing of the ray with the bilinear ground patch of cell (ix, iy) for t in [t0, t1]:
// z(t) - h(u(t), v(t)) is a quadratic in t.
double Scene::ground_in_cell(int ix, int iy, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                             double t0, double t1) const noexcept {
  const double zlo = o.z() + std::min(t0 * d.z(), t1 * d.z());
  if (zlo > static_cast<double>(cell_max_height_[cell_index(ix, iy)])) return kNoHit;
  const double h00 = vertex_height(ix, iy);
  const double a = vertex_height(ix + 1, iy) - h00;
  const double b = vertex_height(ix, iy + 1) - h00;
  const double c =
      h00 - vertex_height(ix + 1, iy) - vertex_height(ix, iy + 1) + vertex_height(ix + 1, iy + 1);
  const double inv = 1.0 / grid_.cell;
  const double u0 = (o.x() + t0 * d.x() - grid_.x0) * inv - ix;
  const double v0 = (o.y() + t0 * d.y() - grid_.y0) * inv - iy;
  const double du = d.x() * inv;
  const double dv = d.y() * inv;
  const double f0 = o.z() + t0 * d.z() - (h00 + a * u0 + b * v0 + c * u0 * v0);
  const double f1 = d.z() - (a * du + b * dv + c * (u0 * dv + v0 * du));
  const double f2 = -c * du * dv;
  const double len = t1 - t0;
  if (f0 <= 0.0) return t0;  // entered below the surface (grazing at a cell border)
  double root = kNoHit;
  if (std::abs(f2) < 1e-12) {
    if (f1 < 0.0) root = -f0 / f1;
  } else {
    const double disc = f1 * f1 - 4.0 * f2 * f0;
    if (disc >= 0.0) {
      const double sq = std::sqrt(disc);
      const double q = -0.5 * (f1 + (f1 >= 0.0 ? sq : -sq));
      double r1 = q / f2;
      double r2 = (q != 0.0) ? f0 / q : kNoHit;
      if (r1 > r2) std::swap(r1, r2);
      root = r1 >= 0.0 ? r1 : (r2 >= 0.0 ? r2 : kNoHit);
    }
  }
  return (root <= len) ? t0 + root : kNoHit;
}

RayHit Scene::raycast(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_range,
                      std::span<const std::uint32_t> ignore) const {
  RayHit best;
  double t_end = max_range;
  double t_ceiling = kNoHit;
  if (ceiling_z_ && d.z() > 0.0) t_ceiling = (*ceiling_z_ - o.z()) / d.z();
  t_end = std::min(t_end, t_ceiling);
  if (d.z() > 0.0 && o.z() < prims_zmax_) t_end = std::min(t_end, (prims_zmax_ - o.z()) / d.z());
  if (d.z() > 0.0 && o.z() >= prims_zmax_ && !ceiling_z_) return best;
  if (d.z() < 0.0) t_end = std::min(t_end, (ground_min_ - 1e-6 - o.z()) / d.z());

  if (++ray_id_ == 0) {
    std::fill(mailbox_.begin(), mailbox_.end(), 0);
    ray_id_ = 1;
  }
  const double inv = 1.0 / grid_.cell;
  const double gx = (o.x() - grid_.x0) * inv;
  const double gy = (o.y() - grid_.y0) * inv;
  int ix = static_cast<int>(std::floor(gx));
  int iy = static_cast<int>(std::floor(gy));
  if (ix < 0 || iy < 0 || ix >= grid_.nx || iy >= grid_.ny) return best;
  const int step_x = d.x() > 0 ? 1 : -1;
  const int step_y = d.y() > 0 ? 1 : -1;
  const double dtx = std::abs(d.x()) > 1e-12 ? grid_.cell / std::abs(d.x()) : kNoHit;
  const double dty = std::abs(d.y()) > 1e-12 ? grid_.cell / std::abs(d.y()) : kNoHit;
  double tmx = std::abs(d.x()) > 1e-12 ? ((d.x() > 0 ? ix + 1 - gx : gx - ix) * dtx) : kNoHit;
  double tmy = std::abs(d.y()) > 1e-12 ? ((d.y() > 0 ? iy + 1 - gy : gy - iy) * dty) : kNoHit;
  double t_cur = 0.0;
  int block_x = -1;
  int block_y = -1;
  while (true) {
    if (block_cells_ > 0 && (ix / block_cells_ != block_x || iy / block_cells_ != block_y)) {
      while (skip_block(ix, iy, t_cur, tmx, tmy, o, d, t_end)) {  // tried once per block
        if (ix < 0 || iy < 0 || ix >= grid_.nx || iy >= grid_.ny) return best;
      }
      block_x = ix / block_cells_;
      block_y = iy / block_cells_;
    }
    const double t_exit = std::min({tmx, tmy, t_end});
    const double tg = ground_in_cell(ix, iy, o, d, t_cur, t_exit);
    if (tg < best.t) best = RayHit{tg, kGroundId, ground_material_};
    const std::size_t c = cell_index(ix, iy);
    for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
      const std::uint32_t id = cell_items_[k];
      if (mailbox_[id] == ray_id_) continue;
      mailbox_[id] = ray_id_;
      if (std::find(ignore.begin(), ignore.end(), id) != ignore.end()) continue;
      const double t = intersect(prims_[id], o, d);
      if (t < best.t && t <= max_range) best = RayHit{t, id, materials_[prims_[id].material]};
    }
    if (best.t <= t_exit) return best;
    if (t_exit >= t_end) break;
    if (tmx < tmy) {
      ix += step_x;
      t_cur = tmx;
      tmx += dtx;
    } else {
      iy += step_y;
      t_cur = tmy;
      tmy += dty;
    }
    if (ix < 0 || iy < 0 || ix >= grid_.nx || iy >= grid_.ny) return best;
  }
  if (t_ceiling <= max_range && t_ceiling <= best.t) {
    return RayHit{t_ceiling, kCeilingId, ceiling_material_};
  }
  return best;
}

}  // namespace lins::sim
