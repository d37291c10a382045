// SpscRing semantics (FIFO, capacity, each overflow policy, pop_wait) and a threaded stress
// test that also runs under ThreadSanitizer (-DLINS_SANITIZE=thread).
#include "lins/pipeline/spsc_ring.hpp"

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <thread>

namespace lins::pipeline {
namespace {

using namespace std::chrono_literals;

TEST(SpscRing, FifoOrderAndCapacity) {
  SpscRing<int> ring(5);
  EXPECT_EQ(ring.capacity(), 5U);
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(ring.try_push(i));
  EXPECT_FALSE(ring.try_push(99)) << "exactly `capacity` elements fit";
  EXPECT_EQ(ring.size_approx(), 5U);
  int v = -1;
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(ring.try_pop(v));
    EXPECT_EQ(v, i);
  }
  EXPECT_FALSE(ring.try_pop(v));
  // Wrap around the physical slots many times.
  for (int i = 0; i < 1000; ++i) {
    ASSERT_TRUE(ring.try_push(i));
    ASSERT_TRUE(ring.try_pop(v));
    ASSERT_EQ(v, i);
  }
  EXPECT_EQ(ring.stats().pushed, 1005U);
  EXPECT_EQ(ring.stats().popped, 1005U);
  EXPECT_EQ(ring.stats().dropped(), 0U);
}

TEST(SpscRing, TryPushNeverCountsDrops) {
  SpscRing<int> ring(2, OverflowPolicy::kDropOldest);
  EXPECT_TRUE(ring.try_push(1));
  EXPECT_TRUE(ring.try_push(2));
  EXPECT_FALSE(ring.try_push(3));
  EXPECT_EQ(ring.stats().dropped(), 0U);
}

TEST(SpscRing, DropNewestKeepsQueuedElements) {
  SpscRing<int> ring(3, OverflowPolicy::kDropNewest);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(ring.push(i), PushResult::kPushed);
  EXPECT_EQ(ring.push(3), PushResult::kDroppedNewest);
  EXPECT_EQ(ring.push(4), PushResult::kDroppedNewest);
  EXPECT_EQ(ring.stats().dropped_newest, 2U);
  EXPECT_EQ(ring.stats().dropped_oldest, 0U);
  int v = -1;
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(ring.try_pop(v));
    EXPECT_EQ(v, i);
  }
  EXPECT_FALSE(ring.try_pop(v));
}

TEST(SpscRing, DropOldestKeepsNewestElements) {
  SpscRing<int> ring(3, OverflowPolicy::kDropOldest);
  for (int i = 0; i < 7; ++i) ring.push(i);
  EXPECT_EQ(ring.stats().dropped_oldest, 4U);
  EXPECT_EQ(ring.stats().dropped_newest, 0U);
  EXPECT_EQ(ring.size_approx(), 3U);
  int v = -1;
  for (int expected : {4, 5, 6}) {
    ASSERT_TRUE(ring.try_pop(v));
    EXPECT_EQ(v, expected);
  }
  EXPECT_FALSE(ring.try_pop(v));
  EXPECT_EQ(ring.push(10), PushResult::kPushed);
  ASSERT_TRUE(ring.try_pop(v));
  EXPECT_EQ(v, 10);
}

TEST(SpscRing, BlockPolicyWaitsForRoomThenTimesOut) {
  SpscRing<int> ring(1, OverflowPolicy::kBlock, 20ms);
  EXPECT_EQ(ring.push(1), PushResult::kPushed);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(ring.push(2), PushResult::kDroppedNewest);  // nobody pops: times out
  EXPECT_GE(std::chrono::steady_clock::now() - t0, 20ms);
  EXPECT_EQ(ring.stats().blocked, 1U);
  EXPECT_EQ(ring.stats().dropped_newest, 1U);

  std::thread consumer([&] {
    std::this_thread::sleep_for(5ms);
    int v = 0;
    EXPECT_TRUE(ring.try_pop(v));
    EXPECT_EQ(v, 1);
  });
  EXPECT_EQ(ring.push(3), PushResult::kPushed) << "room appears while blocked";
  consumer.join();
  int v = 0;
  ASSERT_TRUE(ring.try_pop(v));
  EXPECT_EQ(v, 3);
}

