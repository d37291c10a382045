# Sensor drivers: framers and pure decode functions, no I/O (one library per sensor family).
add_subdirectory(velodyne)
add_subdirectory(robosense)
add_subdirectory(xsens)

add_library(lins_drivers INTERFACE)
target_link_libraries(lins_drivers INTERFACE lins_velodyne lins_robosense lins_xsens)
