#include "algorithms/tactile/normalization.hpp"

#include <stdexcept>
#include <string>

namespace tactus {

CellStatistics cell_statistics(const Eigen::MatrixXd& frames) {
  if (frames.cols() == 0) throw std::invalid_argument("cell statistics: empty series");
  CellStatistics stats;
  const double n = static_cast<double>(frames.cols());
  stats.mean = frames.rowwise().sum() / n;
  // Two passes (mean first) so that large offsets do not cancel the variance away.
  stats.std = ((frames.colwise() - stats.mean).array().square().rowwise().sum() / n).sqrt().matrix();
  return stats;
}

void standardize_cells(Eigen::MatrixXd& frames, const CellStatistics& stats, double min_std) {
  if (stats.mean.size() != frames.rows() || stats.std.size() != frames.rows()) {
    throw std::invalid_argument("standardize cells: statistics of " +
                                std::to_string(stats.mean.size()) + " cells for frames of " +
                                std::to_string(frames.rows()));
  }
  for (Eigen::Index c = 0; c < frames.rows(); ++c) {
    if (stats.std[c] < min_std) {
      frames.row(c).setZero();
    } else {
      frames.row(c) = (frames.row(c).array() - stats.mean[c]) / stats.std[c];
    }
  }
}

void standardize_cells(Eigen::MatrixXd& frames, double min_std) {
  standardize_cells(frames, cell_statistics(frames), min_std);
}

void subtract_first_frame(Eigen::MatrixXd& frames) {
  if (frames.cols() == 0) return;
  const Eigen::VectorXd first = frames.col(0);
  frames.colwise() -= first;
}

}  // namespace tactus
