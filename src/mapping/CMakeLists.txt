# Mapping: map-refined odometry against a bounded local voxel map; map export.
add_library(lins_mapping STATIC voxel_map.cpp scan_to_map.cpp map_refiner.cpp pcd_writer.cpp
            keyframe_store.cpp loop_closer.cpp)
target_link_libraries(lins_mapping PUBLIC lins_nav Eigen3::Eigen)
