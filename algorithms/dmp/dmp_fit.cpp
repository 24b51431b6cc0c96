#include "algorithms/dmp/dmp_fit.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <string>

#include "algorithms/common/error.hpp"
#include "algorithms/dmp/finite_difference.hpp"

namespace tactus::dmp {

namespace {

void check_options(const DmpFitOptions& o) {
  if (o.kernels < 1 || o.kernels > 100000) {
    throw InputError("DMP fit: kernels " + std::to_string(o.kernels) + " is not allowed; use 1 .. 100000");
  }
  if (!(o.ridge >= 0.0) || !std::isfinite(o.ridge)) {
    throw InputError("DMP fit: ridge must be a finite number >= 0");
  }
  if (!(o.goal_scaling_min_span >= 0.0 && o.goal_scaling_min_span <= 1.0)) {
    throw InputError("DMP fit: goal_scaling_min_span must lie in [0, 1]");
  }
}

// Trapezoid share of the time axis of every sample.
Eigen::VectorXd time_weights(const Eigen::VectorXd& t) {
  const Eigen::Index n = t.size();
  Eigen::VectorXd w(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double left = i > 0 ? t[i] - t[i - 1] : 0.0;
    const double right = i + 1 < n ? t[i + 1] - t[i] : 0.0;
    w[i] = 0.5 * (left + right);
  }
  return w;
}

}  // namespace

Dmp fit_dmp(const std::vector<Demonstration>& demos, const DmpFitOptions& options, DmpFitReport* report) {
  check_options(options);
  if (demos.empty()) throw InputError("DMP fit: no demonstrations given");
  for (const auto& d : demos) d.validate();
  const Eigen::Index dims = demos.front().dims();
  for (const auto& d : demos) {
    if (d.dims() != dims) {
      throw InputError("DMP fit: " + d.name + " has " + std::to_string(d.dims()) + " dimensions but " +
                       demos.front().name + " has " + std::to_string(dims));
    }
  }
  const double count = static_cast<double>(demos.size());

  // Reference start, goal and duration: the means over demonstrations.
  Eigen::VectorXd start = Eigen::VectorXd::Zero(dims), goal = Eigen::VectorXd::Zero(dims);
  Eigen::VectorXd extent = Eigen::VectorXd::Zero(dims);
  double duration = 0.0;
  Eigen::Index total = 0;
  for (const auto& d : demos) {
    start += d.positions.row(0).transpose() / count;
    goal += d.positions.row(d.samples() - 1).transpose() / count;
    extent = extent.cwiseMax((d.positions.colwise().maxCoeff() - d.positions.colwise().minCoeff()).transpose());
    duration += d.duration_s() / count;
    total += d.samples();
  }
  std::vector<bool> scaling(static_cast<std::size_t>(dims));
  for (Eigen::Index j = 0; j < dims; ++j) {
    const double min_span = options.goal_scaling_min_span * extent[j];
    bool ok = extent[j] > 0.0 && std::abs(goal[j] - start[j]) >= min_span && goal[j] != start[j];
    for (const auto& d : demos) {
      ok = ok && std::abs(d.positions(d.samples() - 1, j) - d.positions(0, j)) >= min_span;
    }
    scaling[static_cast<std::size_t>(j)] = ok;
  }

  const KernelBasis basis = KernelBasis::evenly_in_time(options.kernels, options.canonical);
  const Eigen::Index m = basis.size();
  Eigen::MatrixXd phi(total, m);  // rows: psi_i(z) z / sum psi
  Eigen::MatrixXd targets(total, dims);
  Eigen::VectorXd weights(total);
  Eigen::VectorXd activations(m);
  Eigen::Index row = 0;
  for (const auto& d : demos) {
    const Eigen::VectorXd t = (d.times_s.array() - d.times_s[0]).matrix();
    const double tau = 1.0 / d.duration_s();
    Eigen::MatrixXd vel, acc;
    differentiate(t, d.positions, vel, acc);
    const Eigen::VectorXd tw = time_weights(t) / (d.duration_s() * count);
    const Eigen::RowVectorXd g = d.positions.row(d.samples() - 1);
    Eigen::RowVectorXd a = Eigen::RowVectorXd::Ones(dims);
    for (Eigen::Index j = 0; j < dims; ++j) {
      if (scaling[static_cast<std::size_t>(j)]) a[j] = (g[j] - d.positions(0, j)) / (goal[j] - start[j]);
    }
    for (Eigen::Index i = 0; i < d.samples(); ++i, ++row) {
      const double z = options.canonical.phase_at(t[i], tau);
      basis.normalized_activations(z, activations);
      phi.row(row) = activations.transpose() * z;
      for (Eigen::Index j = 0; j < dims; ++j) {
        targets(row, j) =
            target_forcing(options.gains, tau, g[j], a[j], d.positions(i, j), vel(i, j), acc(i, j));
      }
      weights[row] = tw[i];
    }
  }

  const Eigen::MatrixXd weighted_phi = weights.asDiagonal() * phi;
  Eigen::MatrixXd normal = phi.transpose() * weighted_phi;
  const Eigen::MatrixXd rhs = weighted_phi.transpose() * targets;
  const double lambda = normal.trace() > 0.0 ? options.ridge * normal.trace() / static_cast<double>(m)
                                             : options.ridge;
  normal.diagonal().array() += lambda;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(normal);
  Eigen::MatrixXd w = ldlt.solve(rhs);
  if (ldlt.info() != Eigen::Success || !w.allFinite()) {
    throw InputError("DMP fit: the regression is singular (" + std::to_string(m) +
                     " kernels for " + std::to_string(total) +
                     " samples); use fewer kernels or a ridge > 0");
  }

  if (report != nullptr) {
    report->samples = total;
    report->lambda = lambda;
    const Eigen::MatrixXd residual = targets - phi * w;
    report->target_forcing_rms = (weights.transpose() * targets.cwiseAbs2()).transpose().cwiseSqrt();
    report->residual_rms = (weights.transpose() * residual.cwiseAbs2()).transpose().cwiseSqrt();
  }
  return Dmp(options.canonical, options.gains, basis, std::move(w), std::move(start), std::move(goal),
             std::move(scaling), duration);
}

}  // namespace tactus::dmp
