// tactus-headless simulate / grasp / calibrate / bench as a user runs them: outputs and exit codes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

struct CliRun {
  int status = -1;
  std::string out, err;
};

CliRun run(const std::string& args) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string err_file = (dir / ("tactus_cli_err_" + std::to_string(::getpid()))).string();
  const std::string cmd = std::string(TACTUS_HEADLESS_BIN) + " " + args + " 2>" + err_file;
  CliRun r;
  FILE* p = ::popen(cmd.c_str(), "r");
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream e(err_file);
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  std::filesystem::remove(err_file);
  return r;
}

TEST(SimulateCommand, JsonReportsStepsSpeedAndPoses) {
  const CliRun r = run("simulate --scene scrape --seconds 0.5 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);  // the whole stdout is one JSON object
  EXPECT_EQ(j["scene"], "scrape");
  EXPECT_EQ(j["steps"], 500);
  EXPECT_DOUBLE_EQ(j["simulated_s"].get<double>(), 0.5);
  EXPECT_GT(j["real_time_factor"].get<double>(), 0.0);
  bool spatula = false;
  for (const auto& b : j["bodies"]) spatula = spatula || b["name"] == "spatula";
  EXPECT_TRUE(spatula);
}

TEST(SimulateCommand, UnknownSceneListsTheKnownOnes) {
  const CliRun r = run("simulate --scene nosuch --seconds 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown scene 'nosuch'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("scrape-elevated"), std::string::npos) << r.err;
}

TEST(SimulateCommand, MalformedSceneFileNamesFileAndLine) {
  const auto path = std::filesystem::temp_directory_path() / "tactus_bad_scene.toml";
  std::ofstream(path) << "[table]\nheight_m = 0.75\n[ramp]\nangle_deg = 95\n";
  const CliRun r = run("simulate --scene " + path.string() + " --seconds 1");
  std::filesystem::remove(path);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("tactus_bad_scene.toml:4"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("ramp.angle_deg"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("0.5 .. 60"), std::string::npos) << r.err;
}

TEST(SimulateCommand, BadArguments) {
  EXPECT_EQ(run("simulate --scene scrape --seconds -1").status, 2);
  EXPECT_EQ(run("simulate --scene scrape --seconds abc").status, 2);
  EXPECT_EQ(run("simulate --scene scrape").status, 2);  // --seconds missing
  const CliRun r = run("simulate --scene scrape --seconds 1 --speed 3");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown option '--speed'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--seconds"), std::string::npos) << r.err;
  EXPECT_EQ(run("nosuchcommand").status, 2);
}

TEST(GraspCommand, ReportsTruePoseAndTheFrame) {
  const auto png = std::filesystem::temp_directory_path() / "tactus_grasp_test.png";
  const CliRun r = run("grasp --object screwdriver --x 5 --y 1 --angle 30 --json --png " + png.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["true_pose"]["x_cm"].get<double>(), 5.0, 0.3);
  EXPECT_NEAR(j["true_pose"]["y_cm"].get<double>(), 1.0, 0.3);
  EXPECT_NEAR(j["true_pose"]["angle_deg"].get<double>(), 30.0, 2.0);
  EXPECT_GT(j["contact_count"].get<int>(), 0);
  const auto& f = j["frame"];
  ASSERT_EQ(f["pads"].size(), 2u);
  ASSERT_EQ(f["accel_g"].size(), 2u);
  EXPECT_NEAR(f["accel_g"][0][1].get<double>(), -1.0, 0.05);  // hand y points down: gravity reads -1 g
  double total = 0;
  for (const auto& pad : f["pads"]) {
    EXPECT_EQ(pad["rows"], 8);
    ASSERT_EQ(pad["pressure_kpa"].size(), 8u);
    ASSERT_EQ(pad["adc"][0].size(), 8u);
    ASSERT_EQ(pad["cell_centers_cm"][0][0].size(), 2u);
    for (const auto& row : pad["pressure_kpa"]) for (const auto& v : row) total += v.get<double>();
  }
  EXPECT_GT(total, 10.0);
  // Pad 1's cells sit half a cell (1 cm) further along x than pad 0's.
  EXPECT_NEAR(f["pads"][1]["cell_centers_cm"][0][0][0].get<double>() - f["pads"][0]["cell_centers_cm"][0][0][0].get<double>(), 1.0, 1e-9);
  std::ifstream in(png, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  std::filesystem::remove(png);
}

TEST(GraspCommand, BadInput) {
  CliRun r = run("grasp --object anvil --x 0 --y 0 --angle 0");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown object 'anvil'"), std::string::npos) << r.err;
  r = run("grasp --object hammer --x 0 --y 0 --angle 0 --force 1000");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("0.5 .. 200"), std::string::npos) << r.err;
  // The hammer's 25 cm handle pointing at the palm.
  r = run("grasp --object hammer --x 0 --y -5 --angle 90");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("inside the palm"), std::string::npos) << r.err;
  EXPECT_EQ(run("grasp --object hammer --x 0 --y 0").status, 2);  // --angle missing
}

TEST(CalibrateCommand, RejectsAnUnknownPad) {
  const CliRun r = run("calibrate --pad 2");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("0|1"), std::string::npos) << r.err;
}

// The frame measurement times a real frame: the settled, held spatula presses a band of cells on
// the pads, so a frame that lost its contacts (or a bench timing an empty loop) shows here.
TEST(Bench, TactileFrameIsMeasuredOnAHeldToolThatPressesCells) {
  const CliRun r = run("bench --only tactile_frame_us --seconds 0.1 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("tactile_frame_us")) << r.out;
  EXPECT_GT(j["tactile_frame_us"]["value"].get<double>(), 0.0);
  EXPECT_GE(j["tactile_frame_us"]["pressed_cells"].get<int>(), 4);
  EXPECT_FALSE(j.contains("scrape_physics_rtf"));  // --only runs one measurement
}

// --peer alternates the scrape scene (both pad contact models) with a peer's timing program; a
// stand-in peer that reports a fixed real-time factor shows the report's shape and arithmetic.
TEST(Bench, PeerComparisonPutsBothPadContactModelsBesideThePeer) {
  const auto dir = std::filesystem::temp_directory_path() / ("tactus_peer_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto peer = dir / "peer.sh";
  std::ofstream(peer) << "#!/bin/sh\ni=0; while [ $i -lt 20000 ]; do i=$((i+1)); done\n"
                         "echo '{\"real_time_factor\": 42.0, \"peer\": \"stand-in\", \"active_taxels\": 128}'\n";
  std::filesystem::permissions(peer, std::filesystem::perms::owner_all);
  std::ofstream(dir / "model.xml") << "<mujoco/>\n";
  const CliRun r = run("bench --peer " + peer.string() + " --peer-model " + (dir / "model.xml").string() +
                       " --rounds 1 --seconds 0.1 --json");
  std::filesystem::remove_all(dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out)["peer_comparison"];
  EXPECT_EQ(j["peer_version"], "stand-in");
  ASSERT_EQ(j["rounds"].size(), 1u);
  const auto& round = j["rounds"][0];
  EXPECT_GT(round["tactus_rtf"].get<double>(), 0.0);
  EXPECT_GT(round["tactus_foundation_rtf"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(j["ratio_median"].get<double>(), round["tactus_rtf"].get<double>() / round["peer_rtf"].get<double>());
  EXPECT_DOUBLE_EQ(j["foundation_ratio_median"].get<double>(),
                   round["tactus_foundation_rtf"].get<double>() / round["peer_rtf"].get<double>());
}

TEST(HelpText, EveryCommandHasHelp) {
  const CliRun list = run("--help");
  ASSERT_EQ(list.status, 0);
  for (const std::string cmd : {"simulate", "grasp", "calibrate", "bench"}) {
    EXPECT_NE(list.out.find(cmd), std::string::npos) << cmd;
    const CliRun h = run(cmd + " --help");
    EXPECT_EQ(h.status, 0) << cmd;
    EXPECT_NE(h.out.find("usage: tactus-headless " + cmd), std::string::npos) << cmd;
  }
}

}  // namespace
