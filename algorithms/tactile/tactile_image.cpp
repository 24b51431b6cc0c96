#include "algorithms/tactile/tactile_image.hpp"

#include <stdexcept>
#include <string>

namespace tactus {

PadLayout PadLayout::grid(int rows, int cols, double pitch_x_m, double pitch_y_m, double center_x_m,
                          double center_y_m) {
  if (rows < 1 || cols < 1) {
    throw std::invalid_argument("pad layout: rows and cols must be >= 1, got " +
                                std::to_string(rows) + " x " + std::to_string(cols));
  }
  PadLayout pad;
  pad.rows = rows;
  pad.cols = cols;
  pad.cell_centers_m.resize(2, rows * cols);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      pad.cell_centers_m(0, r * cols + c) = center_x_m + (c - 0.5 * (cols - 1)) * pitch_x_m;
      pad.cell_centers_m(1, r * cols + c) = center_y_m + (r - 0.5 * (rows - 1)) * pitch_y_m;
    }
  }
  return pad;
}

int SensorLayout::total_cells() const {
  int n = 0;
  for (const auto& p : pads) n += p.cells();
  return n;
}

int SensorLayout::pad_offset(int pad) const {
  int n = 0;
  for (int i = 0; i < pad; ++i) n += pads[i].cells();
  return n;
}

std::shared_ptr<const SensorLayout> SensorLayout::two_pads(int rows, int cols, double pitch_m,
                                                           double shift_x_m, double shift_y_m) {
  auto layout = std::make_shared<SensorLayout>();
  layout->pads.push_back(
      PadLayout::grid(rows, cols, pitch_m, pitch_m, -0.5 * shift_x_m, -0.5 * shift_y_m));
  layout->pads.push_back(
      PadLayout::grid(rows, cols, pitch_m, pitch_m, 0.5 * shift_x_m, 0.5 * shift_y_m));
  return layout;
}

std::shared_ptr<const SensorLayout> SensorLayout::thesis_default() {
  static const auto layout = two_pads(8, 8, 0.020, 0.010, 0.0);
  return layout;
}

TactileImage::TactileImage(std::shared_ptr<const SensorLayout> l, Eigen::VectorXd values)
    : layout(std::move(l)), pressure_kpa(std::move(values)) {
  if (pressure_kpa.size() != layout->total_cells()) {
    throw std::invalid_argument("tactile image: " + std::to_string(pressure_kpa.size()) +
                                " values for a layout of " + std::to_string(layout->total_cells()) +
                                " cells");
  }
}

}  // namespace tactus
