#include <gtest/gtest.h>

#include "algorithms/common/angles.hpp"
#include "algorithms/localization/pose_error.hpp"

namespace tactus::localization {
namespace {

double err_deg(double est_deg, double truth_deg, double sym_deg) {
  return rad_to_deg(symmetric_angle_error(deg_to_rad(est_deg), deg_to_rad(truth_deg), deg_to_rad(sym_deg)));
}

TEST(PoseError, AngleWrapsAround) {
  EXPECT_NEAR(err_deg(359, 1, 0), 2.0, 1e-9);
  EXPECT_NEAR(err_deg(1, 359, 0), 2.0, 1e-9);
  EXPECT_NEAR(err_deg(-179, 179, 0), 2.0, 1e-9);
  EXPECT_NEAR(err_deg(720 + 10, -10, 0), 20.0, 1e-9);
  EXPECT_NEAR(err_deg(180, 0, 0), 180.0, 1e-9);
}

TEST(PoseError, HalfTurnSymmetryFoldsFlips) {
  EXPECT_NEAR(err_deg(180, 0, 180), 0.0, 1e-9);
  EXPECT_NEAR(err_deg(179, 1, 180), 2.0, 1e-9);   // 178 apart, or 2 after a half turn
  EXPECT_NEAR(err_deg(90, -90, 180), 0.0, 1e-9);
  EXPECT_NEAR(err_deg(91, 0, 180), 89.0, 1e-9);
  EXPECT_NEAR(err_deg(359, 181, 180), 2.0, 1e-9);  // wrap-around and symmetry together
}

TEST(PoseError, ThirdTurnSymmetry) {
  EXPECT_NEAR(err_deg(125, 0, 120), 5.0, 1e-9);
  EXPECT_NEAR(err_deg(-118, 0, 120), 2.0, 1e-9);
  EXPECT_NEAR(err_deg(60, 0, 120), 60.0, 1e-9);
}

TEST(PoseError, PositionIsEuclidean) {
  const PoseError e = pose_error({0.03, 0.04, 0.1}, {0.0, 0.0, -0.1}, 0.0);
  EXPECT_NEAR(e.position_m, 0.05, 1e-15);
  EXPECT_NEAR(e.angle_rad, 0.2, 1e-15);
}

}  // namespace
}  // namespace tactus::localization
