// Issue 17, "honest covariance": the published poses (poses.tum) against the ground truth with
// the position covariance published with them (poses.cov), computed as tools/bench_accuracy.py
// does: the error anchored at the first published (non-initializing) pose, position and
// attitude, the covariance rotated by the same anchoring plus (1 mm)^2 on each axis, and a pose
// inside 3 sigma when |e_i| <= 3 sqrt(P_ii) on every axis.
#pragma once

#include <cstddef>

#include "tests/reliability/reliability_support.hpp"

namespace lins::reliability {

struct PoseConsistency {
  std::size_t poses = 0;             ///< scored (not initializing, within the ground truth)
  std::size_t inside = 0;            ///< inside 3 sigma
  std::size_t tracking = 0;          ///< published `tracking`
  std::size_t tracking_outside = 0;  ///< `tracking` and outside 3 sigma
  bool ok = false;                   ///< the files were read and line up
};

PoseConsistency pose_consistency(const fs::path& groundtruth, const fs::path& poses,
                                 const fs::path& covariance);

}  // namespace lins::reliability
