// Receive-time clock of the live sources: CLOCK_REALTIME in nanoseconds (the run clock).
#pragma once

#include "lins/common/time.hpp"

namespace lins::io {

[[nodiscard]] TimeNs realtime_now() noexcept;

}  // namespace lins::io
