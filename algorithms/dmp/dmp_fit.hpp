#pragma once
// Imitation learning of a DMP (section 3.1) from one or several demonstrations.
#include <Eigen/Core>
#include <vector>

#include "algorithms/dmp/demonstration.hpp"
#include "algorithms/dmp/dmp.hpp"

namespace tactus::dmp {

struct DmpFitOptions {
  int kernels = 50;  // m
  CanonicalSystem canonical{};
  DmpGains gains{};
  // Ridge of the normal equations, relative to their mean diagonal:
  // (Phi^T W Phi + lambda I) w = Phi^T W F with lambda = ridge * trace(Phi^T W Phi) / m. Keeps
  // kernels that see (almost) no samples at weight ~0 instead of making the system singular.
  double ridge = 1e-8;
  // A dimension scales with its goal only when every demonstration (and their mean) moves from
  // start to goal by at least this fraction of the dimension's demonstrated extent (max - min).
  double goal_scaling_min_span = 0.05;
};

struct DmpFitReport {
  Eigen::Index samples = 0;            // all samples of all demonstrations
  double lambda = 0.0;                 // the ridge actually added
  Eigen::VectorXd target_forcing_rms;  // per dimension, time-weighted RMS of the target forces
  Eigen::VectorXd residual_rms;        // per dimension, time-weighted RMS of target - fit
};

// Fits a DMP to the demonstrations (all with the same dimensions). For each demonstration k:
//  - times are shifted to start at 0 and normalized by its duration T_k: tau_k = 1 / T_k and
//    z = exp(-alpha_z tau_k t), so demonstrations of different speed or sampling rate line up;
//  - velocity and acceleration come from three-point finite differences on its own time stamps
//    (finite_difference.hpp);
//  - target forces f = (acc / tau_k^2 - alpha_x (beta_x (g_k - x) - v / tau_k)) / a_k, with g_k
//    its last sample and a_k = (g_k - start_k) / (mean goal - mean start) for goal-scaling
//    dimensions, 1 otherwise;
//  - each sample is weighted by its share of the time axis (trapezoid rule, divided by T_k and by
//    the number of demonstrations), so the fit minimizes the error integrated over time whatever
//    the sampling rate, and every demonstration counts equally.
// The weighted ridge regression is solved through its normal equations with an LDLT
// factorization. The model's start and goal are the means over demonstrations, its duration the
// mean duration. Throws InputError on bad demonstrations or options (naming which and why).
Dmp fit_dmp(const std::vector<Demonstration>& demos, const DmpFitOptions& options,
            DmpFitReport* report = nullptr);

}  // namespace tactus::dmp
