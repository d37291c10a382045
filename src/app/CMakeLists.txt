# linsd: the daemon executable (run / replay / --check-config) and its stage wiring.
add_library(lins_app STATIC
  cli.cpp check_config.cpp memory_budget.cpp atomic_file.cpp
  processing_chain.cpp run_stats.cpp run_outputs.cpp replay_sources.cpp
  replay_driver.cpp threaded_pipeline.cpp live_runner.cpp sensor_watch.cpp)
target_link_libraries(lins_app PUBLIC
  lins_pipeline lins_core lins_trajectory lins_frontend lins_io lins_estimator lins_mapping
  lins_fusion Boost::program_options spdlog::spdlog)

add_executable(linsd main.cpp)
target_link_libraries(linsd PRIVATE lins_app)
target_compile_definitions(linsd PRIVATE LINSD_VERSION="${PROJECT_VERSION}")
install(TARGETS linsd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

include(${CMAKE_CURRENT_SOURCE_DIR}/cpack.cmake)
