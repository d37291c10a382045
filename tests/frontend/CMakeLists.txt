# Sensor front ends: the lidar-driver interface, LidarFrontEnd and ImuFrontEnd.
lins_add_gtest(frontend_test
  SOURCES front_end_test.cpp
  LIBS lins_frontend)
