# reliability_test: end-to-end fault-injection tests (issue #7). They drive the built tools
# (lins-sim -> linsd replay -> lins-eval / lins-decode) and assert measured outcomes.
lins_add_gtest(reliability_test
  SOURCES
    reliability_support.cpp
    pcap_edit.cpp
    mtb_edit.cpp
    lidar_faults_test.cpp
    imu_faults_test.cpp
    blackout_test.cpp
    time_faults_test.cpp
    estimator_faults_test.cpp
    bad_input_test.cpp
    determinism_test.cpp
    input_sanity_test.cpp
    stream_integrity_test.cpp
    pose_consistency.cpp
    daemon_process.cpp
    signals_test.cpp
    config_files_test.cpp
    files_test.cpp
    pcap_integrity_test.cpp
    clock_steps_test.cpp
    silence_test.cpp
    counters_test.cpp
    mapping_switch_test.cpp
    live_loss_test.cpp
    fake_imu.cpp
  LIBS lins_io lins_velodyne lins_xsens lins_pipeline lins_sim lins_trajectory util)
target_compile_definitions(reliability_test PRIVATE
  LINS_SIM_EXE="$<TARGET_FILE:lins-sim>"
  LINS_EVAL_EXE="$<TARGET_FILE:lins-eval>"
  LINSD_EXE="$<TARGET_FILE:linsd>"
  LINS_DECODE_EXE="$<TARGET_FILE:lins-decode>"
  LINS_RELIABILITY_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work")
add_dependencies(reliability_test lins-sim linsd lins-eval lins-decode)

# fuzz_replay (LINS_BUILD_FUZZERS=ON with clang): a pcap + IMU log pair through run_replay(), the
# function `linsd replay --deterministic` calls (lins_app). Seeds: fuzz_replay_corpus/.
lins_add_fuzzer(fuzz_replay SOURCES fuzz_replay.cpp LIBS lins_app)
