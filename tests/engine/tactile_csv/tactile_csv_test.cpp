#include "engine/io/tactile_csv.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "algorithms/common/error.hpp"
#include "algorithms/common/rng.hpp"
#include "engine/io/atomic_file.hpp"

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

std::string thesis_header() {
  std::string h;
  for (const auto& name : tactile_csv_header(*SensorLayout::thesis_default())) h += (h.empty() ? "" : ",") + name;
  return h;
}

TEST(TactileCsv, HeaderNamesTheThesisLayout) {
  const auto header = tactile_csv_header(*SensorLayout::thesis_default());
  ASSERT_EQ(header.size(), 129u);
  EXPECT_EQ(header[0], "t");
  EXPECT_EQ(header[1], "p0_r0_c0");
  EXPECT_EQ(header[9], "p0_r1_c0");
  EXPECT_EQ(header[65], "p1_r0_c0");
  EXPECT_EQ(header[128], "p1_r7_c7");
  EXPECT_EQ(cell_column_name(3, 10, 2), "p3_r10_c2");
}

TEST(TactileCsv, RoundTripKeepsEveryBit) {
  Rng rng(2);
  Eigen::MatrixXd frames(128, 5);
  for (int j = 0; j < 5; ++j) {
    for (int i = 0; i < 128; ++i) frames(i, j) = rng.uniform(0.0, 100.0) / 3.0;
  }
  Eigen::VectorXd t(5);
  t << 0.0, 0.02, 0.04, 0.06, 0.08;
  const TactileSeries s(SensorLayout::thesis_default(), t, frames);
  const auto path = std::filesystem::temp_directory_path() / "tactus_tactile_csv_roundtrip.csv";
  write_tactile_csv(path, s);
  const TactileCsv back = read_tactile_csv(path);
  EXPECT_EQ(back.series.frames, frames);
  EXPECT_EQ(back.series.t_s, t);
  EXPECT_EQ(back.series.layout, SensorLayout::thesis_default());  // 2 x 8 x 8: the thesis layout
  EXPECT_TRUE(back.ignored_columns.empty());
  std::filesystem::remove(path);
}

TEST(TactileCsv, AnyOrderAnySizeAndExtraColumns) {
  // One 2 x 3 pad, columns shuffled, an extra column, comments and blank lines.
  const std::string text =
      "# a recording\n"
      "opening_m,p0_r1_c2,t,p0_r0_c0,p0_r0_c1,p0_r0_c2,p0_r1_c0,p0_r1_c1\n"
      "\n"
      "0.05,6,0.0,1,2,3,4,5\n"
      "# between\n"
      "0.05,60,0.1,10,20,30,40,50\n";
  const TactileCsv csv = parse_tactile_csv(text, "f.csv");
  const TactileSeries& s = csv.series;
  ASSERT_EQ(s.layout->pad_count(), 1);
  EXPECT_EQ(s.layout->pads[0].rows, 2);
  EXPECT_EQ(s.layout->pads[0].cols, 3);
  EXPECT_EQ(s.size(), 2);
  EXPECT_EQ(s.frames.col(0), (Eigen::VectorXd(6) << 1, 2, 3, 4, 5, 6).finished());
  EXPECT_DOUBLE_EQ(s.t_s[1], 0.1);
  EXPECT_EQ(csv.ignored_columns, std::vector<std::string>{"opening_m"});
  // Default geometry: 20 mm cells, one pad centred at the origin.
  EXPECT_NEAR(s.layout->pads[0].cell_centers_m(0, 0), -0.02, 1e-15);
  EXPECT_NEAR(s.layout->pads[0].cell_centers_m(1, 0), -0.01, 1e-15);
}

TEST(TactileCsv, DefaultLayoutOfSeveralPads) {
  const auto l = default_layout({{4, 4}, {4, 4}, {4, 4}});
  ASSERT_EQ(l->pad_count(), 3);
  // Pad centres at -10, 0, +10 mm along x.
  for (int p = 0; p < 3; ++p) {
    EXPECT_NEAR(l->pads[p].cell_centers_m.row(0).mean(), 0.01 * (p - 1), 1e-15);
    EXPECT_NEAR(l->pads[p].cell_centers_m(0, 1) - l->pads[p].cell_centers_m(0, 0), 0.02, 1e-15);
  }
  const auto two = default_layout({{6, 5}, {6, 5}});
  EXPECT_NEAR(two->pads[1].cell_centers_m.row(0).mean() - two->pads[0].cell_centers_m.row(0).mean(), 0.01, 1e-15);
}

