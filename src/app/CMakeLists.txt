# linsd: the daemon executable (run / replay / --check-config) and its stage wiring.
set(lins_app_sources cli.cpp check_config.cpp memory_budget.cpp atomic_file.cpp)
set(lins_app_libs lins_pipeline lins_core lins_trajectory Boost::program_options spdlog::spdlog)
set(LINSD_FULL_PIPELINE OFF)
if(TARGET lins_io AND TARGET lins_estimator AND TARGET lins_mapping AND TARGET lins_fusion
   AND TARGET lins_velodyne AND TARGET lins_robosense AND TARGET lins_xsens)
  set(LINSD_FULL_PIPELINE ON)
  list(APPEND lins_app_sources sensor_frontends.cpp processing_chain.cpp run_stats.cpp
       run_outputs.cpp replay_sources.cpp replay_driver.cpp threaded_pipeline.cpp live_runner.cpp
       sensor_watch.cpp)
  list(APPEND lins_app_libs lins_io lins_estimator lins_mapping lins_fusion lins_velodyne
       lins_robosense lins_xsens)
endif()

add_library(lins_app STATIC ${lins_app_sources})
target_link_libraries(lins_app PUBLIC ${lins_app_libs})
target_compile_definitions(lins_app PUBLIC LINSD_FULL_PIPELINE=$<BOOL:${LINSD_FULL_PIPELINE}>)

add_executable(linsd main.cpp)
target_link_libraries(linsd PRIVATE lins_app)
target_compile_definitions(linsd PRIVATE LINSD_VERSION="${PROJECT_VERSION}")
install(TARGETS linsd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

include(${CMAKE_CURRENT_SOURCE_DIR}/cpack.cmake)
