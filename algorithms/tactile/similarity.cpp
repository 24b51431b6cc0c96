#include "algorithms/tactile/similarity.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace tactus {

namespace {

// The similarity matrix is ~10^9 exponentials for a few hundred frames, so the inner loops are
// compiled for several vector widths and the best one is picked when the program loads.
// Not under ThreadSanitizer: the loader runs the clones' ifunc resolver before the TSan runtime is
// initialized, and the instrumented resolver crashes every program at startup (all widths give
// the same bits, so that build runs the default one).
#if defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define TACTUS_TSAN_BUILD 1
#endif
#endif
#if defined(__SANITIZE_THREAD__)
#define TACTUS_TSAN_BUILD 1
#endif
#if (defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__) && defined(__ELF__) && !defined(TACTUS_TSAN_BUILD)
#define TACTUS_SIMD_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define TACTUS_SIMD_CLONES
#endif

// exp(x) for x <= 0, within 1e-15 relative of std::exp, in a form the compiler vectorizes:
// x = k ln2 + r with |r| <= ln2 / 2, exp(r) by its Taylor polynomial of degree 13 (truncation
// error below 5e-18), times 2^k assembled in the exponent bits. Exponents below `lowest` (-708,
// passed in at run time, see similarity.hpp) are clamped: they give ~3e-308 instead of a smaller
// number, which no sum of these terms can notice. Every multiply-add is an explicit fma, so
// all vector widths -- and any machine -- compute the same bits.
[[gnu::always_inline]] inline double exp_nonpositive(double x, double lowest) {
  constexpr double kShifter = 0x1.8p52;  // adding it rounds to an integer kept in the low bits
  constexpr double kLog2e = 1.4426950408889634074;
  constexpr double kLn2Hi = 6.93147180369123816490e-01;  // ln 2 split so that k * hi is exact
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
  x = std::max(x, lowest);
  const double t = std::fma(x, kLog2e, kShifter);
  const double k = t - kShifter;
  double r = std::fma(-k, kLn2Hi, x);
  r = std::fma(-k, kLn2Lo, r);
  double poly = 1.0 / 6227020800.0;  // 1/13!
  poly = std::fma(poly, r, 1.0 / 479001600.0);
  poly = std::fma(poly, r, 1.0 / 39916800.0);
  poly = std::fma(poly, r, 1.0 / 3628800.0);
  poly = std::fma(poly, r, 1.0 / 362880.0);
  poly = std::fma(poly, r, 1.0 / 40320.0);
  poly = std::fma(poly, r, 1.0 / 5040.0);
  poly = std::fma(poly, r, 1.0 / 720.0);
  poly = std::fma(poly, r, 1.0 / 120.0);
  poly = std::fma(poly, r, 1.0 / 24.0);
  poly = std::fma(poly, r, 1.0 / 6.0);
  poly = std::fma(poly, r, 0.5);
  poly = std::fma(poly, r, 1.0);
  poly = std::fma(poly, r, 1.0);
  const std::int64_t biased =
      (std::bit_cast<std::int64_t>(t) - std::bit_cast<std::int64_t>(kShifter) + 1023) << 52;
  return poly * std::bit_cast<double>(biased);
}

// acc[j] += w exp(-gamma_c (p - x[j])^2) for j < n.
TACTUS_SIMD_CLONES void add_gaussian_terms(const double* __restrict x, double* __restrict acc,
                                           int n, double p, double w, double neg_gamma_c,
                                           double lowest) {
  for (int j = 0; j < n; ++j) {
    const double d = p - x[j];
    acc[j] = std::fma(w, exp_nonpositive(neg_gamma_c * d * d, lowest), acc[j]);
  }
}

// out[j] = exp(-gamma_c x[j]^2): the intensity kernel against a zero cell.
TACTUS_SIMD_CLONES void gaussian_of(const double* __restrict x, double* __restrict out, int n,
                                    double neg_gamma_c, double lowest) {
  for (int j = 0; j < n; ++j) out[j] = exp_nonpositive(neg_gamma_c * x[j] * x[j], lowest);
}

// acc[j] += w g[j].
TACTUS_SIMD_CLONES void add_scaled(const double* __restrict g, double* __restrict acc, int n,
                                   double w) {
  for (int j = 0; j < n; ++j) acc[j] = std::fma(w, g[j], acc[j]);
}

// out[t] = w[t] exp(-gamma_c (p[first[t]] - q[second[t]])^2) for t < n.
TACTUS_SIMD_CLONES void pair_terms(const double* __restrict p, const double* __restrict q,
                                   const int* __restrict first, const int* __restrict second,
                                   const double* __restrict w, double* __restrict out, int n,
                                   double neg_gamma_c, double lowest) {
  for (int t = 0; t < n; ++t) {
    const double d = p[first[t]] - q[second[t]];
    out[t] = w[t] * exp_nonpositive(neg_gamma_c * d * d, lowest);
  }
}

bool finite_non_negative(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

KernelSimilarity::KernelSimilarity(const SensorLayout& layout, KernelParams params)
    : params_(params), cells_(layout.total_cells()) {
  if (!finite_non_negative(params.gamma_c) || !finite_non_negative(params.gamma_p)) {
    throw std::invalid_argument("kernel similarity: gamma_c and gamma_p must be finite and >= 0, got " +
                                std::to_string(params.gamma_c) + " and " +
                                std::to_string(params.gamma_p));
  }
  if (!(params.position_cutoff >= 0.0 && params.position_cutoff < 1.0)) {
    throw std::invalid_argument("kernel similarity: position_cutoff must be in [0, 1), got " +
                                std::to_string(params.position_cutoff));
  }
  pair_begin_.reserve(static_cast<std::size_t>(cells_) + 1);
  for (int p = 0; p < layout.pad_count(); ++p) {
    const PadLayout& pad = layout.pads[static_cast<std::size_t>(p)];
    const int offset = layout.pad_offset(p);
    for (int a = 0; a < pad.cells(); ++a) {
      pair_begin_.push_back(static_cast<int>(pair_cell_.size()));
      const int ra = a / pad.cols, ca = a % pad.cols;
      for (int b = 0; b < pad.cells(); ++b) {
        const int dr = ra - b / pad.cols, dc = ca - b % pad.cols;
        const double w = std::exp(-params.gamma_p * static_cast<double>(dr * dr + dc * dc));
        if (w < params.position_cutoff) continue;
        pair_cell_.push_back(offset + b);
        pair_weight_.push_back(w);
      }
    }
  }
  pair_begin_.push_back(static_cast<int>(pair_cell_.size()));
  pair_first_.resize(pair_cell_.size());
  for (int a = 0; a < cells_; ++a) {
    for (int k = pair_begin_[static_cast<std::size_t>(a)];
         k < pair_begin_[static_cast<std::size_t>(a) + 1]; ++k) {
      pair_first_[static_cast<std::size_t>(k)] = a;
    }
  }
}

double KernelSimilarity::operator()(const Eigen::Ref<const Eigen::VectorXd>& p,
                                    const Eigen::Ref<const Eigen::VectorXd>& q) const {
  if (p.size() != cells_ || q.size() != cells_) {
    throw std::invalid_argument("kernel similarity: images of " + std::to_string(p.size()) +
                                " and " + std::to_string(q.size()) + " cells for a layout of " +
                                std::to_string(cells_));
  }
  // Terms in chunks on the stack, summed in pair order.
  constexpr int kChunk = 256;
  double terms[kChunk];
  double sum = 0.0;
  const int total = pair_count();
  for (int start = 0; start < total; start += kChunk) {
    const int n = std::min(kChunk, total - start);
    const auto s = static_cast<std::size_t>(start);
    pair_terms(p.data(), q.data(), pair_first_.data() + s, pair_cell_.data() + s,
               pair_weight_.data() + s, terms, n, -params_.gamma_c, lowest_exponent_);
    for (int t = 0; t < n; ++t) sum += terms[t];
  }
  return sum;
}

void KernelSimilarity::check_frames(const Eigen::MatrixXd& frames, const char* what) const {
  if (frames.rows() != cells_) {
    throw std::invalid_argument(std::string("kernel similarity: ") + what + " has " +
                                std::to_string(frames.rows()) + " rows for a layout of " +
                                std::to_string(cells_) + " cells");
  }
  if (!frames.allFinite()) {
    throw std::invalid_argument(std::string("kernel similarity: ") + what +
                                " has non-finite values");
  }
}

void KernelSimilarity::accumulate_against(const double* p, const Eigen::MatrixXd& b_by_cell,
                                          const Eigen::MatrixXd& b_gauss, Eigen::Index j0,
                                          int count, double* acc, double* zero_weight) const {
  // Cells of p that read exactly 0 (no contact, the common case on raw images) meet every cell b
  // through exp(-gamma_c Q(b)^2), which is precomputed per frame; their position weights are
  // pooled per b so that each such pad region costs one pass instead of one per pair.
  std::fill(zero_weight, zero_weight + cells_, 0.0);
  const double neg_gamma_c = -params_.gamma_c;
  for (int a = 0; a < cells_; ++a) {
    const double pa = p[a];
    const int begin = pair_begin_[static_cast<std::size_t>(a)];
    const int end = pair_begin_[static_cast<std::size_t>(a) + 1];
    if (pa == 0.0) {
      for (int k = begin; k < end; ++k) {
        zero_weight[pair_cell_[static_cast<std::size_t>(k)]] += pair_weight_[static_cast<std::size_t>(k)];
      }
      continue;
    }
    for (int k = begin; k < end; ++k) {
      const double* x = b_by_cell.col(pair_cell_[static_cast<std::size_t>(k)]).data() + j0;
      add_gaussian_terms(x, acc, count, pa, pair_weight_[static_cast<std::size_t>(k)], neg_gamma_c,
                         lowest_exponent_);
    }
  }
  for (int b = 0; b < cells_; ++b) {
    if (zero_weight[b] != 0.0) add_scaled(b_gauss.col(b).data() + j0, acc, count, zero_weight[b]);
  }
}

Eigen::MatrixXd KernelSimilarity::matrix(const Eigen::MatrixXd& frames) const {
  check_frames(frames, "frames");
  const Eigen::Index n = frames.cols();
  // One column per cell (frames contiguous) so the inner loops run over frames.
  const Eigen::MatrixXd by_cell = frames.transpose();
  Eigen::MatrixXd gauss(n, cells_);
  for (int c = 0; c < cells_; ++c) {
    gaussian_of(by_cell.col(c).data(), gauss.col(c).data(), static_cast<int>(n), -params_.gamma_c,
                lowest_exponent_);
  }
  Eigen::MatrixXd s(n, n);
  Eigen::VectorXd acc(n);
  Eigen::VectorXd zero_weight(cells_);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto count = static_cast<int>(n - i);
    acc.head(count).setZero();
    accumulate_against(frames.col(i).data(), by_cell, gauss, i, count, acc.data(),
                       zero_weight.data());
    for (int j = 0; j < count; ++j) {
      s(i, i + j) = acc[j];
      s(i + j, i) = acc[j];
    }
  }
  return s;
}

Eigen::MatrixXd KernelSimilarity::cross(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                        int band) const {
  check_frames(a, "first frame set");
  check_frames(b, "second frame set");
  const Eigen::Index n = a.cols(), m = b.cols();
  const Eigen::MatrixXd by_cell = b.transpose();
  Eigen::MatrixXd gauss(m, cells_);
  for (int c = 0; c < cells_; ++c) {
    gaussian_of(by_cell.col(c).data(), gauss.col(c).data(), static_cast<int>(m), -params_.gamma_c,
                lowest_exponent_);
  }
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(n, m);
  Eigen::VectorXd acc(m);
  Eigen::VectorXd zero_weight(cells_);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index j0 = band < 0 ? 0 : std::max<Eigen::Index>(0, i - band);
    const Eigen::Index j1 = band < 0 ? m : std::min<Eigen::Index>(m, i + band + 1);
    if (j1 <= j0) continue;
    const auto count = static_cast<int>(j1 - j0);
    acc.head(count).setZero();
    accumulate_against(a.col(i).data(), by_cell, gauss, j0, count, acc.data(), zero_weight.data());
    for (int j = 0; j < count; ++j) s(i, j0 + j) = acc[j];
  }
  return s;
}

}  // namespace tactus
