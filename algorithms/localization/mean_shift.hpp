#pragma once
// Mode seeking on a kernel density of SE(2) (thesis 2.3.2, [Che95]): mean-shift iterations
// x <- sum_j k((v_j - x)/h) w_j v_j / sum_j k((v_j - x)/h) w_j, started from the particles, and
// the end points merged into a ranked list of distinct modes.
#include <vector>

#include "algorithms/localization/kde_se2.hpp"
#include "algorithms/localization/pose_estimate.hpp"

namespace tactus::localization {

struct MeanShiftParams {
  int max_iterations = 100;
  double tolerance = 1e-4;      // stop when a step moves less than this (bandwidth units)
  // Starts: particles in order of decreasing weight, skipping any within `start_spacing`
  // bandwidths of a start already taken, at most `max_starts` (0: every particle). Spacing keeps
  // one start per cluster of near-identical votes, so weak but distinct modes still get a start.
  int max_starts = 64;
  double start_spacing = 0.5;
  double merge_distance = 1.0;  // end points closer than this (bandwidth units) are one mode
  // A run that comes within this many bandwidths of an end point already found stops and ends
  // there (the run would climb to the same mode; it saves the slow last steps of every start in
  // a mode's basin). 0: every start runs to convergence (the reference; same modes, see
  // FastInference.JoiningFoundEndsGivesTheModesOfFullRuns). 0.2: most starts join (55 of 64 on
  // the fused hammer case) and 0.2 cuts their steps by a third against 0.05; at 0.5 the test
  // above loses a weak mode, 0.3 still passes.
  double join_distance = 0.2;
};

// Runs mean shift from `start` to convergence.
Se2 mean_shift(const Se2Kde& kde, const Se2& start, const MeanShiftParams& params);

// The start particles (indices) chosen as described in MeanShiftParams.
std::vector<std::size_t> mean_shift_starts(const Se2Kde& kde, const MeanShiftParams& params);

// All modes found from the starts, best (highest density) first; score = density, support =
// number of starts that converged there. Empty for an empty density.
std::vector<PoseMode> find_modes(const Se2Kde& kde, const MeanShiftParams& params);

}  // namespace tactus::localization
