#pragma once
// Probabilistic hierarchical object representation (thesis 2.1, after Detry et al.): a Markov
// tree of features whose leaves are appearance clusters and whose edges hold nonparametric
// relative-pose (compatibility) potentials; pose inference by nonparametric belief propagation.
//
// Fit:
//  1. Every training observation is moved into the object's reference frame (pose T_obj^-1 o,
//     with o the observation's frame: cell centre, patch gradient orientation), so all grasps
//     form one scene with the object at the origin.
//  2. k-means on the appearances gives the codebook; each cluster is a primitive feature whose
//     pose density is the KDE of its members' poses.
//  3. Nodes are shuffled and paired level by level (an odd node out moves up a level unpaired)
//     until one top feature is left. For each pair, `particles` draws s1, s2 of the children give
//     parent particles avg(s1, s2) (positions averaged, angles by the half-way angle), and the
//     child-to-parent compatibility particles s_c^-1 * parent: the parent's pose in the child's
//     frame. (The thesis subtracts poses component-wise, which holds only at the training angle;
//     the frame-relative form stays valid at any angle.) Meta-feature densities are then dropped.
//  4. The correcting transform takes the top feature's pose to the reference frame. The top
//     feature's pose is taken as inference itself sees it: the tree is run on the training
//     observations (in the object frame), and the highest mode T_top of that top belief gives
//     correction = T_top^-1. (The mode of the pairwise averages drawn in step 3 differs from it:
//     a product of messages is not the density of the averages, so using it would bias every
//     estimate by the same transform.)
// Infer (upward messages only; the top belief is what the pose needs):
//  - observations are assigned to their nearest codebook entry; each leaf's observation
//    potential is the KDE of its observations' poses (leaves nobody observed send nothing);
//  - a message child -> parent is `particles` draws x_c * r, x_c from the child's belief and r
//    from the compatibility potential; a parent's belief is the product of its incoming messages,
//    by importance sampling from their equal mixture (weights prod m / mixture, in log space);
//  - the modes of the top belief, each composed with the correction, are the pose hypotheses;
//    with the reachable-angle prior (prior.from_training, default on; reachable_angles.hpp) the
//    reachable ones rank first.
// Draws (steps 3 and every message and proposal) pick particles by weight without adding kernel
// noise: each hop would otherwise add a bandwidth of noise, which the rotation of the relative
// offsets turns into centimetres of position noise per hop. The kernels still smooth every density
// that is evaluated (the importance weights and the mode search).
#include <Eigen/Core>
#include <vector>

#include "algorithms/common/rng.hpp"
#include "algorithms/localization/grasp_observations.hpp"
#include "algorithms/localization/kde_se2.hpp"
#include "algorithms/localization/mean_shift.hpp"
#include "algorithms/localization/pose_estimate.hpp"
#include "algorithms/localization/reachable_angles.hpp"

namespace tactus::localization {

struct PhorParams {
  // Defaults from synthetic trials (docs/localization.md): a large codebook keeps each cluster's
  // appearance, and so its gradient orientation, tight; fewer particles leave the top belief
  // ragged, with spurious modes.
  int codebook_size = 32;
  int kmeans_iterations = 100;
  int particles = 1000;  // per meta-feature density, message and belief
  Se2Bandwidth bandwidth{0.01, 0.2617993877991494};  // 1 cm, 15 degrees: every kernel
  MeanShiftParams mean_shift;
  AnglePriorParams prior;
};

struct PhorNode {
  std::vector<int> children;        // empty for a primitive feature
  int parent = -1;                  // -1 for the top feature
  std::vector<Se2> to_parent;       // compatibility particles: the parent's pose in this node's frame
};

struct PhorModel {
  PhorParams params;
  Eigen::MatrixXd codebook_kpa;     // 9 x k; primitive feature i is node i
  std::vector<PhorNode> nodes;      // children always before their parent; the last is the top
  Se2 correction;                   // reference frame in the top feature's frame
  ReachableAngles reachable;        // from the training grasps (every angle: no restriction)

  [[nodiscard]] int primitive_count() const { return static_cast<int>(codebook_kpa.cols()); }
  [[nodiscard]] int top() const { return static_cast<int>(nodes.size()) - 1; }
};

PhorModel fit_phor(const std::vector<TrainingGrasp>& grasps, const PhorParams& params, Rng& rng);
// Checks a model read from a file: tree structure, sizes, finite values. Throws invalid_argument.
void validate_phor_model(const PhorModel& model);

PoseEstimate infer_phor(const PhorModel& model, const std::vector<ObservedGrasp>& grasps, Rng& rng);

// The pose half-way between a and b (positions averaged, angle by half the smallest rotation).
Se2 average_pose(const Se2& a, const Se2& b);

}  // namespace tactus::localization
