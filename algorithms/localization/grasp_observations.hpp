#pragma once
// The observations of grasps as the localization methods see them.
#include <vector>

#include "algorithms/common/se2.hpp"
#include "algorithms/localization/patch_features.hpp"

namespace tactus::localization {

// A grasp used to build a model: its observations and the true pose of the object's reference
// frame in the hand plane.
struct TrainingGrasp {
  std::vector<Observation> observations;
  Se2 object_pose;
};

// A grasp to localize from. Several can be combined into one estimate when the rigid motion
// `to_common` from each grasp's hand plane into one common frame is known (leave-ten-out: the
// held-out grasps are mapped onto the first one, "the same object pose observed ten times").
// For a single grasp `to_common` is the identity and the estimate is in its own hand plane.
struct ObservedGrasp {
  std::vector<Observation> observations;
  Se2 to_common;
  // How much this part's evidence counts, in (0, 1]: the voting scheme scales its votes' weights
  // by it (a frame taken while the jaws were still closing presses less and is trusted less);
  // ICP and PHOR use every part in full.
  double weight = 1.0;
};

// An observation moved rigidly by `t` (position and gradient orientation; the appearance is the
// sensor's reading and stays as it was).
inline Observation transformed(const Observation& o, const Se2& t) {
  Observation out = o;
  out.position_m = t.apply(o.position_m);
  out.theta = wrap_angle(o.theta + t.theta);
  return out;
}

inline int observation_count(const std::vector<ObservedGrasp>& grasps) {
  int n = 0;
  for (const auto& g : grasps) n += static_cast<int>(g.observations.size());
  return n;
}

}  // namespace tactus::localization
