# End-to-end: lins-sim -> linsd replay -> lins-eval on the five scenes (issues 4 and 5), loop
# closure, the IMU-rate stream, and the committed change-indication trajectory.
lins_add_gtest(e2e_test SOURCES e2e_test.cpp LIBS lins_options lins_trajectory Eigen3::Eigen)
target_compile_definitions(e2e_test PRIVATE
  LINS_SIM_EXE="$<TARGET_FILE:lins-sim>" LINSD_EXE="$<TARGET_FILE:linsd>"
  LINS_EVAL_EXE="$<TARGET_FILE:lins-eval>"
  LINS_E2E_WORK="${CMAKE_CURRENT_BINARY_DIR}/work"
  LINS_E2E_SOURCE="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(e2e_test lins-sim linsd lins-eval)

# Live (issue 6): lins-sim --live -> linsd run (UDP + pseudo-terminal, device configured) ->
# lins-listen; compared with the deterministic replay of what was sent. About 35 s.
lins_add_gtest(live_test SOURCES live_test.cpp LIBS lins_options lins_sim lins_xsens lins_trajectory)
target_compile_definitions(live_test PRIVATE
  LINS_SIM_EXE="$<TARGET_FILE:lins-sim>" LINSD_EXE="$<TARGET_FILE:linsd>"
  LINS_LISTEN_EXE="$<TARGET_FILE:lins-listen>"
  LINS_E2E_WORK="${CMAKE_CURRENT_BINARY_DIR}/work")
add_dependencies(live_test lins-sim linsd lins-listen)
