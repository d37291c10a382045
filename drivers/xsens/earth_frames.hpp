// Changing the local earth frame (ENU / NED / NWU) of Xsens orientation and earth-frame
// outputs. R_to_from maps a vector's coordinates in `from` to coordinates in `to`.
#pragma once

#include <array>

#include "drivers/xsens/xbus_constants.hpp"

namespace lins::xsens {

using Mat3d = std::array<double, 9>;  ///< row-major

/// R such that v_to = R * v_from.
[[nodiscard]] Mat3d earth_frame_rotation(CoordinateFrame to, CoordinateFrame from) noexcept;

/// v_to = R_to_from * v_from.
[[nodiscard]] std::array<double, 3> change_frame_vec3(const std::array<double, 3>& v,
                                                      CoordinateFrame to,
                                                      CoordinateFrame from) noexcept;

/// Sensor-to-earth quaternion (w, x, y, z) re-expressed in the `to` earth frame:
/// q_to = q(R_to_from) * q_from.
[[nodiscard]] std::array<double, 4> change_frame_quat(const std::array<double, 4>& q,
                                                      CoordinateFrame to,
                                                      CoordinateFrame from) noexcept;

/// Sensor-to-earth rotation matrix (row-major) re-expressed: R_to = R_to_from * R_from.
[[nodiscard]] Mat3d change_frame_matrix(const Mat3d& r, CoordinateFrame to,
                                        CoordinateFrame from) noexcept;

/// Roll, pitch, yaw (rad; R = Rz(yaw) Ry(pitch) Rx(roll)) re-expressed in the `to` frame.
[[nodiscard]] std::array<double, 3> change_frame_euler(const std::array<double, 3>& rpy,
                                                       CoordinateFrame to,
                                                       CoordinateFrame from) noexcept;

/// R = Rz(yaw) Ry(pitch) Rx(roll), row-major.
[[nodiscard]] Mat3d euler_to_matrix(const std::array<double, 3>& rpy) noexcept;
/// Inverse of euler_to_matrix (pitch in [-pi/2, pi/2]).
[[nodiscard]] std::array<double, 3> matrix_to_euler(const Mat3d& r) noexcept;

}  // namespace lins::xsens
