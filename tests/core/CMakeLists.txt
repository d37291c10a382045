# core: configuration loader, sensor clocks, scan assembly.
lins_add_gtest(core_test
  SOURCES config_loader_test.cpp config_override_test.cpp clock_offset_estimator_test.cpp
          lidar_clock_test.cpp imu_clock_test.cpp scan_assembler_test.cpp
          lidar_stream_integrity_test.cpp config_docs_test.cpp
  LIBS lins_core lins_alloc_counter)
target_compile_definitions(core_test PRIVATE LINS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

lins_add_benchmark(core_bench SOURCES core_bench.cpp LIBS lins_core)

lins_add_fuzzer(fuzz_config SOURCES fuzz_config.cpp LIBS lins_core)
