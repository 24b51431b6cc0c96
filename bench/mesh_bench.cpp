// Objects from meshes (docs/objects.md): HACD on the shipped 20 064-triangle ridged handle (run
// once: the figure is the one-off cost the cache then saves), and a tactile frame of both pads on
// a held mesh object against the same frame on the convex screwdriver.
#include <benchmark/benchmark.h>

#include "engine/scene/mesh_decomposition.hpp"
#include "engine/scene/mesh_surface.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/sensors/sensor_file.hpp"
#include "engine/sensors/tactile_sensor.hpp"
#include "engine/tasks/grasp.hpp"
#include "engine/world/world.hpp"

namespace tactus {
namespace {

std::filesystem::path ridged_handle_file() {
  for (const auto& p : scene::load_object("screwdriver_ridged").parts) {
    if (p.mesh) return p.mesh->file;
  }
  return {};
}

void BM_HacdDecomposeRidgedHandle20k(benchmark::State& state) {
  scene::TriangleMesh mesh = scene::read_mesh_file(ridged_handle_file());
  scene::check_and_orient_solid(mesh, "ridged_handle.obj");
  std::size_t pieces = 0;
  for (auto _ : state) pieces = scene::decompose_hacd(mesh, scene::HacdParams{}).size();
  state.counters["triangles"] = static_cast<double>(mesh.triangles.size());
  state.counters["pieces"] = static_cast<double>(pieces);
}
BENCHMARK(BM_HacdDecomposeRidgedHandle20k)->Iterations(1)->Unit(benchmark::kSecond);

// Frame of both 8x8 pads in the grasp scene after 0.5 s of settling, holding `object` with its
// grip point at the pad centre.
void tactile_frame(benchmark::State& state, const std::string& object, double x_cm) {
  auto spec = scene::load_scene("grasp");
  spec.objects.front().model = scene::load_object(object);
  spec.objects.front().in_hand = scene::InHandPose{x_cm, 0.0, 10.0};
  world::World world(spec, 0);
  sensors::TactileSensor sensor(world, spec.tactile);
  for (int i = 0; i < 500; ++i) world.step();
  const long pressed = (sensor.read_now().pressure.pressure_kpa.array() > 0.0).count();
  for (auto _ : state) benchmark::DoNotOptimize(sensor.read_now());
  state.counters["pressed_cells"] = static_cast<double>(pressed);
}

void BM_TactileFrameMeshScrewdriver(benchmark::State& state) { tactile_frame(state, "screwdriver_ridged", 6.0); }
void BM_TactileFrameConvexScrewdriver(benchmark::State& state) { tactile_frame(state, "screwdriver", 5.0); }
void BM_TactileFrameMug(benchmark::State& state) { tactile_frame(state, "mug", 0.0); }
BENCHMARK(BM_TactileFrameMeshScrewdriver)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TactileFrameConvexScrewdriver)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TactileFrameMug)->Unit(benchmark::kMicrosecond);

// Issue 18's target: a frame of a 16 x 16 sensor on a mesh object at most 4x the cost of an 8 x 8
// frame on a convex compound. The same grip for both: the handle's grip point at the pad centre,
// turned by 10 degrees, 15 N, settled 0.5 s (the ridged handle's grip point is 1 cm further back).
void sensor_frame(benchmark::State& state, const std::string& sensor, const std::string& object, double x_cm) {
  scene::SceneSpec base = scene::load_scene("grasp");
  sensors::apply_sensor(sensors::load_sensor(sensor), base.tactile);
  tasks::GraspRequest req;
  req.object = scene::load_object(object);
  req.pose = {x_cm, 0.0, 10.0};
  tasks::GraspSession s = tasks::perform_grasp(base, req, 1);
  const long pressed = (s.sensor->read_now().pressure.pressure_kpa.array() > 0.0).count();
  for (auto _ : state) benchmark::DoNotOptimize(s.sensor->read_now().pressure.pressure_kpa.data());
  state.counters["pressed_cells"] = static_cast<double>(pressed);
  state.SetLabel(sensor + " on " + object);
}

void BM_SensorFrameConvex8x8(benchmark::State& state) { sensor_frame(state, "thesis-8x8", "screwdriver", 5.0); }
void BM_SensorFrameMesh16x16(benchmark::State& state) { sensor_frame(state, "fine-16x16", "screwdriver_ridged", 6.0); }
void BM_SensorFrameMesh8x8(benchmark::State& state) { sensor_frame(state, "thesis-8x8", "screwdriver_ridged", 6.0); }
BENCHMARK(BM_SensorFrameConvex8x8)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SensorFrameMesh16x16)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SensorFrameMesh8x8)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace tactus
