# lins_pipeline: the wiring pieces (rings, pools), the pose stream (linsd protocol, MAVLink),
# the UDP publisher and the output predictor. No stage logic lives here.
add_library(lins_pipeline STATIC
  crc.cpp
  futex_wait.cpp
  mavlink_odometry.cpp
  pose_message.cpp
  pose_publisher.cpp
  udp_endpoint.cpp
)
target_link_libraries(lins_pipeline PUBLIC lins_common Threads::Threads)
