# lins-sim: synthetic lidar + IMU data with ground truth (scenes, ray casting, trajectory, IMU,
# sensor encoders and file writers) as the static library lins_sim, plus the lins-sim program.
add_library(lins_sim STATIC
  random.cpp
  planar_path.cpp
  wave_field.cpp
  speed_profile.cpp
  trajectory.cpp
  primitives.cpp
  scene.cpp
  scene_catalog.cpp
  scene_sites_urban.cpp
  scene_sites_open.cpp
  scene_parts.cpp
  scene_layouts.cpp
  scene_sites_built.cpp
  scene_sites_carpark.cpp
  scene_sites_terrain.cpp
  sim_world.cpp
  imu_errors.cpp
  imu_model.cpp
  lidar_spec.cpp
  lidar_scanner.cpp
  lidar_packets.cpp
  lidar_stream.cpp
  imu_stream.cpp
  faults.cpp
  json_writer.cpp
  simulator.cpp
  metadata.cpp
  file_sink.cpp
  mti_emulator.cpp
  live_sink.cpp)
target_link_libraries(lins_sim PUBLIC lins_options lins_common lins_trajectory lins_core Eigen3::Eigen)
# The drivers' own encoders write the packets; the io layer writes pcap and xlog files.
target_link_libraries(lins_sim PUBLIC lins_velodyne lins_robosense lins_xsens lins_io)

add_executable(lins-sim main.cpp)
target_link_libraries(lins-sim PRIVATE lins_sim Boost::program_options)
install(TARGETS lins-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
