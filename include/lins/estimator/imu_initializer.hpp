// Filter initialization from IMU data (Sect. III-C.5): gyro bias = mean rate, roll / pitch from
// the mean (bias-corrected) specific force, local gravity from them. Also starts while moving
// slowly: motion is detected from the accel / gyro standard deviations; then the gravity
// direction still comes from the mean specific force over the window, the gyro bias stays at
// its prior and the velocity is left to the filter (large initial uncertainty).
#pragma once

#include <optional>

#include "lins/common/time.hpp"
#include "lins/estimator/estimator_params.hpp"
#include "lins/estimator/robocentric_state.hpp"
#include "lins/nav/imu_ring.hpp"

namespace lins::estimator {

struct ImuInitialization {
  LocalState state;  ///< local state at b_0 (p = 0, q = identity)
  StateCov covariance = StateCov::Zero();
  Mat3 r_world_body = Mat3::Identity();  ///< roll / pitch, zero yaw
  bool stationary = true;
  double accel_std = 0.0;
  double gyro_std = 0.0;
};

/// Uses the samples of `imu` with time in [t_end - window, t_end]. Empty while the window is not
/// yet covered or the mean specific force is far from gravity.
[[nodiscard]] std::optional<ImuInitialization> initialize_from_imu(const nav::ImuRing& imu,
                                                                   TimeNs t_end,
                                                                   const InitParams& init,
                                                                   const FilterParams& filter);

/// Rotation body -> gravity-aligned world with zero yaw such that R * f points along +z.
[[nodiscard]] Mat3 roll_pitch_from_specific_force(const Vec3& f);

}  // namespace lins::estimator
