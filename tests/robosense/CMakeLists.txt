# RoboSense RS-16: unit tests (through the encoder), decode benchmark and libFuzzer target.
if(LINS_BUILD_TESTS)
  lins_add_gtest(robosense_test
    SOURCES rs16_time_test.cpp rs16_difop_test.cpp rs16_msop_test.cpp rs16_msop_input_test.cpp
            rs16_decoder_test.cpp
    LIBS lins_robosense lins_alloc_counter)
endif()

lins_add_benchmark(robosense_bench
  SOURCES rs16_bench.cpp
  LIBS lins_robosense)

# Built only with LINS_BUILD_FUZZERS=ON (clang): every library is then compiled with coverage
# instrumentation (root CMakeLists), so linking lins_robosense is enough.
lins_add_fuzzer(fuzz_rs16 SOURCES fuzz_rs16.cpp LIBS lins_robosense)
