#pragma once
// Iterative closest point with appearance (thesis 2.2).
//
// Model: every training observation moved into the object's reference frame (T_obj^-1 p), with
// its patch appearance. Inference aligns the observed cloud to the model cloud: nearest
// neighbours in the joint space [position_cm, w * appearance_kpa], the least-squares rigid
// motion of the matched positions by SVD, accumulated until the mean matching distance stops
// improving by more than `tolerance_cm`, falls below `threshold_cm`, or the iteration cap is hit.
// The alignment T maps the hand plane into the object frame, so the object pose is T^-1.
//
// Positions enter the joint space in centimetres so that the thesis's weight w = 0.001 keeps the
// role it had there (the thesis reports positions in cm): a 10 kPa appearance difference then
// counts like 0.01 cm of distance.
//
// Initializations (the thesis starts from the identity only):
//   identity    T = identity (thesis).
//   centroid    T translates the observed centroid onto the model centroid.
//   multistart  the centroid start turned by `starts` equally spaced angles about the observed
//               centroid; every start is run and the alignments ranked by mean distance.
// With the reachable-angle prior (prior.from_training, default on; reachable_angles.hpp) the
// multistart angles are spread over the reachable object angles only, and alignments whose object
// angle is reachable rank before the others.
#include <Eigen/Core>
#include <vector>

#include "algorithms/localization/grasp_observations.hpp"
#include "algorithms/localization/nearest_neighbors.hpp"
#include "algorithms/localization/pose_estimate.hpp"
#include "algorithms/localization/reachable_angles.hpp"

namespace tactus::localization {

enum class IcpInit { kIdentity, kCentroid, kMultiStart };

struct IcpParams {
  double appearance_weight_cm_per_kpa = 0.001;  // w
  int max_iterations = 50;     // updates of the transform, at most
  double tolerance_cm = 1e-6;   // stop when the mean distance improves by less than this
  double threshold_cm = 0.0;    // stop when the mean distance is below this (0: never)
  IcpInit init = IcpInit::kMultiStart;
  int starts = 12;              // multistart only
  // Distinct alignments closer than this are one mode.
  double merge_position_m = 0.01;
  double merge_angle_rad = 0.17453292519943295;
  // Uncertainty (mode_uncertainty.hpp): model points within this distance of a match give the
  // local shape along which it may slide; one cell pitch.
  double neighborhood_m = 0.02;
  AnglePriorParams prior;
};

struct IcpModel {
  IcpParams params;
  Eigen::Matrix2Xd points_m;           // object frame
  Eigen::MatrixXd appearances_kpa;     // 9 x N
  NearestNeighbors joint;              // [position_cm; w * appearance] per point
  Eigen::Vector2d centroid_m = Eigen::Vector2d::Zero();
  ReachableAngles reachable;           // from the training grasps (every angle: no restriction)

  [[nodiscard]] int size() const { return static_cast<int>(points_m.cols()); }
};

struct IcpAlignment {
  Se2 hand_to_object;          // T
  double mean_distance_cm = 0.0;  // mean joint-space nearest-neighbour distance at T
  int iterations = 0;             // updates of T made (at most max_iterations)
};

IcpModel fit_icp(const std::vector<TrainingGrasp>& grasps, const IcpParams& params);
IcpModel make_icp_model(const IcpParams& params, Eigen::Matrix2Xd points_m,
                        Eigen::MatrixXd appearances_kpa, ReachableAngles reachable = {});

// One ICP run of the observations (already in the common frame) from `start`.
IcpAlignment icp_align(const IcpModel& model, const std::vector<Observation>& observations,
                       const Se2& start);

// The covariance (x m, y m, theta rad) of the object pose hand_to_object^-1 of an alignment, as
// described in mode_uncertainty.hpp.
Eigen::Matrix3d icp_pose_covariance(const IcpModel& model, const std::vector<Observation>& observations,
                                    const Se2& hand_to_object);

// The starts of params.init for these observations.
std::vector<Se2> icp_starts(const IcpModel& model, const std::vector<Observation>& observations);

PoseEstimate infer_icp(const IcpModel& model, const std::vector<ObservedGrasp>& grasps);

}  // namespace tactus::localization
