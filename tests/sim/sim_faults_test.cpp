// Fault injection does exactly what the log (meta.json) says, nothing else; and the same seed
// gives bit-identical output.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "sim_recording_sink.hpp"
#include "tools/lins-sim/metadata.hpp"

namespace lins::sim {
namespace {

SimOptions short_run() {
  SimOptions o;
  o.scene = SceneKind::kCity;
  o.seconds = 2.5;
  o.seed = 21;
  return o;
}

TEST(SimFaults, InjectExactlyWhatTheyReport) {
  test::RecordingSink clean;
  (void)test::record(short_run(), clean);
  SimOptions o = short_run();
  o.faults.packet_loss = 0.05;
  o.faults.lidar_blackouts = {{0.5, 0.3}};
  o.faults.imu_gaps = {{1.2, 0.1}, {2.0, 0.05}};
  o.faults.corrupt_lidar_packets = 6;
  o.faults.corrupt_imu_frames = 4;
  test::RecordingSink faulty;
  const SimSummary s = test::record(o, faulty);
  const FaultLog& log = s.faults;

  // Lidar: data packets of the clean run, keyed by index.
  std::map<std::uint64_t, const test::RecordedDatagram*> clean_data;
  for (const auto& d : clean.datagrams) {
    if (d.is_data) clean_data[d.index] = &d;
  }
  std::set<std::uint64_t> missing;
  for (const auto& [i, d] : clean_data) missing.insert(i);
  std::map<std::uint64_t, const CorruptedByte*> corrupted;
  for (const auto& c : log.lidar_corruptions) corrupted[c.index] = &c;
  // Six targets are drawn; a target that is lost or blacked out is not sent, so not corrupted.
  EXPECT_LE(log.lidar_corruptions.size(), 6U);
  EXPECT_GE(log.lidar_corruptions.size(), 3U);
  for (const auto& d : faulty.datagrams) {
    if (!d.is_data) continue;
    missing.erase(d.index);
    const auto& ref = clean_data.at(d.index)->bytes;
    ASSERT_EQ(d.bytes.size(), ref.size());
    std::vector<std::size_t> diff;
    for (std::size_t b = 0; b < ref.size(); ++b) {
      if (ref[b] != d.bytes[b]) diff.push_back(b);
    }
    const auto it = corrupted.find(d.index);
    if (it == corrupted.end()) {
      EXPECT_TRUE(diff.empty()) << "packet " << d.index;
    } else {
      ASSERT_EQ(diff.size(), 1U);
      EXPECT_EQ(diff[0], it->second->offset);
      EXPECT_EQ(ref[diff[0]], it->second->before);
      EXPECT_EQ(d.bytes[diff[0]], it->second->after);
    }
  }
  std::set<std::uint64_t> reported;
  for (const auto& r : log.lost_packets) reported.insert(r.index);
  for (const auto& r : log.blackout_packets) {
    EXPECT_TRUE(reported.insert(r.index).second);  // lost and blacked out never overlap
    const double t = to_seconds(r.time - o.start_time);
    EXPECT_GE(t, 0.5);
    EXPECT_LT(t, 0.8);
  }
  EXPECT_EQ(missing, reported);
  EXPECT_GT(log.lost_packets.size(), 50U);  // ~5 % of ~1880 packets
  EXPECT_LT(log.lost_packets.size(), 150U);
  EXPECT_NEAR(static_cast<double>(log.blackout_packets.size()), 0.3 / 1.327104e-3, 1.0);
  // Aux packets: the one at t = 0.5006 s lies in the blackout; 8:15:01 and :02 do not.
  EXPECT_EQ(log.blackout_aux_packets, 0U);

  // IMU: dropped frames are exactly the reported ones; corrupted frames differ in one byte.
  ASSERT_EQ(faulty.frames.size(), clean.frames.size());
  std::set<std::uint64_t> dropped;
  for (const auto& r : log.imu_dropped) dropped.insert(r.index);
  EXPECT_NEAR(static_cast<double>(dropped.size()), 60.0, 2.0);  // 0.1 s + 0.05 s at 400 Hz
  std::map<std::uint64_t, const CorruptedByte*> imu_bad;
  for (const auto& c : log.imu_corruptions) imu_bad[c.index] = &c;
  std::uint64_t mtb_offset = 0;
  for (std::size_t i = 0; i < faulty.frames.size(); ++i) {
    const auto& f = faulty.frames[i];
    EXPECT_EQ(f.dropped, dropped.count(f.index) == 1) << i;
    const auto& ref = clean.frames[i].bytes;
    std::vector<std::size_t> diff;
    for (std::size_t b = 0; b < ref.size(); ++b) {
      if (ref[b] != f.bytes[b]) diff.push_back(b);
    }
    const auto it = imu_bad.find(f.index);
    if (it == imu_bad.end()) {
      EXPECT_TRUE(diff.empty()) << "frame " << i;
    } else {
      ASSERT_EQ(diff.size(), 1U);
      EXPECT_EQ(diff[0], it->second->offset);
      EXPECT_EQ(it->second->file_offset, mtb_offset + diff[0]);
    }
    if (!f.dropped) mtb_offset += f.bytes.size();
  }
  EXPECT_LE(log.imu_corruptions.size(), 4U);  // a target inside a gap is not sent
  EXPECT_GE(log.imu_corruptions.size(), 3U);

  const std::string meta = make_meta_json(o, s);
  EXPECT_NE(meta.find("\"lost_packets\""), std::string::npos);
  EXPECT_NE(meta.find("\"imu_dropped_total\": " + std::to_string(dropped.size())),
            std::string::npos);
}

TEST(SimDeterminism, SameSeedSameBytesOtherSeedOtherBytes) {
  test::RecordingSink a;
  test::RecordingSink b;
  test::RecordingSink c;
  SimOptions o = short_run();
  o.seconds = 1.0;
  (void)test::record(o, a);
  (void)test::record(o, b);
  o.seed = 22;
  (void)test::record(o, c);
  ASSERT_EQ(a.datagrams.size(), b.datagrams.size());
  for (std::size_t i = 0; i < a.datagrams.size(); ++i) {
    EXPECT_EQ(a.datagrams[i].bytes, b.datagrams[i].bytes);
    EXPECT_EQ(a.datagrams[i].receive_time, b.datagrams[i].receive_time);
  }
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (std::size_t i = 0; i < a.frames.size(); ++i) EXPECT_EQ(a.frames[i].bytes, b.frames[i].bytes);
  std::size_t same = 0;
  for (std::size_t i = 0; i < std::min(a.datagrams.size(), c.datagrams.size()); ++i) {
    same += a.datagrams[i].bytes == c.datagrams[i].bytes ? 1 : 0;
  }
  EXPECT_LT(same, a.datagrams.size() / 10);
}

}  // namespace
}  // namespace lins::sim
