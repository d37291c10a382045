# The LIO module (LINS Sect. III-B/C): feature extraction and the robocentric iterated ESKF.
add_library(lins_estimator STATIC
  deskew.cpp
  feature_extractor.cpp
  feature_selection.cpp
  feature_voxel_map.cpp
  imu_initializer.cpp
  imu_propagation.cpp
  lidar_inertial_odometry.cpp
  robocentric_ieskf.cpp
  segmentation.cpp
  lidar_residuals.cpp
  voxel_downsampler.cpp)
target_link_libraries(lins_estimator PUBLIC lins_common Eigen3::Eigen)
