// The trajectory I/O library: TUM lines round-trip (exact nanosecond times, the fixed precision),
// bad lines are rejected or counted, poses.cov lines round-trip, stats.json flattens.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "lins/trajectory/pose_covariance.hpp"
#include "lins/trajectory/stats_json.hpp"
#include "lins/trajectory/tum.hpp"

namespace lins::trajectory {
namespace {

namespace fs = std::filesystem;

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("lins_trajectory_test_" + name);
  std::ofstream(p) << text;
  return p;
}

TEST(TrajectoryTum, ParsesAndFormatsNanosecondTimesExactly) {
  TimeNs t = 0;
  ASSERT_TRUE(parse_seconds_ns("1717229700.123456789", t));
  EXPECT_EQ(t, 1'717'229'700'123'456'789LL);
  EXPECT_EQ(format_seconds_ns(t), "1717229700.123456789");
  ASSERT_TRUE(parse_seconds_ns("12.5", t));
  EXPECT_EQ(t, 12'500'000'000LL);
  EXPECT_EQ(format_seconds_ns(-1'500'000'000LL), "-1.500000000");
  EXPECT_FALSE(parse_seconds_ns("12.5x", t));
  EXPECT_FALSE(parse_seconds_ns("", t));
  EXPECT_FALSE(parse_seconds_ns("nan", t));
}

// A time that a double cannot hold to the nanosecond (ulp at 1.7e9 s is 238 ns) still
// round-trips: the line is formatted from the integer.
TEST(TrajectoryTum, LineRoundTripsTimeAndKeepsTheFixedPrecision) {
  const TimeNs t = 1'717'229'700'002'500'001LL;
  LineBuffer buf;
  const Eigen::Quaterniond q(0.999996214, -0.002722220, 0.000401616, 0.000001093);
  const std::size_t n = format_tum_line(t, {1.25, -0.0000004, 3.0}, q, buf);
  const std::string line(buf.data(), n);
  EXPECT_EQ(line,
            "1717229700.002500001 1.250000000 -0.000000400 3.000000000 -0.002722220 0.000401616 "
            "0.000001093 0.999996214\n");
  TumPose back;
  ASSERT_EQ(parse_tum_line(line, back), LineKind::kPose);
  EXPECT_EQ(back.time, t);
  EXPECT_EQ(back.p.x(), 1.25);
  EXPECT_EQ(back.q.w(), 0.999996214);
  EXPECT_EQ(format_tum_line(back), line.substr(0, line.size() - 1));
}

TEST(TrajectoryTum, StrictReaderNamesTheFileAndLine) {
  const fs::path ok =
      write_file("ok.tum", "# comment\n\n2.0 1 2 3 0 0 0 2\n1.0 0 0 0 0 0 0 1  # note\n");
  const auto poses = read_tum(ok);
  ASSERT_EQ(poses.size(), 2U);
  EXPECT_EQ(poses[0].time, kNsPerSec);      // sorted by time
  EXPECT_NEAR(poses[1].q.w(), 1.0, 1e-15);  // normalised
  for (const auto& [name, text, what] :
       {std::tuple{"short.tum", "1.0 0 0 0 0 0 1\n", ":1: expected"},
        std::tuple{"extra.tum", "1.0 0 0 0 0 0 0 1 9\n", ":1: expected"},
        std::tuple{"nan.tum", "1.0 0 0 0 0 0 0 1\n2.0 nan 0 0 0 0 0 1\n", ":2: non-finite"},
        std::tuple{"zero.tum", "1.0 0 0 0 0 0 0 0\n", ":1: zero quaternion"}}) {
    const fs::path p = write_file(name, text);
    try {
      (void)read_tum(p);
      ADD_FAILURE() << name << " was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(p.string() + what), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW((void)read_tum(fs::temp_directory_path() / "lins_no_such.tum"), std::runtime_error);
}

TEST(TrajectoryTum, ScanCountsWhatIsWrongInsteadOfThrowing) {
  const fs::path p = write_file("scan.tum",
                                "1.0 0 0 0 0 0 0 1\n"
                                "garbage\n"
                                "2.0 inf 0 0 0 0 0 1\n"
                                "2.0 0 0 0 0 0 0 1\n"
                                "3.0 0 0 0 0 0 0\n");
  const TumScan s = scan_tum(p);
  EXPECT_EQ(s.poses.size(), 3U);
  EXPECT_EQ(s.bad_lines, 2U);
  EXPECT_EQ(s.non_finite, 1U);
  EXPECT_EQ(s.non_monotonic, 1U);
  EXPECT_TRUE(scan_tum(fs::temp_directory_path() / "lins_no_such.tum").poses.empty());
}

TEST(TrajectoryPoseCovariance, LineRoundTripsTheUpperTriangle) {
  Eigen::Matrix<double, 6, 6> c = Eigen::Matrix<double, 6, 6>::Zero();
  c.topLeftCorner<3, 3>() << 0.25, 0.01, -0.02, 0.01, 0.5, 0.003, -0.02, 0.003, 1e-7;
  c(4, 4) = 9.0;  // attitude: not written
  LineBuffer buf;
  const std::size_t n =
      format_covariance_line(1'717'229'700'000'000'007LL, PoseStatus::kTracking, c, buf);
  const std::string line(buf.data(), n);
  EXPECT_EQ(line, "1717229700.000000007 1 0.25 0.01 -0.02 0.5 0.003 1e-07\n");
  PoseCovarianceLine back;
  ASSERT_TRUE(parse_covariance_line(line, back));
  EXPECT_EQ(back.time, 1'717'229'700'000'000'007LL);
  EXPECT_EQ(back.status, 1U);
  EXPECT_EQ(back.matrix(), Eigen::Matrix3d(c.topLeftCorner<3, 3>()));
  EXPECT_FALSE(parse_covariance_line("1.0 1 0.25 0.01", back));
  const fs::path p = write_file("bad.cov", line + "1.0 1 2 3\n");
  EXPECT_THROW((void)read_pose_covariance(p), std::runtime_error);
}

TEST(TrajectoryStatsJson, FlattensNestedNumbersAndSkipsStringsAndArrays) {
  const FlatStats s =
      parse_flat_json(R"({"scans": 201, "stage_timing_ms": {"lio": {"median": 1.5, "count": 3}},)"
                      R"( "name": "a, b", "list": [1, 2], "counters": {"poses.tracking": 7619}})");
  EXPECT_EQ(stat_or(s, "scans", -1), 201.0);
  EXPECT_EQ(stat_or(s, "stage_timing_ms.lio.median", -1), 1.5);
  EXPECT_EQ(stat_or(s, "counters.poses.tracking", -1), 7619.0);
  EXPECT_EQ(stat_or(s, "name", -1), -1.0);
  EXPECT_EQ(s.count("list"), 0U);
  EXPECT_TRUE(read_stats_json(fs::temp_directory_path() / "lins_no_such.json").empty());
}

}  // namespace
}  // namespace lins::trajectory
