lins_add_gtest(fusion_test SOURCES fusion_test.cpp $<TARGET_OBJECTS:lins_alloc_counter> LIBS lins_fusion)
