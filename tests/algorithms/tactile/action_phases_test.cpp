// Phases of synthetic scraping demonstrations (approach in the air / scraping / retreat).
#include "algorithms/tactile/action_phases.hpp"

#include <gtest/gtest.h>

#include "algorithms/common/angles.hpp"
#include "algorithms/tactile/alignment.hpp"
#include "algorithms/tactile/evaluation.hpp"
#include "synthetic_tactile.hpp"

namespace tactus {
namespace {

using testing::make_scrape_demo;
using testing::ScrapeDemoSpec;

std::vector<int> phase_per_frame(const SeriesPhases& p, int n) {
  std::vector<int> out;
  for (int f = 0; f < n; ++f) out.push_back(p.phase_of_frame(f));
  return out;
}

// Distinct phases: the handle tilts one way while moving down, the other way moving back up.
ScrapeDemoSpec distinct_phases(double scale, double stroke_depth, double trend) {
  ScrapeDemoSpec spec;
  spec.air_tilt = 0.15;
  spec.scale = scale;
  spec.stroke_depth = stroke_depth;
  spec.scrape_trend = trend;
  return spec;
}

TEST(ActionPhases, DefaultAffinityRecoversThreePhasesAtEveryScale) {
  // Intensity scales 0.1 .. 10 (a 200 kPa grip, or a 2 kPa one), weak and strong scraping strokes,
  // with and without a force trend; two seeds each.
  for (double scale : {0.1, 1.0, 10.0}) {
    for (double depth : {0.3, 0.6}) {
      for (double trend : {0.0, 0.5}) {
        for (std::uint64_t seed : {1u, 2u}) {
          Rng rng(seed);
          const auto demo = make_scrape_demo(distinct_phases(scale, depth, trend), rng);
          const ActionPhases r = find_action_phases(demo.series, 3);
          const std::string what = "scale " + std::to_string(scale) + " depth " +
                                   std::to_string(depth) + " trend " + std::to_string(trend) +
                                   " seed " + std::to_string(seed);
          EXPECT_GE(adjusted_rand_index(r.clusters, demo.phase), 0.95) << what;
          EXPECT_GE(adjusted_rand_index(phase_per_frame(r.series[0], demo.series.size()), demo.phase), 0.97) << what;
        }
      }
    }
  }
}

TEST(ActionPhases, RawKernelAffinityLosesThePhasesAtLowContrast) {
  // Why the default is not the thesis's raw K: at low pressures the kernel of every pair is near
  // its maximum (max/min of S about 1.05 here) and the raw graph's cut follows the scraping
  // strokes instead of the phases. The kernel distance with local scaling does not care.
  Rng rng(1);
  const auto demo = make_scrape_demo(distinct_phases(0.1, 0.6, 0.0), rng);
  PhaseOptions raw;
  raw.affinity.kind = AffinityKind::kRawKernel;
  const ActionPhases r = find_action_phases(demo.series, 3, raw);
  EXPECT_LT(r.similarity.maxCoeff() / r.similarity.minCoeff(), 1.1);
  EXPECT_LT(adjusted_rand_index(r.clusters, demo.phase), 0.7);
  const ActionPhases d = find_action_phases(demo.series, 3);
  EXPECT_GE(adjusted_rand_index(d.clusters, demo.phase), 0.95);
}

TEST(ActionPhases, AlikeApproachAndRetreatStillGiveThreeSegmentsInOrder) {
  // Moving down and moving back in the air give the same images: the clusters cannot tell them
  // apart, the contiguous phases can.
  Rng rng(4);
  ScrapeDemoSpec spec;  // air_tilt 0: approach and retreat alike
  const auto demo = make_scrape_demo(spec, rng);
  const ActionPhases r = find_action_phases(demo.series, 3);
  const SeriesPhases& p = r.series[0];
  ASSERT_EQ(p.phases.size(), 3u);
  EXPECT_NEAR(p.phases[1].first_frame, spec.approach_frames, 2);
  EXPECT_NEAR(p.phases[2].first_frame, spec.approach_frames + spec.scrape_frames, 2);
  EXPECT_GE(adjusted_rand_index(phase_per_frame(p, demo.series.size()), demo.phase), 0.97);
  // The two air phases share their cluster, the scraping has another.
  EXPECT_EQ(p.phases[0].cluster, p.phases[2].cluster);
  EXPECT_NE(p.phases[0].cluster, p.phases[1].cluster);
  // Times: phase s covers [boundaries_s[s], boundaries_s[s+1]), 50 Hz frames, the last phase
  // ends one frame period after the last frame.
  ASSERT_EQ(p.boundaries_s.size(), 4u);
  EXPECT_DOUBLE_EQ(p.boundaries_s[0], 0.0);
  EXPECT_DOUBLE_EQ(p.boundaries_s[1], demo.series.t_s[p.phases[1].first_frame]);
  EXPECT_NEAR(p.boundaries_s[3], demo.series.size() / 50.0, 1e-12);
  EXPECT_DOUBLE_EQ(p.phases[0].end_s, p.phases[1].start_s);
}

TEST(ActionPhases, AlignedDemonstrationsAtDifferentGraspPoses) {
  // The skill builder's path: three demonstrations with the spatula grasped at different poses and
  // speeds, aligned to a reference pose from slightly wrong pose estimates, clustered together,
  // then split into three phases each. (The handle here is about a cell wide; much narrower
  // ridges lose most of their shape to interpolation on 20 mm cells when warped.)
  const auto layout = SensorLayout::thesis_default();
  const ImageWarper warper(layout);
  const Se2 reference{0.0, 0.0, deg_to_rad(90.0)};
  const Se2 grasps[3] = {{0.004, 0.002, deg_to_rad(80.0)}, {-0.005, 0.0, deg_to_rad(97.0)},
                         {0.0, -0.006, deg_to_rad(88.0)}};
  const Se2 estimate_error{0.001, -0.001, deg_to_rad(2.0)};
  std::vector<TactileSeries> aligned;
  std::vector<std::vector<int>> truth;
  for (int d = 0; d < 3; ++d) {
    ScrapeDemoSpec spec;
    spec.air_tilt = 0.15;
    spec.handle_width_m = 0.015;
    spec.handle_pose = grasps[d];
    spec.approach_frames = 60 + 20 * d;
    spec.scrape_frames = 200 - 30 * d;
    spec.retreat_frames = 70 + 10 * d;
    Rng rng(10 + d);
    auto demo = make_scrape_demo(spec, rng, layout);
    const Se2 motion = alignment_motion(grasps[d] * estimate_error, reference);
    demo.series.frames = warper.warp_frames(demo.series.frames, motion);
    aligned.push_back(demo.series);
    truth.push_back(demo.phase);
  }
  const ActionPhases r = find_action_phases(aligned, 3);
  ASSERT_EQ(r.series.size(), 3u);
  int offset = 0;
  for (int d = 0; d < 3; ++d) {
    const SeriesPhases& p = r.series[d];
    EXPECT_GE(adjusted_rand_index(phase_per_frame(p, aligned[d].size()), truth[d]), 0.95)
        << "demonstration " << d;
    // Scraping is one cluster across all demonstrations, and no air phase belongs to it.
    EXPECT_EQ(p.phases[1].cluster, r.series[0].phases[1].cluster) << "demonstration " << d;
    EXPECT_GE(p.phases[1].cluster_share, 0.95);
    for (int f = 0; f < aligned[d].size(); ++f) {
      if (truth[d][f] != 1) {
        EXPECT_NE(r.clusters[offset + f], p.phases[1].cluster) << d << ":" << f;
      }
    }
    offset += aligned[d].size();
  }
}

TEST(ActionPhases, SameSeedSameResult) {
  Rng rng(6);
  const auto demo = make_scrape_demo(distinct_phases(1.0, 0.3, 0.0), rng);
  PhaseOptions o;
  o.seed = 77;
  const ActionPhases a = find_action_phases(demo.series, 3, o), b = find_action_phases(demo.series, 3, o);
  EXPECT_EQ(a.clusters, b.clusters);
  EXPECT_EQ(a.series[0].boundaries_s, b.series[0].boundaries_s);
}

TEST(ActionPhases, RejectsBadInput) {
  Rng rng(1);
  ScrapeDemoSpec spec;
  spec.approach_frames = spec.scrape_frames = spec.retreat_frames = 2;
  auto demo = make_scrape_demo(spec, rng);
  EXPECT_THROW(find_action_phases(demo.series, 7), std::invalid_argument);
  EXPECT_THROW(find_action_phases(demo.series, 0), std::invalid_argument);
  demo.series.t_s[3] = -1.0;
  EXPECT_THROW(find_action_phases(demo.series, 2), std::invalid_argument);
  EXPECT_THROW(find_action_phases(std::vector<TactileSeries>{}, 2), std::invalid_argument);
}

}  // namespace
}  // namespace tactus
