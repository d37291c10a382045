// Lidar packet faults: random loss (5 %, 20 %), burst loss, duplicated and reordered packets.
// Each replay must finish, keep assembling scans, keep the drift within 2x of the clean run
// and report the fault in its counters.
#include <gtest/gtest.h>

#include "tests/reliability/fixtures.hpp"
#include "tests/reliability/pcap_edit.hpp"

namespace lins::reliability {
namespace {

struct Outcome {
  Replay replay;
  std::map<std::string, double> stats;
  Metrics metrics;
};

Outcome run_faulted(const Drive& d, const fs::path& pcap, const std::string& name) {
  Outcome o;
  o.replay = replay(d.config(), pcap, d.mtb(), fresh_dir(name) / "out");
  o.stats = read_stats(o.replay.stats());
  if (auto m = evaluate(d.groundtruth(), o.replay.odometry())) o.metrics = *m;
  return o;
}

/// The common verdict: ran, assembled, drift bounded by 2x clean, outputs sane.
void expect_tolerated(const Outcome& o, const std::string& name, double min_scan_fraction) {
  const auto clean = read_stats(city_clean().stats());
  const Metrics& cm = city_clean_metrics();
  EXPECT_EQ(o.replay.result.exit_code, 0) << o.replay.result.output;
  EXPECT_GE(stat(o.stats, "counters.assembler.scans"),
            min_scan_fraction * stat(clean, "counters.assembler.scans"));
  ASSERT_GT(o.metrics.pairs, 10) << name << ": odometry does not evaluate";
  EXPECT_LE(o.metrics.end_drift_m, 2.0 * cm.end_drift_m);
  EXPECT_LE(o.metrics.ate_se3_m, 2.0 * cm.ate_se3_m);
  expect_sane_outputs(o.replay);
  record(name, "end drift " + fmt(o.metrics.end_drift_m) + " m (clean " + fmt(cm.end_drift_m) +
                   "), ATE SE3 " + fmt(o.metrics.ate_se3_m) + " m (clean " + fmt(cm.ate_se3_m) +
                   "), scans " + fmt(stat(o.stats, "counters.assembler.scans")) + " (clean " +
                   fmt(stat(clean, "counters.assembler.scans")) + "), datagrams " +
                   fmt(stat(o.stats, "counters.lidar.datagrams")) + " (clean " +
                   fmt(stat(clean, "counters.lidar.datagrams")) + "), missing_packets " +
                   fmt(stat(o.stats, "counters.assembler.missing_packets")) + ", late_packets " +
                   fmt(stat(o.stats, "counters.assembler.late_packets")) + ", dropped_scans " +
                   fmt(stat(o.stats, "counters.assembler.dropped_scans")));
}

std::size_t data_packets(const std::vector<UdpRecord>& recs) {
  std::size_t n = 0;
  for (const auto& r : recs) n += r.is_vlp16_data() ? 1 : 0;
  return n;
}

void random_loss(double probability, const std::string& name) {
  require_clean_baseline();
  const Drive d = simulate("city", {"--packet-loss", std::to_string(probability)});
  const auto sent = data_packets(read_pcap(d.pcap()));
  const auto clean_sent = data_packets(read_pcap(city_drive().pcap()));
  const Outcome o = run_faulted(d, d.pcap(), name);
  const double lost = static_cast<double>(clean_sent - sent);
  EXPECT_GT(lost, 0.5 * probability * static_cast<double>(clean_sent));
  // Every missing data packet inside a revolution shows up in the assembler's counter.
  EXPECT_GE(stat(o.stats, "counters.assembler.missing_packets"), 0.9 * lost);
  EXPECT_EQ(stat(o.stats, "counters.lidar.decoded"), static_cast<double>(sent));
  expect_tolerated(o, name, probability > 0.1 ? 0.8 : 0.9);
  record(name,
         "lost " + fmt(lost) + " of " + fmt(static_cast<double>(clean_sent)) + " data packets");
}

TEST(ReliabilityLidar, RandomLoss5Percent) {
  random_loss(0.05, "RandomLoss5Percent");
}
TEST(ReliabilityLidar, RandomLoss20Percent) {
  random_loss(0.20, "RandomLoss20Percent");
}

TEST(ReliabilityLidar, BurstLoss) {
  require_clean_baseline();
  // 60 consecutive data packets (~80 ms, most of a revolution) lost every 2 s from t = 3 s.
  auto recs = read_pcap(city_drive().pcap());
  const TimeNs t0 = recs.front().t;
  std::vector<UdpRecord> kept;
  std::size_t removed = 0;
  std::size_t in_burst = 0;
  TimeNs next_burst = t0 + 3 * kNsPerSec;
  for (auto& r : recs) {
    if (r.is_vlp16_data() && r.t >= next_burst) {
      if (++in_burst <= 60) {
        ++removed;
        continue;
      }
      in_burst = 0;
      next_burst += 2 * kNsPerSec;
    }
    kept.push_back(std::move(r));
  }
  const fs::path pcap = fresh_dir("BurstLossInput") / "burst.pcap";
  write_pcap(pcap, kept);
  const Outcome o = run_faulted(city_drive(), pcap, "BurstLoss");
  EXPECT_GE(stat(o.stats, "counters.assembler.missing_packets"),
            0.9 * static_cast<double>(removed));
  expect_tolerated(o, "BurstLoss", 0.9);
  record("BurstLoss", "removed " + std::to_string(removed) + " data packets in bursts of 60");
}

TEST(ReliabilityLidar, DuplicatedPackets) {
  require_clean_baseline();
  auto recs = read_pcap(city_drive().pcap());
  std::vector<UdpRecord> out;
  std::size_t dup = 0;
  std::size_t n = 0;
  for (const auto& r : recs) {
    out.push_back(r);
    if (r.is_vlp16_data() && ++n % 10 == 0) {
      out.push_back(r);  // the same datagram delivered twice (switch loop, retransmission)
      ++dup;
    }
  }
  const fs::path pcap = fresh_dir("DuplicatedInput") / "dup.pcap";
  write_pcap(pcap, out);
  const Outcome o = run_faulted(city_drive(), pcap, "DuplicatedPackets");
  const auto clean = read_stats(city_clean().stats());
  EXPECT_EQ(stat(o.stats, "counters.lidar.datagrams"),
            stat(clean, "counters.lidar.datagrams") + static_cast<double>(dup));
  // A duplicate repeats the previous packet's stamp: it must be counted, not assembled twice.
  EXPECT_EQ(stat(o.stats, "counters.assembler.duplicate_packets"), static_cast<double>(dup));
  expect_tolerated(o, "DuplicatedPackets", 0.95);
  record("DuplicatedPackets", "duplicated " + std::to_string(dup) + " data packets");
}

// Swapped neighbours: ScanAssembler merges each out-of-order packet into the revolution it
// belongs to (a cut scan stays open for kReorderWindow packets), so the scans are the clean ones.
TEST(ReliabilityLidar, ReorderedPackets) {
  require_clean_baseline();
  auto recs = read_pcap(city_drive().pcap());
  std::size_t swapped = 0;
  std::size_t n = 0;
  std::size_t prev = recs.size();
  for (std::size_t i = 0; i < recs.size(); ++i) {
    if (!recs[i].is_vlp16_data()) continue;
    if (++n % 10 == 0 && prev < recs.size()) {
      // Swap the payloads of two neighbours, keeping the record stamps increasing.
      std::swap(recs[i].data, recs[prev].data);
      ++swapped;
    }
    prev = i;
  }
  const fs::path pcap = fresh_dir("ReorderedInput") / "reordered.pcap";
  write_pcap(pcap, recs);
  const Outcome o = run_faulted(city_drive(), pcap, "ReorderedPackets");
  // Every swap is seen (merged or, if too late, dropped), none is mistaken for a loss, and no
  // revolution is split: the scan count is the clean one.
  const auto clean = read_stats(city_clean().stats());
  EXPECT_GE(stat(o.stats, "counters.assembler.reordered_packets") +
                stat(o.stats, "counters.assembler.late_packets"),
            static_cast<double>(swapped));
  EXPECT_EQ(stat(o.stats, "counters.assembler.missing_packets"),
            stat(clean, "counters.assembler.missing_packets"));
  EXPECT_EQ(stat(o.stats, "counters.assembler.scans"), stat(clean, "counters.assembler.scans"));
  expect_tolerated(o, "ReorderedPackets", 0.95);
  record("ReorderedPackets", "swapped " + std::to_string(swapped) +
                                 " neighbouring pairs; reordered_packets " +
                                 fmt(stat(o.stats, "counters.assembler.reordered_packets")));
}

}  // namespace
}  // namespace lins::reliability
