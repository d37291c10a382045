#include "lins/mapping/voxel_map.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <cstring>

namespace lins::mapping {

namespace {
// Four floats in one SIMD register (GCC/clang vector extension: SSE on x86-64, NEON on arm64,
// scalar code elsewhere).
using Float4 = float __attribute__((vector_size(16)));
using Int4 = std::int32_t __attribute__((vector_size(16)));  // lane masks of Float4 compares
constexpr std::size_t kLanes = 4;
static_assert(VoxelMap::kPointsPerVoxel % kLanes == 0);

Float4 load4(const float* p) noexcept {
  Float4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
}  // namespace

bool VoxelMap::any_closer(const VoxelPoints& pts, const Eigen::Vector3f& q,
                          float min_sq) noexcept {
  const Float4 qx = {q.x(), q.x(), q.x(), q.x()};
  const Float4 qy = {q.y(), q.y(), q.y(), q.y()};
  const Float4 qz = {q.z(), q.z(), q.z(), q.z()};
  const Float4 limit = {min_sq, min_sq, min_sq, min_sq};
  Int4 closer = {0, 0, 0, 0};
  for (std::size_t i = 0; i < kPointsPerVoxel; i += kLanes) {
    const Float4 dx = load4(&pts.x[i]) - qx;
    const Float4 dy = load4(&pts.y[i]) - qy;
    const Float4 dz = load4(&pts.z[i]) - qz;
    closer |= (dx * dx + dy * dy + dz * dz) < limit;
  }
  return (closer[0] | closer[1] | closer[2] | closer[3]) != 0;
}

namespace {
std::uint32_t next_pow2(std::uint32_t v) {
  std::uint32_t p = 1;
  while (p < v) p <<= 1U;
  return p;
}
}  // namespace

VoxelMap::VoxelMap(const VoxelMapParams& params)
    : params_(params),
      inv_size_(1.0F / params.voxel_size),
      keys_(new Key[params.max_voxels]),  // default-initialised: untouched
      counts_(params.max_voxels, 0),
      pts_(new VoxelPoints[params.max_voxels]),
      slots_(next_pow2(params.max_voxels * 2U)),
      slot_mask_(next_pow2(params.max_voxels * 2U) - 1U) {
  if (params.resident) {
    std::memset(static_cast<void*>(keys_.get()), 0, sizeof(Key) * params.max_voxels);
    std::memset(static_cast<void*>(pts_.get()), 0, sizeof(VoxelPoints) * params.max_voxels);
  }
  free_list_.reserve(params.max_voxels);
  for (std::uint32_t i = params.max_voxels; i > 0; --i) free_list_.push_back(i - 1);
}

VoxelMap::Key VoxelMap::key_of(const Eigen::Vector3f& p) const noexcept {
  return {static_cast<std::int32_t>(std::floor(p.x() * inv_size_)),
          static_cast<std::int32_t>(std::floor(p.y() * inv_size_)),
          static_cast<std::int32_t>(std::floor(p.z() * inv_size_))};
}

std::uint32_t VoxelMap::slot_of(const Key& k) const noexcept {
  // Teschner et al. spatial hash (large primes), masked to the table size.
  const auto h = (static_cast<std::uint32_t>(k.x) * 73856093U) ^
                 (static_cast<std::uint32_t>(k.y) * 19349669U) ^
                 (static_cast<std::uint32_t>(k.z) * 83492791U);
  return h & slot_mask_;
}

std::uint32_t VoxelMap::find(const Key& k) const noexcept {
  for (std::uint32_t s = slot_of(k);; s = (s + 1U) & slot_mask_) {
    const Slot& slot = slots_[s];
    if (slot.voxel == kEmpty) return kEmpty;
    if (slot.key == k) return slot.voxel;
  }
}

bool VoxelMap::insert(const Eigen::Vector3f& p) {
  if (!p.allFinite()) return false;
  const Key k = key_of(p);
  std::uint32_t s = slot_of(k);
  for (;; s = (s + 1U) & slot_mask_) {
    const Slot& slot = slots_[s];
    if (slot.voxel == kEmpty) break;
    if (slot.key == k) {
      const std::uint32_t v = slot.voxel;
      std::int32_t& count = counts_[v];
      if (count >= kPointsPerVoxel) return false;
      VoxelPoints& pts = pts_[v];
      const float min_sq = params_.min_point_spacing * params_.min_point_spacing;
      if (any_closer(pts, p, min_sq)) return false;  // unused entries are far: never closer
      const auto j = static_cast<std::size_t>(count++);
      pts.x[j] = p.x();
      pts.y[j] = p.y();
      pts.z[j] = p.z();
      ++points_;
      return true;
    }
  }
  if (free_list_.empty()) {
    ++rejected_full_;
    return false;
  }
  const std::uint32_t v = free_list_.back();
  free_list_.pop_back();
  keys_[v] = k;
  counts_[v] = 1;
  VoxelPoints& pts = pts_[v];
  pts.x.fill(kFar);
  pts.y.fill(kFar);
  pts.z.fill(kFar);
  pts.x[0] = p.x();
  pts.y[0] = p.y();
  pts.z[0] = p.z();
  slots_[s] = {k, v};
  ++used_voxels_;
  ++points_;
  return true;
}

std::uint32_t VoxelMap::insert_transformed(const Eigen::Isometry3f& pose,
                                           std::span<const Eigen::Vector3f> pts) {
  // Each point is transformed once, kSlotsAhead ahead of its insertion, into a small ring; its
  // hash slot is prefetched then, and (once cached) its voxel kVoxelsAhead ahead.
  std::array<Eigen::Vector3f, kSlotsAhead + 1> world;
  const auto at = [&world](std::size_t j) -> Eigen::Vector3f& { return world[j % world.size()]; };
  const std::size_t n = pts.size();
  const auto transform = [&](std::size_t j) {
    at(j) = pose * pts[j];
    if (at(j).allFinite()) __builtin_prefetch(&slots_[slot_of(key_of(at(j)))]);
  };
  for (std::size_t j = 0; j < n && j < kSlotsAhead; ++j) transform(j);
  std::uint32_t added = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i + kSlotsAhead < n) transform(i + kSlotsAhead);
    if (i + kVoxelsAhead < n) {
      const Eigen::Vector3f& ahead = at(i + kVoxelsAhead);
      const std::uint32_t v = ahead.allFinite() ? find(key_of(ahead)) : kEmpty;
      if (v != kEmpty) {
        __builtin_prefetch(&counts_[v]);
        const char* block = reinterpret_cast<const char*>(&pts_[v]);
        for (std::size_t off = 0; off < sizeof(VoxelPoints); off += 64) __builtin_prefetch(block + off);
      }
    }
    if (insert(at(i))) ++added;
  }
  return added;
}

