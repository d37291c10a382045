// The io module's logger ("io"): one place to set its level; tests may attach sinks to it.
#pragma once

#include <spdlog/logger.h>

namespace lins::io {

/// The "io" logger, created on first use with the default logger's sinks and registered
/// with spdlog so `spdlog::get("io")` and level settings by name work.
spdlog::logger& io_logger();

}  // namespace lins::io
