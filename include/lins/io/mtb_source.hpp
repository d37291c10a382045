// MtbSource: a raw Xbus log (.mtb from MT Manager, or any raw serial capture) replayed as
// kSerialBytes chunks. Such a file has no receive times: records carry receive_time = 0,
// and the IMU clock must then come from the device's own UtcTime / SampleTimeFine.
#pragma once

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "lins/io/source.hpp"

namespace lins::io {

class MtbSource final : public Source {
 public:
  static constexpr std::size_t kDefaultChunk = 4096;

  /// Throws std::runtime_error naming the file when it cannot be opened.
  explicit MtbSource(std::filesystem::path path, std::size_t chunk_bytes = kDefaultChunk);
  /// Takes `file` (owned from now on) after `prefix` was read from it (delivered first): the
  /// input is opened once, so a FIFO or pipe works (open_serial_log).
  MtbSource(std::filesystem::path path, std::FILE* file, ByteSpan prefix);
  ~MtbSource() override;
  MtbSource(const MtbSource&) = delete;
  MtbSource& operator=(const MtbSource&) = delete;

  ReadStatus read(SourceRecord& out, std::chrono::milliseconds timeout) override;
  [[nodiscard]] std::string_view name() const override { return name_; }
  [[nodiscard]] const SourceStats& stats() const override { return stats_; }

 private:
  std::filesystem::path path_;
  std::string name_;
  std::FILE* file_ = nullptr;
  std::vector<std::uint8_t> buffer_;
  std::size_t prefix_bytes_ = 0;  ///< bytes at the start of buffer_ still to deliver
  bool done_ = false;
  SourceStats stats_;
};

/// Opens a serial log for replay, once (a FIFO or pipe works): an XlogSource when the file
/// starts with the .xlog magic, else an MtbSource (raw bytes). Throws std::runtime_error
/// naming the file.
[[nodiscard]] std::unique_ptr<Source> open_serial_log(const std::filesystem::path& path);

}  // namespace lins::io
