#include <gtest/gtest.h>

#include "algorithms/common/angles.hpp"
#include "algorithms/localization/icp.hpp"
#include "algorithms/localization/phor.hpp"
#include "algorithms/localization/pose_error.hpp"
#include "algorithms/localization/reachable_angles.hpp"
#include "algorithms/localization/voting.hpp"
#include "scenes.hpp"

namespace tactus::localization {
namespace {

using test::alone;
using test::grasp_at;

double deg(double d) { return deg_to_rad(d); }

TEST(ReachableAngles, ContainsWrapsAroundHalfATurn) {
  // 179 degrees with a 5 degree margin reaches -178 (3 degrees away across the wrap), not -170.
  const ReachableAngles r({deg(179.0)}, deg(5.0));
  EXPECT_TRUE(r.restricts());
  EXPECT_TRUE(r.contains(deg(179.0)));
  EXPECT_TRUE(r.contains(deg(-178.0)));
  EXPECT_TRUE(r.contains(deg(175.0)));
  EXPECT_FALSE(r.contains(deg(-170.0)));
  EXPECT_FALSE(r.contains(deg(170.0)));
  EXPECT_FALSE(r.contains(0.0));
  // Angles are stored wrapped and sorted: 361 degrees is 1 degree.
  const ReachableAngles w({deg(361.0), deg(-90.0)}, 1e-12);
  ASSERT_EQ(w.angles().size(), 2u);
  EXPECT_NEAR(w.angles()[0], deg(-90.0), 1e-12);
  EXPECT_NEAR(w.angles()[1], deg(1.0), 1e-12);
  EXPECT_TRUE(w.contains(deg(1.0)));
  EXPECT_TRUE(w.contains(deg(-359.0)));
  EXPECT_FALSE(w.contains(deg(1.1)));
}

TEST(ReachableAngles, EmptyOrSwitchedOffContainsEveryAngle) {
  const ReachableAngles any;
  EXPECT_FALSE(any.restricts());
  for (double a : {-180.0, -90.0, 0.0, 45.0, 180.0}) EXPECT_TRUE(any.contains(deg(a)));

  const std::vector<TrainingGrasp> grasps = {{{}, Se2{0.0, 0.0, deg(10.0)}}, {{}, Se2{0.0, 0.0, deg(-30.0)}}};
  AnglePriorParams off;
  off.from_training = false;
  EXPECT_FALSE(ReachableAngles::from_training(grasps, off).restricts());
  AnglePriorParams on;
  on.margin_rad = deg(20.0);
  on.fill_gap_rad = 0.0;
  const ReachableAngles r = ReachableAngles::from_training(grasps, on);
  ASSERT_EQ(r.angles().size(), 2u);
  EXPECT_NEAR(r.angles()[0], deg(-30.0), 1e-12);
  EXPECT_NEAR(r.margin(), deg(20.0), 1e-15);
  EXPECT_TRUE(r.contains(deg(-49.9)));
  EXPECT_TRUE(r.contains(deg(29.9)));
  EXPECT_FALSE(r.contains(deg(31.0)));
  EXPECT_FALSE(r.contains(deg(190.0)));
  EXPECT_THROW(ReachableAngles({0.0}, -0.1), std::invalid_argument);
}

TEST(ReachableAngles, FillsGapsUpToTheGivenWidthRoundTheCircle) {
  // 0 and 80 degrees, margin 10, gaps up to 90 filled: 40 is reachable (80 degree gap), the
  // other gap (280 degrees, from 80 round to 360) is not, beyond the margins.
  const ReachableAngles r({0.0, deg(80.0)}, deg(10.0), deg(90.0));
  EXPECT_TRUE(r.contains(deg(40.0)));
  EXPECT_TRUE(r.contains(deg(89.0)));
  EXPECT_FALSE(r.contains(deg(91.0)));
  EXPECT_FALSE(r.contains(deg(180.0)));
  EXPECT_FALSE(r.contains(deg(-11.0)));
  // A 100 degree gap stays out, but for the margins.
  const ReachableAngles wide({0.0, deg(100.0)}, deg(10.0), deg(90.0));
  EXPECT_FALSE(wide.contains(deg(50.0)));
  EXPECT_TRUE(wide.contains(deg(91.0)));
  // The gap across +-180 degrees: 170 and -130 are 60 degrees apart.
  const ReachableAngles back({deg(170.0), deg(-130.0), 0.0}, deg(5.0), deg(90.0));
  for (double a : {180.0, -180.0, -170.0, -150.0, 175.0}) EXPECT_TRUE(back.contains(deg(a))) << a;
  EXPECT_FALSE(back.contains(deg(90.0)));   // inside the 170 degree gap from 0 to 170
  EXPECT_FALSE(back.contains(deg(-60.0)));  // inside the 130 degree gap from -130 to 0
  // Every gap closed (100, 100, 80 and 80 degrees, filled up to 120): nothing is restricted,
  // and spreading gives the plain equal steps. Filling only up to 99 degrees leaves the two
  // 100 degree gaps open beyond their 2 x 20 degree margins.
  const std::vector<double> four{0.0, deg(100.0), deg(200.0), deg(280.0)};
  const ReachableAngles closed(four, deg(20.0), deg(120.0));
  EXPECT_FALSE(closed.restricts());
  EXPECT_NEAR(angle_diff(closed.spread(4)[1], deg(90.0)), 0.0, 1e-12);
  EXPECT_TRUE(ReachableAngles(four, deg(20.0), deg(99.0)).restricts());
  EXPECT_FALSE(ReachableAngles(four, deg(50.0), 0.0).restricts());  // margins meet in every gap
  EXPECT_FALSE(ReachableAngles({deg(30.0)}, deg(180.0)).restricts());
  // A single angle has one gap of a whole turn: never filled.
  EXPECT_FALSE(ReachableAngles({0.0}, deg(10.0), deg(359.0)).contains(deg(180.0)));
  EXPECT_THROW(ReachableAngles({0.0}, 0.0, -1.0), std::invalid_argument);
}

TEST(ReachableAngles, SpreadTakesEqualSlicesOfTheReachableSteps) {
  // 0 +- 30 degrees is 600 steps of 0.1 degree (centres -29.95 .. 29.95); three slices of 200
  // have their centres at steps 100, 300, 500: -19.95, 0.05 and 20.05 degrees.
  const ReachableAngles r({0.0}, deg(30.0));
  const std::vector<double> s = r.spread(3);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_NEAR(rad_to_deg(s[0]), -19.95, 1e-9);
  EXPECT_NEAR(rad_to_deg(s[1]), 0.05, 1e-9);
  EXPECT_NEAR(rad_to_deg(s[2]), 20.05, 1e-9);

  // Across the wrap: 180 +- 30 degrees, steps -179.95 .. -150.05 then 150.05 .. 179.95.
  const ReachableAngles back({deg(180.0)}, deg(30.0));
  const std::vector<double> b = back.spread(2);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_NEAR(rad_to_deg(b[0]), -164.95, 1e-9);
  EXPECT_NEAR(rad_to_deg(b[1]), 165.05, 1e-9);
  for (double a : back.spread(7)) EXPECT_TRUE(back.contains(a)) << rad_to_deg(a);

  // No restriction: equal steps around the circle.
  const std::vector<double> all = ReachableAngles{}.spread(4);
  ASSERT_EQ(all.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(angle_diff(all[static_cast<std::size_t>(k)], deg(90.0 * k)), 0.0, 1e-12);
  EXPECT_TRUE(r.spread(0).empty());
}

TEST(ReachableAngles, RankPutsReachableModesFirstAndKeepsTheirOrder) {
  std::vector<PoseMode> modes;
  for (double a : {100.0, 10.0, 120.0, -5.0}) modes.push_back({Se2{0.0, 0.0, deg(a)}, 0.0, 1});
  const ReachableAngles r({0.0}, deg(20.0));
  r.rank(modes);
  const double expected[] = {10.0, -5.0, 100.0, 120.0};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(rad_to_deg(modes[static_cast<std::size_t>(i)].pose.theta), expected[i], 1e-12);
  std::vector<PoseMode> same = modes;
  ReachableAngles{}.rank(same);  // no restriction: untouched
  for (std::size_t i = 0; i < same.size(); ++i) EXPECT_EQ(same[i].pose.theta, modes[i].pose.theta);
}

// A compact asymmetric tool on one 8 x 8 pad (as in voting_test.cpp).
SyntheticTool stub_tool() {
  SyntheticTool t;
  t.name = "stub";
  t.capsules.push_back({{-0.06, 0.0}, {0.03, 0.0}, 0.010, 0.014, 15.0, 25.0});
  t.capsules.push_back({{0.03, 0.0}, {0.03, 0.0}, 0.018, 0.018, 30.0, 30.0});
  return t;
}

TEST(ReachableAngles, VotingStoresOnlyTheGridCopiesOfReachableAngles) {
  auto layout = std::make_shared<SensorLayout>();
  layout->pads.push_back(PadLayout::grid(8, 8, 0.02, 0.02, 0.0, 0.0));
  const TrainingGrasp g = grasp_at(stub_tool(), Se2{0.01, -0.015, deg(20.0)}, layout);
  const int n = static_cast<int>(g.observations.size());
  ASSERT_GE(n, 8);
  // Copies stand for 20, 110, 200 and 290 degrees: a 20 degree margin keeps only the first,
  // 90 degrees also the quarter turns (110 and -70), 180 every copy.
  VotingParams p;
  EXPECT_EQ(fit_voting({g}, p).size(), n);
  p.prior.margin_rad = deg(90.0);
  EXPECT_EQ(fit_voting({g}, p).size(), 3 * n);
  p.prior.margin_rad = deg(180.0);
  EXPECT_EQ(fit_voting({g}, p).size(), 4 * n);
  p.prior.from_training = false;
  EXPECT_EQ(fit_voting({g}, p).size(), 4 * n);
}

TEST(ReachableAngles, VotingRanksTheReachableModeFirstAndKeepsTheOther) {
  // Three identical appearances; one votes for the object at 0 degrees, two for it at 180
  // degrees (a long handle's flip). Without the prior the heavier flip wins; with 0 +- 20
  // degrees reachable the 0 degree mode comes first and the flip stays visible as the second.
  Appearance a;
  for (int i = 0; i < 9; ++i) a[i] = 3.0 + i;
  Eigen::MatrixXd app(kPatchCells, 3);
  for (int j = 0; j < 3; ++j) app.col(j) = a;
  Eigen::Matrix2Xd rel(2, 3);
  rel << 0.01, 0.01, 0.01, 0.0, 0.0, 0.0;
  const std::vector<double> theta{0.0, kPi, kPi};
  VotingParams p;
  p.neighbors = 3;
  p.grid_rotations = 1;
  Observation o;
  o.appearance_kpa = a;
  const std::vector<ObservedGrasp> seen = {{{o}, Se2::identity()}};

  const PoseEstimate free = infer_voting(make_voting_model(p, app, rel, theta), seen);
  ASSERT_TRUE(free.valid);
  ASSERT_EQ(free.modes.size(), 2u);
  EXPECT_NEAR(std::abs(free.pose.theta), kPi, 1e-9);
  EXPECT_NEAR(free.modes.front().score, 2.0 * free.modes.back().score, 1e-9);

  const PoseEstimate ranked = infer_voting(make_voting_model(p, app, rel, theta, ReachableAngles({0.0}, deg(20.0))), seen);
  ASSERT_TRUE(ranked.valid);
  ASSERT_EQ(ranked.modes.size(), 2u);
  EXPECT_NEAR(ranked.pose.theta, 0.0, 1e-9);
  EXPECT_NEAR(ranked.pose.x, 0.01, 1e-12);
  EXPECT_NEAR(std::abs(ranked.modes[1].pose.theta), kPi, 1e-9);
  EXPECT_EQ(ranked.modes[0].score, free.modes[1].score);
}

TEST(ReachableAngles, IcpStartsOnReachableAnglesAndFindsAFarTurn) {
  // An L of cells with distinct appearances, trained at 150 degrees: every multistart lies in
  // 150 +- 20 degrees, and a grasp at 160 degrees is recovered exactly.
  std::vector<Observation> l;
  const double pts[][2] = {{0, 0}, {0.02, 0}, {0.04, 0}, {0.06, 0}, {0, 0.02}, {0, 0.04}, {0.02, 0.02}};
  for (int i = 0; i < 7; ++i) {
    Observation o;
    o.position_m = {pts[i][0], pts[i][1]};
    o.appearance_kpa.setConstant(5.0 + i);
    l.push_back(o);
  }
  const auto moved = [&](const Se2& t) {
    std::vector<Observation> out;
    for (const auto& o : l) out.push_back(transformed(o, t));
    return out;
  };
  const Se2 trained{0.03, 0.05, deg(150.0)}, now{0.01, -0.02, deg(160.0)};
  IcpParams p;  // multistart, 12 starts, prior on
  const IcpModel model = fit_icp({{moved(trained), trained}}, p);
  ASSERT_TRUE(model.reachable.restricts());
  const auto starts = icp_starts(model, moved(now));
  ASSERT_EQ(starts.size(), 12u);
  for (const Se2& s : starts) {
    EXPECT_TRUE(model.reachable.contains(-s.theta)) << rad_to_deg(-s.theta);  // T's angle is minus the object's
  }
  const PoseEstimate e = infer_icp(model, {{moved(now), Se2::identity()}});
  ASSERT_TRUE(e.valid);
  const PoseError err = pose_error(e.pose, now, 0.0);
  EXPECT_LT(err.position_m, 1e-9);
  EXPECT_LT(err.angle_rad, 1e-9);
  EXPECT_TRUE(model.reachable.contains(e.pose.theta));
}

TEST(ReachableAngles, EveryMethodTakesItFromTheTrainingGrasps) {
  const auto grasps = test::random_grasps(synthetic_tool("knob-handle"), 6, 4);
  PhorParams pp;
  pp.particles = 60;
  pp.codebook_size = 6;
  Rng rng(3);
  const PhorModel phor = fit_phor(grasps, pp, rng);
  const VotingModel voting = fit_voting(grasps, {});
  const IcpModel icp = fit_icp(grasps, {});
  for (const ReachableAngles* r : {&phor.reachable, &voting.reachable, &icp.reachable}) {
    ASSERT_EQ(r->angles().size(), grasps.size());
    for (const auto& g : grasps) EXPECT_TRUE(r->contains(g.object_pose.theta));
    EXPECT_NEAR(r->margin(), deg(20.0), 1e-15);
    EXPECT_NEAR(r->fill_gap(), deg(120.0), 1e-15);
  }
}

}  // namespace
}  // namespace tactus::localization
