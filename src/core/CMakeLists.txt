# lins_core: configuration (YAML schema + loader), sensor clocks and scan assembly. No I/O
# beyond reading the configuration file.
add_library(lins_core STATIC
  config_schema.cpp
  config_keys.cpp
  config_loader.cpp
)
target_link_libraries(lins_core PUBLIC lins_common yaml-cpp spdlog::spdlog)
