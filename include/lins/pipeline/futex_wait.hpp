// Blocking on a 32-bit atomic word with a timeout (Linux futex; a sleep-poll elsewhere).
// Used by SpscRing::pop_wait so an idle consumer sleeps instead of spinning.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>

namespace lins::pipeline {

/// Sleeps while `word == expected`, at most `timeout`. Returns early on wake_all(word),
/// a value change, a signal or a spurious wake-up: callers re-check their condition.
void wait_on(std::atomic<std::uint32_t>& word, std::uint32_t expected,
             std::chrono::nanoseconds timeout) noexcept;

/// Wakes every thread sleeping in wait_on(word, ...).
void wake_all(std::atomic<std::uint32_t>& word) noexcept;

}  // namespace lins::pipeline
