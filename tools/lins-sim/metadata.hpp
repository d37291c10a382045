// The run's description files: config.yaml (a linsd configuration with the true extrinsic and
// noise values, ready for `linsd replay`) and meta.json (everything about the run, including
// exactly which faults were injected).
#pragma once

#include <filesystem>
#include <string>

#include "tools/lins-sim/simulator.hpp"

namespace lins::sim {

[[nodiscard]] std::string make_config_yaml(const SimOptions& options);
/// The configuration for `linsd run` against `lins-sim --live`: lidar from 127.0.0.1 on the
/// given ports, the IMU on the pseudo-terminal, configure_device true (the device end answers).
[[nodiscard]] std::string make_live_config_yaml(const SimOptions& options, std::uint16_t data_port,
                                                std::uint16_t aux_port,
                                                const std::string& imu_device);
[[nodiscard]] std::string make_meta_json(const SimOptions& options, const SimSummary& summary);
/// Writes both files into `dir`; throws std::runtime_error naming a file on failure.
void write_metadata(const std::filesystem::path& dir, const SimOptions& options,
                    const SimSummary& summary);

/// Writes `text` to `path`; throws std::runtime_error naming it on failure.
void write_text_file(const std::filesystem::path& path, const std::string& text);

/// "a.b.c.d" of a host-order address.
[[nodiscard]] std::string ipv4_string(std::uint32_t ip);

}  // namespace lins::sim
