#include "algorithms/sensor_fit/sensor_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace tactus::sensor_fit {

namespace {

constexpr double kStep = 1e-4;  // central-difference step of the global parameters (log or absolute)

// The parameter vector: globals (log stiffness, log spread[, log a, b, c]) then gains, then offsets.
struct Layout {
  int globals = 0, taxels = 0;
  [[nodiscard]] int size() const { return globals + 2 * taxels; }
  [[nodiscard]] int gain(int k) const { return globals + k; }
  [[nodiscard]] int offset(int k) const { return globals + taxels + k; }
};

Eigen::VectorXd pack(const SensorParams& p, const Layout& l, bool piezo) {
  Eigen::VectorXd x(l.size());
  x[0] = std::log(p.stiffness_kpa_per_mm);
  x[1] = std::log(std::max(p.spread_m, 1e-5));
  if (piezo) {
    x[2] = std::log(p.a);
    x[3] = p.b;
    x[4] = p.c_kpa;
  }
  x.segment(l.globals, l.taxels) = p.gain;
  x.segment(l.globals + l.taxels, l.taxels) = p.offset_counts;
  return x;
}

SensorParams unpack(const Eigen::VectorXd& x, const Layout& l, bool piezo, const SensorParams& like) {
  SensorParams p = like;
  p.stiffness_kpa_per_mm = std::exp(x[0]);
  p.spread_m = std::exp(x[1]);
  if (piezo) {
    p.a = std::exp(x[2]);
    p.b = x[3];
    p.c_kpa = x[4];
  }
  p.gain = x.segment(l.globals, l.taxels);
  p.offset_counts = x.segment(l.globals + l.taxels, l.taxels);
  return p;
}

struct Evaluation {
  Eigen::MatrixXd pressure;  // presses x taxels, kPa
  Eigen::VectorXd depth;     // presses
  Eigen::VectorXd residual;  // counts (presses x taxels, press-major), depths, gauge
  double cost = 0.0;
};

void pressures(const PressModel& m, const std::vector<Press>& presses, double k, double spread, Eigen::MatrixXd& out,
               Eigen::VectorXd& depth) {
  out.resize(static_cast<Eigen::Index>(presses.size()), m.taxels().taxels());
  depth.resize(static_cast<Eigen::Index>(presses.size()));
  Eigen::VectorXd row;
  for (std::size_t i = 0; i < presses.size(); ++i) {
    depth[static_cast<Eigen::Index>(i)] = m.depth_for_force(presses[i], k);
    m.taxel_pressure(presses[i], depth[static_cast<Eigen::Index>(i)], k, spread, row);
    out.row(static_cast<Eigen::Index>(i)) = row.transpose();
  }
}

int depth_count(const std::vector<Press>& presses) {
  return static_cast<int>(std::count_if(presses.begin(), presses.end(), [](const Press& p) { return p.depth_m >= 0.0; }));
}

Evaluation evaluate(const PressModel& m, const std::vector<Press>& presses, const SensorParams& p, const FitOptions& o) {
  Evaluation e;
  pressures(m, presses, p.stiffness_kpa_per_mm, p.spread_m, e.pressure, e.depth);
  const int n = m.taxels().taxels();
  const auto np = static_cast<int>(presses.size());
  e.residual.resize(np * n + depth_count(presses) + 1);
  int row = 0;
  for (int i = 0; i < np; ++i) {
    for (int k = 0; k < n; ++k) e.residual[row++] = m.counts(e.pressure(i, k), p, k) - presses[static_cast<std::size_t>(i)].counts[k];
  }
  for (int i = 0; i < np; ++i) {
    if (presses[static_cast<std::size_t>(i)].depth_m >= 0.0) {
      e.residual[row++] = (e.depth[i] - presses[static_cast<std::size_t>(i)].depth_m) / o.depth_sigma_m;
    }
  }
  e.residual[row] = o.gauge_weight * (p.gain.mean() - 1.0);
  e.cost = e.residual.squaredNorm();
  return e;
}

// J^T J and J^T r at `p` (rows built one at a time: each count row touches the globals, one gain
// and one offset).
void normal_equations(const PressModel& m, const std::vector<Press>& presses, const SensorParams& p, const Layout& l,
                      bool piezo, const Evaluation& e, const FitOptions& o, Eigen::MatrixXd& jtj, Eigen::VectorXd& jtr,
                      Eigen::VectorXd& column_norm2) {
  const int n = l.taxels;
  const auto np = static_cast<int>(presses.size());
  jtj = Eigen::MatrixXd::Zero(l.size(), l.size());
  jtr = Eigen::VectorXd::Zero(l.size());
  // Pressures and depths at perturbed stiffness and spread.
  Eigen::MatrixXd pk_up, pk_dn, ps_up, ps_dn;
  Eigen::VectorXd dk_up, dk_dn, d_unused;
  const double k = p.stiffness_kpa_per_mm, s = p.spread_m;
  pressures(m, presses, k * std::exp(kStep), s, pk_up, dk_up);
  pressures(m, presses, k * std::exp(-kStep), s, pk_dn, dk_dn);
  pressures(m, presses, k, s * std::exp(kStep), ps_up, d_unused);
  pressures(m, presses, k, s * std::exp(-kStep), ps_dn, d_unused);
  SensorParams pa_up = p, pa_dn = p, pb_up = p, pb_dn = p, pc_up = p, pc_dn = p;
  pa_up.a *= std::exp(kStep);
  pa_dn.a *= std::exp(-kStep);
  pb_up.b += kStep * p.b;
  pb_dn.b -= kStep * p.b;
  pc_up.c_kpa += 1e-3;
  pc_dn.c_kpa -= 1e-3;
  std::vector<std::pair<int, double>> entries;
  auto add_row = [&](double r) {
    for (const auto& [i, vi] : entries) {
      jtr[i] += vi * r;
      for (const auto& [j, vj] : entries) jtj(i, j) += vi * vj;
    }
  };
  int row = 0;
  for (int i = 0; i < np; ++i) {
    for (int t = 0; t < n; ++t, ++row) {
      entries.clear();
      const double pres = e.pressure(i, t);
      const double base = m.base_counts(pres, p);
      const double raw = p.gain[t] * base + p.offset_counts[t];
      if (raw <= 0.0 || raw >= m.constants().max_count()) continue;  // clipped: no gradient
      const double g = p.gain[t];
      entries.emplace_back(0, g * (m.base_counts(pk_up(i, t), p) - m.base_counts(pk_dn(i, t), p)) / (2 * kStep));
      entries.emplace_back(1, g * (m.base_counts(ps_up(i, t), p) - m.base_counts(ps_dn(i, t), p)) / (2 * kStep));
      if (piezo) {
        entries.emplace_back(2, g * (m.base_counts(pres, pa_up) - m.base_counts(pres, pa_dn)) / (2 * kStep));
        entries.emplace_back(3, g * (m.base_counts(pres, pb_up) - m.base_counts(pres, pb_dn)) / (2 * kStep * p.b));
        entries.emplace_back(4, g * (m.base_counts(pres, pc_up) - m.base_counts(pres, pc_dn)) / 2e-3);
      }
      entries.emplace_back(l.gain(t), base);
      entries.emplace_back(l.offset(t), 1.0);
      add_row(e.residual[row]);
    }
  }
  for (int i = 0; i < np; ++i) {
    if (presses[static_cast<std::size_t>(i)].depth_m < 0.0) continue;
    entries.clear();
    entries.emplace_back(0, (dk_up[i] - dk_dn[i]) / (2 * kStep) / o.depth_sigma_m);
    add_row(e.residual[row++]);
  }
  entries.clear();
  for (int t = 0; t < n; ++t) entries.emplace_back(l.gain(t), o.gauge_weight / n);
  add_row(e.residual[row]);
  column_norm2 = jtj.diagonal();
}

}  // namespace

