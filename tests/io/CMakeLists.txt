lins_add_gtest(io_test
  SOURCES pcap_source_test.cpp real_capture_test.cpp serial_log_test.cpp
  LIBS lins_io)
