// Configuration files (issue 17): only a regular file of at most 1 MiB is read (a directory,
// /dev/zero or a FIFO is an error naming the path, never a hang or an unbounded read); an error
// quotes at most 80 bytes of a value; and what the configuration allocates at start-up is
// checked against daemon.memory_budget_mb, naming the key that needs the most.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

#include "tests/reliability/fixtures.hpp"

namespace lins::reliability {
namespace {

/// `linsd ARGS` bounded in time (10 s) and memory (1 GiB of address space).
CommandResult linsd_bounded(const std::string& args) {
  return run_command("ulimit -v 1048576; timeout 10 " + std::string(LINSD_EXE) + " " + args);
}

void expect_file_refused(const fs::path& path, const std::string& why) {
  for (const std::string& args :
       {"--check-config " + quote(path.string()), "run -c " + quote(path.string()),
        "replay -c " + quote(path.string()) + " --lidar " + quote(city_drive().pcap().string()) +
            " --imu " + quote(city_drive().mtb().string()) + " --out " +
            quote((fresh_dir("RefusedOut")).string())}) {
    const CommandResult r = linsd_bounded(args);
    EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.output;  // 124 = timed out
    EXPECT_NE(r.output.find(path.string()), std::string::npos) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(why), std::string::npos) << args << "\n" << r.output;
    EXPECT_LT(r.output.size(), 2000U) << args;
  }
}

TEST(ReliabilityConfigFiles, DirectoryIsRefused) {
  expect_file_refused(fresh_dir("ConfigDirectory"), "is a directory");
}

TEST(ReliabilityConfigFiles, DeviceIsRefused) {
  expect_file_refused("/dev/zero", "not a regular file");
}

TEST(ReliabilityConfigFiles, FifoIsRefusedWithoutBlocking) {
  const fs::path fifo = fresh_dir("ConfigFifo") / "config.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_file_refused(fifo, "not a regular file");
}

TEST(ReliabilityConfigFiles, FileOverOneMebibyteIsRefused) {
  const fs::path cfg = fresh_dir("ConfigTooLarge") / "big.yaml";
  {
    std::ofstream out(cfg);
    out << "lidar:\n  model: vlp16\n";
    const std::string comment = "# " + std::string(1000, 'x') + "\n";
    for (int i = 0; i < 1100; ++i) out << comment;
  }
  expect_file_refused(cfg, "larger than 1048576 bytes");
}

TEST(ReliabilityConfigFiles, LongBadValueIsQuotedBounded) {
  const fs::path dir = fresh_dir("ConfigLongValue");
  const std::string huge(900'000, 'h');  // under the 1 MiB file limit
  const fs::path cfg = dir / "long.yaml";
  std::ofstream(cfg) << "output:\n  destination: \"" << huge << "\"\n";
  const CommandResult file = linsd_bounded("--check-config " + quote(cfg.string()));
  EXPECT_EQ(file.exit_code, 1) << file.output.substr(0, 500);
  EXPECT_NE(file.output.find("output.destination"), std::string::npos)
      << file.output.substr(0, 500);
  EXPECT_NE(file.output.find("(900000 bytes)"), std::string::npos) << file.output.substr(0, 500);
  EXPECT_LT(file.output.size(), 1000U);
  const std::string arg(100'000, 'a');  // a command-line argument (below MAX_ARG_STRLEN)
  const CommandResult set =
      linsd_bounded("--check-config " + quote(city_drive().config().string()) + " --set " +
                    quote("lidar.sensor_address=" + arg));
  EXPECT_EQ(set.exit_code, 1) << set.output.substr(0, 500);
  EXPECT_NE(set.output.find("lidar.sensor_address"), std::string::npos)
      << set.output.substr(0, 500);
  EXPECT_LT(set.output.size(), 1000U);
  record("LongBadValueIsQuotedBounded",
         "900000-byte value: message " + std::to_string(file.output.size()) +
             " bytes; 100000-byte --set: " + std::to_string(set.output.size()) + " bytes");
}

TEST(ReliabilityConfigFiles, ScanPoolOverTheMemoryBudgetNamesTheKey) {
  const std::string cfg = quote(city_drive().config().string());
  const CommandResult check =
      linsd_bounded("--check-config " + cfg + " --set lidar.scan_pool_size=1024");
  EXPECT_EQ(check.exit_code, 1) << check.output;
  EXPECT_NE(check.output.find("key 'lidar.scan_pool_size'"), std::string::npos) << check.output;
  EXPECT_NE(check.output.find("daemon.memory_budget_mb"), std::string::npos) << check.output;
  const fs::path out = fresh_dir("ScanPoolBudget") / "out";
  const CommandResult run = linsd_bounded(
      "replay -c " + cfg + " --set lidar.scan_pool_size=1024 --lidar " +
      quote(city_drive().pcap().string()) + " --imu " + quote(city_drive().mtb().string()) +
      " --out " + quote(out.string()) + " --deterministic");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("lidar.scan_pool_size"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("bad_alloc"), std::string::npos) << run.output;
  // The same pool fits a budget raised to hold it.
  const CommandResult raised =
      linsd_bounded("--check-config " + cfg +
                    " --set lidar.scan_pool_size=1024 --set daemon.memory_budget_mb=8192");
  EXPECT_EQ(raised.exit_code, 0) << raised.output.substr(0, 2000);
  record("ScanPoolOverTheMemoryBudgetNamesTheKey",
         check.output.substr(0, std::min<std::size_t>(check.output.size(), 400)));
}

}  // namespace
}  // namespace lins::reliability
