# lins-decode: decoded lidar points / IMU samples from captures and serial logs.
if(TARGET lins_velodyne AND TARGET lins_robosense AND TARGET lins_xsens AND TARGET lins_core)
  add_executable(lins-decode main.cpp format.cpp lidar_packets.cpp lidar_decode.cpp imu_decode.cpp)
  target_link_libraries(lins-decode PRIVATE lins_frontend Boost::program_options)
  install(TARGETS lins-decode RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
else()
  message(STATUS "lins-decode: a driver or lins_core is missing; not built")
endif()
