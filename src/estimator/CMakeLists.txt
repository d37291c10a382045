# The LIO module (LINS Sect. III-B/C): feature extraction and the robocentric iterated ESKF.
add_library(lins_estimator STATIC
  consistency_monitor.cpp
  deskew.cpp
  estimator_params.cpp
  feature_extractor.cpp
  feature_selection.cpp
  feature_voxel_map.cpp
  imu_initializer.cpp
  imu_propagation.cpp
  lidar_inertial_odometry.cpp
  lidar_inertial_odometry_resets.cpp
  published_covariance.cpp
  robocentric_ieskf.cpp
  segmentation.cpp
  lidar_residuals.cpp
  voxel_downsampler.cpp)
target_link_libraries(lins_estimator PUBLIC lins_nav Eigen3::Eigen)

# Feature extraction hot loops: -O3 vectorises the straight per-point passes (curvature, beam
# rejection, labels) and -fno-math-errno lets sqrt inline as one instruction. Neither changes
# a result (no fast-math: IEEE order of operations kept). -fno-math-errno defines a macro, so
# these files cannot use the precompiled header (LINS_PCH).
set_source_files_properties(feature_extractor.cpp feature_selection.cpp segmentation.cpp
  voxel_downsampler.cpp
  PROPERTIES COMPILE_OPTIONS "$<$<NOT:$<CONFIG:Debug>>:-O3>;-fno-math-errno"
             SKIP_PRECOMPILE_HEADERS ON)
