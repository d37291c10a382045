// Prints an EvalResult for people and writes it as JSON for scripts.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>

#include "tools/lins-eval/metrics.hpp"

namespace lins::eval {

void print_report(std::ostream& out, const EvalResult& r);
[[nodiscard]] std::string to_json(const EvalResult& r);
void write_json(const std::filesystem::path& path, const EvalResult& r);

}  // namespace lins::eval
