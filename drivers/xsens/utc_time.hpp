// Conversion between the Xsens UtcTime fields (XDI 0x1010) and nanoseconds since the UNIX epoch.
#pragma once

#include <cstdint>
#include <optional>

#include "drivers/xsens/xbus_constants.hpp"
#include "lins/common/time.hpp"

namespace lins::xsens {

/// UNIX time in ns of the fields (proleptic Gregorian, no leap seconds), or nullopt when a field
/// is out of range (month 0 or > 12, day 0 or past the month's end, hour > 23, minute > 59,
/// second > 60, nanoseconds >= 1e9). Flags are not looked at.
[[nodiscard]] std::optional<TimeNs> utc_fields_to_time_ns(const UtcTimeFields& f) noexcept;

/// The fields of a UNIX time in ns (t >= 0), with the given flags.
[[nodiscard]] UtcTimeFields time_ns_to_utc_fields(TimeNs t, std::uint8_t flags) noexcept;

}  // namespace lins::xsens
