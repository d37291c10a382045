# RoboSense RS-LiDAR-16: MSOP/DIFOP decoding, calibration and the test/simulator encoder.
add_library(lins_robosense STATIC
  rs16_time.cpp
  rs16_difop.cpp
  rs16_calibration.cpp
  rs16_msop.cpp
  rs16_encoder.cpp
  rs16_decoder.cpp)
target_link_libraries(lins_robosense PUBLIC lins_common)