void VoxelMap::scan_voxel(std::uint32_t v, const Eigen::Vector3f& q, int k, float max_sq,
                          Neighbours& out) const {
  const VoxelPoints& pts = pts_[v];
  // Candidates: within max_dist and, with k found already, nearer than the k-th (the bound
  // only tightens while they are inserted, so each is checked again below).
  const float kth = out.count == k ? out.sq_dist[static_cast<std::size_t>(k - 1)]
                                   : std::numeric_limits<float>::infinity();
  const Float4 qx = {q.x(), q.x(), q.x(), q.x()};
  const Float4 qy = {q.y(), q.y(), q.y(), q.y()};
  const Float4 qz = {q.z(), q.z(), q.z(), q.z()};
  const Float4 lim = {max_sq, max_sq, max_sq, max_sq};
  const Float4 kth4 = {kth, kth, kth, kth};
  std::array<float, kPointsPerVoxel> dist{};
  std::uint32_t candidates = 0;
  for (std::size_t i = 0; i < kPointsPerVoxel; i += kLanes) {
    const Float4 dx = load4(&pts.x[i]) - qx;
    const Float4 dy = load4(&pts.y[i]) - qy;
    const Float4 dz = load4(&pts.z[i]) - qz;
    const Float4 sq = dx * dx + dy * dy + dz * dz;  // squaredNorm's order: the same values
    std::memcpy(&dist[i], &sq, sizeof sq);
    const Int4 hit = (sq <= lim) & (sq < kth4);
    candidates |= ((static_cast<std::uint32_t>(hit[0]) & 1U) | (static_cast<std::uint32_t>(hit[1]) & 2U) |
                   (static_cast<std::uint32_t>(hit[2]) & 4U) | (static_cast<std::uint32_t>(hit[3]) & 8U))
                  << i;
  }
  candidates &= (1U << static_cast<std::uint32_t>(counts_[v])) - 1U;  // stored entries only
  while (candidates != 0) {
    const auto src = static_cast<std::size_t>(std::countr_zero(candidates));
    candidates &= candidates - 1U;
    const float d = dist[src];
    if (out.count == k && d >= out.sq_dist[static_cast<std::size_t>(k - 1)]) continue;
    const Eigen::Vector3f p(pts.x[src], pts.y[src], pts.z[src]);
    // Insertion into the sorted list (k is small).
    int j = out.count < k ? out.count++ : k - 1;
    while (j > 0 && out.sq_dist[static_cast<std::size_t>(j - 1)] > d) {
      out.sq_dist[static_cast<std::size_t>(j)] = out.sq_dist[static_cast<std::size_t>(j - 1)];
      out.points[static_cast<std::size_t>(j)] = out.points[static_cast<std::size_t>(j - 1)];
      --j;
    }
    out.sq_dist[static_cast<std::size_t>(j)] = d;
    out.points[static_cast<std::size_t>(j)] = p;
  }
}

