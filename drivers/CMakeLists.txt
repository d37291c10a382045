# Sensor drivers: framers and pure decode functions, no I/O (one library per sensor family).
foreach(family velodyne robosense xsens)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${family}/CMakeLists.txt")
    add_subdirectory(${family})
  endif()
endforeach()

add_library(lins_drivers INTERFACE)
foreach(lib lins_velodyne lins_robosense lins_xsens)
  if(TARGET ${lib})
    target_link_libraries(lins_drivers INTERFACE ${lib})
  endif()
endforeach()