TEST(SpscRing, PopWaitTimesOutWhenEmptyAndWakesOnPush) {
  SpscRing<int> ring(4);
  int v = 0;
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(ring.pop_wait(v, 30ms));
  const auto waited = std::chrono::steady_clock::now() - t0;
  EXPECT_GE(waited, 30ms);
  EXPECT_LT(waited, 1s);

  std::thread producer([&] {
    std::this_thread::sleep_for(20ms);
    EXPECT_TRUE(ring.try_push(42));
  });
  const auto t1 = std::chrono::steady_clock::now();
  EXPECT_TRUE(ring.pop_wait(v, 5s));
  EXPECT_LT(std::chrono::steady_clock::now() - t1, 2s) << "woken by the push, not the timeout";
  EXPECT_EQ(v, 42);
  producer.join();
}

TEST(SpscRing, MaxDepthIsTheLargestBacklogSeenAndWindowsReset) {
  SpscRing<int> ring(8);
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(ring.try_push(i));
  int v = 0;
  while (ring.try_pop(v)) {
  }
  EXPECT_EQ(ring.stats().max_depth, 5U);
  EXPECT_EQ(ring.take_window_max_depth(), 5U);
  EXPECT_EQ(ring.take_window_max_depth(), 0U);  // a new window starts empty
  for (int i = 0; i < 2; ++i) ASSERT_TRUE(ring.try_push(i));
  while (ring.try_pop(v)) {
  }
  EXPECT_EQ(ring.take_window_max_depth(), 2U);
  EXPECT_EQ(ring.stats().max_depth, 5U);  // the whole-run maximum stays
}

TEST(SpscRing, RejectsZeroCapacity) {
  EXPECT_THROW(SpscRing<int>(0), std::invalid_argument);
}

// A payload large enough that a torn copy would show as a checksum mismatch.
struct Payload {
  std::uint64_t seq = 0;
  std::array<std::uint64_t, 7> body{};
  [[nodiscard]] bool consistent() const noexcept {
    for (std::size_t i = 0; i < body.size(); ++i) {
      if (body[i] != seq * (i + 3)) return false;
    }
    return true;
  }
};

Payload make_payload(std::uint64_t seq) {
  Payload p;
  p.seq = seq;
  for (std::size_t i = 0; i < p.body.size(); ++i) p.body[i] = seq * (i + 3);
  return p;
}

// One producer, one consumer; with drops, the consumer must still see strictly increasing,
// intact elements, and pushed == popped + queued at the end.
void run_stress(OverflowPolicy policy, std::uint64_t count) {
  SpscRing<Payload> ring(16, policy, 50ms);
  std::atomic<bool> done{false};
  std::uint64_t received = 0;
  std::uint64_t last = 0;
  bool ordered = true;
  bool intact = true;
  std::thread consumer([&] {
    Payload p;
    for (;;) {
      if (ring.pop_wait(p, 1ms)) {
        ordered = ordered && (received == 0 || p.seq > last);
        intact = intact && p.consistent();
        last = p.seq;
        ++received;
        if ((received & 0x3FFU) == 0) std::this_thread::yield();  // let the ring fill up
      } else if (done.load(std::memory_order_acquire)) {
        if (!ring.try_pop(p)) break;
        ordered = ordered && p.seq > last;
        intact = intact && p.consistent();
        last = p.seq;
        ++received;
      }
    }
  });
  for (std::uint64_t i = 1; i <= count; ++i) ring.push(make_payload(i));
  done.store(true, std::memory_order_release);
  consumer.join();
  const RingStats s = ring.stats();
  EXPECT_TRUE(ordered);
  EXPECT_TRUE(intact);
  EXPECT_EQ(s.popped, received);
  EXPECT_EQ(s.pushed, s.popped + s.dropped_oldest)
      << "every stored element was delivered or evicted";
  EXPECT_EQ(s.pushed + s.dropped_newest, count) << "every push was stored or dropped";
  if (policy == OverflowPolicy::kBlock) {
    EXPECT_EQ(received, count) << "a live consumer never lets a blocking push time out";
  }
  if (policy == OverflowPolicy::kDropNewest || policy == OverflowPolicy::kBlock) {
    EXPECT_EQ(s.dropped_oldest, 0U);
  }
}

TEST(SpscRing, ThreadedStressDropNewest) {
  run_stress(OverflowPolicy::kDropNewest, 200'000);
}
TEST(SpscRing, ThreadedStressDropOldest) {
  run_stress(OverflowPolicy::kDropOldest, 200'000);
}
TEST(SpscRing, ThreadedStressBlock) {
  run_stress(OverflowPolicy::kBlock, 50'000);
}

}  // namespace
}  // namespace lins::pipeline
