# Fusion: the IMU-rate output predictor (latest estimate + IMU since, blended corrections).
add_library(lins_fusion STATIC nav_state.cpp imu_rate_predictor.cpp)
target_link_libraries(lins_fusion PUBLIC lins_nav Eigen3::Eigen)
