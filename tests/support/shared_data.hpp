// Locates real captures in ../shared/data; tests skip visibly when the folder is absent.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace lins::test {

/// The shared/ folder: $LINS_SHARED_DIR if set, else the one configured at build time.
std::filesystem::path shared_dir();

/// Full path of shared/data/<relative>, or nullopt when that file does not exist.
std::optional<std::filesystem::path> shared_data_file(const std::string& relative);

/// Reads a whole file (throws std::runtime_error naming the file on failure).
std::string read_file(const std::filesystem::path& path);

}  // namespace lins::test

/// Skips the current GoogleTest with a visible message when a shared capture is absent.
#define LINS_REQUIRE_SHARED_FILE(var, relative)                                        \
  const auto var##_opt = ::lins::test::shared_data_file(relative);                     \
  if (!var##_opt) {                                                                    \
    GTEST_SKIP() << "shared capture absent: " << (::lins::test::shared_dir() / "data" / \
                                                  (relative)).string();                \
  }                                                                                    \
  const std::filesystem::path& var = *var##_opt
