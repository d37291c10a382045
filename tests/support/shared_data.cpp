#include "tests/support/shared_data.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace lins::test {

std::filesystem::path shared_dir() {
  if (const char* env = std::getenv("LINS_SHARED_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  return LINS_SHARED_DIR;
}

std::optional<std::filesystem::path> shared_data_file(const std::string& relative) {
  auto p = shared_dir() / "data" / relative;
  std::error_code ec;
  if (std::filesystem::is_regular_file(p, ec)) {
    return p;
  }
  return std::nullopt;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::runtime_error("cannot open " + path.string());
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace lins::test
