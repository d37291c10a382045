// Line-by-line reading for the strict readers, with errors that name the file and line.
#pragma once

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace lins::trajectory::detail {

/// "PATH:LINE: WHAT".
inline std::runtime_error line_error(const std::filesystem::path& path, int lineno,
                                     const std::string& what) {
  return std::runtime_error(path.string() + ":" + std::to_string(lineno) + ": " + what);
}

/// Calls fn(line, lineno) for every line of `path` (lineno from 1); throws std::runtime_error
/// "cannot open KIND 'PATH'" when the file cannot be read.
template <class Fn>
void for_each_line(const std::filesystem::path& path, const char* kind, Fn&& fn) {
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error(std::string("cannot open ") + kind + " '" + path.string() + "'");
  std::string line;
  for (int lineno = 1; std::getline(in, line); ++lineno) fn(line, lineno);
}

}  // namespace lins::trajectory::detail
