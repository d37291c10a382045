// libFuzzer target over the whole replay path: the input is split into a pcap capture and an
// IMU log (.xlog or raw .mtb, told apart by the magic as linsd does) and run through
// run_replay() with --deterministic, the function `linsd replay --deterministic` calls, with a
// small configuration (small scan buffers and pools, a short start-up): a seed (four scans)
// takes about 0.3 s of CPU under ASan + UBSan, most of it the filter and the map.
//
// Input layout: a u32 little-endian word (bits 0-30: length N of the pcap part; bit 31 set:
// mapping.enabled false, which skips the map's start-up and refinement), N bytes of pcap, then
// the IMU log (the rest). A length beyond the input takes all of it as the pcap.
// Properties: no crash, no sanitizer report, no uncaught exception other than the
// std::exception main() turns into "linsd: ..." and exit 1; every exit code is 0 or 1; a replay
// that reports success wrote its outputs.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "lins/core/config_loader.hpp"
#include "lins/io/log.hpp"
#include "src/app/cli.hpp"
#include "src/app/replay_driver.hpp"

// UBSan in the fuzz build recovers by default (the root CMakeLists does not pass
// -fno-sanitize-recover): make every report fatal so libFuzzer keeps the input.
extern "C" const char* __ubsan_default_options() {  // NOLINT(bugprone-reserved-identifier)
  return "halt_on_error=1:print_stacktrace=1";
}

namespace {

namespace fs = std::filesystem;

/// The default VLP-16 configuration made small: scan buffers of 2048 columns (a revolution at
/// 600 rpm has 1808), a pool of 4, a 0.1 s start-up window, so that the seeds (whole
/// revolutions with every 5th or 10th packet, tests/reliability/make_fuzz_replay_seeds.py)
/// reach the estimator and the map within 80 kB. Every other key keeps its default.
lins::Config small_config(bool mapping) {
  return lins::load_config_from_string(
      "", "fuzz_replay",
      {"lidar.max_columns=2048", "lidar.scan_pool_size=4", "estimator.max_scan_points=8192",
       "estimator.init.window_s=0.1", "estimator.imu_buffer=1024",
       std::string("mapping.enabled=") + (mapping ? "true" : "false")});
}

const lins::Config& fuzz_config(bool mapping) {
  static const lins::Config with_map = small_config(true);
  static const lins::Config without_map = small_config(false);
  return mapping ? with_map : without_map;
}

const fs::path& scratch_dir() {
  // /dev/shm when present: the inputs and outputs are rewritten for every input. Removed at exit.
  static const fs::path dir = [] {
    const fs::path base = ::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    fs::path d = base / ("lins_fuzz_replay_" + std::to_string(::getpid()));
    fs::create_directories(d / "out");
    return d;
  }();
  return dir;
}

bool write_file(const fs::path& path, const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return false;
  const bool ok = std::fwrite(data, 1, size, f) == size;
  return std::fclose(f) == 0 && ok;
}

void remove_scratch_dir() {
  std::error_code ec;
  fs::remove_all(scratch_dir(), ec);
}

/// Once: logs off (a replay logs its summary), the scratch directory made and removed at exit
/// (registered after it is constructed, so the handler runs before its destructor).
bool set_up() {
  spdlog::set_level(spdlog::level::off);
  lins::io::io_logger().set_level(spdlog::level::off);
  (void)scratch_dir();
  std::atexit(remove_scratch_dir);
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool ready = set_up();
  (void)ready;
  if (size < 4) return 0;
  const std::size_t declared = static_cast<std::size_t>(data[0]) | (std::size_t{data[1]} << 8) |
                               (std::size_t{data[2]} << 16) | (std::size_t{data[3] & 0x7FU} << 24);
  const bool mapping = (data[3] & 0x80U) == 0;
  const std::size_t pcap_size = std::min(declared, size - 4);
  const fs::path& dir = scratch_dir();
  lins::app::CliOptions o;
  o.command = lins::app::Command::kReplay;
  o.lidar = dir / "lidar.pcap";
  o.imu = dir / "imu.log";
  o.out_dir = dir / "out";
  o.deterministic = true;
  o.progress = false;
  if (!write_file(o.lidar, data + 4, pcap_size) ||
      !write_file(o.imu, data + 4 + pcap_size, size - 4 - pcap_size)) {
    return 0;
  }
  std::error_code ec;
  fs::remove(o.out_dir / "stats.json", ec);
  int rc = 1;
  try {
    rc = lins::app::run_replay(o, fuzz_config(mapping));
  } catch (const std::exception&) {
    rc = 1;  // main(): "linsd: <what>" and exit 1 (a clear error, e.g. not a pcap)
  }
  if (rc != 0 && rc != 1) std::abort();
  if (rc == 0 && !fs::exists(o.out_dir / "stats.json")) std::abort();  // success wrote nothing
  return 0;
}
