// In-hand push / pull actions in the simulator and the time-series experiment on them (thesis 4.3):
// the handle really moves through the grip, the images change, same seed gives the same bytes
// on any number of threads, and the DTW similarity separates pushes from pulls.
// tactus-test-labels: threaded one-process
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "algorithms/tactile/dtw.hpp"
#include "engine/io/recording.hpp"
#include "engine/scene/object_model.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/tasks/grasp_collection.hpp"
#include "engine/tasks/inhand_actions.hpp"
#include "engine/tasks/timeseries_experiment.hpp"

namespace tactus {
namespace {

namespace fs = std::filesystem;
using tasks::InHandAction;

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Displacement of the object's grip point in the hand between the first and last frame.
Eigen::Vector2d grip_point_motion_m(const io::Recording& r, const scene::ObjectModel& object) {
  const auto at = [&](const scene::InHandPose& p) {
    const double a = deg_to_rad(p.angle_deg);
    const Eigen::Vector2d g = object.grasp.grip_point_m;
    return Eigen::Vector2d(0.01 * p.x_cm + std::cos(a) * g.x() - std::sin(a) * g.y(),
                           0.01 * p.y_cm + std::sin(a) * g.x() + std::cos(a) * g.y());
  };
  return at(*r.frames.back().object_in_hand) - at(*r.frames.front().object_in_hand);
}

// Four pushes and four pulls of the screwdriver, recorded once for the whole suite on 2 threads.
class InHandActions : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / ("tactus_inhand_actions_" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    object_ = new scene::ObjectModel(scene::load_object("screwdriver"));
    tasks::ActionSetOptions o;
    o.count = 4;
    o.threads = 2;
    actions_ = new std::vector<tasks::ActionSummary>(
        tasks::record_inhand_actions(scene::load_scene("grasp"), *object_, o, 11, *dir_ / "two_threads"));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete actions_;
    delete object_;
    delete dir_;
  }
  static fs::path* dir_;
  static scene::ObjectModel* object_;
  static std::vector<tasks::ActionSummary>* actions_;
};
fs::path* InHandActions::dir_ = nullptr;
scene::ObjectModel* InHandActions::object_ = nullptr;
std::vector<tasks::ActionSummary>* InHandActions::actions_ = nullptr;

TEST_F(InHandActions, HandleSlidesThroughTheGripInThePushDirection) {
  ASSERT_EQ(actions_->size(), 8u);
  for (std::size_t i = 0; i < actions_->size(); ++i) {
    const auto& a = (*actions_)[i];
    const InHandAction expected = i < 4 ? InHandAction::kPush : InHandAction::kPull;
    EXPECT_EQ(a.params.action, expected);
    EXPECT_EQ(a.file.filename().string(), tasks::action_file_name(expected, static_cast<int>(i % 4)));
    const io::Recording r = io::read_recording(a.file);
    EXPECT_EQ(r.header.task, tasks::action_name(expected));
    EXPECT_EQ(r.header.object, "screwdriver");
    ASSERT_EQ(static_cast<int>(r.frames.size()), a.frames);
    ASSERT_TRUE(r.frames.front().object_in_hand && r.frames.back().object_in_hand);
    // The recorded truth: the grip point moved along the push direction by most of the pusher's
    // travel, and little across it.
    const Eigen::Vector2d moved = grip_point_motion_m(r, *object_);
    const double dir = deg_to_rad(a.params.push_direction_deg);
    const Eigen::Vector2d d(std::cos(dir), std::sin(dir));
    EXPECT_GT(moved.dot(d), 0.5 * a.params.distance_m) << a.file;
    EXPECT_LT(moved.dot(d), a.params.distance_m + 0.01) << a.file;
    EXPECT_NEAR(100.0 * moved.dot(d), a.travel_cm, 1e-9);
    // Push: towards the blade (+ object x); pull: back towards the butt.
    const double axis = deg_to_rad(r.frames.front().object_in_hand->angle_deg);
    const double along = moved.dot(Eigen::Vector2d(std::cos(axis), std::sin(axis)));
    if (expected == InHandAction::kPush) {
      EXPECT_GT(along, 0.02) << a.file;
    } else {
      EXPECT_LT(along, -0.02) << a.file;
    }
    // The images change well beyond the sensor's 1.8 kPa detection step.
    EXPECT_GT(a.max_image_change_kpa, 4.0) << a.file;
    // Hold before the pusher arrives (0.3 s, 15 frames): the tool rests in the static grip.
    EXPECT_EQ(r.frames[0].sensors.pressure.pressure_kpa.size(), 128);
    const auto& p0 = *r.frames[0].object_in_hand;
    const auto& p5 = *r.frames[5].object_in_hand;
    EXPECT_LT(std::hypot(p5.x_cm - p0.x_cm, p5.y_cm - p0.y_cm), 0.1) << a.file;
    // Starts within the protocol's ranges.
    const tasks::ActionProtocol p;
    EXPECT_GE(a.params.start_pose.angle_deg, p.angle_min_deg);
    EXPECT_LE(a.params.start_pose.angle_deg, p.angle_max_deg);
    EXPECT_GE(a.params.speed_mps, 0.01 * p.speed_min_cm_s);
    EXPECT_LE(a.params.speed_mps, 0.01 * p.speed_max_cm_s);
  }
}

TEST_F(InHandActions, SlowerActionsHaveLongerSeries) {
  // Frames follow the pusher's travel time (distance / speed) plus the holds.
  for (const auto& a : *actions_) {
    const tasks::ActionProtocol p;
    const double expected_s = p.hold_before_s + (0.01 * p.approach_gap_cm + a.params.distance_m) / a.params.speed_mps + p.hold_after_s;
    EXPECT_NEAR(a.duration_s, expected_s, 0.002) << a.file;
    EXPECT_NEAR(a.frames, expected_s * 50.0, 1.5) << a.file;
  }
}

TEST_F(InHandActions, SameSeedSameBytesOnOneThread) {
  tasks::ActionSetOptions o;
  o.count = 4;
  o.threads = 1;
  const auto again = tasks::record_inhand_actions(scene::load_scene("grasp"), *object_, o, 11, *dir_ / "one_thread");
  ASSERT_EQ(again.size(), actions_->size());
  for (std::size_t i = 0; i < again.size(); ++i) {
    EXPECT_EQ(read_all(again[i].file), read_all((*actions_)[i].file)) << again[i].file;
  }
}

TEST_F(InHandActions, DrawsAreSeededAndSided) {
  const tasks::ActionProtocol p;
  Rng a(5), b(5);
  for (int k = 0; k < 20; ++k) {
    const auto x = tasks::draw_action(InHandAction::kPush, *object_, p, a);
    const auto y = tasks::draw_action(InHandAction::kPush, *object_, p, b);
    EXPECT_EQ(x.start_pose.x_cm, y.start_pose.x_cm);
    EXPECT_EQ(x.speed_mps, y.speed_mps);
  }
  Rng r(9);
  for (int k = 0; k < 50; ++k) {
    for (const auto kind : {InHandAction::kPush, InHandAction::kPull}) {
      const auto d = tasks::draw_action(kind, *object_, p, r);
      // The grip point starts on the -axis side of the pad centre for a push, on the +axis side for a pull.
      const double a = deg_to_rad(d.start_pose.angle_deg);
      const Eigen::Vector2d u(std::cos(a), std::sin(a));
      const Eigen::Vector2d grip = Eigen::Vector2d(0.01 * d.start_pose.x_cm, 0.01 * d.start_pose.y_cm) +
                                   object_->grasp.grip_point_m.x() * u;
      const double along_cm = 100.0 * grip.dot(u);
      if (kind == InHandAction::kPush) {
        EXPECT_LE(along_cm, -p.start_min_cm + 1e-9);
        EXPECT_GE(along_cm, -p.start_max_cm - 1e-9);
      } else {
        EXPECT_GE(along_cm, p.start_min_cm - 1e-9);
        EXPECT_LE(along_cm, p.start_max_cm + 1e-9);
      }
      // Push direction within the jitter of the axis (push) or of the reversed axis (pull).
      const double axis = kind == InHandAction::kPush ? a : a + kPi;
      EXPECT_LE(std::abs(rad_to_deg(angle_diff(deg_to_rad(d.push_direction_deg), axis))), p.direction_jitter_deg + 1e-9);
    }
  }
}

TEST_F(InHandActions, NamesAndBadNames) {
  EXPECT_EQ(tasks::action_from_name("push"), InHandAction::kPush);
  EXPECT_EQ(tasks::action_from_name("pull"), InHandAction::kPull);
  try {
    (void)tasks::action_from_name("shove");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("push or pull"), std::string::npos) << e.what();
  }
  EXPECT_EQ(tasks::action_file_name(InHandAction::kPull, 7), "pull_07.jsonl");
  EXPECT_EQ(tasks::series_localization_from_name("true-pose"), tasks::SeriesLocalization::kTruePose);
  EXPECT_THROW((void)tasks::series_localization_from_name("gps"), InputError);
}

