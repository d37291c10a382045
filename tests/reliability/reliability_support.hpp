// Helpers for the reliability suite: run the built tools (lins-sim, linsd, lins-eval,
// lins-decode) as child processes, cache simulated drives on disk, and read their outputs
// (TUM trajectories, stats.json counters, lins-eval metrics).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace lins::reliability {

namespace fs = std::filesystem;

struct CommandResult {
  int exit_code = -1;  ///< the child's exit status; -1 when it did not exit normally
  std::string output;  ///< stdout and stderr, interleaved
};

/// Runs `command` through /bin/sh with stderr folded into stdout.
CommandResult run_command(const std::string& command);
std::string quote(const std::string& arg);

/// Root of the suite's scratch space (build dir), created on demand.
fs::path work_root();
/// A fresh, empty directory for one test (removed and re-created).
fs::path fresh_dir(const std::string& name);

/// A simulated drive: lidar.pcap, imu.mtb, imu.xlog, groundtruth.tum, config.yaml, meta.json.
struct Drive {
  fs::path dir;
  [[nodiscard]] fs::path pcap() const { return dir / "lidar.pcap"; }
  [[nodiscard]] fs::path mtb() const { return dir / "imu.mtb"; }
  [[nodiscard]] fs::path xlog() const { return dir / "imu.xlog"; }
  [[nodiscard]] fs::path groundtruth() const { return dir / "groundtruth.tum"; }
  [[nodiscard]] fs::path config() const { return dir / "config.yaml"; }
  [[nodiscard]] fs::path meta() const { return dir / "meta.json"; }
};

/// The drive every fault is compared against: `scene` for kDriveSeconds, seed 1, plus `args`.
/// Cached on disk by the argument list and the lins-sim binary, so tests share drives.
Drive simulate(const std::string& scene, const std::vector<std::string>& args = {});
inline constexpr double kDriveSeconds = 16.0;

struct Replay {
  fs::path dir;
  CommandResult result;
  [[nodiscard]] fs::path odometry() const { return dir / "odometry.tum"; }
  [[nodiscard]] fs::path mapped() const { return dir / "mapped.tum"; }
  [[nodiscard]] fs::path poses() const { return dir / "poses.tum"; }
  [[nodiscard]] fs::path stats() const { return dir / "stats.json"; }
};

/// `linsd replay --deterministic` into `out` (re-created).
Replay replay(const fs::path& config, const fs::path& pcap, const fs::path& imu,
              const fs::path& out, const std::vector<std::string>& sets = {});
/// The clean replay of a cached drive, itself cached (same key as the drive plus linsd).
Replay replay_cached(const Drive& drive, const std::vector<std::string>& sets = {});

/// "counters" and top-level numbers of stats.json, flattened: "counters.lidar.decoded",
/// "resets", "degeneracy_events", "scans", ... Empty when the file is missing.
std::map<std::string, double> read_stats(const fs::path& stats_json);
double stat(const std::map<std::string, double>& s, const std::string& key);  ///< -1 if missing

struct TumPose {
  double t = 0;
  double v[7] = {};  ///< x y z qx qy qz qw
};
struct Tum {
  std::vector<TumPose> poses;
  std::size_t bad_lines = 0;      ///< lines that are not 8 numbers
  std::size_t non_finite = 0;     ///< lines holding NaN / inf
  std::size_t non_monotonic = 0;  ///< stamps not strictly after the previous one
};
Tum read_tum(const fs::path& path);
std::size_t poses_after(const Tum& tum, double t);
/// Largest time step between consecutive poses within [from, to].
double max_gap(const Tum& tum, double from, double to);

struct Metrics {
  double end_drift_m = -1;
  double ate_se3_m = -1;
  double ate_4dof_m = -1;
  double distance_m = -1;
  double pairs = 0;
};
/// lins-eval of `est` against `gt`; nullopt (and the tool's output in `log`) on failure.
std::optional<Metrics> evaluate(const fs::path& gt, const fs::path& est,
                                std::string* log = nullptr);

/// First ground-truth stamp (the drive's start), seconds.
double start_time(const Drive& drive);

std::string read_text(const fs::path& path);
/// Writes a line "name: value" into work_root()/measurements.txt (collected for docs).
void record(const std::string& test, const std::string& what);

}  // namespace lins::reliability
