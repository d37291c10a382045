// The reader of linsd's stats.json and of lins-eval's --json report: the numbers of nested
// objects flattened to "a.b.c" keys ("counters.lidar.decoded", "stage_timing_ms.lio.median",
// "end_drift_m"); arrays and strings are skipped.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>

namespace lins::trajectory {

using FlatStats = std::map<std::string, double>;

[[nodiscard]] FlatStats parse_flat_json(std::string_view text);
/// Empty when the file is missing or unreadable.
[[nodiscard]] FlatStats read_stats_json(const std::filesystem::path& path);
/// The value of `key`, or `missing` when absent.
[[nodiscard]] double stat_or(const FlatStats& stats, const std::string& key, double missing);

}  // namespace lins::trajectory
