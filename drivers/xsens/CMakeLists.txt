# Xsens MTi: Xbus framing, MTData2 decoding, device messages and the configuration state machine.
add_library(lins_xsens STATIC
  utc_time.cpp
  xbus_writer.cpp
  xbus_framer.cpp
  earth_frames.cpp
  mtdata2_decoder.cpp
  gnss_pvt.cpp
  imu_sample_extractor.cpp
  xbus_messages.cpp
  xsens_device_configurator.cpp
)
target_link_libraries(lins_xsens PUBLIC lins_common)
