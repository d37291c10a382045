lins_add_gtest(mapping_test SOURCES mapping_test.cpp $<TARGET_OBJECTS:lins_alloc_counter>
               LIBS lins_mapping)
lins_add_benchmark(mapping_bench SOURCES mapping_bench.cpp LIBS lins_mapping)
