// Phases and principal components of a demonstration recorded in the simulator: the gripper holds
// the spatula (scene "scrape"), moves down onto the table, scrapes along it and moves back up,
// while the tactile sensor records at 50 Hz. The true phases are when the spatula touches a static
// surface. The simulator evolves, so the bounds below are loose; docs/tactile-analysis.md has the
// figures for the three scraping scenes.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "algorithms/tactile/action_phases.hpp"
#include "algorithms/tactile/evaluation.hpp"
#include "algorithms/tactile/pca.hpp"
#include "engine/io/tactile_csv.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/sensors/tactile_sensor.hpp"
#include "engine/tasks/grasp.hpp"
#include "engine/world/world.hpp"
#include "run_cli.hpp"

namespace tactus {
namespace {

// Commanded motion (hand offsets from the start pose): hold 1 s, down 7.5 cm in 1.5 s (the
// blade meets the table on the way and is pressed into it), scrape 12 cm along x in 3 s, back up
// in 1.5 s, hold 1 s.
constexpr double kScrapeStartS = 2.5, kScrapeEndS = 5.5, kEndS = 8.0;

Eigen::Vector3d hand_offset(double t) {
  const double down = 0.075, along = 0.12;
  if (t < 1.0) return Eigen::Vector3d::Zero();
  if (t < kScrapeStartS) return {0.0, 0.0, -down * (t - 1.0) / 1.5};
  if (t < kScrapeEndS) return {along * (t - kScrapeStartS) / 3.0, 0.0, -down};
  if (t < 7.0) return {along, 0.0, -down * (1.0 - (t - kScrapeEndS) / 1.5)};
  return {along, 0.0, 0.0};
}

struct Recording {
  TactileSeries series;
  std::vector<int> phase;  // 0 before the first contact, 1 in contact, 2 after the last
  double contact_start_s = 0.0, contact_end_s = 0.0;
};

Recording record_scrape(const std::string& scene_name) {
  const scene::SceneSpec spec = scene::load_scene(scene_name);
  world::World world(spec, 1);
  sensors::TactileSensor sensor(world, spec.tactile);
  std::vector<TactileImage> images;
  std::vector<double> times;
  std::vector<bool> contact;
  const world::SimBody* tool = world.held_object();
  sensor.add_listener([&](const sensors::TactileFrame& f) {
    images.push_back(f.pressure);
    times.push_back(f.t);
    int points = 0;
    for (const auto& body : world.bodies()) {
      if (body.get() != tool && body->kind == world::BodyKind::kStatic) {
        points += tasks::contact_points_between(world, *tool, *body);
      }
    }
    contact.push_back(points > 0);
  });
  const Eigen::Isometry3d start = world.gripper().hand_pose();
  while (world.time_s() < kEndS) {
    Eigen::Isometry3d target = start;
    target.translation() += hand_offset(world.time_s());
    world.gripper().set_target(target);
    world.step();
  }
  Recording r;
  r.series = TactileSeries::from_images(images, times);
  int first = -1, last = -1;
  for (int f = 0; f < static_cast<int>(contact.size()); ++f) {
    if (contact[static_cast<std::size_t>(f)]) {
      if (first < 0) first = f;
      last = f;
    }
  }
  EXPECT_GE(first, 0) << scene_name << ": the spatula never touched the table";
  r.contact_start_s = times[static_cast<std::size_t>(std::max(first, 0))];
  r.contact_end_s = times[static_cast<std::size_t>(std::max(last, 0))];
  for (int f = 0; f < static_cast<int>(times.size()); ++f) r.phase.push_back(f < first ? 0 : f <= last ? 1 : 2);
  return r;
}

std::vector<int> phase_per_frame(const SeriesPhases& p, int n) {
  std::vector<int> out;
  for (int f = 0; f < n; ++f) out.push_back(p.phase_of_frame(f));
  return out;
}

TEST(SimulatedScrape, ThreePhasesFollowTheContact) {
  const Recording rec = record_scrape("scrape");
  ASSERT_GE(rec.series.size(), 390);
  const ActionPhases r = find_action_phases(rec.series, 3);
  const SeriesPhases& p = r.series[0];
  // The images change as soon as the blade is pressed onto the table: the scraping phase starts
  // within 0.45 s of the first contact. It ends when the images settle after lift-off, which can
  // take a little longer than the contact (the spatula rocks back in the grip).
  EXPECT_NEAR(p.boundaries_s[1], rec.contact_start_s, 0.45);
  EXPECT_GT(p.boundaries_s[2], rec.contact_end_s - 0.45);
  EXPECT_LT(p.boundaries_s[2], rec.contact_end_s + 1.0);
  EXPECT_GE(adjusted_rand_index(phase_per_frame(p, rec.series.size()), rec.phase), 0.7);
  // Scraping is a cluster of its own.
  EXPECT_NE(p.phases[1].cluster, p.phases[0].cluster);
}

TEST(SimulatedScrape, FirstComponentMovesInContact) {
  const Recording rec = record_scrape("scrape");
  // The first principal component moves far from its air value while scraping (thesis Fig. 3.1).
  const PcaModel pca = fit_pca(rec.series.frames, 2);
  const Eigen::MatrixXd scores = pca.project_frames(rec.series.frames, 1);
  double air_mean = 0.0, air_sq = 0.0, scrape_dev = 0.0;
  int air = 0, scrape = 0;
  for (int f = 0; f < rec.series.size(); ++f) {
    if (rec.series.t_s[f] < 2.0) {
      air_mean += scores(0, f);
      air_sq += scores(0, f) * scores(0, f);
      ++air;
    }
  }
  air_mean /= air;
  const double air_std = std::sqrt(std::max(0.0, air_sq / air - air_mean * air_mean));
  for (int f = 0; f < rec.series.size(); ++f) {
    if (rec.series.t_s[f] > 3.0 && rec.series.t_s[f] < 5.0) {
      scrape_dev += std::abs(scores(0, f) - air_mean);
      ++scrape;
    }
  }
  EXPECT_GT(scrape_dev / scrape, 10.0 * air_std + 1e-9);
}

TEST(SimulatedScrape, PhasesCommandOnTheRecording) {
  const Recording rec = record_scrape("scrape");
  test_cli::Scratch dir;
  io::write_tactile_csv(dir.path("scrape.csv"), rec.series);
  const auto run = dir.run("phases --frames scrape.csv --k 3 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  EXPECT_NEAR(j["series"][0]["boundaries_s"][1].get<double>(), rec.contact_start_s, 0.45);
  EXPECT_NEAR(j["series"][0]["boundaries_s"][2].get<double>(), rec.contact_end_s, 1.0);
}

}  // namespace
}  // namespace tactus
