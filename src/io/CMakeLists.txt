# lins_io: every input source behind lins::io::Source (pcap, UDP, serial, .xlog, .mtb) and
# the writers used by lins-record. Only pcap_source.cpp uses libpcap.
add_library(lins_io STATIC
  log.cpp
  udp_frame.cpp
  pcap_source.cpp
  pcap_writer.cpp
  xlog.cpp
  mtb_source.cpp
  clock.cpp
  wait_readable.cpp
  udp_source.cpp
  serial_source.cpp
)
target_link_libraries(lins_io
  PUBLIC lins_common spdlog::spdlog Boost::boost Threads::Threads
  PRIVATE PkgConfig::PCAP)
target_include_directories(lins_io PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