TEST(TactileCsv, GivenLayoutIsUsedAndChecked) {
  auto layout = std::make_shared<SensorLayout>();
  layout->pads.push_back(PadLayout::grid(1, 2, 0.005, 0.005, 0.1, 0.2));
  const TactileCsv csv = parse_tactile_csv("t,p0_r0_c0,p0_r0_c1\n0,1,2\n", "f.csv", layout);
  EXPECT_EQ(csv.series.layout, layout);
  auto other = std::make_shared<SensorLayout>();
  other->pads.push_back(PadLayout::grid(2, 1, 0.005, 0.005, 0.0, 0.0));
  try {
    parse_tactile_csv("t,p0_r0_c0,p0_r0_c1\n0,1,2\n", "f.csv", other);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("f.csv:1:1"));
    EXPECT_THAT(e.what(), HasSubstr("1x2"));
  }
}

TEST(TactileCsv, ErrorsNameFileLineAndColumn) {
  EXPECT_THAT(message_of("p0_r0_c0\n1\n"), HasSubstr("f.csv:1:1: no time column 't'"));
  EXPECT_THAT(message_of("# c\nt,p0_r0_c0,p0_rX_c1\n0,1,2\n"),
              AllOf(HasSubstr("f.csv:2:3"), HasSubstr("'p0_rX_c1' is not a cell name"),
                    HasSubstr("p{pad}_r{row}_c{col}")));
  EXPECT_THAT(message_of("t,p0_r0_c0,p0_r0_c0\n0,1,2\n"), HasSubstr("f.csv:1:3: column 'p0_r0_c0' appears twice"));
  EXPECT_THAT(message_of("t,t,p0_r0_c0\n0,1,2\n"), HasSubstr("f.csv:1:2: column 't' appears twice"));
  EXPECT_THAT(message_of("t,p0_r0_c0,p0_r1_c1\n0,1,2\n"), HasSubstr("'p0_r0_c1' is missing"));
  EXPECT_THAT(message_of("t,p1_r0_c0\n0,1\n"), HasSubstr("numbered from 0"));
  EXPECT_THAT(message_of("t,x\n0,1\n"), HasSubstr("no cell columns"));
  EXPECT_THAT(message_of("t,p0_r0_c0\n"), HasSubstr("f.csv: no frames"));
  // Time order: line numbers count comments and blank lines; t is column 2 here.
  EXPECT_THAT(message_of("p0_r0_c0,t\n1,0.5\n# gap\n\n2,0.4\n"),
              AllOf(HasSubstr("f.csv:5:2: column 't': 0.4 is before the previous frame's 0.5")));
  // Numbers: from the shared CSV reader, with the line and the column's name.
  EXPECT_THAT(message_of("t,p0_r0_c0\n0,abc\n"), AllOf(HasSubstr("f.csv:2"), HasSubstr("p0_r0_c0"), HasSubstr("abc")));
  EXPECT_THAT(message_of("t,p0_r0_c0\n0,1,2\n"), HasSubstr("f.csv:2"));
}

TEST(TactileCsv, ThesisSizedFileParses) {
  std::string text = thesis_header() + "\n0";
  for (int i = 0; i < 128; ++i) text += "," + std::to_string(i);
  text += "\n";
  const TactileCsv csv = parse_tactile_csv(text, "f.csv");
  EXPECT_EQ(csv.series.image(0).at(1, 7, 7), 127.0);
  EXPECT_EQ(csv.series.image(0).at(0, 1, 0), 8.0);
}

TEST(TactileCsv, MissingFile) {
  EXPECT_THROW(read_tactile_csv("/nonexistent/dir/frames.csv"), InputError);
}

}  // namespace
}  // namespace tactus::io
