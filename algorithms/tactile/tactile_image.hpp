#pragma once
// The tactile image shared by the whole project: one or more pads of rows x cols cells, pressures
// in kPa, and the position of every cell centre in the hand plane (metres). Works the same for the
// simulator's 8 x 8 pads, denser future sensors and recorded real data.
#include <Eigen/Core>
#include <memory>
#include <vector>

namespace tactus {

// Geometry of one pad. Cell (r, c) has flat index r * cols + c.
struct PadLayout {
  int rows = 8;
  int cols = 8;
  Eigen::Matrix2Xd cell_centers_m;  // 2 x (rows * cols): hand-plane x, y of each cell centre

  [[nodiscard]] int cells() const { return rows * cols; }

  // A regular grid: cell (r, c) at (origin_x + (c - (cols-1)/2) pitch_x, origin_y + (r - (rows-1)/2)
  // pitch_y); columns run along hand-plane x, rows along y.
  static PadLayout grid(int rows, int cols, double pitch_x_m, double pitch_y_m, double center_x_m,
                        double center_y_m);
};

// Geometry of all pads of a sensor. Images store the pads one after another.
struct SensorLayout {
  std::vector<PadLayout> pads;

  [[nodiscard]] int pad_count() const { return static_cast<int>(pads.size()); }
  [[nodiscard]] int total_cells() const;
  [[nodiscard]] int pad_offset(int pad) const;  // index of the pad's first cell in an image vector

  // The thesis's gripper: two 8 x 8 pads of 20 mm cells, shifted by half a cell (10 mm) along x
  // against each other, with the hand-plane origin midway between the two pad centres.
  static std::shared_ptr<const SensorLayout> thesis_default();
  static std::shared_ptr<const SensorLayout> two_pads(int rows, int cols, double pitch_m,
                                                      double shift_x_m, double shift_y_m);
};

struct TactileImage {
  std::shared_ptr<const SensorLayout> layout;
  Eigen::VectorXd pressure_kpa;  // layout->total_cells() values, pad-major, row-major in a pad

  TactileImage() = default;
  explicit TactileImage(std::shared_ptr<const SensorLayout> l)
      : layout(std::move(l)), pressure_kpa(Eigen::VectorXd::Zero(layout->total_cells())) {}
  TactileImage(std::shared_ptr<const SensorLayout> l, Eigen::VectorXd values);

  [[nodiscard]] double at(int pad, int row, int col) const {
    return pressure_kpa[layout->pad_offset(pad) + row * layout->pads[pad].cols + col];
  }
  double& at(int pad, int row, int col) {
    return pressure_kpa[layout->pad_offset(pad) + row * layout->pads[pad].cols + col];
  }
  // The pad as a rows x cols row-major view.
  using PadMap = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;
  [[nodiscard]] PadMap pad(int p) const {
    const auto& pl = layout->pads[p];
    return PadMap(pressure_kpa.data() + layout->pad_offset(p), pl.rows, pl.cols);
  }
};

}  // namespace tactus
