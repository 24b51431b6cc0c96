#pragma once
// Synthetic grasps for the localization tests (algorithms/localization/synthetic.hpp).
#include <vector>

#include "algorithms/localization/grasp_observations.hpp"
#include "algorithms/localization/synthetic.hpp"

namespace tactus::localization::test {

inline TrainingGrasp grasp_at(const SyntheticTool& tool, const Se2& pose,
                              const std::shared_ptr<const SensorLayout>& layout, const SyntheticNoise& noise = {},
                              std::uint64_t seed = 0) {
  Rng rng(seed);
  return {extract_observations(synthetic_image(tool, pose, layout, noise, rng), FeatureParams{}), pose};
}

// `count` grasps at random poses of the tool (its grasp ranges), seeded.
inline std::vector<TrainingGrasp> random_grasps(const SyntheticTool& tool, int count, std::uint64_t seed,
                                                const SyntheticNoise& noise = {},
                                                std::shared_ptr<const SensorLayout> layout = SensorLayout::thesis_default()) {
  std::vector<TrainingGrasp> out;
  Rng rng(seed);
  for (int i = 0; i < count; ++i) {
    Rng g = rng.split(static_cast<std::uint64_t>(i));
    const Se2 pose = random_grasp_pose(tool, g);
    out.push_back({extract_observations(synthetic_image(tool, pose, layout, noise, g), FeatureParams{}), pose});
  }
  return out;
}

// The pose reached by turning `pose` by `angle` about the hand-plane origin.
inline Se2 turned_about_origin(const Se2& pose, double angle) { return Se2{0.0, 0.0, angle} * pose; }

// One observed grasp in its own hand plane.
inline std::vector<ObservedGrasp> alone(const TrainingGrasp& g) { return {{g.observations, Se2::identity()}}; }

}  // namespace tactus::localization::test
