#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "algorithms/common/error.hpp"
#include "dataset_fixture.hpp"
#include "engine/io/atomic_file.hpp"

namespace tactus {
namespace {

using test::synthetic_dataset;
using test::TempDir;

// Replaces the first occurrence of `from` in line `line` (0 = header) of a formatted dataset.
std::string edit_line(const std::string& text, int line, const std::string& from, const std::string& to) {
  std::size_t start = 0;
  for (int i = 0; i < line; ++i) start = text.find('\n', start) + 1;
  const std::size_t end = text.find('\n', start);
  std::string l = text.substr(start, end - start);
  const std::size_t at = l.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not on line " << line;
  if (at != std::string::npos) l.replace(at, from.size(), to);
  return text.substr(0, start) + l + text.substr(end);
}

// Replaces line `line` by its JSON edited by `f`.
template <class F>
std::string edit_json(const std::string& text, int line, F f) {
  std::size_t start = 0;
  for (int i = 0; i < line; ++i) start = text.find('\n', start) + 1;
  const std::size_t end = text.find('\n', start);
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(text.substr(start, end - start));
  f(j);
  return text.substr(0, start) + j.dump() + text.substr(end);
}

std::string error_of(const std::string& text) {
  try {
    io::parse_grasp_dataset(text, "grasps.jsonl");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(GraspDataset, RoundTripKeepsEveryValue) {
  io::GraspDataset d = synthetic_dataset("knob-handle", 3, 5, {0.5, 0.05});
  d.notes = "three grasps";
  d.info = {{"settle_s", 0.5}};
  d.grasps[1].true_pose.reset();  // grasps without ground truth are allowed
  d.grasps[2].info = {{"opening_m", 0.031}, {"contact_count", 12}};
  d.grasps[2].frames.push_back({0.52, d.grasps[2].frames[0].pressure, std::nullopt, std::nullopt});
  d.grasps[2].frames[1].pressure.pressure_kpa *= 1.5;
  const std::string text = io::format_grasp_dataset(d);
  const io::GraspDataset r = io::parse_grasp_dataset(text, "mem");
  EXPECT_EQ(r.object, "knob-handle");
  EXPECT_EQ(r.symmetry_deg, 0.0);
  EXPECT_EQ(r.grip_force_n, 15.0);
  ASSERT_TRUE(r.seed.has_value());
  EXPECT_EQ(*r.seed, 5u);
  EXPECT_EQ(r.source, "synthetic");
  EXPECT_EQ(r.notes, "three grasps");
  EXPECT_EQ(r.info.at("settle_s"), 0.5);
  ASSERT_EQ(r.layout->pad_count(), 2);
  for (int p = 0; p < 2; ++p) {
    EXPECT_EQ(r.layout->pads[p].rows, 8);
    EXPECT_LT((r.layout->pads[p].cell_centers_m - d.layout->pads[p].cell_centers_m).cwiseAbs().maxCoeff(), 1e-12);
  }
  ASSERT_EQ(r.grasps.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(r.grasps[i].index, d.grasps[i].index);
    ASSERT_EQ(r.grasps[i].frames.size(), d.grasps[i].frames.size());
    for (std::size_t f = 0; f < d.grasps[i].frames.size(); ++f) {
      EXPECT_EQ(r.grasps[i].frames[f].t_s, d.grasps[i].frames[f].t_s);
      EXPECT_EQ(r.grasps[i].frames[f].pressure.pressure_kpa, d.grasps[i].frames[f].pressure.pressure_kpa);  // bit-exact
    }
    EXPECT_EQ(r.grasps[i].true_pose.has_value(), d.grasps[i].true_pose.has_value());
    if (d.grasps[i].true_pose) {
      EXPECT_EQ(r.grasps[i].true_pose->x_cm, d.grasps[i].true_pose->x_cm);
      EXPECT_EQ(r.grasps[i].true_pose->angle_deg, d.grasps[i].true_pose->angle_deg);
    }
  }
  EXPECT_EQ(r.grasps[2].info.at("contact_count"), 12.0);
  EXPECT_EQ(io::format_grasp_dataset(r), text);  // same bytes again
}

TEST(GraspDataset, LinesAreSelfContainedJsonInTheDocumentedLayout) {
  const io::GraspDataset d = synthetic_dataset("tape", 2, 1);
  const std::string text = io::format_grasp_dataset(d);
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  const auto header = nlohmann::json::parse(line);
  EXPECT_EQ(header["format"], "tactus.grasp-dataset");
  EXPECT_EQ(header["version"], 1);
  EXPECT_EQ(header["symmetry_deg"], 180.0);
  EXPECT_EQ(header["grasp_count"], 2);
  EXPECT_EQ(header["units"]["position"], "cm");
  const auto& pad0 = header["layout"]["pads"][0];
  EXPECT_EQ(pad0["cell_centers_cm"].size(), 64u);
  // Cell (0, 0) of pad 0 of the thesis layout, and cell (0, 1) one pitch further along x.
  EXPECT_EQ(pad0["cell_centers_cm"][0], nlohmann::json({-7.5, -7.0}));
  EXPECT_EQ(pad0["cell_centers_cm"][1], nlohmann::json({-5.5, -7.0}));
  std::getline(in, line);
  const auto g = nlohmann::json::parse(line);
  EXPECT_EQ(g["index"], 0);
  EXPECT_TRUE(g["true_pose"].contains("angle_deg"));
  const auto& pressure = g["frames"][0]["pressure_kpa"];
  ASSERT_EQ(pressure.size(), 2u);        // pads
  ASSERT_EQ(pressure[1].size(), 8u);     // rows
  ASSERT_EQ(pressure[1][3].size(), 8u);  // cols
  EXPECT_EQ(pressure[1][3][5].get<double>(), d.grasps[0].frames[0].pressure.at(1, 3, 5));
}

TEST(GraspDataset, MalformedFilesNameLineAndField) {
  const std::string good = io::format_grasp_dataset(synthetic_dataset("tape", 2, 1));
  struct Case {
    std::string text;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"", "grasps.jsonl: empty file"},
      {"{not json\n", "grasps.jsonl:1: not valid JSON"},
      {edit_line(good, 0, "tactus.grasp-dataset", "tactus.other"), "grasps.jsonl:1: format is 'tactus.other'"},
      {edit_line(good, 0, "\"version\":1", "\"version\":2"), "grasps.jsonl:1: version 2 is not supported"},
      {edit_line(good, 0, "\"symmetry_deg\":180.0", "\"symmetry_deg\":70"), "grasps.jsonl:1: symmetry_deg: must be 0 or a divisor of 360"},
      {edit_line(good, 0, "\"grip_force_n\"", "\"grip_force\""), "grasps.jsonl:1: unknown field 'grip_force'"},
      {edit_line(good, 0, "\"position\":\"cm\"", "\"position\":\"mm\""), "grasps.jsonl:1: units.position is 'mm'"},
      {edit_line(good, 0, "\"rows\":8", "\"rows\":7"), "grasps.jsonl:1: layout.pads[0].cell_centers_cm: 64 rows; expected 56"},
      {edit_line(good, 0, "\"rows\":8", "\"pitch_cm\":2,\"rows\":8"), "grasps.jsonl:1: layout.pads[0]: unknown field 'pitch_cm'"},
      {edit_line(good, 0, "\"layout\":{\"pads\"", "\"layout\":{\"sensor\":1,\"pads\""), "grasps.jsonl:1: layout: unknown field 'sensor'"},
      {edit_line(good, 0, "\"grasp_count\":2", "\"grasp_count\":3"), "declares grasp_count 3 but the file has 2"},
      {edit_line(good, 2, "\"index\":1", "\"index\":0"), "grasps.jsonl:3: index: grasp 0 appears twice"},
      {edit_line(good, 1, "\"index\":0", "\"index\":-1"), "grasps.jsonl:2: index: -1 is out of range"},
      {edit_line(good, 1, "\"x_cm\"", "\"x\""), "grasps.jsonl:2: true_pose: unknown field 'x'"},
      {edit_json(good, 2, [](auto& j) { j["frames"][0]["pressure_kpa"][0][0][0] = "high"; }),
       "grasps.jsonl:3: frames[0].pressure_kpa[0][0][0]: expected a number, got string"},
      {edit_json(good, 2, [](auto& j) { j["frames"][0]["pressure_kpa"].erase(1); }),
       "grasps.jsonl:3: frames[0].pressure_kpa: expected one image (rows x cols) per pad, 2 pads"},
      {edit_json(good, 2, [](auto& j) { j["frames"][0]["pressure_kpa"][1].erase(7); }),
       "grasps.jsonl:3: frames[0].pressure_kpa[1]: 7 rows; expected 8"},
      {edit_line(good, 2, "[[[", "[[[1,"), "grasps.jsonl:3: frames[0].pressure_kpa[0][0]: 9 values; expected 8"},
      {edit_json(good, 1, [](auto& j) { j["frames"] = nlohmann::ordered_json::array(); }),
       "grasps.jsonl:2: frames: expected a non-empty list"},
      {edit_json(good, 1, [](auto& j) { j.erase("true_pose"); }), "grasps.jsonl:2: missing field 'true_pose'"},
      {edit_json(good, 1, [](auto& j) { j["frames"][0]["t"] = nullptr; }), "grasps.jsonl:2: frames[0].t: expected a number, got null"},
      {good + "[1, 2]\n", "grasps.jsonl:4: expected a JSON object on every line"},
  };
  for (const auto& c : cases) {
    const std::string msg = error_of(c.text);
    EXPECT_NE(msg.find(c.expected), std::string::npos) << "expected '" << c.expected << "' in: " << msg;
  }
}

TEST(GraspDataset, BlankLinesAndCrLfAreAccepted) {
  const std::string good = io::format_grasp_dataset(synthetic_dataset("tape", 2, 1));
  std::string crlf;
  for (char c : good) {
    if (c == '\n') crlf += "\r\n\r\n";
    else crlf += c;
  }
  EXPECT_EQ(io::parse_grasp_dataset(crlf, "crlf").grasps.size(), 2u);
}

TEST(GraspDataset, WritesAtomicallyAndRefusesInvalidData) {
  TempDir dir;
  const auto path = dir.file("grasps.jsonl");
  io::GraspDataset d = synthetic_dataset("tape", 2, 1);
  io::write_grasp_dataset(path, d);
  const std::string before = io::read_file(path);
  EXPECT_EQ(io::read_grasp_dataset(path).grasps.size(), 2u);

  io::GraspDataset bad = d;
  bad.grasps[1].frames[0].pressure.pressure_kpa[7] = std::nan("");
  EXPECT_THROW(io::write_grasp_dataset(path, bad), InputError);
  bad = d;
  bad.grasps[1].index = 0;
  EXPECT_THROW(io::write_grasp_dataset(path, bad), InputError);
  bad = d;
  bad.grasps[0].frames.clear();
  EXPECT_THROW(io::write_grasp_dataset(path, bad), InputError);
  bad = d;
  bad.symmetry_deg = 100.0;
  EXPECT_THROW(io::write_grasp_dataset(path, bad), InputError);
  EXPECT_EQ(io::read_file(path), before);  // the old file is untouched
  EXPECT_EQ(dir.count_files(), 1);          // and no temporary is left behind

  EXPECT_THROW(io::write_grasp_dataset(dir.file("no/such/dir/g.jsonl"), d), InputError);
  try {
    io::read_grasp_dataset(dir.file("missing.jsonl"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.jsonl"), std::string::npos);
  }
}

TEST(GraspDataset, MeanFrameAveragesAllFrames) {
  io::GraspDataset d = synthetic_dataset("tape", 1, 1);
  auto& g = d.grasps[0];
  g.frames.push_back({1.0, g.frames[0].pressure, std::nullopt, std::nullopt});
  g.frames[1].pressure.pressure_kpa *= 3.0;
  const TactileImage last = io::grasp_image(g, io::FrameChoice::kLast);
  const TactileImage mean = io::grasp_image(g, io::FrameChoice::kMean);
  EXPECT_EQ(last.pressure_kpa, g.frames[1].pressure.pressure_kpa);
  EXPECT_LT((mean.pressure_kpa - 2.0 * g.frames[0].pressure.pressure_kpa).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_THROW(io::frame_choice_from_name("first"), InputError);
}

}  // namespace
}  // namespace tactus

namespace tactus {
namespace {

TEST(GraspDataset, ReadsTheCheckedInVersion1Example) {
  // tests/data/localization/tape_3_grasps_v1.jsonl, written by `localize synth --tool tape
  // --count 3 --seed 1`, is kept as written so that format changes cannot silently break old
  // files. Values checked here were read from it with Python's json module.
  const io::GraspDataset d =
      io::read_grasp_dataset(std::string(TACTUS_TEST_DATA_DIR) + "/localization/tape_3_grasps_v1.jsonl");
  EXPECT_EQ(d.object, "tape");
  EXPECT_EQ(d.symmetry_deg, 180.0);
  EXPECT_EQ(d.source, "synthetic");
  ASSERT_EQ(d.grasps.size(), 3u);
  ASSERT_TRUE(d.grasps[0].true_pose.has_value());
  EXPECT_EQ(d.grasps[0].true_pose->x_cm, -1.4377425000725537);
  EXPECT_EQ(d.grasps[0].true_pose->angle_deg, -56.07038959743665);
  EXPECT_EQ(d.grasps[1].frames[0].pressure.at(1, 3, 4), 9.038248227375899);
  EXPECT_EQ(d.grasps[0].frames[0].pressure.pad(0).maxCoeff(), 19.874629162313493);
  EXPECT_NEAR(d.layout->pads[1].cell_centers_m(0, 0), -0.065, 1e-15);
}

}  // namespace
}  // namespace tactus
