#pragma once
// The C++ objects behind tactus.World and tactus.TactileFrame, shared by the bind_*.cpp files (an
// environment binding can take a World from Python and step it).
#include <pybind11/pybind11.h>

#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "engine/robot/arm_sim.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/sensors/tactile_sensor.hpp"
#include "engine/world/world.hpp"

#ifdef TACTUS_HAVE_RENDER
#include "engine/render/offscreen_renderer.hpp"
#endif

namespace tactus::python {

// A World with its tactile sensor (as app/sim_session.cpp builds them). Held by shared_ptr: the
// Python World and every Gripper/Body handle taken from it share ownership, so none can dangle.
// `mutex` serializes access, since step() runs without the GIL.
struct PyWorld {
  PyWorld(const scene::SceneSpec& spec, std::uint64_t seed);
  PyWorld(std::unique_ptr<world::World> world, std::unique_ptr<robot::ArmSim> arm,
          std::unique_ptr<sensors::TactileSensor> sensor, std::uint64_t seed);
  ~PyWorld();
  PyWorld(const PyWorld&) = delete;
  PyWorld& operator=(const PyWorld&) = delete;

  std::uint64_t seed = 0;
  std::mutex mutex;
  std::unique_ptr<world::World> world;
  std::unique_ptr<robot::ArmSim> arm;  // scenes with [robot]; destroyed after the sensor, before world
  std::unique_ptr<sensors::TactileSensor> sensor;  // destroyed before world
#ifdef TACTUS_HAVE_RENDER
  std::unique_ptr<render::OffscreenRenderer> renderer;  // made by the first render()
#endif
};

// tactus.Layout: the geometry of a sensor's pads (shared, immutable).
struct PyLayout {
  std::shared_ptr<const SensorLayout> layout;
};

// A snapshot of a TactileFrame with the derived arrays numpy views point into.
struct PyFrame {
  static std::shared_ptr<PyFrame> snapshot(const sensors::TactileFrame& f);
  // (pads, rows, cols), or ValueError naming `what` when the pads differ in shape.
  [[nodiscard]] std::vector<pybind11::ssize_t> image_shape(const char* what) const;

  sensors::TactileFrame frame;
  std::vector<double> centers_cm;  // (pads, rows, cols, 2)
  std::array<double, 6> accel{};   // (2, 3), g
  int pads = 0, rows = 0, cols = 0;
  bool uniform = true;
};

// A copy of `spec` with `sensor` (a preset of assets/sensors or a sensor file path) on both pads, as
// `[tactile] sensor = ...` in a scene file; ValueError "WHERE: sensor: ..." naming the known presets.
scene::SceneSpec scene_with_sensor(scene::SceneSpec spec, const std::string& sensor, const std::string& where);

}  // namespace tactus::python
