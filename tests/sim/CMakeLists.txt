lins_add_gtest(sim_test
  SOURCES sim_trajectory_test.cpp sim_scene_test.cpp sim_decode_test.cpp sim_faults_test.cpp
          sim_config_test.cpp sim_cli_test.cpp sim_setup_test.cpp sim_imu_errors_test.cpp
          sim_recording_sink.cpp sim_scene_class_test.cpp sim_class_motion_test.cpp
          sim_scene_probe.cpp
  LIBS lins_sim lins_eval lins_core)
target_compile_definitions(sim_test PRIVATE LINS_SIM_EXE="$<TARGET_FILE:lins-sim>")
add_dependencies(sim_test lins-sim)
lins_add_benchmark(sim_bench SOURCES sim_bench.cpp LIBS lins_sim)
