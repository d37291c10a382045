# lins-eval: trajectory scoring (drift %, ATE, KITTI RPE) as the library lins_eval + the program.
add_library(lins_eval STATIC alignment.cpp metrics.cpp report.cpp)
target_link_libraries(lins_eval PUBLIC lins_options lins_trajectory Eigen3::Eigen)

add_executable(lins-eval main.cpp)
target_link_libraries(lins-eval PRIVATE lins_eval Boost::program_options)
target_compile_definitions(lins-eval PRIVATE
  LINS_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/tools/plot_trajectory.py")
install(TARGETS lins-eval RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
