// Counts heap allocations made through global operator new (and malloc-free paths do not count).
// Link the `lins_alloc_counter` object library to enable it in a test or benchmark program.
#pragma once

#include <cstdint>

namespace lins::test {

/// Number of calls to any global operator new since program start.
std::uint64_t allocation_count() noexcept;

/// Counts allocations in a scope: `AllocationScope s; ...; EXPECT_EQ(s.count(), 0);`
class AllocationScope {
 public:
  AllocationScope() noexcept : start_(allocation_count()) {}
  [[nodiscard]] std::uint64_t count() const noexcept { return allocation_count() - start_; }

 private:
  std::uint64_t start_;
};

}  // namespace lins::test
