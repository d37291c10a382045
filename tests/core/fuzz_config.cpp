// libFuzzer target over the YAML configuration loader. Input: a YAML document, optionally
// followed by lines "--set key=value" after a line "--". Properties: only ConfigError escapes;
// a configuration that loads dumps to YAML that loads back to an equal configuration.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "lins/core/config_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::string_view document = input;
  std::vector<std::string> overrides;
  if (const auto sep = input.find("\n--\n"); sep != std::string_view::npos) {
    document = input.substr(0, sep);
    std::string_view rest = input.substr(sep + 4);
    while (!rest.empty()) {
      const auto nl = rest.find('\n');
      overrides.emplace_back(rest.substr(0, nl));
      rest = nl == std::string_view::npos ? std::string_view{} : rest.substr(nl + 1);
    }
  }
  lins::Config config;
  try {
    config = lins::load_config_from_string(document, "fuzz.yaml", overrides);
  } catch (const lins::ConfigError&) {
    return 0;  // rejected with a message: fine
  }
  const std::string dumped = lins::dump_config(config);
  if (lins::load_config_from_string(dumped, "dump") != config) {
    std::abort();  // dump_config must round-trip whatever the loader accepts
  }
  return 0;
}
