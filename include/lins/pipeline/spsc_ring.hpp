// A single-producer / single-consumer ring of fixed capacity (ARCHITECTURE.md "Threads are
// wiring"). The producer and consumer indices sit on separate cache lines and each side caches
// the other's index, so a push or pop touches the shared line only when the cached value says
// the ring looks full or empty. Memory is allocated once, in the constructor.
//
// Overflow policy (fixed per ring, counted in RingStats):
//  - kDropNewest: push() on a full ring discards the new element.
//  - kDropOldest: push() on a full ring discards the oldest queued element and stores the new
//    one. The producer then advances the consumer index with a CAS; the consumer claims an
//    element (CAS) before copying it and announces the claim, so the producer never overwrites
//    a slot being read. (If the single slot it needs is being read at that instant, the new
//    element is dropped instead and counted as dropped_newest.)
//  - kBlock: push() waits for room up to block_timeout, then drops the new element (counted).
// try_push() never drops and never waits: it returns false when the ring is full.
// pop_wait() spins briefly, then sleeps on a futex until a push or the timeout.
#pragma once

#include <atomic>
#include <bit>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <thread>
#include <type_traits>

#include "lins/pipeline/futex_wait.hpp"

namespace lins::pipeline {

enum class OverflowPolicy : std::uint8_t { kDropNewest, kDropOldest, kBlock };

enum class PushResult : std::uint8_t {
  kPushed,               ///< stored, nothing lost
  kPushedDroppedOldest,  ///< stored after discarding the oldest element (kDropOldest)
  kDroppedNewest,        ///< the new element was discarded (kDropNewest, or kBlock timed out)
};

/// Counters of one ring; safe to read from any thread (relaxed snapshots).
struct RingStats {
  std::uint64_t pushed = 0;          ///< elements stored
  std::uint64_t popped = 0;          ///< elements delivered to the consumer
  std::uint64_t dropped_newest = 0;  ///< new elements discarded on overflow
  std::uint64_t dropped_oldest = 0;  ///< queued elements discarded on overflow
  std::uint64_t blocked = 0;         ///< push() calls that had to wait for room (kBlock)
  std::uint64_t max_depth = 0;       ///< most elements the consumer found queued at once
  [[nodiscard]] std::uint64_t dropped() const noexcept { return dropped_newest + dropped_oldest; }
};

[[nodiscard]] constexpr const char* to_string(OverflowPolicy p) noexcept {
  switch (p) {
    case OverflowPolicy::kDropNewest:
      return "drop-newest";
    case OverflowPolicy::kDropOldest:
      return "drop-oldest";
    case OverflowPolicy::kBlock:
      return "block";
  }
  return "unknown";
}

inline constexpr std::size_t kCacheLine = 64;

template <typename T>
class SpscRing {
  static_assert(std::is_default_constructible_v<T> && std::is_copy_assignable_v<T>,
                "ring elements are default-constructed once and copied in and out");

 public:
  explicit SpscRing(std::size_t capacity, OverflowPolicy policy = OverflowPolicy::kDropNewest,
                    std::chrono::nanoseconds block_timeout = std::chrono::milliseconds(100))
      : capacity_(capacity),
        mask_(std::bit_ceil(capacity + 1) - 1),
        policy_(policy),
        block_timeout_(block_timeout) {
    if (capacity == 0 || capacity > (std::size_t{1} << 30)) {
      throw std::invalid_argument("SpscRing capacity must be in [1, 2^30]");
    }
    slots_ = std::make_unique<T[]>(mask_ + 1);
  }

  SpscRing(const SpscRing&) = delete;
  SpscRing& operator=(const SpscRing&) = delete;

  // ---- producer side -------------------------------------------------------------------
  /// Stores `v` if there is room; never drops, never waits.
  [[nodiscard]] bool try_push(const T& v) noexcept {
    const std::uint64_t t = tail_.load(std::memory_order_relaxed);
    if (t - head_cache_ >= capacity_) {
      head_cache_ = head_.load(std::memory_order_acquire);
      if (t - head_cache_ >= capacity_) return false;
    }
    if (policy_ == OverflowPolicy::kDropOldest && !slot_writable(t)) return false;
    publish(t, v);
    return true;
  }

