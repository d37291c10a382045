#include "tests/reliability/reliability_support.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "lins/trajectory/stats_json.hpp"
#include "lins/trajectory/tum.hpp"

namespace lins::reliability {
namespace {

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return h;
}

std::string exe_stamp(const char* exe) {
  std::error_code ec;
  const auto t = fs::last_write_time(exe, ec);
  const auto size = fs::file_size(exe, ec);
  return std::to_string(t.time_since_epoch().count()) + ":" + std::to_string(size);
}

std::string hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

/// Runs `make(tmp)` into a temporary directory and renames it to `dir` unless `dir` is
/// already complete (holds the ".done" marker); parallel ctest runs may race, both win.
void build_cached(const fs::path& dir, const std::function<void(const fs::path&)>& make) {
  if (fs::exists(dir / ".done")) return;
  const fs::path tmp = dir.string() + ".tmp" + std::to_string(::getpid());
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  make(tmp);
  std::ofstream(tmp / ".done") << "ok\n";
  std::error_code ec;
  if (!fs::exists(dir / ".done")) {
    fs::remove_all(dir, ec);
    fs::rename(tmp, dir, ec);
  }
  fs::remove_all(tmp, ec);
  if (!fs::exists(dir / ".done")) throw std::runtime_error("could not create " + dir.string());
}

}  // namespace

CommandResult run_command(const std::string& command) {
  CommandResult r;
  const std::string full = command + " 2>&1";
  std::FILE* p = ::popen(full.c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string quote(const std::string& arg) {
  std::string s = "'";
  for (const char c : arg) s += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return s + "'";
}

fs::path work_root() {
  const fs::path root = LINS_RELIABILITY_WORK_DIR;
  fs::create_directories(root);
  return root;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = work_root() / "tests" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

Drive simulate(const std::string& scene, const std::vector<std::string>& args) {
  std::string cmd = std::string(LINS_SIM_EXE) + " --scene " + quote(scene) + " --seconds " +
                    std::to_string(kDriveSeconds) + " --seed 1";
  for (const auto& a : args) cmd += " " + quote(a);
  const fs::path dir =
      work_root() / "drives" / (scene + "-" + hex(fnv1a(cmd + exe_stamp(LINS_SIM_EXE))));
  build_cached(dir, [&](const fs::path& tmp) {
    const auto r = run_command(cmd + " --out " + quote(tmp.string()));
    std::ofstream(tmp / "sim.log") << cmd << "\n" << r.output;
    if (r.exit_code != 0) throw std::runtime_error("lins-sim failed: " + cmd + "\n" + r.output);
  });
  return Drive{dir};
}

Replay replay(const fs::path& config, const fs::path& pcap, const fs::path& imu,
              const fs::path& out, const std::vector<std::string>& sets) {
  fs::remove_all(out);
  std::string cmd = std::string(LINSD_EXE) + " replay --deterministic --no-progress -c " +
                    quote(config.string()) + " --lidar " + quote(pcap.string()) + " --imu " +
                    quote(imu.string());
  for (const auto& s : sets) cmd += " --set " + quote(s);
  Replay r;
  r.dir = out;
  r.result = run_command(cmd + " --out " + quote(out.string()));
  fs::create_directories(out.parent_path());
  std::ofstream(out.string() + ".log") << cmd << "\nexit " << r.result.exit_code << "\n"
                                       << r.result.output;
  return r;
}

Replay replay_cached(const Drive& drive, const std::vector<std::string>& sets) {
  std::string key = drive.dir.string() + exe_stamp(LINSD_EXE);
  for (const auto& s : sets) key += "|" + s;
  const fs::path dir =
      work_root() / "replays" / (drive.dir.filename().string() + "-" + hex(fnv1a(key)));
  Replay out;
  build_cached(dir, [&](const fs::path& tmp) {
    const Replay r = replay(drive.config(), drive.pcap(), drive.mtb(), tmp / "out", sets);
    std::ofstream(tmp / "exit_code") << r.result.exit_code << "\n";
    std::ofstream(tmp / "output.log") << r.result.output;
  });
  out.dir = dir / "out";
  std::ifstream(dir / "exit_code") >> out.result.exit_code;
  out.result.output = read_text(dir / "output.log");
  return out;
}

std::map<std::string, double> read_stats(const fs::path& stats_json) {
  return trajectory::read_stats_json(stats_json);
}

double stat(const std::map<std::string, double>& s, const std::string& key) {
  return trajectory::stat_or(s, key, -1.0);
}

Tum read_tum(const fs::path& path) {
  const trajectory::TumScan scan = trajectory::scan_tum(path);
  Tum tum{{}, scan.bad_lines, scan.non_finite, scan.non_monotonic};
  tum.poses.reserve(scan.poses.size());
  for (const auto& p : scan.poses) {
    tum.poses.push_back(
        {to_seconds(p.time), {p.p.x(), p.p.y(), p.p.z(), p.q.x(), p.q.y(), p.q.z(), p.q.w()}});
  }
  return tum;
}

std::size_t poses_after(const Tum& tum, double t) {
  std::size_t n = 0;
  for (const auto& p : tum.poses) n += p.t > t ? 1 : 0;
  return n;
}

double max_gap(const Tum& tum, double from, double to) {
  double gap = 0;
  for (std::size_t i = 1; i < tum.poses.size(); ++i) {
    if (tum.poses[i].t < from || tum.poses[i - 1].t > to) continue;
    gap = std::max(gap, tum.poses[i].t - tum.poses[i - 1].t);
  }
  return gap;
}

std::optional<Metrics> evaluate(const fs::path& gt, const fs::path& est, std::string* log) {
  const fs::path json = est.string() + ".eval.json";
  fs::remove(json);
  const auto r = run_command(std::string(LINS_EVAL_EXE) + " --gt " + quote(gt.string()) +
                             " --est " + quote(est.string()) + " --json " + quote(json.string()));
  if (log != nullptr) *log = r.output;
  if (r.exit_code != 0) return std::nullopt;
  const auto s = read_stats(json);
  Metrics m;
  m.end_drift_m = stat(s, "end_drift_m");
  m.ate_se3_m = stat(s, "ate_rmse_se3_m");
  m.ate_4dof_m = stat(s, "ate_rmse_4dof_m");
  m.distance_m = stat(s, "distance_m");
  m.pairs = stat(s, "pairs");
  return m;
}

double start_time(const Drive& drive) {
  const Tum gt = read_tum(drive.groundtruth());
  return gt.poses.empty() ? 0.0 : gt.poses.front().t;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

void record(const std::string& test, const std::string& what) {
  std::ofstream(work_root() / "measurements.txt", std::ios::app) << test << ": " << what << "\n";
  std::printf("[measured] %s: %s\n", test.c_str(), what.c_str());
}

}  // namespace lins::reliability
