// Writes a point cloud as binary PCD v0.7 (FIELDS x y z, float32), readable by PCL and
// CloudCompare.
#pragma once

#include <filesystem>

#include "lins/mapping/voxel_map.hpp"

namespace lins::mapping {

/// Writes every point of `map` (flushed and fsynced); throws std::runtime_error naming the file
/// and the reason (e.g. "No space left on device") on any write error.
/// Returns the number of points written.
std::uint64_t write_pcd(const std::filesystem::path& path, const VoxelMap& map);

}  // namespace lins::mapping
