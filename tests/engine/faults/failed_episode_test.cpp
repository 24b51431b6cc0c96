// How learning treats failed episodes (engine/tasks/learning.hpp, docs/hardening.md): a diverged or
// lost-tool episode is never fed to REPS with its own (garbage) reward; it gets the worst reward of
// its set's successful episodes minus one standard deviation of them (at least 1), and a set where
// every episode failed is an error, not an update.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "engine/tasks/learning.hpp"

namespace tactus {
namespace {

using tasks::EpisodeResult;
using tasks::EpisodeStatus;

EpisodeResult episode(double reward, EpisodeStatus status = EpisodeStatus::kOk) {
  EpisodeResult r;
  r.reward = reward;
  r.status = status;
  if (status != EpisodeStatus::kOk) r.message = tasks::episode_status_name(status);
  return r;
}

TEST(FailedEpisodes, GetTheWorstSuccessfulRewardMinusOneStandardDeviation) {
  // Successful rewards -1, -3, -5: worst -5, sample sd 2. The diverged one reported NaN.
  const std::vector<EpisodeResult> set = {episode(-1), episode(std::numeric_limits<double>::quiet_NaN(), EpisodeStatus::kDiverged),
                                          episode(-3), episode(-5), episode(1e9, EpisodeStatus::kLostObject)};
  const Eigen::VectorXd r = tasks::rewards_for_update(set);
  ASSERT_EQ(r.size(), 5);
  EXPECT_DOUBLE_EQ(r[0], -1);
  EXPECT_DOUBLE_EQ(r[1], -7);
  EXPECT_DOUBLE_EQ(r[2], -3);
  EXPECT_DOUBLE_EQ(r[3], -5);
  EXPECT_DOUBLE_EQ(r[4], -7);  // a lost tool's huge reward is not believed either
  EXPECT_TRUE(r.allFinite());
}

TEST(FailedEpisodes, PenaltyIsAtLeastOneBelowTheWorstWhenRewardsAgree) {
  const std::vector<EpisodeResult> set = {episode(-2), episode(-2.1), episode(0, EpisodeStatus::kDiverged)};
  const Eigen::VectorXd r = tasks::rewards_for_update(set);
  EXPECT_DOUBLE_EQ(r[2], -2.1 - 1.0);
  const std::vector<EpisodeResult> one = {episode(-4), episode(0, EpisodeStatus::kLostObject)};
  EXPECT_DOUBLE_EQ(tasks::rewards_for_update(one)[1], -5.0);
}

TEST(FailedEpisodes, ASetWithoutASuccessfulEpisodeIsAnError) {
  const std::vector<EpisodeResult> set = {episode(0, EpisodeStatus::kDiverged), episode(0, EpisodeStatus::kLostObject)};
  try {
    (void)tasks::rewards_for_update(set);
    ADD_FAILURE() << "a set of failed episodes gave rewards";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("every episode of the set failed"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("diverged"), std::string::npos) << e.what();  // says why
  }
}

TEST(FailedEpisodes, StatusNames) {
  EXPECT_EQ(tasks::episode_status_name(EpisodeStatus::kOk), "ok");
  EXPECT_EQ(tasks::episode_status_name(EpisodeStatus::kDiverged), "diverged");
  EXPECT_NE(tasks::episode_status_name(EpisodeStatus::kLostObject), "");
}

}  // namespace
}  // namespace tactus
