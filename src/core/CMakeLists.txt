# lins_core: configuration (YAML schema + loader), sensor clocks and scan assembly. No I/O
# beyond reading the configuration file.
add_library(lins_core STATIC
  config_schema.cpp
  config_keys.cpp
  config_loader.cpp
  clock_offset_estimator.cpp
  lidar_clock.cpp
  lidar_stream_integrity.cpp
  imu_clock.cpp
  scan_assembler.cpp
)
target_link_libraries(lins_core PUBLIC lins_common yaml-cpp spdlog::spdlog)