void VoxelMap::locate(const Eigen::Vector3f& q, float max_sq, Block& b) const noexcept {
  b.valid = q.allFinite();
  if (!b.valid) return;
  const Eigen::Vector3f s = q * inv_size_;
  const Key base = key_of(q);
  // The neighbour on the side nearest to q, per axis, and the squared distance to the face
  // shared with it (m^2).
  std::array<std::int32_t, 3> step{};
  std::array<float, 3> face_sq{};
  const std::array<float, 3> frac{s.x() - static_cast<float>(base.x),
                                  s.y() - static_cast<float>(base.y),
                                  s.z() - static_cast<float>(base.z)};
  for (std::size_t a = 0; a < 3; ++a) {
    step[a] = frac[a] < 0.5F ? -1 : 1;
    const float f = (frac[a] < 0.5F ? frac[a] : 1.0F - frac[a]) * params_.voxel_size;
    face_sq[a] = f * f;
  }
  for (std::size_t i = 0; i < 8; ++i) {
    b.keys[i] = {base.x + ((i & 1U) != 0 ? step[0] : 0), base.y + ((i & 2U) != 0 ? step[1] : 0),
                 base.z + ((i & 4U) != 0 ? step[2] : 0)};
    b.box_sq[i] = ((i & 1U) != 0 ? face_sq[0] : 0.0F) + ((i & 2U) != 0 ? face_sq[1] : 0.0F) +
                  ((i & 4U) != 0 ? face_sq[2] : 0.0F);
    b.voxel[i] = kEmpty;
    // A voxel whose nearest face is beyond max_dist cannot hold a neighbour: not looked up.
    b.slot[i] = b.box_sq[i] <= max_sq ? slot_of(b.keys[i]) : kEmpty;
    if (b.slot[i] != kEmpty) __builtin_prefetch(&slots_[b.slot[i]]);
  }
}

