// ScanAssembler on synthetic packets: point-level cuts at several rpm and cut angles, loss and
// reorder accounting (inside a scan and around the cut: the reorder window), pool exhaustion,
// overflow, forced cuts and no allocation per packet.
#include "lins/core/scan_assembler.hpp"

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <set>
#include <tuple>

#include "tests/core/synthetic_packets.hpp"
#include "tests/support/alloc_counter.hpp"

namespace lins {
namespace {

using test::SyntheticLidar;

LidarGeometry geometry16() {
  LidarGeometry g;
  g.rings = 16;
  return g;
}

LidarConfig config_with(double cut_deg, std::uint32_t pool = 8) {
  LidarConfig c;
  c.cut_azimuth_deg = cut_deg;
  c.scan_pool_size = pool;
  return c;
}

struct Collected {
  std::vector<Scan> scans;
  std::vector<std::vector<LidarPoint>> points;
};

/// Feeds packets in `order` (packet numbers), releasing every scan after copying it.
Collected run_order(ScanAssembler& sa, const SyntheticLidar& lidar,
                    const std::vector<std::int64_t>& order, bool flush = true) {
  Collected out;
  auto pkt = std::make_unique<PacketPoints>();
  auto take = [&](std::optional<ScanHandle> s) {
    for (; s; s = sa.poll()) {
      out.scans.push_back(*s);
      out.points.emplace_back(s->points.begin(), s->points.end());
      EXPECT_TRUE(sa.release(s->pool_index));
    }
  };
  for (const std::int64_t i : order) {
    lidar.fill(i, *pkt);
    take(sa.process(*pkt, lidar.packet_time(i)));
  }
  if (flush) take(sa.flush());
  return out;
}

/// Feeds packets [0, n) except `skip`.
Collected run(ScanAssembler& sa, const SyntheticLidar& lidar, std::int64_t n,
              const std::set<std::int64_t>& skip = {}, bool flush = false) {
  std::vector<std::int64_t> order;
  for (std::int64_t i = 0; i < n; ++i) {
    if (skip.count(i) == 0) order.push_back(i);
  }
  return run_order(sa, lidar, order, flush);
}

/// Packets [0, n) with every `every`-th one swapped with its predecessor (the reliability test's
/// fault: neighbours delivered in the wrong order).
std::vector<std::int64_t> swapped_neighbours(std::int64_t n, std::int64_t every,
                                             std::size_t* swaps = nullptr) {
  std::vector<std::int64_t> order;
  for (std::int64_t i = 0; i < n; ++i) order.push_back(i);
  std::size_t count = 0;
  for (std::int64_t i = every; i < n; i += every) {
    std::swap(order[static_cast<std::size_t>(i)], order[static_cast<std::size_t>(i - 1)]);
    ++count;
  }
  if (swaps != nullptr) *swaps = count;
  return order;
}

/// Every scan holds exactly the points of one revolution (by the cut), consecutive.
void expect_exact_revolutions(const Collected& got, const SyntheticLidar& lidar, int cut_cdeg,
                              std::int64_t packets) {
  std::map<std::int64_t, std::size_t> expected;  // revolution -> points
  const std::int64_t columns = packets * lidar.columns_per_packet();
  const int per_column = SyntheticLidar::kRings * (lidar.dual ? 2 : 1);
  for (std::int64_t c = 0; c < columns; ++c) expected[lidar.revolution(c, cut_cdeg)] += per_column;
  ASSERT_GE(got.scans.size(), 2U);
  const std::int64_t first_rev = lidar.revolution(0, cut_cdeg);
  for (std::size_t k = 0; k < got.scans.size(); ++k) {
    const std::int64_t rev = first_rev + static_cast<std::int64_t>(k);
    EXPECT_EQ(got.points[k].size(), expected[rev]) << "scan " << k;
    for (const LidarPoint& p : got.points[k]) {
      ASSERT_EQ(lidar.revolution(static_cast<std::int64_t>(p.x), cut_cdeg), rev) << "scan " << k;
    }
  }
}

class ScanAssemblerCut : public ::testing::TestWithParam<std::tuple<double, double, bool>> {
};

TEST_P(ScanAssemblerCut, CutsAtPointLevelAtAnyRpm) {
  const auto [rpm, cut_deg, dual] = GetParam();
  SyntheticLidar lidar;
  lidar.rpm = rpm;
  lidar.dual = dual;
  lidar.start_cdeg = 12345;
  const int cut_cdeg = static_cast<int>(std::lround(cut_deg * 100));
  ScanAssembler sa(config_with(cut_deg), geometry16());
  // 3.5 revolutions worth of packets.
  const double packets_per_rev = 60.0 / rpm / (lidar.columns_per_packet() * 55.296e-6);
  const auto n = static_cast<std::int64_t>(packets_per_rev * 3.5);
  const Collected got = run(sa, lidar, n, {}, /*flush=*/true);
  expect_exact_revolutions(got, lidar, cut_cdeg, n);
  EXPECT_EQ(sa.counters().missing_packets, 0U);
  EXPECT_EQ(sa.counters().overflowed_points, 0U);
  EXPECT_EQ(sa.counters().forced_cuts, 0U);
  // At least one packet was split between two scans (points of one packet in both).
  std::size_t split = 0;
  for (std::size_t k = 1; k < got.scans.size(); ++k) {
    const auto last_col = static_cast<std::int64_t>(got.points[k - 1].back().x);
    const auto first_col = static_cast<std::int64_t>(got.points[k].front().x);
    split += (last_col / lidar.columns_per_packet() == first_col / lidar.columns_per_packet());
  }
  EXPECT_GT(split, 0U);
}

INSTANTIATE_TEST_SUITE_P(Rpm, ScanAssemblerCut,
                         ::testing::Values(std::make_tuple(600.0, 0.0, false),
                                           std::make_tuple(1200.0, 90.0, false),
                                           std::make_tuple(300.0, 359.5, false),
                                           std::make_tuple(600.0, 180.0, true),
                                           std::make_tuple(1200.0, 0.3, true)));

TEST(ScanAssembler, PointTimesAreRebasedToScanStart) {
  SyntheticLidar lidar;
  ScanAssembler sa(config_with(0.0), geometry16());
  const Collected got = run(sa, lidar, 200);
  ASSERT_GE(got.scans.size(), 2U);
  for (std::size_t k = 0; k < got.scans.size(); ++k) {
    const Scan& s = got.scans[k];
    std::int32_t lo = INT32_MAX, hi = INT32_MIN;
    for (const LidarPoint& p : got.points[k]) {
      const auto col = static_cast<std::int64_t>(p.x);
      const TimeNs abs = lidar.t0 + col * SyntheticLidar::kColumnNs +
                         static_cast<TimeNs>(p.y) * SyntheticLidar::kFiringNs;
      EXPECT_EQ(s.start_time + p.time_ns, abs);
      lo = std::min(lo, p.time_ns);
      hi = std::max(hi, p.time_ns);
    }
    EXPECT_EQ(lo, 0);
    EXPECT_EQ(s.end_time - s.start_time, hi);
    EXPECT_EQ(s.sequence, k);
  }
}

TEST(ScanAssembler, CountsInjectedLossExactly) {
  SyntheticLidar lidar;
  ScanAssembler sa(config_with(0.0), geometry16());
  const std::set<std::int64_t> skip{10, 11, 12, 50, 90, 91, 92,  93,
                                    94, 95, 96, 97, 98, 99, 100, 170};
  const Collected got = run(sa, lidar, 230, skip, true);
  EXPECT_EQ(sa.counters().missing_packets, skip.size());
  std::uint64_t per_scan = 0, packets = 0;
  for (const Scan& s : got.scans) {
    per_scan += s.missing_packets;
    packets += s.packets;
  }
  EXPECT_EQ(per_scan, skip.size());
  EXPECT_GE(packets, 230 - skip.size());  // split packets count in both scans
  EXPECT_EQ(sa.counters().packets, 230 - skip.size());
}

TEST(ScanAssembler, MergesReorderedPacketsAndDropsLateOnes) {
  SyntheticLidar lidar;
  ScanAssembler sa(config_with(0.0), geometry16());
  auto pkt = std::make_unique<PacketPoints>();
  std::vector<Scan> scans;
  std::size_t points = 0;
  auto feed = [&](std::int64_t i) {
    lidar.fill(i, *pkt);
    for (auto s = sa.process(*pkt, lidar.packet_time(i)); s; s = sa.poll()) {
      scans.push_back(*s);
      points += s->points.size();
      sa.release(s->pool_index);
    }
  };
  // 0..19, then 21 before 20 (inside a scan), then on.
  for (std::int64_t i = 0; i < 20; ++i) feed(i);
  feed(21);
  feed(20);
  const std::int64_t per_rev = 76;  // ~75.4 packets per revolution at 600 rpm
  for (std::int64_t i = 22; i < per_rev + 5; ++i) feed(i);
  ASSERT_EQ(scans.size(), 1U);
  EXPECT_EQ(sa.counters().reordered_packets, 1U);
  EXPECT_EQ(sa.counters().missing_packets, 0U);
  EXPECT_EQ(scans[0].missing_packets, 0U);
  // A packet from the finished revolution arriving now is late.
  feed(per_rev - 10);
  EXPECT_EQ(sa.counters().late_packets, 1U);
  EXPECT_EQ(sa.counters().missing_packets, 0U);
  // All points of packets 0..per_rev+4 that belong to revolution 0 were in scan 0.
  std::size_t rev0 = 0;
  for (std::int64_t c = 0; c < (per_rev + 5) * 24; ++c)
    rev0 += lidar.revolution(c, 0) == 0 ? 16 : 0;
  EXPECT_EQ(points, rev0);
}

TEST(ScanAssembler, SwappedNeighboursStayInTheirRevolutionAtAnyRpm) {
  // Every 7th packet swapped with its predecessor: several swaps fall on a cut (the packet after
  // the cut arrives first). Each scan must still be exactly its revolution, with no extra cuts.
  for (const bool dual : {false, true}) {
    for (const double rpm : {300.0, 600.0, 1200.0}) {
      SyntheticLidar lidar;
      lidar.rpm = rpm;
      lidar.dual = dual;
      lidar.start_cdeg = 4321;
      ScanAssembler sa(config_with(0.0), geometry16());
      const double packets_per_rev =
          60.0 / rpm / (lidar.columns_per_packet() * SyntheticLidar::kColumnNs * 1e-9);
      const auto n = static_cast<std::int64_t>(packets_per_rev * 8.5);
      std::size_t swaps = 0;
      const Collected got = run_order(sa, lidar, swapped_neighbours(n, 7, &swaps));
      SCOPED_TRACE(std::to_string(rpm) + " rpm, dual " + std::to_string(dual));
      expect_exact_revolutions(got, lidar, 0, n);
      EXPECT_EQ(got.scans.size(), 9U);
      EXPECT_EQ(sa.counters().reordered_packets, swaps);
      EXPECT_EQ(sa.counters().late_packets, 0U);
      EXPECT_EQ(sa.counters().late_points, 0U);
      EXPECT_EQ(sa.counters().missing_packets, 0U);
      std::uint64_t per_scan_missing = 0;
      for (const Scan& s : got.scans) per_scan_missing += s.missing_packets;
      EXPECT_EQ(per_scan_missing, 0U);
    }
  }
}

/// Packet numbers 0..n with packet `which` moved `delay` positions later.
std::vector<std::int64_t> delayed(std::int64_t n, std::int64_t which, std::int64_t delay) {
  std::vector<std::int64_t> order;
  for (std::int64_t i = 0; i < n; ++i) {
    if (i != which) order.push_back(i);
    if (i == which + delay) order.push_back(which);
  }
  return order;
}

/// The last packet number whose first point is before the first cut at 0 deg.
std::int64_t last_packet_before_cut(const SyntheticLidar& lidar) {
  std::int64_t k = 0;
  while (lidar.revolution((k + 1) * lidar.columns_per_packet(), 0) == 0) ++k;
  return k;
}

TEST(ScanAssembler, ReorderWindowMergesAPacketDelayedPastTheCut) {
  SyntheticLidar lidar;
  const std::int64_t k = last_packet_before_cut(lidar);  // straddles the cut or ends before it
  for (std::int64_t delay = 1; delay <= static_cast<std::int64_t>(ScanAssembler::kReorderWindow);
       ++delay) {
    ScanAssembler sa(config_with(0.0), geometry16());
    const std::int64_t n = 200;
    const Collected got = run_order(sa, lidar, delayed(n, k, delay));
    SCOPED_TRACE("delay " + std::to_string(delay));
    expect_exact_revolutions(got, lidar, 0, n);
    EXPECT_EQ(sa.counters().reordered_packets, 1U);
    EXPECT_EQ(sa.counters().late_packets + sa.counters().late_points, 0U);
    EXPECT_EQ(sa.counters().missing_packets, 0U);
  }
}

TEST(ScanAssembler, PacketDelayedBeyondTheWindowIsLateAndCutsNothing) {
  SyntheticLidar lidar;
  const std::int64_t k = last_packet_before_cut(lidar) - 1;  // entirely before the cut
  const auto delay = static_cast<std::int64_t>(ScanAssembler::kReorderWindow) + 3;
  ScanAssembler sa(config_with(0.0), geometry16());
  const std::int64_t n = 200;
  const Collected got = run_order(sa, lidar, delayed(n, k, delay));
  // Same scans as without the fault, minus packet k's points in the first one.
  ASSERT_EQ(got.scans.size(), 3U);
  std::size_t rev0 = 0;
  for (std::int64_t c = 0; c < n * 24; ++c) rev0 += lidar.revolution(c, 0) == 0 ? 16 : 0;
  EXPECT_EQ(got.points[0].size(), rev0 - 24U * 16U);
  EXPECT_EQ(sa.counters().late_packets, 1U);
  EXPECT_EQ(sa.counters().missing_packets, 0U);  // its gap is not a loss either
  EXPECT_EQ(got.scans[0].missing_packets, 1U);   // (the scan was handed out before it came)
}

TEST(ScanAssembler, StraddlingPacketBeyondTheWindowDropsOnlyItsOldPoints) {
  SyntheticLidar lidar;
  lidar.start_cdeg = 100;  // the cut falls inside a packet
  std::int64_t k = 0;      // the packet holding the cut
  while (lidar.revolution((k + 1) * lidar.columns_per_packet() - 1, 0) == 0) ++k;
  ASSERT_EQ(lidar.revolution(k * lidar.columns_per_packet(), 0), 0);
  const auto delay = static_cast<std::int64_t>(ScanAssembler::kReorderWindow) + 2;
  ScanAssembler sa(config_with(0.0), geometry16());
  const std::int64_t n = 200;
  const Collected got = run_order(sa, lidar, delayed(n, k, delay));
  ASSERT_EQ(got.scans.size(), 3U);  // no spurious cut from the old points
  std::size_t old_points = 0;
  for (std::int64_t c = k * 24; c < (k + 1) * 24; ++c) {
    old_points += lidar.revolution(c, 0) == 0 ? 16 : 0;
  }
  EXPECT_EQ(sa.counters().late_points, old_points);
  EXPECT_EQ(sa.counters().missing_packets, 0U);
  // Its new-revolution points joined scan 1 (which is otherwise exact).
  std::size_t rev1 = 0;
  for (std::int64_t c = 0; c < n * 24; ++c) rev1 += lidar.revolution(c, 0) == 1 ? 16 : 0;
  EXPECT_EQ(got.points[1].size(), rev1);
}

TEST(ScanAssembler, DropsRepeatedDatagrams) {
  SyntheticLidar lidar;
  ScanAssembler sa(config_with(0.0), geometry16());
  auto pkt = std::make_unique<PacketPoints>();
  std::size_t points = 0;
  for (std::int64_t i = 0; i < 80; ++i) {
    lidar.fill(i, *pkt);
    for (int copy = 0; copy < (i == 30 ? 2 : 1); ++copy) {
      for (auto s = sa.process(*pkt, lidar.packet_time(i)); s; s = sa.poll()) {
        points += s->points.size();
        sa.release(s->pool_index);
      }
    }
  }
  std::size_t rev0 = 0;
  for (std::int64_t c = 0; c < 80 * 24; ++c) rev0 += lidar.revolution(c, 0) == 0 ? 16 : 0;
  EXPECT_EQ(sa.counters().duplicate_packets, 1U);
  EXPECT_EQ(points, rev0);
}

TEST(ScanAssembler, DropsWholeScansWhenThePoolIsExhausted) {
  SyntheticLidar lidar;
  ScanAssembler sa(config_with(0.0, /*pool=*/2), geometry16());
  auto pkt = std::make_unique<PacketPoints>();
  std::vector<Scan> held;
  std::int64_t i = 0;
  auto feed_until_scans = [&](std::size_t count) {
    while (held.size() < count && i < 2000) {
      lidar.fill(i, *pkt);
      if (auto s = sa.process(*pkt, lidar.packet_time(i++))) held.push_back(*s);
    }
  };
  feed_until_scans(2);  // both buffers now handed out and held
  ASSERT_EQ(held.size(), 2U);
  EXPECT_EQ(sa.free_buffers(), 0U);
  // Two more revolutions: no buffer -> both dropped, none returned.
  const std::int64_t stop = i + 160;  // 2.1 revolutions: two more crossings
  for (; i < stop; ++i) {
    lidar.fill(i, *pkt);
    EXPECT_FALSE(sa.process(*pkt, lidar.packet_time(i)).has_value());
  }
  EXPECT_EQ(sa.counters().dropped_scans, 2U);
  EXPECT_TRUE(sa.release(held[0].pool_index));
  EXPECT_TRUE(sa.release(held[1].pool_index));
  EXPECT_FALSE(sa.release(held[1].pool_index));  // double release refused
  // The scan in progress was already being dropped; the next full one gets a buffer again.
  feed_until_scans(3);
  ASSERT_EQ(held.size(), 3U);
  EXPECT_EQ(sa.counters().dropped_scans, 3U);
  EXPECT_EQ(held[2].sequence, held[1].sequence + 1 + sa.counters().dropped_scans);
}

TEST(ScanAssembler, CountsOverflowedPoints) {
  SyntheticLidar lidar;
  LidarConfig c = config_with(0.0);
  c.max_columns = 500;
  c.max_returns = 1;
  ScanAssembler sa(c, geometry16());
  EXPECT_EQ(sa.buffer_capacity(), 500U * 16U);
  const Collected got = run(sa, lidar, 100);
  ASSERT_EQ(got.scans.size(), 1U);
  EXPECT_EQ(got.points[0].size(), 500U * 16U);
  std::size_t rev0 = 0, rev1 = 0;  // the second revolution is in progress and overflows too
  for (std::int64_t c2 = 0; c2 < 100 * 24; ++c2) {
    (lidar.revolution(c2, 0) == 0 ? rev0 : rev1) += 16;
  }
  ASSERT_GT(rev1, 500U * 16U);
  EXPECT_EQ(sa.counters().overflowed_points, (rev0 - 500U * 16U) + (rev1 - 500U * 16U));
}

TEST(ScanAssembler, ForcesACutWhenTheAzimuthNeverCrosses) {
  SyntheticLidar lidar;
  lidar.rpm = 0.0;  // motor stopped: azimuth constant
  lidar.start_cdeg = 9000;
  ScanAssembler sa(config_with(0.0), geometry16());
  const Collected got = run(sa, lidar, 700);  // 0.93 s
  const double scan_s = 0.3;
  EXPECT_EQ(got.scans.size(), static_cast<std::size_t>(700 * 24 * 55.296e-6 / scan_s));
  EXPECT_EQ(sa.counters().forced_cuts, got.scans.size());
  for (const Scan& s : got.scans) EXPECT_LE(to_seconds(s.end_time - s.start_time), scan_s + 0.002);
}

TEST(ScanAssembler, RestartsAfterTheClockStepsBack) {
  SyntheticLidar lidar;
  ScanAssembler sa(config_with(0.0), geometry16());
  auto pkt = std::make_unique<PacketPoints>();
  std::size_t after_step = 0;
  for (std::int64_t i = 0; i < 400; ++i) {
    lidar.fill(i, *pkt);
    const TimeNs t = lidar.packet_time(i) - (i >= 100 ? 10 * kNsPerSec : 0);
    for (auto s = sa.process(*pkt, t); s; s = sa.poll()) {
      after_step += s->start_time < lidar.t0 ? 1 : 0;
      sa.release(s->pool_index);
    }
  }
  EXPECT_EQ(sa.counters().time_steps, 1U);
  EXPECT_EQ(sa.counters().late_packets, 0U);
  EXPECT_GE(after_step, 3U);  // (400 - 100) packets = 3.98 revolutions after the step
}

TEST(ScanAssembler, NoAllocationPerPacketAfterConstruction) {
  SyntheticLidar lidar;
  lidar.rpm = 1200;
  ScanAssembler sa(config_with(45.0), geometry16());
  auto pkt = std::make_unique<PacketPoints>();
  const std::vector<std::int64_t> order = swapped_neighbours(2000, 5);  // reordering included
  std::size_t scans = 0;
  test::AllocationScope scope;
  for (const std::int64_t i : order) {
    lidar.fill(i, *pkt);
    for (auto s = sa.process(*pkt, lidar.packet_time(i)); s; s = sa.poll()) {
      ++scans;
      sa.release(s->pool_index);
    }
  }
  EXPECT_EQ(scope.count(), 0U);
  EXPECT_GT(scans, 30U);
}

}  // namespace
}  // namespace lins
