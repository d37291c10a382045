# lins_trajectory: the one reader and writer of TUM trajectories, poses.cov and stats.json, for
# linsd, the tools and the tests.
add_library(lins_trajectory STATIC tum.cpp pose_covariance.cpp stats_json.cpp)
target_link_libraries(lins_trajectory PUBLIC lins_common Eigen3::Eigen)
