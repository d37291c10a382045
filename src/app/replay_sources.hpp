// Replay inputs: the pcap and serial-log sources opened from the command line, with the held
// "next record" each needs for a timestamp-ordered merge, and a progress line for a TTY.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "lins/core/config.hpp"
#include "lins/io/source.hpp"

namespace lins::app {

/// A source plus a copy of its next record (so it can be compared before it is consumed).
/// It is a Source itself (the held record first), so an input opened once can be peeked at
/// (the first lidar time anchors a raw .mtb log) and then handed on: FIFOs and pipes work.
class HeldSource final : public io::Source {
 public:
  explicit HeldSource(std::unique_ptr<io::Source> src) : src_(std::move(src)) {}
  /// Loads the next record if none is held; false at the end of the stream or after an error.
  bool peek();
  [[nodiscard]] const io::SourceRecord& record() const noexcept { return rec_; }
  void consume() noexcept { held_ = false; }
  [[nodiscard]] io::Source& source() noexcept { return *src_; }
  /// True once the source reported a read error (a corrupt record): the input did not end
  /// cleanly, so the replay must fail instead of using half of it.
  [[nodiscard]] bool failed() const noexcept { return failed_; }

  /// The held record (if any), then the source's; kError once after a read error.
  io::ReadStatus read(io::SourceRecord& out, std::chrono::milliseconds timeout) override;
  [[nodiscard]] std::string_view name() const override { return src_->name(); }
  [[nodiscard]] const io::SourceStats& stats() const override { return src_->stats(); }

 private:
  std::unique_ptr<io::Source> src_;
  io::SourceRecord rec_;
  std::vector<std::uint8_t> data_;
  bool held_ = false;
  bool ended_ = false;
  bool failed_ = false;
  bool error_reported_ = false;
};

[[nodiscard]] std::unique_ptr<io::Source> open_lidar_capture(const std::filesystem::path& path,
                                                             const LidarConfig& lidar);

/// "\r[replay] 12.3 s of data, 8.1x real time, 123 scans" at most 5 times a second (TTY only).
class ProgressLine {
 public:
  explicit ProgressLine(bool enabled);
  void update(TimeNs data_time, std::uint64_t scans);
  void finish();

 private:
  bool enabled_;
  TimeNs first_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_{};
  bool printed_ = false;
};

}  // namespace lins::app
