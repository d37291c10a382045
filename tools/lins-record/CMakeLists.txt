# lins-record: live lidar UDP to pcap and IMU serial to .xlog.
add_executable(lins-record main.cpp recorder.cpp)
target_link_libraries(lins-record PRIVATE lins_frontend Boost::program_options Threads::Threads)
install(TARGETS lins-record RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
