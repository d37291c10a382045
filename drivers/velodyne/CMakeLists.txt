# Velodyne VLP-16 / Puck Hi-Res: timing, calibration, pure packet decoders and a test encoder.
add_library(lins_velodyne STATIC
  nmea.cpp
  vlp16_calibration.cpp
  vlp16_decoder.cpp
  vlp16_encoder.cpp
  vlp16_position.cpp
)
target_link_libraries(lins_velodyne PUBLIC lins_common)
