// The joint panel's numbers (app/joint_table): per movable joint of the arm its angle, limits,
// where the angle sits between them and the applied torque against the effort limit, as the arm
// reports them; and the panel only for scenes with an arm.
#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/common/angles.hpp"
#include "app/joint_table.hpp"
#include "app/panels/panel.hpp"
#include "app/studio.hpp"
#include "tests/app/studio_options.hpp"

namespace tactus::app {
namespace {

TEST(JointTable, FractionBetweenTheLimitsIsClampedAndSafeForAnEmptyRange) {
  EXPECT_DOUBLE_EQ(fraction_between(-170.0, -170.0, 170.0), 0.0);
  EXPECT_DOUBLE_EQ(fraction_between(170.0, -170.0, 170.0), 1.0);
  EXPECT_DOUBLE_EQ(fraction_between(0.0, -170.0, 170.0), 0.5);
  EXPECT_DOUBLE_EQ(fraction_between(60.0, -120.0, 120.0), 0.75);
  EXPECT_DOUBLE_EQ(fraction_between(125.0, -120.0, 120.0), 1.0);  // Bullet's slop past a limit
  EXPECT_DOUBLE_EQ(fraction_between(1.0, 2.0, 2.0), 0.5);
}


TEST(JointTable, RowsAreTheArmsJointsWithItsAnglesLimitsAndTorques) {
  Studio studio(deterministic_options("scrape-arm"));
  studio.session().step(300);  // the controller holds the arm against gravity
  const robot::ArmSim& arm = *studio.session().arm();
  const std::vector<JointRow> rows = joint_rows(arm);
  ASSERT_EQ(rows.size(), 7u);
  const Eigen::VectorXd q = arm.q();
  const char* names[] = {"a1", "a2", "a3", "a4", "a5", "a6", "a7"};
  const double limit_deg[] = {170, 120, 170, 120, 170, 120, 170};   // docs/robots.md
  const double effort_nm[] = {176, 176, 100, 100, 100, 38, 38};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const JointRow& r = rows[i];
    SCOPED_TRACE(r.name);
    EXPECT_EQ(r.name, names[i]);
    EXPECT_NEAR(r.angle_deg, rad_to_deg(q[static_cast<Eigen::Index>(i)]), 1e-9);
    ASSERT_TRUE(r.limited);
    EXPECT_NEAR(r.lower_deg, -limit_deg[i], 1e-3);
    EXPECT_NEAR(r.upper_deg, limit_deg[i], 1e-3);
    EXPECT_NEAR(r.limit_fraction, (r.angle_deg - r.lower_deg) / (r.upper_deg - r.lower_deg), 1e-12);
    EXPECT_NEAR(r.torque_nm, arm.torques()[static_cast<Eigen::Index>(i)], 1e-12);
    EXPECT_DOUBLE_EQ(r.effort_nm, effort_nm[i]);
    EXPECT_NEAR(r.effort_fraction, std::abs(r.torque_nm) / effort_nm[i], 1e-12);
    EXPECT_FALSE(r.near_limit);
  }
  // The rest posture (-19.5, 90, -70.5 deg at a2, a4, a6) and gravity: the shoulder carries the
  // outstretched arm, the joints about the vertical almost nothing.
  EXPECT_NEAR(rows[3].angle_deg, 90.0, 10.0);
  EXPECT_GT(std::abs(rows[1].torque_nm), 5.0);
  EXPECT_LT(std::abs(rows[0].torque_nm), std::abs(rows[1].torque_nm));
}

TEST(JointTable, AJointNearItsLimitIsMarked) {
  Studio studio(deterministic_options("scrape-arm"));
  const robot::ArmSim& arm = *studio.session().arm();
  const std::vector<JointRow> rows = joint_rows(arm, 80.0);  // a margin wider than a4's 30 deg to its limit
  EXPECT_TRUE(rows[3].near_limit) << rows[3].angle_deg;
  EXPECT_FALSE(rows[0].near_limit) << rows[0].angle_deg;
}

TEST(JointPanel, IsShownForScenesWithAnArmOnly) {
  const auto panel = make_joint_panel();
  EXPECT_TRUE(panel->visible(Studio(deterministic_options("scrape-arm"))));
  EXPECT_FALSE(panel->visible(Studio(deterministic_options("scrape"))));
}

}  // namespace
}  // namespace tactus::app
