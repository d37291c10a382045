// An output file written under a temporary name in the same directory and renamed over its
// final name only when the whole run succeeded: a failed or interrupted run never leaves a
// truncated file behind, and never deletes, empties or replaces an earlier run's file. Every
// write is checked; finish() flushes and fsyncs and throws naming the file on any error (a full
// disk); commit() renames. Not committed, the temporary file is removed by the destructor.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>

namespace lins::app {

/// `path` with ".tmp" appended: where an output is written before commit.
[[nodiscard]] std::filesystem::path staging_path(const std::filesystem::path& path);

/// Renames `staged` over `path` and fsyncs the directory; throws std::runtime_error naming
/// `path` on failure.
void commit_staged(const std::filesystem::path& staged, const std::filesystem::path& path);

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path);  ///< throws std::runtime_error naming it
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Buffered write; the first failure (errno) is kept and reported by finish().
  void write(const char* data, std::size_t n) noexcept;
  /// Flush, fsync, close; throws std::runtime_error "writing PATH: REASON" on any error.
  void finish();
  /// finish() (when not yet done), then the rename over the final name.
  void commit();
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

 private:
  std::filesystem::path path_;
  std::filesystem::path staged_;
  std::FILE* file_ = nullptr;
  int error_ = 0;  ///< errno of the first failed write, 0 = none
  bool finished_ = false;
  bool committed_ = false;
};

}  // namespace lins::app
