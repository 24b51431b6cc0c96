// The read-out chain against hand-computed values of the divider and the material law.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/sensors/piezo_electronics.hpp"

namespace tactus::sensors {
namespace {

TEST(PiezoElectronics, MaterialLawMatchesTheDocumentedOperatingPoints) {
  PiezoElectronics e{PiezoParams{}};
  EXPECT_NEAR(e.resistance_ohm(1.8), 50000.0, 500.0);
  EXPECT_NEAR(e.resistance_ohm(100.0), 500.0, 5.0);
  EXPECT_NEAR(e.pressure_from_resistance_kpa(e.resistance_ohm(37.0)), 37.0, 1e-9);
  EXPECT_TRUE(std::isinf(e.resistance_ohm(0.0)));
}

TEST(PiezoElectronics, DividerCountsByHand) {
  PiezoParams p;
  PiezoElectronics e{p};
  // R = R_pd: V_out = Vcc / 2 -> half scale.
  EXPECT_NEAR(e.counts_from_conductance(1.0 / p.pulldown_ohm), 1023.0 / 2.0, 1e-9);
  // R = 3 R_pd: a quarter.
  EXPECT_NEAR(e.counts_from_conductance(1.0 / (3 * p.pulldown_ohm)), 1023.0 / 4.0, 1e-9);
}

TEST(PiezoElectronics, ThresholdSaturationAndQuantization) {
  PiezoParams p;
  p.noise_counts = 0.0;
  PiezoElectronics e{p};
  Rng rng(1);
  Eigen::MatrixXd scratch(1, 4);
  const double kpa[4] = {0.5, 10.0, 60.0, 500.0};
  int adc[4];
  double out[4];
  e.read_pad(kpa, 1, 4, rng, adc, out, scratch);
  EXPECT_EQ(out[0], 0.0);                      // below 1.8 kPa
  EXPECT_NEAR(out[1], 10.0, 0.3);              // one count is a fraction of a kPa here
  EXPECT_NEAR(out[2], 60.0, 1.5);
  EXPECT_DOUBLE_EQ(out[3], p.saturation_kpa);  // beyond the range
  EXPECT_LT(adc[1], adc[2]);
  EXPECT_LE(adc[3], 1023);
}

TEST(PiezoElectronics, GhostingLightsTheFourthCornerOfAPressedRectangle) {
  PiezoParams p;
  p.noise_counts = 0.0;
  p.crosstalk = 1.0;
  PiezoElectronics e{p};
  Rng rng(1);
  Eigen::MatrixXd scratch(2, 2);
  const double kpa[4] = {50.0, 50.0, 50.0, 0.0};  // (1,1) is not pressed
  int adc[4];
  double out[4];
  e.read_pad(kpa, 2, 2, rng, adc, out, scratch);
  EXPECT_GT(out[3], 1.8);
  p.crosstalk = 0.0;
  PiezoElectronics clean{p};
  clean.read_pad(kpa, 2, 2, rng, adc, out, scratch);
  EXPECT_EQ(out[3], 0.0);
}

}  // namespace
}  // namespace tactus::sensors
