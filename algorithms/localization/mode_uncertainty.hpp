#pragma once
// The spread and the share of the evidence of every mode of a pose estimate.
//
// Voting and PHOR (particles of a kernel density): every particle goes to the mode nearest to it
// in the density's normalized distance u, if u is within the density's cutoff (particles farther
// from every mode count in the total only). A mode's weight is its particles' weight over the
// total. A uniform handle's votes line up along its axis, so every spread below is long along it.
//  - PHOR's particles are draws of the top belief, a posterior: the covariance is that of the
//    belief's part that belongs to the mode, the particles' weighted covariance about their
//    weighted mean (angles as differences in the tangent space at the mode) plus the kernel's
//    own, diag(h_p^2, h_p^2, h_theta^2).
//  - Votes are measurements, each patch's K votes one measurement: the covariance is that of the
//    mode's votes (no kernel) divided by the number of distinct measurement sites that voted for
//    it (a standard error of their mean). A site is a cell position in the common frame, so the
//    same cell seen in several frames at rest counts once (its frames differ only by sensor
//    noise), while the cells of a re-grasp, at new positions along the handle, count anew.
//
// ICP (one alignment per mode): a Gauss-Newton information matrix of the matched points in which
// each match may slide along the local shape of the model cloud: the match b_i of an observation
// carries the covariance C_i of the model points within `neighborhood_m` of it (long along a
// handle, short across it) plus the residual variance; the covariance is the inverse of the
// MEAN information of one match, not of their sum, because the cells of one contact see the same
// surface and are far from independent (their sum would shrink the spread with the cell count).
#include <vector>

#include "algorithms/common/se2.hpp"
#include "algorithms/localization/kde_se2.hpp"
#include "algorithms/localization/pose_estimate.hpp"

namespace tactus::localization {

// Fills weight and covariance of `modes` (poses in the density's frame) from the particles: with
// `site_of_particle` empty as a posterior (PHOR), else as votes of those measurement sites (ids
// >= 0, one per particle).
void attach_particle_uncertainty(const Se2Kde& particles, std::vector<PoseMode>& modes,
                                 const std::vector<int>& site_of_particle = {});

// The covariance of `pose * offset` given the covariance of `pose` (first order; the offset is
// exact), for modes composed with a fixed correction (PHOR).
Eigen::Matrix3d right_composed_covariance(const Eigen::Matrix3d& cov, const Se2& pose, const Se2& offset);

// The covariance of `pose.inverse()` given the covariance of `pose` (first order).
Eigen::Matrix3d inverse_covariance(const Eigen::Matrix3d& cov, const Se2& pose);

// 2-D position and 3-D pose Mahalanobis distances squared of an error (estimate - truth, angle as
// the smallest difference) under a mode's covariance; a singular covariance gives +infinity
// unless the error is zero along its null directions.
double position_mahalanobis2(const PoseMode& mode, const Eigen::Vector2d& error_m);

}  // namespace tactus::localization