// The time-series pipeline on the 4 + 4 actions: localize on the first image (voting, a model from
// a small grasp dataset), align, subtract, standardize, DTW: pushes and pulls separate.
TEST_F(InHandActions, TimeSeriesSimilaritySeparatesPushFromPull) {
  std::vector<io::Recording> recs;
  std::vector<std::string> names;
  for (const auto& a : *actions_) {
    recs.push_back(io::read_recording(a.file));
    names.push_back(a.file.filename().string());
  }
  tasks::GraspCollectionOptions g = tasks::default_grasp_options();
  g.count = 16;
  const io::GraspDataset data = tasks::collect_grasps(scene::load_scene("grasp"), *object_, g, 3);
  std::vector<int> all;
  for (int i = 0; i < static_cast<int>(data.grasps.size()); ++i) all.push_back(i);
  tasks::TimeseriesOptions o;
  o.threads = 2;
  const auto model = localization::fit_model(o.setup.method, tasks::training_grasps(data, all, o.setup), o.setup.params, 0);

  for (const auto how : {tasks::SeriesLocalization::kVoting, tasks::SeriesLocalization::kTruePose}) {
    o.localization = how;
    const auto r = tasks::run_timeseries_experiment(recs, names, *object_, &model, o);
    SCOPED_TRACE(r.localization);
    ASSERT_EQ(r.classes, (std::vector<std::string>{"push", "pull"}));
    ASSERT_EQ(r.similarity.rows(), 8);
    EXPECT_EQ(r.failed_localizations, 0);
    EXPECT_GE(r.loo_1nn_accuracy, 7.0 / 8.0);
    EXPECT_GT(r.within_mean, r.between_mean);
    for (double w : r.class_within_mean) EXPECT_GT(w, r.between_mean);
    for (int i = 0; i < 8; ++i) EXPECT_NEAR(r.similarity(i, i), 1.0, 1e-12);
    EXPECT_TRUE(r.dtw.isApprox(r.dtw.transpose()));
    if (how == tasks::SeriesLocalization::kTruePose) {
      EXPECT_EQ(r.mean_position_error_cm, 0.0);
    } else {
      // First-image voting localization is inexact but not wild (thesis: inexact localization).
      EXPECT_LT(r.mean_position_error_cm, 2.0);
      EXPECT_LT(r.mean_angle_error_deg, 15.0);
    }
    const auto files = tasks::write_timeseries_files(*dir_ / ("out_" + r.localization), r);
    for (const auto& f : files) EXPECT_GT(fs::file_size(f), 0u) << f;
    EXPECT_EQ(read_all(*dir_ / ("out_" + r.localization) / "fig4_3.png").substr(1, 3), "PNG");
  }
  // Voting needs a model.
  o.localization = tasks::SeriesLocalization::kVoting;
  EXPECT_THROW((void)tasks::run_timeseries_experiment(recs, names, *object_, nullptr, o), InputError);
}

