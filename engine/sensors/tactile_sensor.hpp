#pragma once
// The gripper's sensors as the real hand delivers them: both tactile matrices read column by column
// at about 50 Hz (pressure model -> electronics), the two accelerometers (BMA020-like: +-2/4/8 g,
// 10 bits) and the opening potentiometer. Attach one to a World; it samples after physics steps
// and publishes a TactileFrame at the sensor rate. Destroy it before its World.
#include <functional>
#include <vector>

#include "algorithms/common/rng.hpp"
#include "engine/sensors/force_readout.hpp"
#include "engine/sensors/piezo_electronics.hpp"
#include "engine/sensors/pressure_model.hpp"
#include "engine/sensors/tactile_frame.hpp"
#include "engine/sensors/tactile_params.hpp"
#include "engine/world/world.hpp"

namespace tactus::sensors {

class TactileSensor {
 public:
  // The sensor's noise comes from a generator split off the world's, so one world seed fixes all.
  TactileSensor(world::World& world, const TactileSensorParams& params = {});
  ~TactileSensor();
  TactileSensor(const TactileSensor&) = delete;
  TactileSensor& operator=(const TactileSensor&) = delete;

  [[nodiscard]] const TactileFrame& latest() const { return frame_; }  // the last complete frame
  [[nodiscard]] long long frame_count() const { return frames_; }
  [[nodiscard]] int steps_per_frame() const { return steps_per_frame_; }
  [[nodiscard]] double frame_period_s() const;
  [[nodiscard]] const TactileSensorParams& params() const { return params_; }
  [[nodiscard]] const std::shared_ptr<const SensorLayout>& layout() const { return model_.layout(); }
  [[nodiscard]] PressureModel& model() { return model_; }

  // Called with every new frame (recorders, GUIs). Returns an id for remove_listener.
  int add_listener(std::function<void(const TactileFrame&)> listener);
  void remove_listener(int id);

  // The ideal pressures (before electronics, no scan) of the current physics state.
  void ideal_now(Eigen::VectorXd& pressure_kpa, std::array<double, 2>& normal_force_n);
  // Completes a frame now from the current state (both scan ends at this instant), e.g. to read
  // a settled grasp without waiting for the next frame boundary.
  const TactileFrame& read_now();

 private:
  void on_step();
  void publish(const Eigen::VectorXd& start_kpa, const Eigen::VectorXd& end_kpa);
  void fill_shear(const Eigen::VectorXd& ideal_kpa);

  world::World& world_;
  TactileSensorParams params_;
  PressureModel model_;
  PiezoElectronics electronics_;
  ForceReadout force_readout_;
  Rng rng_;
  int step_listener_id_ = 0;
  int steps_per_frame_ = 20;
  int step_in_frame_ = 0;
  long long frames_ = 0;
  Eigen::VectorXd ideal_start_, ideal_end_, scanned_;
  std::array<double, 2> force_{0.0, 0.0};
  std::array<Eigen::Vector3d, 2> accel_sum_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  Eigen::MatrixXd conductance_scratch_;
  TactileFrame frame_;
  std::vector<std::pair<int, std::function<void(const TactileFrame&)>>> listeners_;
  int next_listener_id_ = 1;
};

}  // namespace tactus::sensors
