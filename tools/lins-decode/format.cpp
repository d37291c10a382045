#include "format.hpp"

#include <cstdio>

namespace lins::tools {

std::string format_seconds(TimeNs t) {
  const bool negative = t < 0;
  const auto mag = static_cast<std::uint64_t>(negative ? -(t + 1) : t) + (negative ? 1U : 0U);
  char buf[40];
  std::snprintf(buf, sizeof buf, "%s%llu.%09llu", negative ? "-" : "",
                static_cast<unsigned long long>(mag / 1'000'000'000ULL),
                static_cast<unsigned long long>(mag % 1'000'000'000ULL));
  return buf;
}

const char* return_mode_name(ReturnMode m) noexcept {
  switch (m) {
    case ReturnMode::kStrongest:
      return "strongest";
    case ReturnMode::kLast:
      return "last";
    case ReturnMode::kDual:
      return "dual";
    case ReturnMode::kUnknown:
      return "unknown";
  }
  return "unknown";
}

}  // namespace lins::tools
