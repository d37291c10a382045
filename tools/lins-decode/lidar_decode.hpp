// lins-decode CAPTURE.pcap: decoded points per packet or per assembled scan.
#pragma once

#include <filesystem>
#include <iosfwd>

#include "lins/core/config.hpp"

namespace lins::tools {

struct LidarDecodeOptions {
  bool csv = false;
  bool scans = false;
  bool points = true;          ///< false: only the per-packet / per-scan lines and the summary
  bool filter_source = false;  ///< apply lidar.sensor_address (only when given explicitly)
};

/// Returns the process exit code (0 = ok, 1 = nothing decoded).
int decode_lidar_capture(const std::filesystem::path& capture, const Config& config,
                         const LidarDecodeOptions& options, std::ostream& out, std::ostream& err);

}  // namespace lins::tools
