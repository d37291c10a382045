add_executable(lins-listen main.cpp listen_stats.cpp)
target_link_libraries(lins-listen PRIVATE lins_pipeline lins_trajectory Boost::program_options)
install(TARGETS lins-listen RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