  /// Stores `v` applying the ring's overflow policy.
  PushResult push(const T& v) noexcept {
    if (try_push(v)) return PushResult::kPushed;
    switch (policy_) {
      case OverflowPolicy::kDropNewest:
        break;
      case OverflowPolicy::kDropOldest:
        return push_dropping_oldest(v);
      case OverflowPolicy::kBlock:
        return push_blocking(v);
    }
    bump(dropped_newest_);
    return PushResult::kDroppedNewest;
  }

  // ---- consumer side -------------------------------------------------------------------
  /// Takes the oldest element if there is one.
  [[nodiscard]] bool try_pop(T& out) noexcept {
    std::uint64_t h = head_.load(std::memory_order_relaxed);
    if (!element_available(h)) return false;
    if (policy_ != OverflowPolicy::kDropOldest) {
      out = slots_[h & mask_];
      head_.store(h + 1, std::memory_order_release);
    } else if (!claim(h, out)) {
      return false;
    }
    bump(popped_);
    return true;
  }

  /// Takes the oldest element, waiting up to `timeout` for one (brief spin, then futex sleep).
  [[nodiscard]] bool pop_wait(T& out, std::chrono::nanoseconds timeout) noexcept {
    for (int i = 0; i < kSpinIterations; ++i) {
      if (try_pop(out)) return true;
      cpu_relax();
    }
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      // Announce the sleep in the low bit; producers add 2 per push and wake when it is set.
      const std::uint32_t word = wake_word_.fetch_or(1U, std::memory_order_acq_rel) | 1U;
      if (try_pop(out)) break;
      const auto left = deadline - std::chrono::steady_clock::now();
      if (left <= std::chrono::nanoseconds::zero()) {
        wake_word_.fetch_and(~1U, std::memory_order_acq_rel);
        return false;
      }
      wait_on(wake_word_, word, left);
    }
    wake_word_.fetch_and(~1U, std::memory_order_acq_rel);
    return true;
  }

  // ---- either side ---------------------------------------------------------------------
  [[nodiscard]] std::size_t capacity() const noexcept { return capacity_; }
  [[nodiscard]] OverflowPolicy policy() const noexcept { return policy_; }
  /// Elements queued right now (exact only when both sides are idle).
  [[nodiscard]] std::size_t size_approx() const noexcept {
    const std::uint64_t h = head_.load(std::memory_order_acquire);
    const std::uint64_t t = tail_.load(std::memory_order_acquire);
    return t > h ? static_cast<std::size_t>(t - h) : 0;
  }
  [[nodiscard]] RingStats stats() const noexcept {
    RingStats s;
    s.pushed = pushed_.load(std::memory_order_relaxed);
    s.popped = popped_.load(std::memory_order_relaxed);
    s.dropped_newest = dropped_newest_.load(std::memory_order_relaxed);
    s.dropped_oldest = dropped_oldest_.load(std::memory_order_relaxed);
    s.blocked = blocked_.load(std::memory_order_relaxed);
    s.max_depth = max_depth_.load(std::memory_order_relaxed);
    return s;
  }
  /// The most elements the consumer found queued since the previous call (any thread may ask;
  /// a depth is seen when the consumer refreshes its view of the producer's index).
  [[nodiscard]] std::uint64_t take_window_max_depth() noexcept {
    return window_depth_.exchange(0, std::memory_order_relaxed);
  }

 private:
  static constexpr int kSpinIterations = 256;
  static constexpr std::uint64_t kNoClaim = std::numeric_limits<std::uint64_t>::max();

  static void cpu_relax() noexcept {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#elif defined(__aarch64__)
    asm volatile("yield");
#endif
  }

