// Determinism: two --deterministic replays of the same input are byte-identical.
#include <gtest/gtest.h>

#include "tests/reliability/fixtures.hpp"

namespace lins::reliability {
namespace {

TEST(ReliabilityDeterminism, TwoReplaysByteIdentical) {
  require_clean_baseline();
  const fs::path dir = fresh_dir("Determinism");
  const Drive& d = city_drive();
  const Replay a = replay(d.config(), d.pcap(), d.mtb(), dir / "a");
  const Replay b = replay(d.config(), d.pcap(), d.mtb(), dir / "b");
  ASSERT_EQ(a.result.exit_code, 0) << a.result.output;
  ASSERT_EQ(b.result.exit_code, 0) << b.result.output;
  for (const char* f : {"odometry.tum", "mapped.tum", "poses.tum", "map.pcd"}) {
    const std::string x = read_text(a.dir / f);
    EXPECT_FALSE(x.empty()) << f;
    EXPECT_TRUE(x == read_text(b.dir / f)) << f << " differs between two replays";
    // ... and equal to the cached clean replay made by another process.
    EXPECT_TRUE(x == read_text(city_clean().dir / f)) << f << " differs from the clean replay";
  }
  record("Determinism", "odometry.tum " + std::to_string(read_text(a.odometry()).size()) +
                            " bytes, poses.tum " + std::to_string(read_text(a.poses()).size()) +
                            " bytes identical in 3 replays");
}

TEST(ReliabilityDeterminism, XlogInputByteIdentical) {
  const fs::path dir = fresh_dir("DeterminismXlog");
  const Drive& d = city_drive();
  const Replay a = replay(d.config(), d.pcap(), d.xlog(), dir / "a");
  const Replay b = replay(d.config(), d.pcap(), d.xlog(), dir / "b");
  ASSERT_EQ(a.result.exit_code, 0) << a.result.output;
  for (const char* f : {"odometry.tum", "mapped.tum", "poses.tum"}) {
    const std::string x = read_text(a.dir / f);
    EXPECT_FALSE(x.empty()) << f;
    EXPECT_TRUE(x == read_text(b.dir / f)) << f << " differs between two replays";
  }
}

}  // namespace
}  // namespace lins::reliability
