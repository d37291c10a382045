// .xlog: the project's timestamped serial log (docs/xlog-format.md). Each record is one
// chunk of serial bytes as read from the port, with the receive time taken right after
// the read, so replay sees exactly the byte stream and timing the daemon saw.
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "lins/io/source.hpp"

namespace lins::io {

inline constexpr std::array<std::uint8_t, 8> kXlogMagic = {'L', 'I', 'N', 'S', 'X', 'L', 'O', 'G'};
inline constexpr std::uint16_t kXlogVersion = 1;
inline constexpr std::size_t kXlogFileHeaderSize = 16;
inline constexpr std::size_t kXlogRecordHeaderSize = 12;
inline constexpr std::uint32_t kXlogMaxRecord = 1U << 20;  ///< larger lengths mean corruption

class XlogWriter {
 public:
  /// Creates (truncates) `path` and writes the header; throws std::runtime_error naming it.
  explicit XlogWriter(const std::filesystem::path& path);
  ~XlogWriter();
  XlogWriter(const XlogWriter&) = delete;
  XlogWriter& operator=(const XlogWriter&) = delete;

  /// Appends one record; returns false (and counts) on a write error or an oversize chunk.
  bool write(TimeNs receive_time, ByteSpan bytes);
  void flush();
  [[nodiscard]] std::uint64_t records() const noexcept { return records_; }
  [[nodiscard]] std::uint64_t write_errors() const noexcept { return write_errors_; }

 private:
  std::FILE* file_ = nullptr;
  std::uint64_t records_ = 0;
  std::uint64_t write_errors_ = 0;
};

/// Replays an .xlog as kSerialBytes records with their receive times.
class XlogSource final : public Source {
 public:
  /// Throws std::runtime_error naming the file when it is missing or not an .xlog.
  explicit XlogSource(std::filesystem::path path);
  /// Takes `file` (owned from now on), already read past the 8-byte magic: the input is opened
  /// once and never seeks, so a FIFO or pipe works (open_serial_log).
  XlogSource(std::filesystem::path path, std::FILE* file_after_magic);
  ~XlogSource() override;
  XlogSource(const XlogSource&) = delete;
  XlogSource& operator=(const XlogSource&) = delete;

  /// Never waits. A cut-off last record is a warning (naming the byte offset) and
  /// kEndOfStream; an impossible record length is kError once, then kEndOfStream.
  ReadStatus read(SourceRecord& out, std::chrono::milliseconds timeout) override;
  [[nodiscard]] std::string_view name() const override { return name_; }
  [[nodiscard]] const SourceStats& stats() const override { return stats_; }
  [[nodiscard]] std::optional<std::uint64_t> truncated_tail_offset() const noexcept {
    return truncated_tail_offset_;
  }

 private:
  ReadStatus cut_off(std::uint64_t offset, std::size_t got, std::size_t wanted);
  void read_header(std::size_t magic_bytes_read);

  std::filesystem::path path_;
  std::string name_;
  std::FILE* file_ = nullptr;
  std::uint64_t offset_ = kXlogFileHeaderSize;
  std::vector<std::uint8_t> buffer_;
  bool done_ = false;
  std::optional<std::uint64_t> truncated_tail_offset_;
  SourceStats stats_;
};

/// True when `path` starts with the .xlog magic (false for missing or short files).
[[nodiscard]] bool is_xlog_file(const std::filesystem::path& path);

}  // namespace lins::io
