// tactus-test-labels: threaded
//
// Smoke tests of the threading the engine is used with (and the ThreadSanitizer run of CI builds
// every program labelled `threaded`, as above): the studio builds a World on a background thread
// while the current one keeps stepping (app/sim_session.cpp), parallel episodes step independent
// Worlds on several threads, and loaders may run on any thread. Each thread's results must equal
// the same work done on one thread, and TSan must see no race (Bullet, toml++, nlohmann, assets).
#include <gtest/gtest.h>

#include <future>
#include <thread>
#include <vector>

#include "engine/io/recording.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/sensors/tactile_sensor.hpp"
#include "engine/world/world.hpp"

namespace tactus {
namespace {

struct Episode {
  std::vector<double> state;
  Eigen::VectorXd last_pressure;
  long long frames = 0;
};

// A short run of a scene with its tactile sensor: what an episode does.
Episode run_episode(const std::string& scene, std::uint64_t seed, int steps) {
  const scene::SceneSpec spec = scene::load_scene(scene);
  world::World world(spec, seed);
  sensors::TactileSensor sensor(world, spec.tactile);
  for (int i = 0; i < steps; ++i) world.step();
  return {world.state_vector(), sensor.latest().pressure.pressure_kpa, sensor.frame_count()};
}

void expect_same(const Episode& a, const Episode& b) {
  EXPECT_EQ(a.state, b.state);
  EXPECT_EQ(a.frames, b.frames);
  EXPECT_EQ(a.last_pressure, b.last_pressure);
}

TEST(Threads, WorldBuiltInTheBackgroundWhileAnotherSteps) {
  // As the studio loads a scene: the old world steps on this thread meanwhile.
  const scene::SceneSpec spec = scene::load_scene("scrape");
  world::World current(spec, 1);
  auto pending = std::async(std::launch::async, [] {
    const scene::SceneSpec next = scene::load_scene("grasp");
    return std::make_unique<world::World>(next, 2);
  });
  while (pending.wait_for(std::chrono::seconds(0)) != std::future_status::ready) current.step();
  current.step();
  std::unique_ptr<world::World> loaded = pending.get();
  for (int i = 0; i < 50; ++i) loaded->step();
  world::World reference(scene::load_scene("grasp"), 2);
  for (int i = 0; i < 50; ++i) reference.step();
  EXPECT_EQ(loaded->state_vector(), reference.state_vector());
}

TEST(Threads, ParallelEpisodesEqualSerialOnes) {
  constexpr int kSteps = 150;
  const std::vector<std::pair<std::string, std::uint64_t>> jobs = {{"scrape", 1}, {"scrape", 2}, {"grasp", 1}, {"scrape", 1}};
  std::vector<Episode> serial;
  for (const auto& [scene, seed] : jobs) serial.push_back(run_episode(scene, seed, kSteps));
  std::vector<std::future<Episode>> parallel;
  for (const auto& job : jobs) {
    parallel.push_back(std::async(std::launch::async, [job] { return run_episode(job.first, job.second, kSteps); }));
  }
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    SCOPED_TRACE(jobs[i].first + " seed " + std::to_string(jobs[i].second));
    expect_same(parallel[i].get(), serial[i]);
  }
  expect_same(serial[0], serial[3]);  // same scene and seed, same bytes
}

TEST(Threads, LoadersOnSeveralThreads) {
  const auto load_all = [] {
    std::size_t n = 0;
    for (const auto& name : scene::scene_names()) n += scene::load_scene(name).objects.size();
    for (const auto& name : scene::object_names()) n += scene::load_object(name).parts.size();
    return n;
  };
  const std::size_t expected = load_all();
  std::vector<std::future<std::size_t>> runs;
  for (int t = 0; t < 4; ++t) runs.push_back(std::async(std::launch::async, load_all));
  for (auto& r : runs) EXPECT_EQ(r.get(), expected);
}

}  // namespace
}  // namespace tactus
