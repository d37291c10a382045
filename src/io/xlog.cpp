#include "lins/io/xlog.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "lins/io/log.hpp"

namespace lins::io {
namespace {

// File header offsets (docs/xlog-format.md).
constexpr std::size_t kMagicOffset = 0;
constexpr std::size_t kVersionOffset = 8;
constexpr std::size_t kHeaderSizeOffset = 10;
constexpr std::size_t kFlagsOffset = 12;
// Record header offsets.
constexpr std::size_t kTimeOffset = 0;
constexpr std::size_t kLengthOffset = 8;

std::runtime_error xlog_error(const std::filesystem::path& path, const std::string& what) {
  return std::runtime_error("xlog " + path.string() + ": " + what);
}

}  // namespace

XlogWriter::XlogWriter(const std::filesystem::path& path) {
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr)
    throw xlog_error(path, std::string("cannot create: ") + std::strerror(errno));
  std::array<std::uint8_t, kXlogFileHeaderSize> h{};
  std::copy(kXlogMagic.begin(), kXlogMagic.end(), h.begin() + kMagicOffset);
  store_le<std::uint16_t>(h, kVersionOffset, kXlogVersion);
  store_le<std::uint16_t>(h, kHeaderSizeOffset, static_cast<std::uint16_t>(kXlogFileHeaderSize));
  store_le<std::uint32_t>(h, kFlagsOffset, 0);
  if (std::fwrite(h.data(), 1, h.size(), file_) != h.size()) {
    std::fclose(file_);
    file_ = nullptr;
    throw xlog_error(path, "cannot write the file header");
  }
}

XlogWriter::~XlogWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void XlogWriter::flush() {
  std::fflush(file_);
}

bool XlogWriter::write(TimeNs receive_time, ByteSpan bytes) {
  if (bytes.size() > kXlogMaxRecord) {
    ++write_errors_;
    return false;
  }
  std::array<std::uint8_t, kXlogRecordHeaderSize> h{};
  store_le<std::int64_t>(h, kTimeOffset, receive_time);
  store_le<std::uint32_t>(h, kLengthOffset, static_cast<std::uint32_t>(bytes.size()));
  const bool ok =
      std::fwrite(h.data(), 1, h.size(), file_) == h.size() &&
      (bytes.empty() || std::fwrite(bytes.data(), 1, bytes.size(), file_) == bytes.size());
  if (!ok) {
    ++write_errors_;
    return false;
  }
  ++records_;
  return true;
}

XlogSource::XlogSource(std::filesystem::path path)
    : path_(std::move(path)), name_("xlog:" + path_.string()) {
  file_ = std::fopen(path_.c_str(), "rb");
  if (file_ == nullptr)
    throw xlog_error(path_, std::string("cannot open: ") + std::strerror(errno));
  read_header(0);
}

XlogSource::XlogSource(std::filesystem::path path, std::FILE* file_after_magic)
    : path_(std::move(path)), name_("xlog:" + path_.string()), file_(file_after_magic) {
  read_header(kXlogMagic.size());
}

void XlogSource::read_header(std::size_t magic_bytes_read) {
  std::array<std::uint8_t, kXlogFileHeaderSize> h{};
  std::copy(kXlogMagic.begin(), kXlogMagic.begin() + static_cast<std::ptrdiff_t>(magic_bytes_read),
            h.begin());
  const std::size_t got = magic_bytes_read + std::fread(h.data() + magic_bytes_read, 1,
                                                        h.size() - magic_bytes_read, file_);
  const auto close_and_throw = [&](const std::string& what) {
    std::fclose(file_);
    file_ = nullptr;
    throw xlog_error(path_, what);
  };
  if (got < h.size() || !std::equal(kXlogMagic.begin(), kXlogMagic.end(), h.begin())) {
    close_and_throw("not an .xlog file (bad magic or short header)");
  }
  const auto version = load_le<std::uint16_t>(h, kVersionOffset);
  const auto header_size = load_le<std::uint16_t>(h, kHeaderSizeOffset);
  if (version != kXlogVersion) close_and_throw("unsupported version " + std::to_string(version));
  if (header_size < kXlogFileHeaderSize) close_and_throw("bad header size");
  // A longer header (future fields) is skipped by reading it (no seek: FIFOs work).
  for (std::size_t i = kXlogFileHeaderSize; i < header_size; ++i) {
    if (std::fgetc(file_) == EOF) close_and_throw("short header");
  }
  offset_ = header_size;
}

XlogSource::~XlogSource() {
  if (file_ != nullptr) std::fclose(file_);
}

ReadStatus XlogSource::cut_off(std::uint64_t offset, std::size_t got, std::size_t wanted) {
  done_ = true;
  truncated_tail_offset_ = offset;
  ++stats_.truncated;
  io_logger().warn(
      "xlog {}: last record cut off at byte offset {} ({} of {} bytes); {} records used",
      path_.string(), offset, got, wanted, stats_.records);
  return ReadStatus::kEndOfStream;
}

ReadStatus XlogSource::read(SourceRecord& out, std::chrono::milliseconds /*timeout*/) {
  if (done_) return ReadStatus::kEndOfStream;
  std::array<std::uint8_t, kXlogRecordHeaderSize> h{};
  const std::size_t got = std::fread(h.data(), 1, h.size(), file_);
  if (got == 0) {
    done_ = true;
    return ReadStatus::kEndOfStream;
  }
  if (got < h.size()) return cut_off(offset_, got, h.size());
  const auto length = load_le<std::uint32_t>(h, kLengthOffset);
  if (length > kXlogMaxRecord) {
    done_ = true;
    ++stats_.errors;
    io_logger().error("xlog {}: corrupt record at byte offset {}: length {} exceeds {}",
                      path_.string(), offset_, length, kXlogMaxRecord);
    return ReadStatus::kError;
  }
  if (buffer_.size() < length) buffer_.resize(length);
  const std::size_t body = std::fread(buffer_.data(), 1, length, file_);
  if (body < length) return cut_off(offset_, h.size() + body, h.size() + length);
  offset_ += h.size() + length;
  out = SourceRecord{};
  out.kind = SourceRecord::Kind::kSerialBytes;
  out.receive_time = load_le<std::int64_t>(h, kTimeOffset);
  out.data = ByteSpan(buffer_.data(), length);
  ++stats_.records;
  stats_.bytes += length;
  return ReadStatus::kOk;
}

bool is_xlog_file(const std::filesystem::path& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return false;
  std::array<std::uint8_t, kXlogMagic.size()> m{};
  const bool ok = std::fread(m.data(), 1, m.size(), f) == m.size() && m == kXlogMagic;
  std::fclose(f);
  return ok;
}

}  // namespace lins::io
