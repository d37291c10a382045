# lins_pipeline: the wiring pieces (rings, pools), the pose stream (linsd protocol, MAVLink),
# the output streams (UDP or serial), sd_notify and real-time thread settings. No stage logic lives here.
add_library(lins_pipeline STATIC
  crc.cpp
  futex_wait.cpp
  mavlink_odometry.cpp
  pose_message.cpp
  pose_publisher.cpp
  pose_stream.cpp
  realtime.cpp
  sd_notify.cpp
  stream_sink.cpp
  udp_endpoint.cpp
)
target_link_libraries(lins_pipeline PUBLIC lins_common Eigen3::Eigen Threads::Threads)
