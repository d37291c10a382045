# lins-decode: decoded lidar points / IMU samples from captures and serial logs.
add_executable(lins-decode main.cpp format.cpp lidar_packets.cpp lidar_decode.cpp imu_decode.cpp)
target_link_libraries(lins-decode PRIVATE lins_frontend Boost::program_options)
install(TARGETS lins-decode RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