void VoxelMap::resolve(Block& b) const noexcept {
  if (!b.valid) return;
  for (std::size_t i = 0; i < 8; ++i) {
    if (b.slot[i] == kEmpty) continue;
    std::uint32_t v = kEmpty;
    for (std::uint32_t s = b.slot[i];; s = (s + 1U) & slot_mask_) {
      const Slot& slot = slots_[s];
      if (slot.voxel == kEmpty) break;
      if (slot.key == b.keys[i]) {
        v = slot.voxel;
        break;
      }
    }
    b.voxel[i] = v;
    if (v == kEmpty) continue;
    __builtin_prefetch(&counts_[v]);
    const char* block = reinterpret_cast<const char*>(&pts_[v]);
    for (std::size_t off = 0; off < sizeof(VoxelPoints); off += 64) __builtin_prefetch(block + off);
  }
}

void VoxelMap::search(const Eigen::Vector3f& q, const Block& b, int k, float max_sq,
                      Neighbours& out) const {
  out.count = 0;
  if (k > Neighbours::kMax) k = Neighbours::kMax;
  if (k <= 0 || !b.valid) return;
  // q's voxel, the three face neighbours, the three edge neighbours, the corner.
  static constexpr std::array<std::size_t, 8> kOrder{0, 1, 2, 4, 3, 5, 6, 7};
  for (const std::size_t i : kOrder) {
    if (b.voxel[i] == kEmpty) continue;
    if (out.count == k && b.box_sq[i] >= out.sq_dist[static_cast<std::size_t>(k - 1)]) continue;
    scan_voxel(b.voxel[i], q, k, max_sq, out);
  }
}

void VoxelMap::nearest(const Eigen::Vector3f& q, int k, float max_dist, Neighbours& out) const {
  Block b;
  const float max_sq = max_dist * max_dist;
  locate(q, max_sq, b);
  resolve(b);
  search(q, b, k, max_sq, out);
}

void VoxelMap::clear() {
  std::fill(slots_.begin(), slots_.end(), Slot{});
  std::fill(counts_.begin(), counts_.end(), 0);
  free_list_.clear();
  for (std::uint32_t i = static_cast<std::uint32_t>(counts_.size()); i > 0; --i) {
    free_list_.push_back(i - 1);
  }
  used_voxels_ = 0;
  points_ = 0;
}

void VoxelMap::erase_slot(std::uint32_t slot) {
  // Backward-shift deletion keeps every probe chain unbroken.
  std::uint32_t hole = slot;
  for (std::uint32_t s = (slot + 1U) & slot_mask_; slots_[s].voxel != kEmpty;
       s = (s + 1U) & slot_mask_) {
    const std::uint32_t home = slot_of(slots_[s].key);
    // Move s into the hole if its home is not in the cyclic range (hole, s].
    const bool in_range = (hole <= s) ? (home > hole && home <= s) : (home > hole || home <= s);
    if (!in_range) {
      slots_[hole] = slots_[s];
      hole = s;
    }
  }
  slots_[hole] = Slot{};
}

std::uint32_t VoxelMap::evict_outside(const Eigen::Vector3f& centre, float radius) {
  const float r_sq = radius * radius;
  std::uint32_t removed = 0;
  for (std::uint32_t v = 0; v < counts_.size(); ++v) {
    if (counts_[v] == 0) continue;
    const Key& key = keys_[v];
    const Eigen::Vector3f c((static_cast<float>(key.x) + 0.5F) * params_.voxel_size,
                            (static_cast<float>(key.y) + 0.5F) * params_.voxel_size,
                            (static_cast<float>(key.z) + 0.5F) * params_.voxel_size);
    if ((c - centre).squaredNorm() <= r_sq) continue;
    for (std::uint32_t s = slot_of(key);; s = (s + 1U) & slot_mask_) {
      if (slots_[s].voxel == v) {
        erase_slot(s);
        break;
      }
    }
    points_ -= static_cast<std::uint64_t>(counts_[v]);
    counts_[v] = 0;
    free_list_.push_back(v);
    --used_voxels_;
    ++removed;
  }
  return removed;
}

}  // namespace lins::mapping
