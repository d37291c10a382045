// lins-record's recording loops: live lidar UDP (data + aux port) into one pcap and the IMU
// serial port into an .xlog, each source read by its own thread until `stop` is set.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>

#include "lins/core/config.hpp"

namespace lins::tools {

struct RecordOptions {
  std::optional<std::filesystem::path> pcap;  ///< nullopt: lidar not recorded
  std::optional<std::filesystem::path> xlog;  ///< nullopt: IMU not recorded
  double max_seconds = 0.0;                   ///< 0 = until stopped
};

/// Records until `stop` becomes true (or max_seconds pass); prints a summary to `err`.
/// Throws std::runtime_error (naming the file/port) when a source or writer cannot be opened.
int record(const Config& config, const RecordOptions& options, const std::atomic<bool>& stop,
           std::ostream& err);

}  // namespace lins::tools
