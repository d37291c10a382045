// A fixed set of buffers allocated at start-up and handed between threads by index
// (ARCHITECTURE.md: "a scan is handed over by index, never copied"). acquire() and release()
// are lock-free and safe from any threads (a tagged Treiber stack of free indices); no memory
// is allocated after the constructor.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>

namespace lins::pipeline {

struct PoolStats {
  std::uint64_t acquired = 0;      ///< successful acquire() calls
  std::uint64_t released = 0;      ///< release() calls that returned a buffer
  std::uint64_t exhausted = 0;     ///< acquire() calls that found every buffer in use
  std::uint64_t bad_releases = 0;  ///< release() of an index out of range or already free
};

template <typename T>
class ObjectPool {
 public:
  using Index = std::uint32_t;

  /// Allocates `size` buffers, each constructed as a copy of `prototype` (so a buffer's own
  /// capacity, e.g. a reserved vector, is set up here and never grows in the hot path).
  explicit ObjectPool(std::uint32_t size, const T& prototype = T{})
      : size_(size), objects_(), next_(), in_use_() {
    if (size == 0 || size >= kNil) throw std::invalid_argument("ObjectPool size out of range");
    objects_ = std::make_unique<T[]>(size);
    next_ = std::make_unique<std::atomic<Index>[]>(size);
    in_use_ = std::make_unique<std::atomic<bool>[]>(size);
    for (Index i = 0; i < size; ++i) {
      objects_[i] = prototype;
      next_[i].store(i + 1 < size ? i + 1 : kNil, std::memory_order_relaxed);
      in_use_[i].store(false, std::memory_order_relaxed);
    }
    head_.store(pack(0, 0), std::memory_order_release);
  }

  ObjectPool(const ObjectPool&) = delete;
  ObjectPool& operator=(const ObjectPool&) = delete;

  /// Takes a free buffer, or nullopt (counted) when all are in use.
  [[nodiscard]] std::optional<Index> acquire() noexcept {
    std::uint64_t old = head_.load(std::memory_order_acquire);
    for (;;) {
      const Index top = index_of(old);
      if (top == kNil) {
        exhausted_.fetch_add(1, std::memory_order_relaxed);
        return std::nullopt;
      }
      const Index below = next_[top].load(std::memory_order_relaxed);
      if (head_.compare_exchange_weak(old, pack(below, tag_of(old) + 1), std::memory_order_acq_rel,
                                      std::memory_order_acquire)) {
        in_use_[top].store(true, std::memory_order_relaxed);
        acquired_.fetch_add(1, std::memory_order_relaxed);
        return top;
      }
    }
  }

  /// Returns a buffer; false (counted) for an index that is out of range or not in use.
  bool release(Index i) noexcept {
    if (i >= size_ || !in_use_[i].exchange(false, std::memory_order_acq_rel)) {
      bad_releases_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    std::uint64_t old = head_.load(std::memory_order_acquire);
    do {
      next_[i].store(index_of(old), std::memory_order_relaxed);
    } while (!head_.compare_exchange_weak(old, pack(i, tag_of(old) + 1), std::memory_order_acq_rel,
                                          std::memory_order_acquire));
    released_.fetch_add(1, std::memory_order_relaxed);
    return true;
  }

  /// The buffer behind an index the caller holds (no bounds check in the hot path).
  [[nodiscard]] T& operator[](Index i) noexcept { return objects_[i]; }
  [[nodiscard]] const T& operator[](Index i) const noexcept { return objects_[i]; }

  [[nodiscard]] std::uint32_t size() const noexcept { return size_; }
  [[nodiscard]] std::uint32_t in_use() const noexcept {
    return static_cast<std::uint32_t>(acquired_.load(std::memory_order_relaxed) -
                                      released_.load(std::memory_order_relaxed));
  }
  [[nodiscard]] PoolStats stats() const noexcept {
    return {acquired_.load(std::memory_order_relaxed), released_.load(std::memory_order_relaxed),
            exhausted_.load(std::memory_order_relaxed),
            bad_releases_.load(std::memory_order_relaxed)};
  }

 private:
  static constexpr Index kNil = 0xFFFF'FFFFU;
  // head_ = (ABA tag << 32) | top index.
  static constexpr std::uint64_t pack(Index i, std::uint64_t tag) noexcept {
    return (tag << 32U) | i;
  }
  static constexpr Index index_of(std::uint64_t v) noexcept { return static_cast<Index>(v); }
  static constexpr std::uint64_t tag_of(std::uint64_t v) noexcept { return v >> 32U; }

  const std::uint32_t size_;
  std::unique_ptr<T[]> objects_;
  std::unique_ptr<std::atomic<Index>[]> next_;
  std::unique_ptr<std::atomic<bool>[]> in_use_;
  std::atomic<std::uint64_t> head_{0};
  std::atomic<std::uint64_t> acquired_{0};
  std::atomic<std::uint64_t> released_{0};
  std::atomic<std::uint64_t> exhausted_{0};
  std::atomic<std::uint64_t> bad_releases_{0};
};

}  // namespace lins::pipeline
