// lins-decode --imu LOG.mtb|LOG.xlog: decoded MTData2 samples and frame counters.
#pragma once

#include <filesystem>
#include <iosfwd>

namespace lins::tools {

/// Returns the process exit code (0 = ok, 1 = no MTData2 message found).
int decode_imu_log(const std::filesystem::path& log, bool csv, std::ostream& out,
                   std::ostream& err);

}  // namespace lins::tools
