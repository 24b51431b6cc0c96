#include "algorithms/tactile/tactile_series.hpp"

#include <stdexcept>
#include <string>

namespace tactus {

TactileSeries::TactileSeries(std::shared_ptr<const SensorLayout> l, Eigen::VectorXd times,
                             Eigen::MatrixXd values)
    : layout(std::move(l)), t_s(std::move(times)), frames(std::move(values)) {
  if (!layout) throw std::invalid_argument("tactile series: no layout");
  if (frames.rows() != layout->total_cells()) {
    throw std::invalid_argument("tactile series: frames have " + std::to_string(frames.rows()) +
                                " rows for a layout of " + std::to_string(layout->total_cells()) +
                                " cells");
  }
  if (t_s.size() != frames.cols()) {
    throw std::invalid_argument("tactile series: " + std::to_string(t_s.size()) +
                                " time stamps for " + std::to_string(frames.cols()) + " frames");
  }
}

TactileSeries TactileSeries::from_images(const std::vector<TactileImage>& images,
                                         const std::vector<double>& times) {
  if (images.empty()) throw std::invalid_argument("tactile series: no images");
  if (times.size() != images.size()) {
    throw std::invalid_argument("tactile series: " + std::to_string(times.size()) +
                                " time stamps for " + std::to_string(images.size()) + " images");
  }
  const auto& layout = images.front().layout;
  Eigen::MatrixXd frames(layout->total_cells(), static_cast<Eigen::Index>(images.size()));
  Eigen::VectorXd t(static_cast<Eigen::Index>(times.size()));
  for (std::size_t k = 0; k < images.size(); ++k) {
    if (images[k].pressure_kpa.size() != frames.rows()) {
      throw std::invalid_argument("tactile series: image " + std::to_string(k) + " has " +
                                  std::to_string(images[k].pressure_kpa.size()) +
                                  " cells, the first has " + std::to_string(frames.rows()));
    }
    frames.col(static_cast<Eigen::Index>(k)) = images[k].pressure_kpa;
    t[static_cast<Eigen::Index>(k)] = times[k];
  }
  return TactileSeries(layout, std::move(t), std::move(frames));
}

Eigen::MatrixXd concatenate_frames(const std::vector<TactileSeries>& series) {
  if (series.empty()) return {};
  Eigen::Index total = 0;
  for (const auto& s : series) {
    if (s.frames.rows() != series.front().frames.rows()) {
      throw std::invalid_argument("concatenate frames: series with " +
                                  std::to_string(s.frames.rows()) + " and " +
                                  std::to_string(series.front().frames.rows()) + " cells");
    }
    total += s.frames.cols();
  }
  Eigen::MatrixXd out(series.front().frames.rows(), total);
  Eigen::Index col = 0;
  for (const auto& s : series) {
    out.middleCols(col, s.frames.cols()) = s.frames;
    col += s.frames.cols();
  }
  return out;
}

}  // namespace tactus
