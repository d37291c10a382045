// The run's description files: config.yaml (a linsd configuration with the true extrinsic and
// noise values, ready for `linsd replay`) and meta.json (everything about the run, including
// exactly which faults were injected).
#pragma once

#include <filesystem>
#include <string>

#include "tools/lins-sim/simulator.hpp"

namespace lins::sim {

[[nodiscard]] std::string make_config_yaml(const SimOptions& options);
[[nodiscard]] std::string make_meta_json(const SimOptions& options, const SimSummary& summary);
/// Writes both files into `dir`; throws std::runtime_error naming a file on failure.
void write_metadata(const std::filesystem::path& dir, const SimOptions& options,
                    const SimSummary& summary);

/// "vlp16" | "vlp16_hires" | "rs16".
[[nodiscard]] std::string lidar_model_name(LidarModel m);
/// "a.b.c.d" of a host-order address.
[[nodiscard]] std::string ipv4_string(std::uint32_t ip);

}  // namespace lins::sim