  // Single-writer counters: a relaxed load + store is enough and cheaper than an RMW.
  static void bump(std::atomic<std::uint64_t>& c) noexcept {
    c.store(c.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
  }

  void publish(std::uint64_t t, const T& v) noexcept {
    slots_[t & mask_] = v;
    tail_.store(t + 1, std::memory_order_release);
    bump(pushed_);
    // An RMW on the wake word orders this push against a consumer announcing its sleep.
    if ((wake_word_.fetch_add(2U, std::memory_order_acq_rel) & 1U) != 0) wake_all(wake_word_);
  }

  /// kDropOldest: the slot for index t last held element t - (mask_+1); it may be rewritten
  /// unless the consumer is copying exactly that element right now.
  [[nodiscard]] bool slot_writable(std::uint64_t t) const noexcept {
    const std::uint64_t slots = mask_ + 1;
    if (t < slots) return true;
    return claim_.load(std::memory_order_acquire) != t - slots;
  }

  PushResult push_dropping_oldest(const T& v) noexcept {
    const std::uint64_t t = tail_.load(std::memory_order_relaxed);
    bool dropped = false;
    head_cache_ = head_.load(std::memory_order_acquire);
    while (t - head_cache_ >= capacity_) {
      std::uint64_t h = head_cache_;
      if (head_.compare_exchange_weak(h, h + 1, std::memory_order_acq_rel,
                                      std::memory_order_acquire)) {
        bump(dropped_oldest_);
        dropped = true;
        h += 1;
      }
      head_cache_ = h;  // on failure h holds the consumer's newer index
    }
    if (!slot_writable(t)) {
      bump(dropped_newest_);
      return PushResult::kDroppedNewest;
    }
    publish(t, v);
    return dropped ? PushResult::kPushedDroppedOldest : PushResult::kPushed;
  }

  PushResult push_blocking(const T& v) noexcept {
    bump(blocked_);
    const auto deadline = std::chrono::steady_clock::now() + block_timeout_;
    for (int i = 0;; ++i) {
      if (try_push(v)) return PushResult::kPushed;
      if (std::chrono::steady_clock::now() >= deadline) break;
      if (i < kSpinIterations) {
        cpu_relax();
      } else if (i < 8 * kSpinIterations) {
        std::this_thread::yield();
      } else {
        std::this_thread::sleep_for(std::chrono::microseconds(20));
      }
    }
    bump(dropped_newest_);
    return PushResult::kDroppedNewest;
  }

  [[nodiscard]] bool element_available(std::uint64_t h) noexcept {
    if (h < tail_cache_) return true;
    tail_cache_ = tail_.load(std::memory_order_acquire);
    if (h >= tail_cache_) return false;
    note_depth(tail_cache_ - h);
    return true;
  }

  void note_depth(std::uint64_t d) noexcept {
    if (d > max_depth_.load(std::memory_order_relaxed)) {
      max_depth_.store(d, std::memory_order_relaxed);
    }
    std::uint64_t w = window_depth_.load(std::memory_order_relaxed);
    while (d > w && !window_depth_.compare_exchange_weak(w, d, std::memory_order_relaxed)) {
    }
  }

  /// kDropOldest: claims element h (the producer may be discarding it concurrently), copies it.
  [[nodiscard]] bool claim(std::uint64_t h, T& out) noexcept {
    for (;;) {
      claim_.store(h, std::memory_order_release);
      if (head_.compare_exchange_weak(h, h + 1, std::memory_order_acq_rel,
                                      std::memory_order_acquire)) {
        break;
      }
      if (!element_available(h)) {
        claim_.store(kNoClaim, std::memory_order_release);
        return false;
      }
    }
    out = slots_[h & mask_];
    claim_.store(kNoClaim, std::memory_order_release);
    return true;
  }

  // Immutable after construction.
  const std::size_t capacity_;
  const std::uint64_t mask_;
  const OverflowPolicy policy_;
  const std::chrono::nanoseconds block_timeout_;
  std::unique_ptr<T[]> slots_;

  // Producer line: its index, its cache of the consumer's index, its counters.
  alignas(kCacheLine) std::atomic<std::uint64_t> tail_{0};
  std::uint64_t head_cache_ = 0;
  std::atomic<std::uint64_t> pushed_{0};
  std::atomic<std::uint64_t> dropped_newest_{0};
  std::atomic<std::uint64_t> dropped_oldest_{0};
  std::atomic<std::uint64_t> blocked_{0};

  // Consumer line.
  alignas(kCacheLine) std::atomic<std::uint64_t> head_{0};
  std::uint64_t tail_cache_ = 0;
  std::atomic<std::uint64_t> claim_{kNoClaim};
  std::atomic<std::uint64_t> popped_{0};
  std::atomic<std::uint64_t> max_depth_{0};
  std::atomic<std::uint64_t> window_depth_{0};  // also reset by take_window_max_depth()

  // Sleep/wake word (bit 0: consumer sleeping; push adds 2).
  alignas(kCacheLine) std::atomic<std::uint32_t> wake_word_{0};
};

}  // namespace lins::pipeline