TEST(TimeSeriesDtw, ThreadedMatrixEqualsTheLibraryMatrixBitForBit) {
  Rng rng(4);
  const auto layout = SensorLayout::thesis_default();
  std::vector<Eigen::MatrixXd> series;
  for (int s = 0; s < 5; ++s) {
    Eigen::MatrixXd f(128, 12 + 3 * s);
    for (Eigen::Index i = 0; i < f.size(); ++i) f.data()[i] = rng.normal();
    series.push_back(f);
  }
  const KernelSimilarity k(*layout);
  for (int w : {-1, 4}) {
    const Eigen::MatrixXd a = dtw_similarity_matrix(k, series, w);
    for (int threads : {1, 3}) {
      const Eigen::MatrixXd b = tasks::dtw_matrix(k, series, w, threads);
      ASSERT_EQ(a.rows(), b.rows());
      for (Eigen::Index i = 0; i < a.size(); ++i) EXPECT_EQ(a.data()[i], b.data()[i]);
    }
  }
}

TEST(TimeSeriesMeasures, WithinAndBetweenMeans) {
  Eigen::MatrixXd s(4, 4);
  s << 1, 0.9, 0.2, 0.3,  //
      0.9, 1, 0.4, 0.1,   //
      0.2, 0.4, 1, 0.7,   //
      0.3, 0.1, 0.7, 1;
  double w = 0, b = 0;
  std::vector<double> per;
  tasks::within_between(s, {0, 0, 1, 1}, w, b, per);
  EXPECT_DOUBLE_EQ(w, 0.8);
  EXPECT_DOUBLE_EQ(b, 0.25);
  ASSERT_EQ(per.size(), 2u);
  EXPECT_DOUBLE_EQ(per[0], 0.9);
  EXPECT_DOUBLE_EQ(per[1], 0.7);
}

}  // namespace
}  // namespace tactus
