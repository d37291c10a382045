#include "lins/io/mtb_source.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "lins/io/log.hpp"
#include "lins/io/xlog.hpp"

namespace lins::io {

MtbSource::MtbSource(std::filesystem::path path, std::size_t chunk_bytes)
    : path_(std::move(path)),
      name_("mtb:" + path_.string()),
      buffer_(std::max<std::size_t>(chunk_bytes, 1)) {
  file_ = std::fopen(path_.c_str(), "rb");
  if (file_ == nullptr) {
    throw std::runtime_error("serial log " + path_.string() +
                             ": cannot open: " + std::strerror(errno));
  }
}

MtbSource::MtbSource(std::filesystem::path path, std::FILE* file, ByteSpan prefix)
    : path_(std::move(path)),
      name_("mtb:" + path_.string()),
      file_(file),
      buffer_(std::max<std::size_t>(kDefaultChunk, prefix.size())),
      prefix_bytes_(prefix.size()) {
  std::copy(prefix.begin(), prefix.end(), buffer_.begin());
}

MtbSource::~MtbSource() {
  if (file_ != nullptr) std::fclose(file_);
}

ReadStatus MtbSource::read(SourceRecord& out, std::chrono::milliseconds /*timeout*/) {
  if (done_) return ReadStatus::kEndOfStream;
  // The first chunk starts with the prefix open_serial_log read (same chunks as a plain read).
  const std::size_t prefix = std::exchange(prefix_bytes_, 0);
  const std::size_t got =
      prefix + std::fread(buffer_.data() + prefix, 1, buffer_.size() - prefix, file_);
  if (got == 0) {
    done_ = true;
    if (std::ferror(file_) != 0) {
      ++stats_.errors;
      io_logger().error("serial log {}: read error: {}", path_.string(), std::strerror(errno));
      return ReadStatus::kError;
    }
    return ReadStatus::kEndOfStream;
  }
  out = SourceRecord{};
  out.kind = SourceRecord::Kind::kSerialBytes;
  out.receive_time = 0;  // a raw log has no receive times
  out.data = ByteSpan(buffer_.data(), got);
  ++stats_.records;
  stats_.bytes += got;
  return ReadStatus::kOk;
}

std::unique_ptr<Source> open_serial_log(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) {
    throw std::runtime_error("serial log " + path.string() + ": no such file");
  }
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    throw std::runtime_error("serial log " + path.string() +
                             ": cannot open: " + std::strerror(errno));
  }
  std::array<std::uint8_t, kXlogMagic.size()> magic{};
  const std::size_t got = std::fread(magic.data(), 1, magic.size(), f);
  if (got == magic.size() && magic == kXlogMagic) return std::make_unique<XlogSource>(path, f);
  return std::make_unique<MtbSource>(path, f, ByteSpan(magic.data(), got));
}

}  // namespace lins::io
