#include "check_config.hpp"

#include <ostream>

#include "lins/core/config_loader.hpp"
#include "memory_budget.hpp"
#include "lins/pipeline/pose_publisher.hpp"
#include "lins/pipeline/udp_endpoint.hpp"

namespace lins::app {

Config load_checked_config(const std::filesystem::path& file,
                           const std::vector<std::string>& set_overrides) {
  Config c = load_config(file, set_overrides);
  try {
    (void)pipeline::parse_pose_format(c.output.format);
    std::string host;
    std::uint16_t port = 0;
    pipeline::split_host_port(c.output.destination, host, port);
  } catch (const std::exception& e) {
    throw ConfigError(file.string(), "output", 0, 0, e.what());
  }
  check_memory_budget(c, file.string());
  return c;
}

int check_config(const std::filesystem::path& file, const std::vector<std::string>& set_overrides,
                 std::ostream& out, std::ostream& err) {
  try {
    const Config c = load_checked_config(file, set_overrides);
    out << "# effective configuration of " << file.string() << "\n" << dump_config(c);
    if (!dump_config(c).empty() && dump_config(c).back() != '\n') out << '\n';
    return 0;
  } catch (const std::exception& e) {
    err << "linsd: invalid configuration: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace lins::app
