#include "memory_budget.hpp"

#include <Eigen/Core>
#include <algorithm>

#include "lins/common/lidar_types.hpp"
#include "lins/core/config_loader.hpp"

namespace lins::app {
namespace {

constexpr std::uint64_t kMiB = std::uint64_t{1} << 20;

std::string mib_text(std::uint64_t bytes) {
  return std::to_string((bytes + kMiB - 1) / kMiB) + " MiB";
}

}  // namespace

std::vector<StartupAllocation> startup_allocations(const Config& c) {
  std::vector<StartupAllocation> out;
  // ScanAssembler: pool x (rings x max_columns x max_returns) points (scan_assembler.cpp).
  const std::uint64_t rings = LidarGeometry{}.rings;
  const std::uint64_t scan_points = rings * std::max<std::uint32_t>(c.lidar.max_columns, 1) *
                                    std::clamp<std::uint32_t>(c.lidar.max_returns, 1, 2);
  const std::uint64_t pool = std::max<std::uint32_t>(c.lidar.scan_pool_size, 1);
  out.push_back({"lidar.scan_pool_size", pool * scan_points * sizeof(LidarPoint),
                 std::to_string(pool) + " buffers x " + std::to_string(scan_points) + " points (" +
                     std::to_string(rings) + " rings x lidar.max_columns x " +
                     "lidar.max_returns) x " + std::to_string(sizeof(LidarPoint)) + " B"});
  // MappingJob: edge + plane feature buffers of max_scan_points each; the jobs in flight, the
  // spare job of a scan that is not mapped and the deterministic chain's own.
  const std::uint64_t jobs = kMappingJobsInFlight + 2;
  const std::uint64_t per_point = 2 * sizeof(Eigen::Vector3f);
  out.push_back({"estimator.max_scan_points", jobs * c.estimator.max_scan_points * per_point,
                 std::to_string(jobs) + " mapping jobs x " +
                     std::to_string(c.estimator.max_scan_points) + " points x " +
                     std::to_string(per_point) + " B"});
  std::sort(out.begin(), out.end(), [](const StartupAllocation& a, const StartupAllocation& b) {
    return a.bytes > b.bytes;
  });
  return out;
}

void check_memory_budget(const Config& c, const std::string& source) {
  const std::vector<StartupAllocation> a = startup_allocations(c);
  std::uint64_t total = 0;
  for (const auto& x : a) total += x.bytes;
  const std::uint64_t budget = static_cast<std::uint64_t>(c.daemon.memory_budget_mb) * kMiB;
  if (total <= budget || a.empty()) return;
  std::string parts;
  for (const auto& x : a) {
    parts += (parts.empty() ? "" : "; ") + x.key + ": " + mib_text(x.bytes) + " (" + x.detail + ")";
  }
  throw ConfigError(source, a.front().key, 0, 0,
                    "the configuration allocates " + mib_text(total) + " at start-up, over " +
                        "daemon.memory_budget_mb = " + std::to_string(c.daemon.memory_budget_mb) +
                        " MiB [" + parts + "]; lower " + a.front().key +
                        " or raise daemon.memory_budget_mb");
}

}  // namespace lins::app
