#pragma once
// What every localization method returns: the best pose of the object's reference frame in the
// hand plane and the ranked alternatives (modes), so a user can see, for example, the second mode
// that a long symmetric handle produces half a turn away from the first.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "algorithms/common/se2.hpp"

namespace tactus::localization {

struct PoseMode {
  Se2 pose;
  // Voting and PHOR: kernel density at the mode, sum_j w_j k(u_j) / sum_j w_j in [0, 1] (1 when
  // every particle sits on the mode). ICP: mean nearest-neighbour distance of the alignment
  // (lower is better).
  double score = 0.0;
  int support = 0;  // how many mean-shift or ICP starts ended here
  // Share of the evidence behind this mode, in [0, 1] (the modes' weights sum to at most 1).
  // Voting and PHOR: the weight of the votes / particles nearest to this mode (within the
  // density's cutoff) over all of them. ICP: the share of the starts that converged here.
  double weight = 0.0;
  // Spread of the pose, on (x m, y m, theta rad); see mode_uncertainty.hpp for how each method
  // forms it. Zero when there was nothing to form it from.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
};

struct PoseEstimate {
  bool valid = false;      // false when there was nothing to localize from (no observations)
  Se2 pose;                // == modes.front().pose when valid
  std::vector<PoseMode> modes;  // best first
  std::string score_name;  // "density" or "mean_residual_cm"
  int observation_count = 0;
  int vote_count = 0;      // voting: votes; PHOR: top particles; ICP: 0
};

}  // namespace tactus::localization
