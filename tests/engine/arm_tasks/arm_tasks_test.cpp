// Teaching, skill building and learning with the 7-DoF arm carrying the gripper (issue 17, item 3):
// the scripted demonstrations, the skill and the closed-loop episodes run on the scrape-arm scenes
// as on the floating gripper's, and the recordings also hold the arm's joint angles.
// tactus-test-labels: one-process
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "engine/gripper/gripper.hpp"
#include "engine/io/recording.hpp"
#include "engine/robot/arm_sim.hpp"
#include "engine/robot/robot_model.hpp"
#include "engine/robot/urdf_loader.hpp"
#include "engine/tasks/demonstration.hpp"
#include "engine/tasks/episode.hpp"
#include "engine/tasks/learning.hpp"
#include "engine/tasks/skill.hpp"
#include "../scraping/taught_skill.hpp"

namespace tactus {
namespace {

class ArmTasks : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::filesystem::temp_directory_path() / ("tactus_arm_tasks_" + std::to_string(::getpid()));
    taught_ = testing::teach_scrape_skill(scene::load_scene("scrape-arm"), dir_).release();
  }
  static void TearDownTestSuite() {
    delete taught_;
    std::filesystem::remove_all(dir_);
  }
  static std::filesystem::path dir_;
  static testing::TaughtSkill* taught_;
};
std::filesystem::path ArmTasks::dir_;
testing::TaughtSkill* ArmTasks::taught_ = nullptr;

double angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

TEST_F(ArmTasks, DemonstrationsRecordTheJointAnglesThatPutTheHandWhereItWas) {
  const auto scene = scene::load_scene("scrape-arm");
  const robot::RobotModel arm = robot::load_urdf(scene.robot->urdf);
  const int flange = arm.link_index(scene.robot->flange_link);
  ASSERT_GE(flange, 0);
  const world::GripperParams gp;  // the scene's gripper is the built-in one
  const Eigen::Isometry3d hand_in_flange = robot::gripper_hand_in_flange(gp.pad_size_y_m, gp.palm_gap_m, gp.palm_size_m.y());
  const Eigen::Isometry3d base = scene.robot->base_pose();
  for (const io::Recording& rec : taught_->demos) {
    EXPECT_EQ(rec.header.robot_urdf, "lwr4_arm.urdf");
    ASSERT_EQ(rec.header.joint_names.size(), 7u);
    for (int i = 0; i < 7; ++i) {
      EXPECT_EQ(rec.header.joint_names[static_cast<std::size_t>(i)], arm.joints[static_cast<std::size_t>(arm.movable[static_cast<std::size_t>(i)])].name);
    }
    ASSERT_GT(rec.frames.size(), 100u);
    Eigen::VectorXd low = rec.frames.front().joint_q_rad, high = low;
    double worst_mm = 0, worst_deg = 0;
    for (const io::RecordedFrame& f : rec.frames) {
      ASSERT_EQ(f.joint_q_rad.size(), 7);
      for (int i = 0; i < 7; ++i) {
        const robot::Joint& j = arm.joints[static_cast<std::size_t>(arm.movable[static_cast<std::size_t>(i)])];
        EXPECT_GE(f.joint_q_rad[i], j.lower);
        EXPECT_LE(f.joint_q_rad[i], j.upper);
      }
      low = low.cwiseMin(f.joint_q_rad);
      high = high.cwiseMax(f.joint_q_rad);
      // The recorded angles through the URDF's kinematics give the recorded hand pose: what a
      // person replaying the joint angles on the arm would see.
      const Eigen::Isometry3d hand = base * robot::link_poses(arm, f.joint_q_rad)[static_cast<std::size_t>(flange)] * hand_in_flange;
      worst_mm = std::max(worst_mm, 1000.0 * (hand.translation() - f.hand.translation()).norm());
      worst_deg = std::max(worst_deg, angle_between(hand.linear(), f.hand.linear()) * 180.0 / M_PI);
    }
    EXPECT_LT(worst_mm, 2.0);
    EXPECT_LT(worst_deg, 1.0);
    // The stroke moves the arm: the shoulder and elbow swing by degrees, not by noise.
    EXPECT_GT((high - low).maxCoeff(), 0.05);
  }
}

TEST_F(ArmTasks, TheSkillFromArmDemonstrationsFindsTheThreePhases) {
  ASSERT_EQ(taught_->skill->phase_count(), 3);
  EXPECT_GE(testing::demos_whose_phases_match_the_script(*taught_->skill, taught_->summaries), 3);
  for (const auto& summary : taught_->summaries) EXPECT_GT(summary.max_normal_force_n, 5.0);  // the blade pressed on the table
}

TEST_F(ArmTasks, EpisodesOnTheArmFollowTheSkillAndFeelTheHigherTable) {
  const tasks::EpisodeRunner plain(*taught_->skill, scene::load_scene("scrape-arm"));
  const tasks::EpisodeRunner elevated(*taught_->skill, scene::load_scene("scrape-arm-elevated"));
  const auto a = plain.run(Eigen::VectorXd::Zero(taught_->skill->feedback_size()), 7, true);
  const auto b = elevated.run(Eigen::VectorXd::Zero(taught_->skill->feedback_size()), 7);
  ASSERT_EQ(a.status, tasks::EpisodeStatus::kOk) << a.message;
  EXPECT_GT(a.reward, -3.0);
  EXPECT_LT(b.reward, 3.0 * a.reward);
  // The arm's hand tracks the commanded target as the floating gripper's does.
  double worst_cm = 0;
  for (Eigen::Index k = 0; k < a.trace.hand_m.cols(); ++k) {
    worst_cm = std::max(worst_cm, 100.0 * (a.trace.hand_m.col(k) - a.trace.target_m.col(k)).norm());
  }
  EXPECT_LT(worst_cm, 6.0);
}

TEST_F(ArmTasks, LearningOnTheArmBeatsNoFeedbackOnTheElevatedTable) {
  tasks::LearnOptions o;
  o.updates = 4;
  o.episodes = 10;
  o.runs = 1;
  o.threads = 2;
  const auto scene = scene::load_scene("scrape-arm-elevated");
  const auto r = tasks::learn_feedback(*taught_->skill, scene, o, 11);
  ASSERT_EQ(r.sets.size(), 5u);
  const testing::LearnedAndZero rewards = testing::learned_and_zero_rewards(*taught_->skill, scene, r.final_mean_over_runs);
  EXPECT_GT(rewards.learned, rewards.zero);
}

}  // namespace
}  // namespace tactus
