// Issue 20: the model file carries the calibration of its spread. `localize fit` fits the position
// and angle scales by the inner cross-validation on its training grasps and stores them;
// `localize infer` (and tactus.localization.infer, the same function) scales every mode's
// covariance by them and says which scale it applied; a file without them reads as scale 1.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "algorithms/common/angles.hpp"
#include "dataset_fixture.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/localization_model_json.hpp"
#include "engine/report/localization_report.hpp"
#include "engine/tasks/localization_eval.hpp"

namespace tactus {
namespace {

namespace loc = localization;
using test::synthetic_dataset;
using test::TempDir;

const loc::SyntheticNoise kNoise{0.5, 0.05};

io::LocalizationModelFile fit_and_read(const io::GraspDataset& d, const TempDir& dir, const tasks::LocalizationSetup& setup = {}) {
  report::fit_localization_model("grasps.jsonl", d, setup, dir.file("m.json").string());
  return io::read_localization_model(dir.file("m.json"));
}

TEST(ModelCalibration, InferScalesEveryCovarianceByTheStoredFactorsSquared) {
  const io::GraspDataset d = synthetic_dataset("tapered-handle", 12, 4, kNoise);
  TempDir dir;
  const io::LocalizationModelFile fitted = fit_and_read(d, dir);
  ASSERT_TRUE(fitted.spread_scale.has_value());
  io::LocalizationModelFile raw = fitted;
  raw.spread_scale.reset();  // as a file written before the scale was stored
  io::LocalizationModelFile known = fitted;
  known.spread_scale = io::SpreadScaleRecord{2.0, 3.0, 7, 5};
  // Through the file, so the factors are the ones read back.
  io::write_localization_model(dir.file("known.json"), known);
  known = io::read_localization_model(dir.file("known.json"));
  const auto a = report::infer_localization("raw.json", raw, "grasps.jsonl", d, 5, 0);
  const auto b = report::infer_localization("known.json", known, "grasps.jsonl", d, 5, 0);
  EXPECT_EQ(a["spread_scale"]["source"], "none");
  EXPECT_EQ(a["spread_scale"]["position"], 1.0);
  EXPECT_EQ(a["spread_scale"]["angle"], 1.0);
  EXPECT_NE(a["spread_scale"]["note"].get<std::string>().find("raw spread"), std::string::npos);
  EXPECT_EQ(b["spread_scale"]["source"], "model file");
  EXPECT_EQ(b["spread_scale"]["position"], 2.0);
  EXPECT_EQ(b["spread_scale"]["angle"], 3.0);
  EXPECT_EQ(b["spread_scale"]["trials"], 7);
  EXPECT_FALSE(b["spread_scale"].contains("note"));
  // cov (x_cm, y_cm, angle_deg) -> D cov D with D = diag(2, 2, 3): x-y entries times 4, angle
  // times 9, position-angle entries times 6; poses and weights untouched.
  const double factor[3] = {2.0, 2.0, 3.0};
  int modes = 0;
  ASSERT_EQ(a["estimates"].size(), b["estimates"].size());
  for (std::size_t e = 0; e < a["estimates"].size(); ++e) {
    const auto& ma = a["estimates"][e]["modes"];
    const auto& mb = b["estimates"][e]["modes"];
    ASSERT_EQ(ma.size(), mb.size());
    for (std::size_t m = 0; m < ma.size(); ++m) {
      EXPECT_EQ(ma[m]["x_cm"], mb[m]["x_cm"]);
      EXPECT_EQ(ma[m]["weight"], mb[m]["weight"]);
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
          const double raw_rc = ma[m]["cov"][r][c].get<double>();
          EXPECT_NEAR(mb[m]["cov"][r][c].get<double>(), raw_rc * factor[r] * factor[c], 1e-12 * (1.0 + std::abs(raw_rc) * 9.0))
              << "estimate " << e << " mode " << m << " cov[" << r << "][" << c << "]";
        }
      }
      ++modes;
    }
  }
  EXPECT_GE(modes, 12);
  // The fitted model's own factors are applied too (and differ from 1 on noisy grasps).
  const auto c = report::infer_localization("m.json", fitted, "grasps.jsonl", d, 5, 0);
  EXPECT_EQ(c["spread_scale"]["position"], fitted.spread_scale->position);
  const double p = fitted.spread_scale->position;
  EXPECT_NEAR(c["estimates"][0]["modes"][0]["cov"][0][0].get<double>(),
              a["estimates"][0]["modes"][0]["cov"][0][0].get<double>() * p * p, 1e-12);
}

// Coverage of the best mode's spread over the grasps of `d`, localized one by one with `file`'s
// model, the covariance scaled by `scale`.
tasks::UncertaintyCalibration held_out_coverage(const io::LocalizationModelFile& file, const io::GraspDataset& d,
                                                const tasks::SpreadScale& scale) {
  tasks::LocalizationSetup setup;
  setup.features = file.features;
  setup.frames = file.frames;
  tasks::UncertaintyCalibration c;
  for (const auto& g : d.grasps) {
    loc::PoseEstimate e = loc::infer_pose(file.model, tasks::grasp_observed_parts(g, setup), 0);
    if (!e.valid) continue;
    tasks::apply_spread_scale(e, scale);
    tasks::add_to_calibration(c, e.modes.front(), tasks::pose_from_in_hand(*g.true_pose), deg_to_rad(d.symmetry_deg));
  }
  return c;
}

