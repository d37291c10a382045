// Output files (issue 17): every replay output is written under NAME.tmp, checked, fsynced and
// renamed only when the run succeeded. A full disk is an error naming the file (non-zero
// exit), and a failed run never deletes, empties or replaces an earlier run's outputs.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>

#include "drivers/xsens/xbus_writer.hpp"
#include "tests/reliability/fixtures.hpp"
#include "tests/reliability/mtb_edit.hpp"

namespace lins::reliability {
namespace {

constexpr std::array kOutputs{"odometry.tum", "mapped.tum", "poses.tum", "poses.cov", "map.pcd",
                             "stats.json"};

/// `linsd replay --deterministic` into `out` without clearing it first.
CommandResult replay_into(const fs::path& out, const fs::path& pcap, const fs::path& imu) {
  return run_command(std::string(LINSD_EXE) + " replay --deterministic --no-progress -c " +
                     quote(city_drive().config().string()) + " --lidar " + quote(pcap.string()) +
                     " --imu " + quote(imu.string()) + " --out " + quote(out.string()));
}

std::map<std::string, std::vector<std::uint8_t>> snapshot(const fs::path& out) {
  std::map<std::string, std::vector<std::uint8_t>> s;
  for (const char* f : kOutputs) s[f] = read_bytes(out / f);
  return s;
}

void expect_unchanged(const fs::path& out,
                      const std::map<std::string, std::vector<std::uint8_t>>& before) {
  for (const auto& [name, bytes] : before) {
    ASSERT_TRUE(fs::exists(out / name)) << name << " deleted";
    EXPECT_EQ(read_bytes(out / name), bytes) << name << " changed";
  }
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_NE(e.path().extension(), ".tmp") << e.path() << " left behind";
  }
}

/// An IMU log with no MTData2 message: the replay fails (nothing to estimate with).
fs::path imu_log_without_data(const fs::path& dir) {
  std::vector<std::uint8_t> bytes;
  std::array<std::uint8_t, 64> frame{};
  const std::array<std::uint8_t, 4> payload{1, 2, 3, 4};
  for (int i = 0; i < 200; ++i) {
    const auto n = xsens::write_xbus_frame(0xFF, 0x3E, ByteSpan(payload), MutableByteSpan(frame));
    bytes.insert(bytes.end(), frame.begin(), frame.begin() + static_cast<std::ptrdiff_t>(n));
  }
  const fs::path mtb = dir / "no_data.mtb";
  write_bytes(mtb, bytes);
  return mtb;
}

TEST(ReliabilityFiles, FailedReplayKeepsThePreviousRunsOutputs) {
  require_clean_baseline();
  const fs::path dir = fresh_dir("FailedReplayKeepsOutputs");
  const fs::path out = dir / "out";
  const CommandResult good = replay_into(out, city_drive().pcap(), city_drive().mtb());
  ASSERT_EQ(good.exit_code, 0) << good.output;
  const auto before = snapshot(out);
  for (const auto& [name, bytes] : before) ASSERT_FALSE(bytes.empty()) << name;
  EXPECT_EQ(before.at("odometry.tum"), read_bytes(city_clean().odometry()));
  const CommandResult bad = replay_into(out, city_drive().pcap(), imu_log_without_data(dir));
  EXPECT_EQ(bad.exit_code, 1) << bad.output;
  expect_unchanged(out, before);
}

/// A tmpfs of `bytes` at `dir` while alive (root only); `ok` false when it cannot be mounted.
struct SmallDisk {
  SmallDisk(const fs::path& d, std::uint64_t bytes) : dir(d) {
    fs::create_directories(dir);
    const std::string opts = "size=" + std::to_string(bytes);
    ok = ::geteuid() == 0 && ::mount("tmpfs", dir.c_str(), "tmpfs", 0, opts.c_str()) == 0;
    if (!ok) why = ::geteuid() != 0 ? "not root" : std::strerror(errno);
  }
  ~SmallDisk() {
    if (ok) ::umount2(dir.c_str(), MNT_DETACH);
  }
  SmallDisk(const SmallDisk&) = delete;
  SmallDisk& operator=(const SmallDisk&) = delete;
  fs::path dir;
  bool ok = false;
  std::string why;
};

TEST(ReliabilityFiles, FullDiskIsAnErrorAndKeepsThePreviousRun) {
  require_clean_baseline();
  std::uint64_t run_bytes = 0;
  for (const char* f : kOutputs) run_bytes += fs::file_size(city_clean().dir / f);
  // Room for one run and half of a second: the second run fills the disk.
  const std::uint64_t disk = (run_bytes + run_bytes / 2 + 65535) / 4096 * 4096;
  const fs::path dir = fresh_dir("FullDisk");
  SmallDisk small(dir / "disk", disk);
  if (!small.ok) {
    GTEST_SKIP() << "cannot mount a " << disk << "-byte tmpfs (" << small.why
                 << "): the full-disk test needs root and mount(2); skipped";
  }
  const fs::path out = small.dir / "out";
  const CommandResult first = replay_into(out, city_drive().pcap(), city_drive().mtb());
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const auto before = snapshot(out);
  for (const char* f : {"odometry.tum", "mapped.tum", "poses.tum", "map.pcd"}) {
    EXPECT_EQ(before.at(f), read_bytes(city_clean().dir / f)) << f;
  }
  const CommandResult second = replay_into(out, city_drive().pcap(), city_drive().mtb());
  EXPECT_EQ(second.exit_code, 1) << second.output;
  EXPECT_NE(second.output.find("No space left on device"), std::string::npos) << second.output;
  EXPECT_NE(second.output.find(out.string() + "/"), std::string::npos) << second.output;
  expect_unchanged(out, before);
  record("FullDiskIsAnErrorAndKeepsThePreviousRun",
         "tmpfs " + std::to_string(disk) + " B, one run " + std::to_string(run_bytes) +
             " B; second run: exit " + std::to_string(second.exit_code));
}

}  // namespace
}  // namespace lins::reliability
