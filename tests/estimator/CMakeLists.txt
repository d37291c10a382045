# Estimator (LIO) tests and benchmark.
add_library(lins_estimator_test_support STATIC synthetic_world.cpp lio_harness.cpp)
target_link_libraries(lins_estimator_test_support PUBLIC lins_estimator lins_options)

lins_add_gtest(estimator_test
  SOURCES jacobian_test.cpp propagation_test.cpp feature_test.cpp lio_test.cpp
          config_params_test.cpp published_covariance_test.cpp
  LIBS lins_estimator lins_estimator_test_support lins_alloc_counter lins_core)

lins_add_benchmark(estimator_bench
  SOURCES estimator_bench.cpp
  LIBS lins_estimator lins_estimator_test_support)

# Drift on the project simulator's scenes (in-process).
add_executable(estimator_sim_drift sim_drift.cpp)
target_link_libraries(estimator_sim_drift PRIVATE lins_estimator lins_estimator_test_support lins_sim)