// Squared distance of the coverage at 1, 2, 3 sd (per axis pooled, and 2-D) from a Gaussian's.
double mismatch(const tasks::UncertaintyCalibration& c) {
  const double n = c.trials;
  const double axis[3] = {(c.x_1sd + c.y_1sd + c.angle_1sd) / (3 * n), (c.x_2sd + c.y_2sd + c.angle_2sd) / (3 * n),
                          (c.x_3sd + c.y_3sd + c.angle_3sd) / (3 * n)};
  const double pos[3] = {c.position_1sd / n, c.position_2sd / n, c.position_3sd / n};
  double s = 0.0;
  for (int k = 0; k < 3; ++k) {
    s += std::pow(axis[k] - tasks::kGaussianCoverage1d[k], 2) + std::pow(pos[k] - tasks::kGaussianCoverage2d[k], 2);
  }
  return s;
}

TEST(ModelCalibration, FittedScaleGivesHeldOutCoverageNearAGaussiansOnFreshGrasps) {
  // A model of 40 noisy synthetic grasps of the tapered handle (its scale from 20 of them held
  // out in 5 inner folds), then 60 grasps drawn with another seed: the stored scale brings their
  // coverage at 1, 2 and 3 sd within 15 points of a Gaussian's (pooled x, y, angle; and 2-D
  // position), and closer to it than the raw spread.
  const io::GraspDataset train = synthetic_dataset("tapered-handle", 40, 4, kNoise);
  const io::GraspDataset fresh = synthetic_dataset("tapered-handle", 60, 21, kNoise);
  TempDir dir;
  const io::LocalizationModelFile file = fit_and_read(train, dir);
  ASSERT_TRUE(file.spread_scale.has_value());
  const io::SpreadScaleRecord s = *file.spread_scale;
  EXPECT_EQ(s.folds, 5);
  EXPECT_EQ(s.trials, 20);
  EXPECT_NE(s.position, 1.0);
  const auto calibrated = held_out_coverage(file, fresh, {s.position, s.angle, s.trials, s.folds});
  const auto raw = held_out_coverage(file, fresh, {});
  ASSERT_EQ(calibrated.trials, 60);
  const double n = calibrated.trials;
  const auto& c = calibrated;
  const double axis[3] = {(c.x_1sd + c.y_1sd + c.angle_1sd) / (3 * n), (c.x_2sd + c.y_2sd + c.angle_2sd) / (3 * n),
                          (c.x_3sd + c.y_3sd + c.angle_3sd) / (3 * n)};
  const double pos[3] = {c.position_1sd / n, c.position_2sd / n, c.position_3sd / n};
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(axis[k], tasks::kGaussianCoverage1d[k], 0.15) << (k + 1) << " sd per axis";
    EXPECT_NEAR(pos[k], tasks::kGaussianCoverage2d[k], 0.15) << (k + 1) << " sd 2-D";
  }
  EXPECT_LT(mismatch(calibrated), mismatch(raw));
}

TEST(ModelCalibration, NoFoldsStoresFactorOneAndTheSameDataGivesTheSameBytes) {
  const io::GraspDataset d = synthetic_dataset("knob-handle", 10, 6, kNoise);
  TempDir dir;
  tasks::LocalizationSetup none;
  none.calibration_folds = 0;
  const tasks::SpreadScale s = tasks::model_spread_scale(d, none);
  EXPECT_EQ(s.position, 1.0);
  EXPECT_EQ(s.angle, 1.0);
  EXPECT_EQ(s.trials, 0);
  EXPECT_EQ(s.folds, 0);
  const io::LocalizationModelFile f = fit_and_read(d, dir, none);
  ASSERT_TRUE(f.spread_scale.has_value());
  EXPECT_EQ(f.spread_scale->folds, 0);
  EXPECT_EQ(f.spread_scale->position, 1.0);
  // Deterministic: fitting again writes the same bytes, scale included.
  const std::string first = io::read_file(dir.file("m.json"));
  tasks::LocalizationSetup calibrated;
  fit_and_read(d, dir, calibrated);
  const std::string a = io::read_file(dir.file("m.json"));
  fit_and_read(d, dir, calibrated);
  EXPECT_EQ(io::read_file(dir.file("m.json")), a);
  EXPECT_NE(a, first);
  // Up to 20 grasps held out, but one of the 10 always trains: 9 held out in 5 inner folds.
  const tasks::SpreadScale t = tasks::model_spread_scale(d, calibrated);
  EXPECT_EQ(t.folds, 5);
  EXPECT_EQ(t.trials, 9);
}

}  // namespace
}  // namespace tactus
