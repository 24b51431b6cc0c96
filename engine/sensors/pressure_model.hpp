#pragma once
// Pressure images from geometry (before the electronics). For every pad:
//   1. penetration field: at s x s sample points per cell, a ray from the rigid backing through the
//      5 mm foam finds how deep any touching body reaches into the undeformed foam layer,
//      delta = h - t_hit (0 when nothing is in the foam, h when it reaches the backing);
//   2. elastic foundation: local pressure proportional to delta, spread laterally by a Gaussian of
//      standard deviation `spread_m` (the stretched fabric and foam carry load sideways), reflected
//      at the foam's edges so no load leaves the foam;
//   3. per-cell average of the spread field;
//   4. scale so that sum(pressure * cell area) over the field equals the normal force the contact
//      solver applies to that pad's foam (contact points on the foam only).
// When the solver reports force but the geometry shows no penetration (bodies touching within
// the collision margin), the force is deposited at the contact points and spread the same way.
#include <Eigen/Core>
#include <array>
#include <unordered_map>
#include <vector>

#include "engine/sensors/ray_cast.hpp"
#include "engine/sensors/tactile_params.hpp"
#include "engine/world/world.hpp"

namespace tactus::sensors {

class PressureModel {
 public:
  PressureModel(const world::World& world, const TactileSensorParams& params);

  // Writes the ideal pressure of every cell (kPa, layout order) and each pad's normal force (N).
  // Allocates nothing.
  void compute(const world::World& world, Eigen::VectorXd& pressure_kpa, std::array<double, 2>& normal_force_n);

  [[nodiscard]] const std::shared_ptr<const SensorLayout>& layout() const { return layout_; }
  // Last penetration field of a pad (metres), (rows + 2 border) * s by (cols + 2 border) * s,
  // row-major; for tests and visualisation.
  [[nodiscard]] const Eigen::MatrixXd& penetration_field(int pad) const { return pads_[pad].penetration; }
  [[nodiscard]] double sample_spacing_x_m(int pad) const { return pads_[pad].dx; }
  [[nodiscard]] double sample_spacing_y_m(int pad) const { return pads_[pad].dy; }
  // Pad-frame (x, y) of sample (0, 0) of that field (row j, column i lies at origin + (i dx, j dy)).
  [[nodiscard]] Eigen::Vector2d sample_origin_m(int pad) const { return {pads_[pad].x0, pads_[pad].y0}; }
  // The tangential force the touching bodies exert on a pad's foam in the last compute(): the
  // in-plane (pad-frame x, y = hand-plane axes) part of the contact forces, newtons; for the
  // shear channels.
  [[nodiscard]] const Eigen::Vector2d& friction_force_n(int pad) const { return pads_[pad].friction_n; }

 private:
  struct PadState {
    int rows = 0, cols = 0, border = 0, s = 0;
    int nx = 0, ny = 0;               // samples along x (columns) and y (rows), border included
    double dx = 0, dy = 0;            // sample spacing
    double x0 = 0, y0 = 0;            // pad-frame coordinates of sample (0, 0)
    double cell_area = 0;
    int foam_i0 = 0, foam_i1 = -1, foam_j0 = 0, foam_j1 = -1;  // samples that lie on the foam
    Eigen::MatrixXd penetration;      // ny x nx
    Eigen::MatrixXd spread;           // ny x nx
    Eigen::MatrixXd scratch;          // ny x nx
    std::vector<char> row_loaded, col_loaded;  // penetration has a non-zero sample in this row / column
    std::vector<char> row_reached, col_reached;  // within the kernel's reach of a loaded one
    std::vector<double> kernel_x, kernel_y;
    std::vector<int> block_i, block_j;  // explicit taxel centres: first sample of each taxel's s x s block
    Eigen::Vector2d friction_n = Eigen::Vector2d::Zero();
  };
  struct Contact {
    const world::SimBody* body;
  };

  void penetration_from_body(int pad, const world::SimBody& body, const Eigen::Isometry3d& pad_pose);
  void spread_field(PadState& st);

  TactileSensorParams params_;
  double foam_m_;
  Eigen::Vector2d pad_half_size_m_;
  std::shared_ptr<const SensorLayout> layout_;
  std::array<PadState, 2> pads_;
  std::unordered_map<const world::SimBody*, std::vector<RayPart>> ray_parts_;
  std::vector<const world::SimBody*> touching_;  // reused per pad
  std::vector<Eigen::Vector3d> contact_points_;  // pad frame, with force in z
};

}  // namespace tactus::sensors
