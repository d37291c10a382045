// Closed-form trajectory alignment: SE(3) by Umeyama (no scale) and 4-DoF (yaw about the
// gravity axis + translation), both least squares over corresponding positions.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace lins::eval {

/// T minimising sum |dst_i - T src_i|^2 over rotations and translations (Umeyama 1991).
[[nodiscard]] Eigen::Isometry3d align_se3(const std::vector<Eigen::Vector3d>& src,
                                          const std::vector<Eigen::Vector3d>& dst);
/// The same restricted to a rotation about z (gravity-aligned frames: roll and pitch are
/// observable, yaw and position are not).
[[nodiscard]] Eigen::Isometry3d align_yaw_translation(const std::vector<Eigen::Vector3d>& src,
                                                      const std::vector<Eigen::Vector3d>& dst);

}  // namespace lins::eval
