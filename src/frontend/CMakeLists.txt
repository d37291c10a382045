# lins_frontend: the sensor front ends below the app (datagram -> Scan, serial bytes ->
# ImuSample) and the one lidar-driver interface shared by linsd, lins-decode and lins-record.
add_library(lins_frontend STATIC
  lidar_driver.cpp
  lidar_front_end.cpp
  imu_front_end.cpp
)
target_link_libraries(lins_frontend PUBLIC lins_core lins_io lins_velodyne lins_robosense lins_xsens)
