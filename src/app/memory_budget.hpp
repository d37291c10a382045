// What a configuration makes linsd allocate at start-up, against daemon.memory_budget_mb: the
// buffers whose size a key sets (the assembler's scan pool, the estimator's mapping-job feature
// buffers). Checked by --check-config and before run / replay allocate anything, so a key inside
// its documented range but too large for the machine fails with the key's name instead of
// std::bad_alloc (docs/daemon.md, "Memory budget").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lins/core/config.hpp"

namespace lins::app {

/// Scans in flight between the estimator and mapping threads (PipelineOptions::mapping_jobs).
inline constexpr std::size_t kMappingJobsInFlight = 4;

struct StartupAllocation {
  std::string key;  ///< the key that sizes it, e.g. "lidar.scan_pool_size"
  std::uint64_t bytes = 0;
  std::string detail;  ///< how it is computed, e.g. "8 buffers x 128000 points x 28 B"
};

/// The start-up allocations the configuration sizes, largest first.
[[nodiscard]] std::vector<StartupAllocation> startup_allocations(const Config& config);

/// Throws ConfigError(source, key of the largest allocation) when their sum exceeds
/// daemon.memory_budget_mb.
void check_memory_budget(const Config& config, const std::string& source);

}  // namespace lins::app
