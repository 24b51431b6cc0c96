#pragma once
// The in-hand angles a grasp can have, as the training grasps show them.
//
// A robot that grasps from above by turning its wrist only reaches part of the circle (the tools
// here: handle angles in [-60, 60] degrees), and so does every grasp a model is trained on. A long
// handle looks almost the same turned by half a turn, so without this knowledge every method can
// answer with the flipped pose, which no grasp could have produced. `ReachableAngles` is the set
// of angles within `margin` of some training grasp's angle, together with every gap between two
// neighbouring training angles (round the circle) no wider than `fill_gap`: few training grasps
// spread over a wide range leave holes that new grasps fall into (16 grasps round the whole
// circle leave gaps of up to 95 degrees when one is held out), while the flipped poses of a
// [-60, 60] degree range lie beyond the range's ends, in its one gap of 240 degrees or more. Methods use it to
//   - store only the grid-rotated voting patches whose object angle is reachable,
//   - place ICP starts on reachable angles only,
//   - rank reachable modes before unreachable ones (voting, ICP, PHOR), so an unreachable mode
//     is only returned when there is no other.
// An empty set (no training angles, or the prior switched off) contains every angle, and so does
// a set whose gaps are all closed; then nothing is restricted (same results as without it).
#include <vector>

#include "algorithms/common/angles.hpp"
#include "algorithms/localization/grasp_observations.hpp"
#include "algorithms/localization/pose_estimate.hpp"

namespace tactus::localization {

struct AnglePriorParams {
  bool from_training = true;                  // false: every angle is reachable (the thesis)
  double margin_rad = 0.3490658503988659;     // 20 degrees beyond the training angles
  double fill_gap_rad = 2.0943951023931953;   // gaps up to 120 degrees between training angles are reachable
};

class ReachableAngles {
 public:
  ReachableAngles() = default;  // every angle
  ReachableAngles(std::vector<double> angles_rad, double margin_rad, double fill_gap_rad = 0.0);
  // From the training grasps' object angles (every angle when params.from_training is false).
  static ReachableAngles from_training(const std::vector<TrainingGrasp>& grasps, const AnglePriorParams& params);

  // False when every angle is reachable: no angles, or every gap between neighbouring angles
  // closed by the margins or the gap filling.
  [[nodiscard]] bool restricts() const { return restricts_; }
  [[nodiscard]] bool contains(double theta_rad) const;
  [[nodiscard]] const std::vector<double>& angles() const { return angles_; }  // sorted, wrapped
  [[nodiscard]] double margin() const { return margin_; }
  [[nodiscard]] double fill_gap() const { return fill_gap_; }

  // `count` angles spread evenly over the reachable part of the circle (every angle when the set
  // does not restrict): the reachable ones among 3600 steps of 0.1 degree, taken at equal strides.
  [[nodiscard]] std::vector<double> spread(int count) const;

  // Stable partition of `modes`: reachable poses first, each part keeping its order.
  void rank(std::vector<PoseMode>& modes) const;

 private:
  std::vector<double> angles_;
  double margin_ = 0.0;
  double fill_gap_ = 0.0;
  bool restricts_ = false;
};

}  // namespace tactus::localization
