#include <gtest/gtest.h>

#include <functional>
#include <variant>
#include <vector>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "dataset_fixture.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/localization_model_json.hpp"

namespace tactus {
namespace {

namespace loc = localization;
using test::synthetic_dataset;
using test::TempDir;

io::LocalizationModelFile fitted(loc::Method method, const io::GraspDataset& d) {
  tasks::LocalizationSetup setup;
  setup.params.phor.particles = 60;
  setup.params.phor.codebook_size = 6;
  std::vector<int> all;
  for (std::size_t i = 0; i < d.grasps.size(); ++i) all.push_back(static_cast<int>(i));
  io::LocalizationModelFile f;
  f.object = d.object;
  f.symmetry_deg = d.symmetry_deg;
  f.features = setup.features;
  f.trained_on_file = "grasps.jsonl";
  f.trained_on_grasps = static_cast<int>(all.size());
  f.model = loc::fit_model(method, tasks::training_grasps(d, all, setup), setup.params, 3);
  return f;
}

class ModelFile : public ::testing::TestWithParam<loc::Method> {};

TEST_P(ModelFile, RoundTripGivesTheSameEstimatesAndBytes) {
  const io::GraspDataset d = synthetic_dataset("knob-handle", 6, 2, {0.5, 0.05});
  const io::LocalizationModelFile f = fitted(GetParam(), d);
  TempDir dir;
  io::write_localization_model(dir.file("m.json"), f);
  const io::LocalizationModelFile r = io::read_localization_model(dir.file("m.json"));
  EXPECT_EQ(loc::model_method(r.model), GetParam());
  EXPECT_EQ(r.object, "knob-handle");
  EXPECT_EQ(r.trained_on_grasps, 6);
  EXPECT_EQ(io::localization_model_to_json(r).dump(), io::localization_model_to_json(f).dump());
  tasks::LocalizationSetup setup;
  const auto obs = tasks::grasp_observations(d.grasps[1], setup);
  const auto a = loc::infer_pose(f.model, {{obs, Se2::identity()}}, 9);
  const auto b = loc::infer_pose(r.model, {{obs, Se2::identity()}}, 9);
  ASSERT_TRUE(a.valid);
  EXPECT_EQ(a.pose.x, b.pose.x);
  EXPECT_EQ(a.pose.y, b.pose.y);
  EXPECT_EQ(a.pose.theta, b.pose.theta);
  EXPECT_EQ(a.modes.size(), b.modes.size());
}

INSTANTIATE_TEST_SUITE_P(AllMethods, ModelFile,
                         ::testing::Values(loc::Method::kVoting, loc::Method::kIcp, loc::Method::kPhor),
                         [](const auto& info) { return loc::method_name(info.param); });

std::string load_error(const nlohmann::ordered_json& doc) {
  try {
    io::localization_model_from_json(doc, "m.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ModelFile, KeepsTheReachableAnglesAndReadsOlderFilesWithout) {
  const io::GraspDataset d = synthetic_dataset("knob-handle", 5, 4);
  for (loc::Method m : {loc::Method::kVoting, loc::Method::kIcp, loc::Method::kPhor}) {
    const io::LocalizationModelFile f = fitted(m, d);
    const auto j = io::localization_model_to_json(f);
    ASSERT_EQ(j["model"]["reachable_angles_rad"].size(), 5u) << loc::method_name(m);
    EXPECT_EQ(j["params"]["angle_prior"]["from_training"], true);
    const auto reachable = [](const io::LocalizationModelFile& file) {
      return std::visit([](const auto& model) { return model.reachable; }, file.model);
    };
    const loc::ReachableAngles r = reachable(io::localization_model_from_json(j, "m.json"));
    EXPECT_EQ(r.angles(), reachable(f).angles());
    EXPECT_EQ(r.margin(), reachable(f).margin());
    EXPECT_EQ(r.fill_gap(), reachable(f).fill_gap());
    for (const auto& g : d.grasps) EXPECT_TRUE(r.contains(deg_to_rad(g.true_pose->angle_deg)));

    // A file from before the prior (no angle_prior, no reachable angles): every angle reachable.
    auto old = j;
    old["params"].erase("angle_prior");
    old["model"].erase("reachable_angles_rad");
    EXPECT_FALSE(reachable(io::localization_model_from_json(old, "m.json")).restricts());

    auto bad = j;
    bad["params"]["angle_prior"]["margin_rad"] = -1.0;
    EXPECT_NE(load_error(bad).find("m.json: params.angle_prior.margin_rad"), std::string::npos) << load_error(bad);
    bad = j;
    bad["model"]["reachable_angles_rad"][1] = "x";
    EXPECT_NE(load_error(bad).find("m.json: model.reachable_angles_rad[1]: expected a number"), std::string::npos)
        << load_error(bad);
  }
}

TEST(ModelFileErrors, NameTheField) {
  const io::GraspDataset d = synthetic_dataset("tape", 4, 2);
  const auto voting = io::localization_model_to_json(fitted(loc::Method::kVoting, d));
  const auto phor = io::localization_model_to_json(fitted(loc::Method::kPhor, d));
  const auto icp = io::localization_model_to_json(fitted(loc::Method::kIcp, d));
  auto j = voting;
  j["method"] = "hough";
  EXPECT_NE(load_error(j).find("m.json: method: unknown localization method 'hough'; choose voting|icp|phor"), std::string::npos) << load_error(j);
  j = voting;
  j["params"]["neighbors"] = 0;
  EXPECT_NE(load_error(j).find("m.json: params.neighbors: 0 is out of range"), std::string::npos) << load_error(j);
  j = voting;
  j["params"]["grid_rotations"] = 3;
  EXPECT_NE(load_error(j).find("grid_rotations must be 1, 2 or 4"), std::string::npos) << load_error(j);
  j = voting;
  j["model"]["relative_pose"].erase(0);
  EXPECT_NE(load_error(j).find("m.json: model.relative_pose"), std::string::npos) << load_error(j);
  j = voting;
  j["model"]["appearance_kpa"][2][4] = "x";
  EXPECT_NE(load_error(j).find("m.json: model.appearance_kpa[2][4]: expected a number"), std::string::npos) << load_error(j);
  j = icp;
  j["params"]["init"] = "random";
  EXPECT_NE(load_error(j).find("m.json: params.init: unknown ICP initialization 'random'"), std::string::npos) << load_error(j);
  j = phor;
  j["model"]["nodes"][0]["parent"] = 0;
  EXPECT_NE(load_error(j).find("m.json: model: phor model: node 0: parent must be a later node"), std::string::npos) << load_error(j);
  j = phor;
  j["model"]["correction"] = {1, 2};
  EXPECT_NE(load_error(j).find("m.json: model.correction: 2 values; expected 3"), std::string::npos) << load_error(j);
  j = phor;
  j.erase("features");
  EXPECT_NE(load_error(j).find("m.json: missing field 'features'"), std::string::npos) << load_error(j);
  j = voting;
  j["version"] = 7;
  EXPECT_NE(load_error(j).find("version 7 is not supported"), std::string::npos) << load_error(j);
}

TEST(ModelFile, KeepsTheSpreadScaleAndFusePhasesAndReadsOlderFilesWithout) {
  const io::GraspDataset d = synthetic_dataset("tape", 4, 2);
  io::LocalizationModelFile f = fitted(loc::Method::kVoting, d);
  f.spread_scale = io::SpreadScaleRecord{1.25, 0.75, 20, 5};
  f.frames = io::FrameChoice::kFuse;
  f.fuse_phases = {io::FramePhase::kRest, io::FramePhase::kLift};
  const auto j = io::localization_model_to_json(f);
  EXPECT_EQ(j["spread_scale"]["position"], 1.25);
  EXPECT_EQ(j["features"]["fuse_phases"], nlohmann::ordered_json::array({"rest", "lift"}));
  const io::LocalizationModelFile r = io::localization_model_from_json(j, "m.json");
  ASSERT_TRUE(r.spread_scale.has_value());
  EXPECT_EQ(r.spread_scale->position, 1.25);
  EXPECT_EQ(r.spread_scale->angle, 0.75);
  EXPECT_EQ(r.spread_scale->trials, 20);
  EXPECT_EQ(r.spread_scale->folds, 5);
  EXPECT_EQ(r.fuse_phases, f.fuse_phases);
  EXPECT_EQ(io::localization_model_to_json(r).dump(), j.dump());
  // Older files: no scale (factor 1 at inference), fused frames of the rest phase only.
  auto old = j;
  old.erase("spread_scale");
  old["features"].erase("fuse_phases");
  const io::LocalizationModelFile o = io::localization_model_from_json(old, "m.json");
  EXPECT_FALSE(o.spread_scale.has_value());
  EXPECT_EQ(o.fuse_phases, std::vector<io::FramePhase>{io::FramePhase::kRest});
  // Frames last: no fuse_phases written.
  f.frames = io::FrameChoice::kLast;
  EXPECT_FALSE(io::localization_model_to_json(f)["features"].contains("fuse_phases"));
}

TEST(ModelFileErrors, NameTheSpreadScaleAndFusePhaseFields) {
  const io::GraspDataset d = synthetic_dataset("tape", 4, 2);
  io::LocalizationModelFile f = fitted(loc::Method::kVoting, d);
  f.spread_scale = io::SpreadScaleRecord{1.5, 1.2, 20, 5};
  f.frames = io::FrameChoice::kFuse;
  const auto good = io::localization_model_to_json(f);
  const auto expect = [&](const std::function<void(nlohmann::ordered_json&)>& edit, const std::string& message) {
    auto j = good;
    edit(j);
    EXPECT_NE(load_error(j).find(message), std::string::npos) << load_error(j);
  };
  expect([](auto& j) { j["spread_scale"]["position"] = -1.0; }, "m.json: spread_scale.position: must be > 0");
  expect([](auto& j) { j["spread_scale"]["angle"] = 0.0; }, "m.json: spread_scale.angle: must be > 0");
  expect([](auto& j) { j["spread_scale"]["position"] = "wide"; }, "m.json: spread_scale.position: expected a number, got string");
  expect([](auto& j) { j["spread_scale"].erase("angle"); }, "m.json: spread_scale: missing field 'angle'");
  expect([](auto& j) { j["spread_scale"]["trials"] = 2.5; }, "m.json: spread_scale.trials: expected an integer");
  expect([](auto& j) { j["spread_scale"]["folds"] = 101; }, "m.json: spread_scale.folds: 101 is out of range; allowed: 0 .. 100");
  expect([](auto& j) { j["spread_scale"] = 2.0; }, "m.json: spread_scale: expected an object");
  expect([](auto& j) { j["features"]["fuse_phases"] = {"rest", "squeeze"}; },
         "m.json: features.fuse_phases[1]: unknown frame phase 'squeeze'; choose closing|settling|rest|lift");
  expect([](auto& j) { j["features"]["fuse_phases"] = nlohmann::ordered_json::array(); },
         "m.json: features.fuse_phases: expected a non-empty list of phase names");
  expect([](auto& j) { j["features"]["fuse_phases"] = {3}; }, "m.json: features.fuse_phases[0]: expected a string");
}

TEST(ModelFileErrors, UnreadableFiles) {
  TempDir dir;
  io::write_file_atomic(dir.file("bad.json"), "{\"format\": ");
  try {
    io::read_localization_model(dir.file("bad.json"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json: not valid JSON"), std::string::npos) << e.what();
  }
  EXPECT_THROW(io::read_localization_model(dir.file("none.json")), InputError);
}

}  // namespace
}  // namespace tactus
