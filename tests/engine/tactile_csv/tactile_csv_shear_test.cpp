// Shear channels in the tactile CSV (engine/io/tactile_csv.hpp): columns shear_x_p{pad}_r{row}_c{col}
// and shear_y_..., read back bit for bit; files without them unchanged; incomplete shear is an error.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "algorithms/common/error.hpp"
#include "algorithms/common/rng.hpp"
#include "engine/io/tactile_csv.hpp"

namespace tactus::io {
namespace {

using ::testing::HasSubstr;

std::string message_of(const std::string& text) {
  try {
    parse_tactile_csv(text, "f.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(TactileCsvShear, RoundTripKeepsEveryBitOfPressureAndShear) {
  // A 4 x 4 pad pair (the triaxial preset's shape) with 40 mm cells: geometry in comment lines.
  const auto layout = SensorLayout::two_pads(4, 4, 0.040, 0.0, 0.0);
  Rng rng(7);
  Eigen::MatrixXd p(32, 4);
  ShearSeries shear{Eigen::MatrixXd(32, 4), Eigen::MatrixXd(32, 4)};
  for (int f = 0; f < 4; ++f) {
    for (int k = 0; k < 32; ++k) {
      p(k, f) = rng.uniform(0.0, 30.0) / 7.0;
      shear.x_n(k, f) = rng.uniform(-1.0, 1.0) / 3.0;
      shear.y_n(k, f) = rng.uniform(-1.0, 1.0) / 11.0;
    }
  }
  const TactileSeries s(layout, Eigen::VectorXd::LinSpaced(4, 0.0, 0.03), p);
  const std::string text = format_tactile_csv(s, &shear);
  // Header: t, the 32 pressures, then shear x and shear y of every cell in image order.
  const std::size_t header_at = text.find("\nt,") + 1;
  const std::string header = text.substr(header_at, text.find('\n', header_at) - header_at);
  EXPECT_THAT(header, HasSubstr("p1_r3_c3,shear_x_p0_r0_c0,shear_x_p0_r0_c1,"));
  EXPECT_THAT(header, HasSubstr("shear_x_p1_r3_c3,shear_y_p0_r0_c0,"));
  EXPECT_EQ(header.substr(header.size() - 17), ",shear_y_p1_r3_c3");

  const TactileCsv back = parse_tactile_csv(text, "f.csv");
  ASSERT_TRUE(back.shear.has_value());
  EXPECT_EQ(back.series.frames, p);
  EXPECT_EQ(back.shear->x_n, shear.x_n);
  EXPECT_EQ(back.shear->y_n, shear.y_n);
  EXPECT_EQ(back.series.layout->pads[1].cell_centers_m, layout->pads[1].cell_centers_m);
  EXPECT_TRUE(back.ignored_columns.empty());
  EXPECT_EQ(format_tactile_csv(back.series, &*back.shear), text);  // and the same bytes again
}

TEST(TactileCsvShear, WithoutShearTheBytesAreUnchanged) {
  const TactileSeries s(SensorLayout::thesis_default(), Eigen::VectorXd::LinSpaced(2, 0.0, 0.02),
                        Eigen::MatrixXd::Constant(128, 2, 1.5));
  const std::string text = format_tactile_csv(s);
  EXPECT_EQ(text.find("shear"), std::string::npos);
  EXPECT_EQ(text.substr(0, 12), "t,p0_r0_c0,p");  // no comment lines for the thesis's layout
  const TactileCsv back = parse_tactile_csv(text, "f.csv");
  EXPECT_FALSE(back.shear.has_value());
  EXPECT_EQ(format_tactile_csv(back.series), text);
}

TEST(TactileCsvShear, ShearColumnsInAnyOrderAmongOthers) {
  const TactileCsv csv = parse_tactile_csv(
      "shear_y_p0_r0_c1,t,p0_r0_c0,opening_m,shear_x_p0_r0_c1,p0_r0_c1,shear_x_p0_r0_c0,shear_y_p0_r0_c0\n"
      "-4,0,1,0.05,3,2,5,6\n",
      "f.csv");
  ASSERT_TRUE(csv.shear.has_value());
  EXPECT_EQ(csv.shear->x_n, (Eigen::MatrixXd(2, 1) << 5, 3).finished());
  EXPECT_EQ(csv.shear->y_n, (Eigen::MatrixXd(2, 1) << 6, -4).finished());
  EXPECT_EQ(csv.ignored_columns, std::vector<std::string>{"opening_m"});
}

TEST(TactileCsvShear, IncompleteOrMisnamedShearIsAnError) {
  EXPECT_THAT(message_of("t,p0_r0_c0,p0_r0_c1,shear_x_p0_r0_c0,shear_x_p0_r0_c1,shear_y_p0_r0_c0\n0,1,2,3,4,5\n"),
              AllOf(HasSubstr("f.csv:1:1"), HasSubstr("'shear_y_p0_r0_c1' is missing")));
  EXPECT_THAT(message_of("t,p0_r0_c0,shear_x_p0_r0_c0,shear_y_p0_r0_c0,shear_x_p1_r0_c0\n0,1,2,3,4\n"),
              AllOf(HasSubstr("f.csv:1:5"), HasSubstr("'shear_x_p1_r0_c0' is the shear of a cell that has no pressure column")));
  EXPECT_THAT(message_of("t,p0_r0_c0,shear_x_r0_c0\n0,1,2\n"),
              AllOf(HasSubstr("f.csv:1:3"), HasSubstr("shear_x_p{pad}_r{row}_c{col}")));
  EXPECT_THAT(message_of("t,p0_r0_c0,shear_x_p0_r0_c0,shear_x_p0_r0_c0\n0,1,2,3\n"), HasSubstr("appears twice"));
}

}  // namespace
}  // namespace tactus::io
