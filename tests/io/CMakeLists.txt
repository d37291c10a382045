lins_add_gtest(io_test
  SOURCES pcap_source_test.cpp real_capture_test.cpp serial_log_test.cpp udp_source_test.cpp serial_source_test.cpp
  LIBS lins_io)

# Throughput of the replay sources (prints packets/s, bytes/s).
lins_add_benchmark(io_bench SOURCES io_bench.cpp LIBS lins_io)

# Fuzzer (LINS_BUILD_FUZZERS=ON with clang): arbitrary bytes as a pcap file and as frames.
if(LINS_BUILD_FUZZERS AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # The io sources under test are compiled into the fuzzer so they get coverage instrumentation.
  set(io_src ${PROJECT_SOURCE_DIR}/src/io)
  lins_add_fuzzer(fuzz_pcap
    SOURCES fuzz_pcap.cpp ${io_src}/pcap_source.cpp ${io_src}/udp_frame.cpp ${io_src}/log.cpp
    LIBS lins_common PkgConfig::PCAP spdlog::spdlog)
endif()

# End-to-end checks of the tools.
lins_add_gtest(io_tools_test SOURCES tools_test.cpp LIBS lins_io lins_velodyne lins_robosense lins_xsens)
target_compile_definitions(io_tools_test PRIVATE
  LINS_DECODE_BIN="$<TARGET_FILE:lins-decode>" LINS_RECORD_BIN="$<TARGET_FILE:lins-record>")
add_dependencies(io_tools_test lins-decode lins-record)