Eigen::MatrixXd count_residuals(const PressModel& model, const std::vector<Press>& presses, const SensorParams& params) {
  const Evaluation e = evaluate(model, presses, params, FitOptions{});
  const int n = model.taxels().taxels();
  Eigen::MatrixXd out(static_cast<Eigen::Index>(presses.size()), n);
  for (Eigen::Index i = 0; i < out.rows(); ++i) out.row(i) = e.residual.segment(i * n, n).transpose();
  return out;
}

FitResult fit_sensor(const PressModel& model, const std::vector<Press>& presses, const SensorParams& start,
                     const FitOptions& o) {
  const int n = model.taxels().taxels();
  if (presses.empty()) throw std::invalid_argument("fit_sensor: no presses");
  for (const auto& p : presses) {
    if (p.counts.size() != n) throw std::invalid_argument("fit_sensor: a press has the wrong number of counts");
  }
  if (start.gain.size() != n || start.offset_counts.size() != n) {
    throw std::invalid_argument("fit_sensor: start gains/offsets need one value per taxel");
  }
  const bool piezo = model.constants().chain == Chain::kPiezo;
  const Layout l{piezo ? 5 : 2, n};
  const auto np = static_cast<Eigen::Index>(presses.size());
  auto count_rms = [&](const Evaluation& e, Eigen::VectorXd& per_press) {
    per_press.resize(np);
    for (Eigen::Index i = 0; i < np; ++i) per_press[i] = std::sqrt(e.residual.segment(i * n, n).squaredNorm() / n);
    return std::sqrt(e.residual.head(np * n).squaredNorm() / static_cast<double>(np * n));
  };

  FitResult result;
  Eigen::VectorXd x = pack(start, l, piezo);
  SensorParams p = start;
  Evaluation e = evaluate(model, presses, p, o);
  result.rms_before_counts = count_rms(e, result.press_rms_before);
  double lambda = 1e-3;
  Eigen::MatrixXd jtj;
  Eigen::VectorXd jtr, colnorm2;
  for (int it = 0; it < o.max_iterations; ++it) {
    result.iterations = it + 1;
    normal_equations(model, presses, p, l, piezo, e, o, jtj, jtr, colnorm2);
    bool improved = false;
    for (int tries = 0; tries < 12 && !improved; ++tries) {
      Eigen::MatrixXd a = jtj;
      for (int j = 0; j < l.size(); ++j) a(j, j) += lambda * std::max(jtj(j, j), 1e-9) + 1e-12;
      const Eigen::VectorXd step = a.ldlt().solve(-jtr);
      Eigen::VectorXd x_new = x + step;
      if (piezo) x_new[3] = std::max(x_new[3], 1e-3);  // b > 0
      const SensorParams p_new = unpack(x_new, l, piezo, p);
      Evaluation e_new = evaluate(model, presses, p_new, o);
      if (std::isfinite(e_new.cost) && e_new.cost < e.cost) {
        const double gain = (e.cost - e_new.cost) / std::max(e.cost, 1e-300);
        x = x_new;
        p = p_new;
        e = std::move(e_new);
        lambda = std::max(lambda / 3.0, 1e-9);
        improved = true;
        if (gain < 1e-10) it = o.max_iterations;  // converged
      } else {
        lambda *= 4.0;
      }
    }
    if (!improved) break;
  }
  result.rms_after_counts = count_rms(e, result.press_rms_after);
  result.depth_m = e.depth;
  // Noise: count residuals of unclipped readings, the rounding variance (1/12) taken out.
  double ss = 0;
  int used = 0;
  for (Eigen::Index i = 0; i < np; ++i) {
    for (int t = 0; t < n; ++t) {
      const double measured = presses[static_cast<std::size_t>(i)].counts[t];
      if (measured <= 0.0 || measured >= model.constants().max_count()) continue;
      ss += e.residual[i * n + t] * e.residual[i * n + t];
      ++used;
    }
  }
  result.residuals = used;

  // Identifiability at the solution.
  normal_equations(model, presses, p, l, piezo, e, o, jtj, jtr, colnorm2);
  const double max_norm = std::sqrt(colnorm2.maxCoeff());
  std::vector<int> excited;
  for (int j = 0; j < l.size(); ++j) {
    if (std::sqrt(colnorm2[j]) > 1e-9 * max_norm) excited.push_back(j);
  }
  const auto ne = static_cast<Eigen::Index>(excited.size());
  const double dof = std::max(1.0, static_cast<double>(used) - static_cast<double>(ne));
  p.noise_counts = std::sqrt(std::max(0.0, ss / dof - 1.0 / 12.0));
  const double sigma2 = std::max(ss / dof, 1.0 / 12.0);
  Eigen::MatrixXd a(ne, ne);
  Eigen::VectorXd d(ne);
  for (Eigen::Index i = 0; i < ne; ++i) d[i] = std::sqrt(colnorm2[excited[static_cast<std::size_t>(i)]]);
  for (Eigen::Index i = 0; i < ne; ++i) {
    for (Eigen::Index j = 0; j < ne; ++j) a(i, j) = jtj(excited[static_cast<std::size_t>(i)], excited[static_cast<std::size_t>(j)]) / (d[i] * d[j]);
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(a);
  const Eigen::VectorXd ev = eig.eigenvalues().cwiseMax(0.0);
  const double ev_max = ev.maxCoeff();
  result.condition_number = ev[0] > 0 ? ev_max / ev[0] : std::numeric_limits<double>::infinity();
  Eigen::VectorXd var = Eigen::VectorXd::Zero(ne);
  for (Eigen::Index q = 0; q < ne; ++q) {
    if (ev[q] <= 1e-14 * ev_max) {
      // A null direction: every parameter with a share in it is undetermined.
      for (Eigen::Index i = 0; i < ne; ++i) {
        if (std::abs(eig.eigenvectors()(i, q)) > 1e-6) var[i] = std::numeric_limits<double>::infinity();
      }
      continue;
    }
    var += eig.eigenvectors().col(q).cwiseAbs2() / ev[q];
  }
  Eigen::VectorXd std_err = Eigen::VectorXd::Constant(l.size(), std::numeric_limits<double>::infinity());
  for (Eigen::Index i = 0; i < ne; ++i) std_err[excited[static_cast<std::size_t>(i)]] = std::sqrt(sigma2 * var[i]) / d[i];

  auto names = [&](int j) -> std::string {
    static const char* g[] = {"stiffness_kpa_per_mm", "spread_mm", "law_a", "law_b", "law_c_kpa"};
    if (j < l.globals) return g[j];
    if (j < l.globals + n) return "gain[" + std::to_string(j - l.globals) + "]";
    return "offset[" + std::to_string(j - l.globals - n) + "]";
  };
  {
    std::vector<std::pair<double, int>> share;
    for (Eigen::Index i = 0; i < ne; ++i) share.emplace_back(std::abs(eig.eigenvectors()(i, 0)), excited[static_cast<std::size_t>(i)]);
    std::sort(share.rbegin(), share.rend());
    for (std::size_t i = 0; i < std::min<std::size_t>(3, share.size()); ++i) result.weakest_direction.push_back(names(share[i].second));
  }
  for (int j = 0; j < l.size(); ++j) {
    ParameterReport r;
    r.name = names(j);
    const bool log_param = j == 0 || j == 1 || (piezo && j == 2);
    auto value_of = [&](const Eigen::VectorXd& v) {
      const double raw = log_param ? std::exp(v[j]) : v[j];
      return j == 1 ? 1000.0 * raw : raw;  // spread in mm
    };
    const double starts[] = {start.stiffness_kpa_per_mm, 1000.0 * start.spread_m, start.a, start.b, start.c_kpa};
    r.start = j < l.globals ? starts[j] : (j < l.globals + n ? start.gain[j - l.globals] : start.offset_counts[j - l.globals - n]);
    r.value = value_of(x);
    const double se = std_err[j];
    r.std_error = log_param ? std::abs(r.value) * se : se;
    double tolerance = 0;
    if (log_param || (piezo && j == 3)) tolerance = o.rel_tolerance * std::abs(r.value);
    else if (piezo && j == 4) tolerance = o.c_tolerance_kpa;
    else if (j < l.globals + n) tolerance = o.gain_tolerance;
    else tolerance = o.offset_tolerance_counts;
    if (!std::isfinite(se)) {
      r.determined = false;
      r.why = std::sqrt(colnorm2[j]) <= 1e-9 * max_norm ? "the data never excite it (no reading depends on it)"
                                                          : "it lies in a direction the data do not constrain";
    } else if (r.std_error > tolerance) {
      r.determined = false;
      r.why = "standard error " + std::to_string(r.std_error) + " exceeds the tolerance " + std::to_string(tolerance);
    }
    result.parameters.push_back(r);
  }
  result.params = p;
  return result;
}

}  // namespace tactus::sensor_fit
