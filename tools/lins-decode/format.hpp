// Small text helpers shared by the lins-decode printers.
#pragma once

#include <cstdint>
#include <string>

#include "lins/common/lidar_types.hpp"
#include "lins/common/time.hpp"

namespace lins::tools {

/// Exact decimal seconds of a nanosecond time ("1700000000.123456789"), no float rounding.
std::string format_seconds(TimeNs t);

const char* return_mode_name(ReturnMode m) noexcept;

}  // namespace lins::tools
