// linsd --check-config: loads FILE with the overrides, checks what the daemon derives from it
// (output format and destination, the start-up allocations against daemon.memory_budget_mb),
// prints the effective configuration as YAML.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "lins/core/config.hpp"

namespace lins::app {

/// Loads and validates; throws lins::ConfigError / std::exception with the reason.
[[nodiscard]] Config load_checked_config(const std::filesystem::path& file,
                                         const std::vector<std::string>& set_overrides);

/// Returns the process exit code: 0 and the YAML on `out`, or 1 and the error on `err`.
int check_config(const std::filesystem::path& file, const std::vector<std::string>& set_overrides,
                 std::ostream& out, std::ostream& err);

}  // namespace lins::app
