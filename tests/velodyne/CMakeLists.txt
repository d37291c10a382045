# Velodyne driver tests, benchmark and fuzzer.
if(LINS_BUILD_TESTS OR LINS_BUILD_BENCHMARKS)
  # Test-only capture reading (libpcap directly; the daemon uses lins::io::PcapSource).
  add_library(lins_velodyne_test_capture STATIC udp_capture.cpp vlp16_capture_util.cpp)
  target_link_libraries(lins_velodyne_test_capture PUBLIC lins_options lins_common lins_test_support
                                                          PkgConfig::PCAP)
endif()

if(LINS_BUILD_TESTS)
  lins_add_gtest(velodyne_test
    SOURCES
      vlp16_timing_test.cpp
      vlp16_decoder_test.cpp
      vlp16_bad_input_test.cpp
      vlp16_position_test.cpp
      vlp16_capture_test.cpp
      vlp16_reference_test.cpp
      vlp16_alloc_test.cpp
    LIBS lins_velodyne lins_velodyne_test_capture lins_alloc_counter yaml-cpp)
endif()

lins_add_benchmark(velodyne_bench
  SOURCES vlp16_bench.cpp
  LIBS lins_velodyne lins_velodyne_test_capture)

# Built only with LINS_BUILD_FUZZERS=ON (clang); every library is then coverage-instrumented.
lins_add_fuzzer(fuzz_vlp16 SOURCES fuzz_vlp16.cpp LIBS lins_velodyne)
