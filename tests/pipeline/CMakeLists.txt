# Pipeline tests: rings, pools, pose stream, publisher, linsd CLI.
set(LINS_NODE_MODULES "/opt/lins-node/node_modules" CACHE PATH
    "node_modules holding node-mavlink (independent MAVLink decoder for pipeline_test)")

# The lock-free parts on their own, so the ThreadSanitizer stage builds only lins_pipeline.
lins_add_gtest(pipeline_ring_test SOURCES spsc_ring_test.cpp object_pool_test.cpp LIBS lins_pipeline)

set(pipeline_test_sources
  pose_message_test.cpp
  mavlink_test.cpp
  publisher_test.cpp
  stream_links_test.cpp
  sd_notify_test.cpp
  latency_histogram_test.cpp
  linsd_cli_test.cpp
)
if(LINS_BUILD_TESTS)
  lins_add_gtest(pipeline_test SOURCES ${pipeline_test_sources} LIBS lins_pipeline)
  target_compile_definitions(pipeline_test PRIVATE
    LINS_NODE_MODULES="${LINS_NODE_MODULES}"
    LINS_MAVLINK_DECODER="${CMAKE_CURRENT_SOURCE_DIR}/mavlink_decode.cjs"
    LINS_PIPELINE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  target_compile_definitions(pipeline_test PRIVATE LINSD_EXE="$<TARGET_FILE:linsd>")
  add_dependencies(pipeline_test linsd)
endif()

lins_add_benchmark(pipeline_bench SOURCES pipeline_bench.cpp LIBS lins_pipeline lins_app)

# The whole daemon's threaded pipeline in-process with a counting operator new (issue 6).
lins_add_gtest(daemon_alloc_test SOURCES daemon_alloc_test.cpp LIBS lins_app lins_alloc_counter)
lins_add_gtest(estimate_fuser_test SOURCES estimate_fuser_test.cpp LIBS lins_app)
lins_add_gtest(output_streams_test SOURCES output_streams_test.cpp LIBS lins_app)
target_compile_definitions(daemon_alloc_test PRIVATE
  LINS_SIM_EXE="$<TARGET_FILE:lins-sim>"
  LINS_DAEMON_TEST_WORK="${CMAKE_CURRENT_BINARY_DIR}/daemon_work")
add_dependencies(daemon_alloc_test lins-sim)

lins_add_fuzzer(fuzz_pose_protocol SOURCES fuzz_pose_protocol.cpp LIBS lins_pipeline)
