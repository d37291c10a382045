#include "replay_sources.hpp"

#include <unistd.h>

#include <cstdio>

#include "lins/io/pcap_source.hpp"
#include "lins/io/udp_source.hpp"

namespace lins::app {

bool HeldSource::peek() {
  if (held_) return true;
  if (ended_) return false;
  for (;;) {
    io::SourceRecord r;
    const io::ReadStatus st = src_->read(r, std::chrono::milliseconds(0));
    if (st == io::ReadStatus::kOk) {
      data_.assign(r.data.begin(), r.data.end());
      rec_ = r;
      rec_.data = ByteSpan(data_);
      held_ = true;
      return true;
    }
    if (st == io::ReadStatus::kTimeout) continue;
    ended_ = true;
    failed_ = st == io::ReadStatus::kError;
    return false;
  }
}

io::ReadStatus HeldSource::read(io::SourceRecord& out, std::chrono::milliseconds /*timeout*/) {
  if (!peek()) {
    if (failed_ && !error_reported_) {
      error_reported_ = true;
      return io::ReadStatus::kError;
    }
    return io::ReadStatus::kEndOfStream;
  }
  out = rec_;  // rec_.data points into data_: valid until the next read, as Source promises
  consume();
  return io::ReadStatus::kOk;
}

std::unique_ptr<io::Source> open_lidar_capture(const std::filesystem::path& path,
                                               const LidarConfig& lidar) {
  io::PcapFilter filter;
  filter.dst_ports = {lidar.port, lidar.aux_port};
  if (!lidar.sensor_address.empty()) filter.src_ip = io::parse_ipv4(lidar.sensor_address);
  return std::make_unique<io::PcapSource>(path, filter);
}

ProgressLine::ProgressLine(bool enabled) : enabled_(enabled && ::isatty(STDERR_FILENO) == 1) {}

void ProgressLine::update(TimeNs data_time, std::uint64_t scans) {
  if (!enabled_) return;
  if (first_ == 0) first_ = data_time;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(200)) return;
  last_ = now;
  const double data_s = to_seconds(data_time - first_);
  const double wall_s = std::chrono::duration<double>(now - start_).count();
  std::fprintf(stderr, "\r[replay] %8.2f s of data  %6.2fx real time  %6llu scans ", data_s,
               wall_s > 0 ? data_s / wall_s : 0.0, static_cast<unsigned long long>(scans));
  printed_ = true;
}

void ProgressLine::finish() {
  if (printed_) std::fprintf(stderr, "\n");
}

}  // namespace lins::app
