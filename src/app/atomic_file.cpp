#include "atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace lins::app {
namespace {

std::runtime_error file_error(const std::filesystem::path& path, int err) {
  return std::runtime_error("writing " + path.string() + ": " + std::strerror(err));
}

}  // namespace

std::filesystem::path staging_path(const std::filesystem::path& path) {
  std::filesystem::path p = path;
  p += ".tmp";
  return p;
}

void commit_staged(const std::filesystem::path& staged, const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::rename(staged, path, ec);
  if (ec) throw std::runtime_error("writing " + path.string() + ": " + ec.message());
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    (void)::fsync(fd);  // the rename itself on disk (best effort: not every fs allows it)
    ::close(fd);
  }
}

AtomicFile::AtomicFile(std::filesystem::path path)
    : path_(std::move(path)), staged_(staging_path(path_)) {
  file_ = std::fopen(staged_.c_str(), "wb");
  if (file_ == nullptr) throw file_error(staged_, errno);
}

AtomicFile::~AtomicFile() {
  if (file_ != nullptr) std::fclose(file_);
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(staged_, ec);
  }
}

void AtomicFile::write(const char* data, std::size_t n) noexcept {
  if (error_ != 0 || file_ == nullptr) return;
  if (std::fwrite(data, 1, n, file_) != n) error_ = errno != 0 ? errno : EIO;
}

void AtomicFile::finish() {
  if (finished_) return;
  finished_ = true;
  if (error_ == 0 && std::fflush(file_) != 0) error_ = errno;
  if (error_ == 0 && ::fsync(::fileno(file_)) != 0) error_ = errno;
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (error_ == 0 && closed != 0) error_ = errno;
  if (error_ != 0) throw file_error(path_, error_);
}

void AtomicFile::commit() {
  finish();
  commit_staged(staged_, path_);
  committed_ = true;
}

}  // namespace lins::app
