#include "lins/io/log.hpp"

#include <spdlog/spdlog.h>

#include <memory>

namespace lins::io {

spdlog::logger& io_logger() {
  static const std::shared_ptr<spdlog::logger> logger = [] {
    if (auto existing = spdlog::get("io")) return existing;
    const auto& sinks = spdlog::default_logger()->sinks();
    auto created = std::make_shared<spdlog::logger>("io", sinks.begin(), sinks.end());
    created->set_level(spdlog::default_logger()->level());
    spdlog::register_logger(created);
    return created;
  }();
  return *logger;
}

}  // namespace lins::io
