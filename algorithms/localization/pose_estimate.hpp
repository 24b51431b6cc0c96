#pragma once
// What every localization method returns: the best pose of the object's reference frame in the
// hand plane and the ranked alternatives (modes), so a user can see, for example, the second mode
// that a long symmetric handle produces half a turn away from the first.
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
