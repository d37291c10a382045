# Xsens driver: unit, golden (real captures) and allocation tests; benchmark; fuzzers.
lins_add_gtest(xsens_test
  SOURCES
    xbus_writer_test.cpp
    xbus_framer_test.cpp
    mtdata2_decoder_test.cpp
    xbus_messages_test.cpp
    xsens_configurator_test.cpp
    xsens_capture_test.cpp
    xsens_serial_capture_test.cpp
    xsens_alloc_test.cpp
    imu_sample_extractor_test.cpp
  LIBS lins_xsens lins_alloc_counter)

lins_add_benchmark(xsens_bench SOURCES xsens_bench.cpp LIBS lins_xsens)

# Built only with LINS_BUILD_FUZZERS=ON (clang); every library is then coverage-instrumented.
lins_add_fuzzer(fuzz_xbus_framer SOURCES fuzz_xbus_framer.cpp LIBS lins_xsens)
lins_add_fuzzer(fuzz_mtdata2 SOURCES fuzz_mtdata2.cpp LIBS lins_xsens)
