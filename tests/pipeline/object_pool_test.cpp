#include "lins/pipeline/object_pool.hpp"

#include <gtest/gtest.h>

#include <set>
#include <thread>
#include <vector>

#include "lins/pipeline/spsc_ring.hpp"

namespace lins::pipeline {
namespace {

TEST(ObjectPool, HandsOutEveryBufferOnceThenReportsExhaustion) {
  ObjectPool<std::vector<int>> pool(4, std::vector<int>(100, 7));
  std::set<std::uint32_t> seen;
  for (int i = 0; i < 4; ++i) {
    const auto idx = pool.acquire();
    ASSERT_TRUE(idx.has_value());
    EXPECT_TRUE(seen.insert(*idx).second);
    EXPECT_EQ(pool[*idx].size(), 100U) << "buffers are copies of the prototype";
  }
  EXPECT_FALSE(pool.acquire().has_value());
  EXPECT_EQ(pool.stats().exhausted, 1U);
  EXPECT_EQ(pool.in_use(), 4U);
  EXPECT_TRUE(pool.release(2));
  EXPECT_FALSE(pool.release(2)) << "double release is refused";
  EXPECT_FALSE(pool.release(99)) << "out of range";
  EXPECT_EQ(pool.stats().bad_releases, 2U);
  const auto again = pool.acquire();
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(*again, 2U);
}

TEST(ObjectPool, BuffersTravelByIndexBetweenThreads) {
  // Producer fills a buffer and passes its index through a ring; the consumer checks and
  // releases it. Buffers must never be handed out twice at once.
  ObjectPool<std::vector<std::uint64_t>> pool(8, std::vector<std::uint64_t>(64));
  SpscRing<std::uint32_t> ring(8, OverflowPolicy::kBlock, std::chrono::seconds(5));
  constexpr std::uint64_t kCount = 20'000;
  bool ok = true;
  std::thread consumer([&] {
    for (std::uint64_t n = 0; n < kCount; ++n) {
      std::uint32_t idx = 0;
      while (!ring.pop_wait(idx, std::chrono::milliseconds(100))) {
      }
      const auto& buf = pool[idx];
      for (const auto v : buf) ok = ok && v == n;
      pool.release(idx);
    }
  });
  for (std::uint64_t n = 0; n < kCount; ++n) {
    std::optional<std::uint32_t> idx;
    while (!(idx = pool.acquire())) std::this_thread::yield();
    for (auto& v : pool[*idx]) v = n;
    ASSERT_EQ(ring.push(*idx), PushResult::kPushed);
  }
  consumer.join();
  EXPECT_TRUE(ok);
  EXPECT_EQ(pool.in_use(), 0U);
  EXPECT_EQ(pool.stats().bad_releases, 0U);
}

}  // namespace
}  // namespace lins::pipeline
