// The bad-input table: every subcommand of tactus-headless (as listed by --help) with missing,
// malformed, out-of-range and contradictory arguments must exit with status 2, print nothing on
// stdout, name the option / file / field on stderr together with what is allowed, and leave an
// existing output file as it was. docs/hardening.md lists the same rows (a test checks that).
//
// Each row is a test of its own (BadInput/Row.<id>). Rows marked `open` are known gaps (the CLI
// accepts the arguments); they are skipped with the reason, and listed as such in the docs.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_process.hpp"

namespace tactus {
namespace {

namespace fs = std::filesystem;
using test::CliResult;
using test::run_headless;

// ------------------------------------------------------------------ fixture files

// Input files of the rows, made once per build directory (shared by the test processes, which
// ctest runs one per row, under a lock) and remade when tactus-headless is newer.
fs::path fixture_dir() {
  static const fs::path dir = [] {
    const fs::path d = fs::path(TACTUS_HEADLESS_BIN).parent_path() / "bad_input_fixtures";
    fs::create_directories(d);
    const int lock = ::open((d.string() + ".lock").c_str(), O_RDWR | O_CREAT, 0644);
    ::flock(lock, LOCK_EX);
    const fs::path ready = d / "ready";
    std::error_code ec;
    const bool fresh = fs::exists(ready) && fs::last_write_time(ready, ec) >= fs::last_write_time(TACTUS_HEADLESS_BIN, ec);
    if (!fresh) {
      fs::remove(ready);
      const auto put = [&](const std::string& name, const std::string& text) {
        std::ofstream(d / name, std::ios::binary) << text;
      };
      std::string frames = "# two 8 x 8 pads\nt";
      for (int p = 0; p < 2; ++p)
        for (int r = 0; r < 8; ++r)
          for (int c = 0; c < 8; ++c) frames += ",p" + std::to_string(p) + "_r" + std::to_string(r) + "_c" + std::to_string(c);
      frames += "\n";
      for (int f = 0; f < 4; ++f) {
        frames += std::to_string(0.02 * f);
        for (int k = 0; k < 128; ++k) {
          frames += ',';  // appended apart: GCC 12 warns falsely (-Wrestrict) on "," + to_string here
          frames += std::to_string((k * 7 + f * 13) % 11);
        }
        frames += "\n";
      }
      put("frames.csv", frames);
      put("frames_4cells.csv", "t,p0_r0_c0,p0_r0_c1,p0_r1_c0,p0_r1_c1\n0,1,2,3,4\n0.02,2,2,1,0\n0.04,0,1,5,2\n");
      put("frames_one.csv", "t,p0_r0_c0,p0_r0_c1\n0,1,2\n");
      put("frames_bad.csv", "t,p0_r0_c0,p0_r0_c1\n0,1,2\n0.02,abc,2\n");
      put("frames_gap.csv", "t,p0_r0_c0,p0_r1_c1\n0,1,2\n0.02,1,2\n");
      // URDF robots (robot info / robot fk rows): one good, one per kind of malformed file.
      const std::string two_links = "<robot name=\"r\"><link name=\"base\"/><link name=\"arm\"/>";
      put("robot_ok.urdf", two_links + "<joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"arm\"/>"
                           "<limit lower=\"-0.5\" upper=\"0.5\" effort=\"1\" velocity=\"1\"/></joint></robot>\n");
      put("robot_ball_joint.urdf", two_links + "<joint name=\"j\" type=\"ball\"><parent link=\"base\"/><child link=\"arm\"/></joint></robot>\n");
      put("robot_no_parent.urdf", two_links + "<joint name=\"j\" type=\"fixed\"><parent link=\"nowhere\"/><child link=\"arm\"/></joint></robot>\n");
      put("robot_negative_mass.urdf", "<robot name=\"r\"><link name=\"base\"><inertial><mass value=\"-1\"/>"
                                      "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link></robot>\n");
      put("robot_mesh_absent.urdf", "<robot name=\"r\"><link name=\"base\"><visual><geometry><mesh filename=\"gone.stl\"/>"
                                    "</geometry></visual></link></robot>\n");
      put("frames_latin1.csv", "t,p0_r0_c0,temp\xe9rature\n0,1,20\n0.02,2,21\n");
      put("demo.csv", "t,x,y,z\n0,0,0,0.5\n0.1,0.1,0.01,0.4\n0.2,0.2,0.04,0.3\n0.3,0.3,0.09,0.2\n0.4,0.35,0.16,0.1\n0.5,0.4,0.25,0\n");
      put("demo_xy.csv", "t,x,y\n0,0,0\n0.1,0.1,0.01\n0.2,0.2,0.04\n");
      put("demo_back.csv", "t,x\n0,0\n0.1,1\n0.05,2\n");
      put("episodes.csv", "reward,theta_1,theta_2\n-1,0.5,0.1\n-0.2,0.1,0.2\n-2,1,-1\n-0.5,-0.3,0.4\n");
      put("episodes_one.csv", "reward,theta_1\n-1,0.5\n");
      put("bad.json", "{\"format\": \"tactus.dmp-model\", \"version\": 1,\n  \"columns\": [\"x\"\n");
      put("scene_bad.toml", "[table]\nheight_m = 0.75\n[ramp]\nangle_deg = 95\n");
      put("scene_rates.toml", "[physics]\nrate_hz = 100\n[sensor]\nrate_hz = 200\n");
      put("scene_two_held.toml",
          "[[object]]\nname = \"spatula\"\nin_hand = [0, 0, 90]\n[[object]]\nname = \"hammer\"\nin_hand = [1, 0, 0]\n");
      put("scene_empty_hand.toml", "[table]\nheight_m = 0.75\n");
      put("scene_4x4_pads.toml", "[[object]]\nname = \"spatula\"\nin_hand = [0, 0, 90]\n[tactile]\nrows = 4\ncols = 4\n");
      fs::create_directories(d / "demos_bad");
      put("demos_bad/demo_00.jsonl", "{\"format\": \"tactus.recording\"}\nnot json\n");
      put("object_bad.toml", "name = \"stick\"\n[[part]]\nshape = \"cube\"\nsize_m = [0.1, 0.01, 0.01]\nmass_kg = 0.1\n");
      put("notadir", "a file, not a folder\n");
      fs::create_directories(d / "adir");
      fs::create_directories(d / "keep");
      const auto make = [&](std::vector<std::string> args) {
        const CliResult r = run_headless(args, d);
        if (r.status != 0) {
          std::string cmd;
          for (const auto& a : args) cmd += " " + a;
          ADD_FAILURE() << "fixture:" << cmd << " failed (" << r.status << "): " << r.err;
        }
      };
      const std::string D = d.string() + "/";
      make({"dmp", "fit", "--demo", D + "demo.csv", "--kernels", "5", "--out", D + "model.json"});
      make({"reps", "update", "--samples", D + "episodes.csv", "--epsilon", "0.5", "--policy-out", D + "policy.json"});
      make({"localize", "synth", "--tool", "handle", "--count", "12", "--out", D + "grasps.jsonl"});
      make({"localize", "synth", "--tool", "tape", "--count", "3", "--out", D + "tape.jsonl"});
      make({"localize", "fit", "--data", D + "grasps.jsonl", "--method", "voting", "--out", D + "voting.json"});
      // A real skill for the `learn` rows (two short demonstrations, few kernels: about a second).
      make({"teach", "--task", "scrape", "--demos", "2", "--out", D + "demos"});
      make({"skill", "build", "--demos", D + "demos", "--out", D + "skill.json", "--kernels", "5", "--no-figures"});
      // What --help lists, once: every row process needs it, and a run of the CLI costs more than a
      // gtest start, especially under the sanitizers.
      const CliResult help = run_headless({"--help"}, d);
      put("commands.txt", help.out);
      put("ready", "");
    }
    ::flock(lock, LOCK_UN);
    ::close(lock);
    return d;
  }();
  return dir;
}

// ------------------------------------------------------------------ the table

struct Case {
  std::string id;                   // test name
  std::string command;              // as --help lists it
  std::string kind;                 // missing | malformed | out-of-range | contradictory | unknown
  std::vector<std::string> args;    // {D}/ = fixture folder, {K} = this row's output file
  std::vector<std::string> expect;  // on stderr, each of them
  std::string keep;                 // extension of {K}: it exists before the run and must survive
  std::string open;                 // known gap: why the row does not pass yet
};

// The rows as plain static data, made into Cases at run time: as one braced list of Cases (strings
// and vectors) GCC 12 took 27 to 38 s of CPU at -O3 on this file; as static text, a few seconds.
// Rows leave out the trailing members they do not need.
struct CaseText {
  const char* id;
  const char* command;
  const char* kind;
  std::initializer_list<const char*> args;
  std::initializer_list<const char*> expect;
  const char* keep = "";
  const char* open = "";
};
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
const CaseText kCaseTexts[] = {
      // the command line itself
      {"no_command", "", "missing", {}, {"usage: tactus-headless COMMAND", "simulate"}},
      {"unknown_command", "", "unknown", {"simulat"}, {"unknown command 'simulat'", "simulate"}},
      {"half_a_command", "", "missing", {"dmp"}, {"unknown command 'dmp'", "dmp fit", "dmp rollout"}},
      // simulate (also the framework's rules for every command)
      {"simulate_missing_scene", "simulate", "missing", {"simulate", "--seconds", "1"}, {"missing required option --scene"}},
      {"simulate_missing_seconds", "simulate", "missing", {"simulate", "--scene", "scrape"},
       {"missing required option --seconds", "0 .. 3600"}},
      {"simulate_missing_value", "simulate", "missing", {"simulate", "--scene"}, {"--scene needs a value", "NAME|PATH"}},
      {"simulate_seconds_not_a_number", "simulate", "malformed", {"simulate", "--scene", "scrape", "--seconds", "abc"},
       {"--seconds", "'abc' is not a number", "0 .. 3600"}},
      {"simulate_scene_file_bad_field", "simulate", "malformed", {"simulate", "--scene", "{D}/scene_bad.toml", "--seconds", "1"},
       {"scene_bad.toml:4", "ramp.angle_deg", "0.5 .. 60"}},
      {"simulate_switch_with_value", "simulate", "malformed", {"simulate", "--scene", "scrape", "--seconds", "1", "--json=1"},
       {"--json is a switch and takes no value"}},
      {"simulate_unknown_option", "simulate", "unknown", {"simulate", "--scene", "scrape", "--seconds", "1", "--speed", "3"},
       {"unknown option '--speed'", "--seconds", "--seed"}},
      {"simulate_stray_argument", "simulate", "unknown", {"simulate", "scrape", "--seconds", "1"},
       {"unexpected argument 'scrape'", "--scene"}},
      {"simulate_unknown_scene", "simulate", "unknown", {"simulate", "--scene", "nosuch", "--seconds", "1"},
       {"unknown scene 'nosuch'", "scrape-elevated"}},
      {"simulate_seconds_too_long", "simulate", "out-of-range", {"simulate", "--scene", "scrape", "--seconds", "4000"},
       {"--seconds", "'4000' is out of range", "0 .. 3600"}},
      {"simulate_negative_seed", "simulate", "out-of-range", {"simulate", "--scene", "scrape", "--seconds", "1", "--seed", "-1"},
       {"--seed", "0 .. 9223372036854775807"}},
      {"simulate_option_twice", "simulate", "contradictory", {"simulate", "--scene", "scrape", "--seconds", "1", "--seconds", "2"},
       {"--seconds given more than once"}},
      {"simulate_sensor_faster_than_physics", "simulate", "contradictory", {"simulate", "--scene", "{D}/scene_rates.toml", "--seconds", "1"},
       {"scene_rates.toml", "sensor.rate_hz", "must not exceed physics.rate_hz"}},
      {"simulate_two_objects_in_hand", "simulate", "contradictory", {"simulate", "--scene", "{D}/scene_two_held.toml", "--seconds", "1"},
       {"scene_two_held.toml", "at most one [[object]] may be in_hand"}},
      // grasp
      {"grasp_missing_angle", "grasp", "missing", {"grasp", "--object", "hammer", "--x", "0", "--y", "0"},
       {"missing required option --angle", "-360 .. 360"}},
      {"grasp_x_with_unit", "grasp", "malformed", {"grasp", "--object", "hammer", "--x", "1cm", "--y", "0", "--angle", "0"},
       {"--x", "'1cm' is not a number", "-30 .. 30"}},
      {"grasp_object_file_bad_shape", "grasp", "malformed", {"grasp", "--object", "{D}/object_bad.toml", "--x", "0", "--y", "0", "--angle", "0"},
       {"object_bad.toml:3", "part[1].shape", "\"cube\" is not allowed", "\"box\""}},
      {"grasp_unknown_object", "grasp", "unknown", {"grasp", "--object", "nosuch", "--x", "0", "--y", "0", "--angle", "0"},
       {"unknown object 'nosuch'", "hammer"}},
      {"grasp_force_too_high", "grasp", "out-of-range", {"grasp", "--object", "hammer", "--x", "0", "--y", "0", "--angle", "0", "--force", "500"},
       {"--force", "0.5 .. 200"}},
      {"grasp_png_is_a_folder", "grasp", "contradictory",
       {"grasp", "--object", "hammer", "--x", "0", "--y", "0", "--angle", "0", "--settle", "0", "--png", "{D}/adir"},
       {"adir", "not a regular file"}},
      // calibrate
      {"calibrate_missing_scene_value", "calibrate", "missing", {"calibrate", "--scene"}, {"--scene needs a value"}},
      {"calibrate_force_not_a_number", "calibrate", "malformed", {"calibrate", "--force", "abc"}, {"--force", "'abc' is not a number", "0.5 .. 50"}},
      {"calibrate_pad_2", "calibrate", "out-of-range", {"calibrate", "--pad", "2"}, {"--pad", "'2' is not allowed", "0|1"}},
      {"calibrate_scene_without_probe", "calibrate", "contradictory", {"calibrate", "--scene", "scrape", "--pad", "0"}, {"not a probe ball", "calibration"}},
      // teach
      {"teach_missing_demos", "teach", "missing", {"teach", "--task", "scrape", "--out", "{D}/adir"}, {"missing required option --demos", "1 .. 100"}},
      {"teach_demos_not_an_integer", "teach", "malformed", {"teach", "--task", "scrape", "--demos", "two", "--out", "{D}/adir"},
       {"--demos", "'two' is not an integer", "1 .. 100"}},
      {"teach_unknown_task", "teach", "unknown", {"teach", "--task", "push", "--demos", "1", "--out", "{D}/adir"},
       {"--task", "'push' is not allowed", "scrape"}},
      {"teach_too_many_demos", "teach", "out-of-range", {"teach", "--task", "scrape", "--demos", "101", "--out", "{D}/adir"},
       {"--demos", "'101' is out of range", "1 .. 100"}},
      {"teach_out_inside_a_file", "teach", "contradictory", {"teach", "--task", "scrape", "--demos", "1", "--out", "{D}/notadir/sub"},
       {"--out", "cannot create directory", "notadir/sub"}},
      // grasps
      {"grasps_missing_count", "grasps", "missing", {"grasps", "--object", "hammer", "--out", "{K}"}, {"missing required option --count", "1 .. 10000"}, ".jsonl"},
      {"grasps_count_not_an_integer", "grasps", "malformed", {"grasps", "--object", "hammer", "--count", "ten", "--out", "{K}"},
       {"--count", "'ten' is not an integer"}, ".jsonl"},
      {"grasps_offset_too_large", "grasps", "out-of-range", {"grasps", "--object", "hammer", "--count", "2", "--offset-cm", "9", "--out", "{K}"},
       {"--offset-cm", "0 .. 8"}, ".jsonl"},
      {"grasps_no_frames", "grasps", "out-of-range", {"grasps", "--object", "hammer", "--count", "2", "--frames", "0", "--out", "{K}"},
       {"--frames", "1 .. 100"}, ".jsonl"},
      {"grasps_empty_angle_range", "grasps", "contradictory",
       {"grasps", "--object", "hammer", "--count", "2", "--angle-min", "90", "--angle-max", "-90", "--out", "{K}"}, {"angle range", "90", "-90", "empty"}, ".jsonl"},
      // bench
      {"bench_missing_only_value", "bench", "missing", {"bench", "--only"}, {"--only needs a value"}},
      {"bench_seconds_not_a_number", "bench", "malformed", {"bench", "--seconds", "fast"}, {"--seconds", "'fast' is not a number", "0.1 .. 60"}},
      {"bench_seconds_too_short", "bench", "out-of-range", {"bench", "--seconds", "0.01"}, {"--seconds", "0.1 .. 60"}},
      {"bench_unknown_measurement", "bench", "unknown", {"bench", "--only", "nosuch"}, {"--only", "unknown measurement 'nosuch'", "scrape_physics_rtf"}},
      // similarity
      {"similarity_missing_out", "similarity", "missing", {"similarity", "--frames", "{D}/frames.csv"}, {"missing required option --out"}},
      {"similarity_missing_file", "similarity", "missing", {"similarity", "--frames", "{D}/nosuch.csv", "--out", "{K}"},
       {"nosuch.csv", "no such file"}, ".csv"},
      {"similarity_bad_number", "similarity", "malformed", {"similarity", "--frames", "{D}/frames_bad.csv", "--out", "{K}"},
       {"frames_bad.csv:3", "p0_r0_c0", "'abc' is not a finite number"}, ".csv"},
      {"similarity_missing_cell", "similarity", "malformed", {"similarity", "--frames", "{D}/frames_gap.csv", "--out", "{K}"},
       {"frames_gap.csv:1", "column 'p0_r0_c1' is missing"}, ".csv"},
      {"similarity_header_not_utf8", "similarity", "malformed", {"similarity", "--frames", "{D}/frames_latin1.csv", "--out", "{K}"},
       {"frames_latin1.csv:1", "header column 3", "UTF-8"}, ".csv"},
      {"similarity_negative_gamma", "similarity", "out-of-range", {"similarity", "--frames", "{D}/frames.csv", "--gamma-c", "-1", "--out", "{K}"},
       {"--gamma-c", "'-1' is out of range", "0 .. 1e+06"}, ".csv"},
      {"similarity_out_is_a_folder", "similarity", "contradictory", {"similarity", "--frames", "{D}/frames.csv", "--out", "{D}/adir"},
       {"adir", "not a regular file"}},
      {"similarity_out_in_missing_folder", "similarity", "contradictory", {"similarity", "--frames", "{D}/frames.csv", "--out", "{D}/nosuch/s.csv"},
       {"nosuch", "does not exist"}},
      // pca
      {"pca_missing_frames", "pca", "missing", {"pca", "--components", "1"}, {"missing required option --frames"}},
      {"pca_components_not_an_integer", "pca", "malformed", {"pca", "--frames", "{D}/frames.csv", "--components", "two", "--out", "{K}"},
       {"--components", "'two' is not an integer"}, ".json"},
      {"pca_too_many_components", "pca", "out-of-range", {"pca", "--frames", "{D}/frames.csv", "--components", "5", "--out", "{K}"},
       {"--components", "'5' is out of range", "1 .. 4"}, ".json"},
      {"pca_one_frame", "pca", "out-of-range", {"pca", "--frames", "{D}/frames_one.csv", "--components", "1", "--out", "{K}"},
       {"at least 2 frames", "got 1"}, ".json"},
      {"pca_different_pads", "pca", "contradictory", {"pca", "--frames", "{D}/frames.csv", "--frames", "{D}/frames_4cells.csv", "--components", "1", "--out", "{K}"},
       {"frames_4cells.csv", "4 cells", "128"}, ".json"},
      // phases
      {"phases_missing_k", "phases", "missing", {"phases", "--frames", "{D}/frames.csv"}, {"missing required option --k"}},
      {"phases_unknown_affinity", "phases", "malformed", {"phases", "--frames", "{D}/frames.csv", "--k", "2", "--affinity", "gaussian"},
       {"--affinity", "'gaussian' is not allowed", "local-scaling|kernel"}},
      {"phases_k_above_frames", "phases", "out-of-range", {"phases", "--frames", "{D}/frames.csv", "--k", "9"}, {"--k", "'9' is out of range", "1 .. 4"}},
      {"phases_no_restarts", "phases", "out-of-range", {"phases", "--frames", "{D}/frames.csv", "--k", "2", "--restarts", "0"}, {"--restarts", "1 .. 1000"}},
      {"phases_different_pads", "phases", "contradictory", {"phases", "--frames", "{D}/frames.csv", "--frames", "{D}/frames_4cells.csv", "--k", "2"},
       {"frames_4cells.csv", "4 cells", "128"}},
      // dtw
      {"dtw_missing_out", "dtw", "missing", {"dtw", "--series", "{D}/frames.csv", "--series", "{D}/frames.csv"}, {"missing required option --out"}},
      {"dtw_window_not_an_integer", "dtw", "malformed", {"dtw", "--series", "{D}/frames.csv", "--series", "{D}/frames.csv", "--window", "wide", "--out", "{K}"},
       {"--window", "'wide' is not an integer"}, ".csv"},
      {"dtw_negative_window", "dtw", "out-of-range", {"dtw", "--series", "{D}/frames.csv", "--series", "{D}/frames.csv", "--window", "-1", "--out", "{K}"},
       {"--window", "0 .. 1000000"}, ".csv"},
      {"dtw_one_series", "dtw", "contradictory", {"dtw", "--series", "{D}/frames.csv", "--out", "{K}"}, {"--series", "at least two series", "got 1"}, ".csv"},
      {"dtw_different_pads", "dtw", "contradictory", {"dtw", "--series", "{D}/frames.csv", "--series", "{D}/frames_4cells.csv", "--out", "{K}"},
       {"frames_4cells.csv", "4 cells", "128"}, ".csv"},
      // dmp fit
      {"dmp_fit_missing_kernels", "dmp fit", "missing", {"dmp", "fit", "--demo", "{D}/demo.csv", "--out", "{K}"}, {"missing required option --kernels", "1 .. 1000"}, ".json"},
      {"dmp_fit_time_backwards", "dmp fit", "malformed", {"dmp", "fit", "--demo", "{D}/demo_back.csv", "--kernels", "5", "--out", "{K}"},
       {"demo_back.csv:4", "strictly increase"}, ".json"},
      {"dmp_fit_no_kernels", "dmp fit", "out-of-range", {"dmp", "fit", "--demo", "{D}/demo.csv", "--kernels", "0", "--out", "{K}"}, {"--kernels", "'0' is out of range", "1 .. 1000"}, ".json"},
      {"dmp_fit_ridge_too_large", "dmp fit", "out-of-range", {"dmp", "fit", "--demo", "{D}/demo.csv", "--kernels", "5", "--ridge", "2", "--out", "{K}"},
       {"--ridge", "0 .. 1"}, ".json"},
      {"dmp_fit_different_columns", "dmp fit", "contradictory", {"dmp", "fit", "--demo", "{D}/demo.csv", "--demo", "{D}/demo_xy.csv", "--kernels", "5", "--out", "{K}"},
       {"demo_xy.csv", "columns t,x,y differ", "t,x,y,z"}, ".json"},
      // dmp rollout
      {"dmp_rollout_missing_out", "dmp rollout", "missing", {"dmp", "rollout", "--model", "{D}/model.json"}, {"missing required option --out"}},
      {"dmp_rollout_model_not_json", "dmp rollout", "malformed", {"dmp", "rollout", "--model", "{D}/bad.json", "--out", "{K}"}, {"bad.json", "not valid JSON"}, ".csv"},
      {"dmp_rollout_model_of_another_kind", "dmp rollout", "malformed", {"dmp", "rollout", "--model", "{D}/policy.json", "--out", "{K}"},
       {"policy.json", "format is 'tactus.gaussian-policy'", "expected 'tactus.dmp-model'"}, ".csv"},
      {"dmp_rollout_goal_not_numbers", "dmp rollout", "malformed", {"dmp", "rollout", "--model", "{D}/model.json", "--goal", "1,x,3", "--out", "{K}"},
       {"--goal", "'x'", "comma-separated"}, ".csv"},
      {"dmp_rollout_tau_zero", "dmp rollout", "out-of-range", {"dmp", "rollout", "--model", "{D}/model.json", "--tau", "0", "--out", "{K}"},
       {"--tau", "'0' is out of range", "1e-06 .. 1e+06"}, ".csv"},
      {"dmp_rollout_goal_of_two_for_three", "dmp rollout", "contradictory", {"dmp", "rollout", "--model", "{D}/model.json", "--goal", "1,2", "--out", "{K}"},
       {"--goal", "2 values", "3 dimensions (x,y,z)"}, ".csv"},
      {"dmp_rollout_step_too_large_for_tau", "dmp rollout", "contradictory",
       {"dmp", "rollout", "--model", "{D}/model.json", "--dt", "0.5", "--tau", "100", "--out", "{K}"}, {"--dt", "too large for tau 100", "at most"}, ".csv"},
      {"dmp_rollout_too_many_rows", "dmp rollout", "contradictory",
       {"dmp", "rollout", "--model", "{D}/model.json", "--dt", "0.000001", "--duration", "86400", "--out", "{K}"}, {"--duration / --dt", "10^7 rows"}, ".csv"},
      // reps update
      {"reps_update_missing_epsilon", "reps update", "missing", {"reps", "update", "--samples", "{D}/episodes.csv"}, {"missing required option --epsilon", "1e-9 .. 50"}},
      {"reps_update_not_episodes", "reps update", "malformed", {"reps", "update", "--samples", "{D}/demo.csv", "--epsilon", "0.5", "--policy-out", "{K}"},
       {"demo.csv", "first column must be 'reward'"}, ".json"},
      {"reps_update_epsilon_zero", "reps update", "out-of-range", {"reps", "update", "--samples", "{D}/episodes.csv", "--epsilon", "0", "--policy-out", "{K}"},
       {"--epsilon", "'0' is out of range", "1e-09 .. 50"}, ".json"},
      {"reps_update_one_episode", "reps update", "contradictory", {"reps", "update", "--samples", "{D}/episodes_one.csv", "--epsilon", "0.5", "--policy-out", "{K}"},
       {"episodes_one.csv", "1 sample", "at least 2"}, ".json"},
      // reps sample
      {"reps_sample_no_policy", "reps sample", "missing", {"reps", "sample", "--count", "3", "--out", "{K}"}, {"missing --policy", "--mean", "--sigma"}, ".csv"},
      {"reps_sample_mean_not_numbers", "reps sample", "malformed", {"reps", "sample", "--mean", "0,zero", "--sigma", "1", "--count", "3", "--out", "{K}"},
       {"--mean", "'zero'"}, ".csv"},
      {"reps_sample_no_count", "reps sample", "out-of-range", {"reps", "sample", "--mean", "0,0", "--sigma", "1", "--count", "0", "--out", "{K}"},
       {"--count", "1 .. 1000000"}, ".csv"},
      {"reps_sample_zero_sigma", "reps sample", "out-of-range", {"reps", "sample", "--mean", "0,0", "--sigma", "0", "--count", "3", "--out", "{K}"},
       {"--sigma", "1e-12 .. 1e+12"}, ".csv"},
      {"reps_sample_policy_and_mean", "reps sample", "contradictory",
       {"reps", "sample", "--policy", "{D}/policy.json", "--mean", "0,0", "--sigma", "1", "--count", "3", "--out", "{K}"}, {"either --policy or --mean", "not both"}, ".csv"},
      // localize
      {"localize_missing_cv", "localize", "missing", {"localize", "--data", "{D}/grasps.jsonl", "--method", "voting"}, {"missing required option --cv", "loo|l10o"}},
      {"localize_data_not_a_dataset", "localize", "malformed", {"localize", "--data", "{D}/frames.csv", "--method", "voting", "--cv", "loo"},
       {"frames.csv:1", "not valid JSON"}},
      {"localize_unknown_method", "localize", "unknown", {"localize", "--data", "{D}/grasps.jsonl", "--method", "svm", "--cv", "loo"},
       {"--method", "'svm' is not allowed", "voting|icp|phor"}},
      {"localize_no_neighbors", "localize", "out-of-range", {"localize", "--data", "{D}/grasps.jsonl", "--method", "voting", "--cv", "loo", "--neighbors", "0"},
       {"--neighbors", "1 .. 1000"}},
      {"localize_group_as_large_as_data", "localize", "out-of-range",
       {"localize", "--data", "{D}/grasps.jsonl", "--method", "voting", "--cv", "l10o", "--group-size", "12"}, {"group size", "1 .. 11", "got 12"}},
      {"localize_hand_poses_with_turned_patches", "localize", "contradictory",
       {"localize", "--data", "{D}/grasps.jsonl", "--method", "voting", "--cv", "loo", "--relative-pose", "hand", "--grid-rotations", "4"},
       {"--grid-rotations 4 needs --relative-pose patch"}},
      {"localize_group_size_with_loo", "localize", "contradictory",
       {"localize", "--data", "{D}/grasps.jsonl", "--method", "voting", "--cv", "loo", "--group-size", "5"}, {"--group-size", "l10o"}},
      {"localize_option_of_another_method", "localize", "contradictory",
       {"localize", "--data", "{D}/grasps.jsonl", "--method", "icp", "--cv", "loo", "--codebook", "4"}, {"--codebook", "phor"}},
      // localize fit
      {"localize_fit_missing_out", "localize fit", "missing", {"localize", "fit", "--data", "{D}/grasps.jsonl", "--method", "voting"}, {"missing required option --out"}},
      {"localize_fit_data_not_json", "localize fit", "malformed", {"localize", "fit", "--data", "{D}/bad.json", "--method", "voting", "--out", "{K}"},
       {"bad.json:1", "not valid JSON"}, ".json"},
      {"localize_fit_few_particles", "localize fit", "out-of-range", {"localize", "fit", "--data", "{D}/grasps.jsonl", "--method", "phor", "--particles", "5", "--out", "{K}"},
       {"--particles", "'5' is out of range", "10 .. 100000"}, ".json"},
      {"localize_fit_out_is_a_folder", "localize fit", "contradictory", {"localize", "fit", "--data", "{D}/grasps.jsonl", "--method", "voting", "--out", "{D}/adir"},
       {"adir"}},
      // localize infer
      {"localize_infer_missing_model", "localize infer", "missing", {"localize", "infer", "--data", "{D}/grasps.jsonl"}, {"missing required option --model"}},
      {"localize_infer_model_of_another_kind", "localize infer", "malformed", {"localize", "infer", "--model", "{D}/model.json", "--data", "{D}/grasps.jsonl"},
       {"model.json", "format is 'tactus.dmp-model'", "expected 'tactus.localization-model'"}},
      {"localize_infer_negative_modes", "localize infer", "out-of-range", {"localize", "infer", "--model", "{D}/voting.json", "--data", "{D}/grasps.jsonl", "--modes", "-1"},
       {"--modes", "0 .. 1000"}},
      {"localize_infer_other_object", "localize infer", "contradictory", {"localize", "infer", "--model", "{D}/voting.json", "--data", "{D}/tape.jsonl"},
       {"tape.jsonl", "grasps are of 'tape'", "fit on 'handle'"}},
      // localize synth
      {"localize_synth_missing_count", "localize synth", "missing", {"localize", "synth", "--tool", "handle", "--out", "{K}"}, {"missing required option --count"}, ".jsonl"},
      {"localize_synth_count_not_an_integer", "localize synth", "malformed", {"localize", "synth", "--tool", "handle", "--count", "many", "--out", "{K}"},
       {"--count", "'many' is not an integer"}, ".jsonl"},
      {"localize_synth_unknown_tool", "localize synth", "unknown", {"localize", "synth", "--tool", "saw", "--count", "2", "--out", "{K}"},
       {"--tool", "'saw' is not allowed", "tapered-handle|knob-handle|handle|tape"}, ".jsonl"},
      {"localize_synth_gain_too_large", "localize synth", "out-of-range", {"localize", "synth", "--tool", "handle", "--count", "2", "--gain-sd", "2", "--out", "{K}"},
       {"--gain-sd", "0 .. 1"}, ".jsonl"},
      {"localize_synth_out_is_a_folder", "localize synth", "contradictory", {"localize", "synth", "--tool", "handle", "--count", "2", "--out", "{D}/adir"},
       {"adir"}},
      // skill build
      {"skill_build_missing_demos", "skill build", "missing", {"skill", "build", "--out", "{K}"}, {"missing required option --demos DIR"}, ".json"},
      {"skill_build_bad_recording", "skill build", "malformed", {"skill", "build", "--demos", "{D}/demos_bad", "--out", "{K}"},
       {"demos_bad/demo_00.jsonl:1", "missing field 'version'"}, ".json"},
      {"skill_build_unknown_alignment", "skill build", "malformed", {"skill", "build", "--demos", "{D}/demos", "--align", "best", "--out", "{K}"},
       {"--align", "'best' is not allowed", "true-pose"}, ".json"},
      {"skill_build_too_many_components", "skill build", "out-of-range", {"skill", "build", "--demos", "{D}/demos", "--components", "9", "--out", "{K}"},
       {"--components", "'9' is out of range", "1 .. 8"}, ".json"},
      {"skill_build_too_few_kernels", "skill build", "out-of-range", {"skill", "build", "--demos", "{D}/demos", "--kernels", "4", "--out", "{K}"},
       {"--kernels", "'4' is out of range", "5 .. 200"}, ".json"},
      {"skill_build_demos_is_a_file", "skill build", "contradictory", {"skill", "build", "--demos", "{D}/notadir", "--out", "{K}"},
       {"notadir", "is not a directory of recordings"}, ".json"},
      {"skill_build_empty_demos", "skill build", "contradictory", {"skill", "build", "--demos", "{D}/adir", "--out", "{K}"},
       {"adir", "holds no recordings (*.jsonl)"}, ".json"},
      {"skill_build_out_is_a_folder", "skill build", "contradictory", {"skill", "build", "--demos", "{D}/demos", "--no-figures", "--out", "{D}/adir"},
       {"cannot write", "adir", "not a regular file"}},
      // learn
      {"learn_missing_scene", "learn", "missing", {"learn", "--skill", "{D}/skill.json"}, {"missing required option --scene NAME|PATH"}},
      {"learn_missing_skill", "learn", "missing", {"learn", "--scene", "scrape"}, {"missing required option --skill SKILL"}},
      {"learn_skill_not_json", "learn", "malformed", {"learn", "--skill", "{D}/bad.json", "--scene", "scrape"}, {"bad.json", "not valid JSON"}},
      {"learn_sigma_not_a_number", "learn", "malformed", {"learn", "--skill", "{D}/skill.json", "--scene", "scrape", "--sigma", "abc"},
       {"--sigma", "'abc' is not a number", "0.01 .. 100"}},
      {"learn_no_updates", "learn", "out-of-range", {"learn", "--skill", "{D}/skill.json", "--scene", "scrape", "--updates", "0"},
       {"--updates", "'0' is out of range", "1 .. 100"}},
      {"learn_one_episode", "learn", "out-of-range", {"learn", "--skill", "{D}/skill.json", "--scene", "scrape", "--episodes", "1"},
       {"--episodes", "'1' is out of range", "2 .. 1000"}},
      {"learn_scene_without_tool", "learn", "contradictory",
       {"learn", "--skill", "{D}/skill.json", "--scene", "{D}/scene_empty_hand.toml", "--updates", "1", "--episodes", "2", "--runs", "1"},
       {"scene_empty_hand", "no object held in the hand"}},
      {"learn_scene_of_other_pads", "learn", "contradictory",
       {"learn", "--skill", "{D}/skill.json", "--scene", "{D}/scene_4x4_pads.toml", "--updates", "1", "--episodes", "2", "--runs", "1"},
       {"32 tactile cells", "built for 128"}},
      {"learn_out_inside_a_file", "learn", "contradictory", {"learn", "--skill", "{D}/skill.json", "--scene", "scrape", "--out", "{D}/notadir/sub"},
       {"--out", "cannot create directory", "notadir/sub"}},
      // actions
      {"actions_missing_out", "actions", "missing", {"actions", "--count", "1"}, {"missing required option --out DIR"}},
      {"actions_count_not_an_integer", "actions", "malformed", {"actions", "--count", "x", "--out", "{D}/adir"}, {"--count", "'x' is not an integer", "1 .. 500"}},
      {"actions_unknown_object", "actions", "unknown", {"actions", "--count", "1", "--object", "nosuch", "--out", "{D}/adir"},
       {"unknown object 'nosuch'", "screwdriver"}},
      {"actions_no_actions", "actions", "out-of-range", {"actions", "--count", "0", "--out", "{D}/adir"}, {"--count", "'0' is out of range", "1 .. 500"}},
      {"actions_out_inside_a_file", "actions", "contradictory", {"actions", "--count", "1", "--out", "{D}/notadir/sub"},
       {"cannot create directory", "notadir/sub"}},
      // reproduce all
      {"reproduce_all_missing_out", "reproduce all", "missing", {"reproduce", "all", "--quick"}, {"missing required option --out DIR"}},
      {"reproduce_all_threads_not_an_integer", "reproduce all", "malformed", {"reproduce", "all", "--out", "{D}/adir", "--threads", "x"},
       {"--threads", "'x' is not an integer", "1 .. 256"}},
      {"reproduce_all_no_threads", "reproduce all", "out-of-range", {"reproduce", "all", "--out", "{D}/adir", "--threads", "0"},
       {"--threads", "'0' is out of range", "1 .. 256"}},
      {"reproduce_all_out_is_a_file", "reproduce all", "contradictory", {"reproduce", "all", "--quick", "--out", "{D}/notadir"},
       {"--out", "cannot create directory", "notadir"}},
      // reproduce timeseries
      {"reproduce_timeseries_missing_out", "reproduce timeseries", "missing", {"reproduce", "timeseries", "--count", "2"}, {"missing required option --out DIR"}},
      {"reproduce_timeseries_window_not_an_integer", "reproduce timeseries", "malformed",
       {"reproduce", "timeseries", "--out", "{D}/adir", "--window", "x"}, {"--window", "'x' is not an integer", "0 .. 100000"}},
      {"reproduce_timeseries_unknown_localization", "reproduce timeseries", "malformed",
       {"reproduce", "timeseries", "--out", "{D}/adir", "--localization", "best"}, {"--localization", "'best' is not allowed", "voting|true-pose"}},
      {"reproduce_timeseries_one_action", "reproduce timeseries", "out-of-range", {"reproduce", "timeseries", "--out", "{D}/adir", "--count", "1"},
       {"--count", "'1' is out of range", "2 .. 500"}},
      {"reproduce_timeseries_count_and_actions", "reproduce timeseries", "contradictory",
       {"reproduce", "timeseries", "--out", "{D}/adir", "--actions", "{D}/demos", "--count", "5"}, {"--count and --actions exclude each other"}},
      {"reproduce_timeseries_prior_without_voting", "reproduce timeseries", "contradictory",
       {"reproduce", "timeseries", "--out", "{D}/adir", "--localization", "true-pose", "--no-angle-prior"}, {"--no-angle-prior needs --localization voting"}},
      // reproduce localization
      {"reproduce_localization_missing_out", "reproduce localization", "missing", {"reproduce", "localization"}, {"missing required option --out DIR"}},
      {"reproduce_localization_unknown_method", "reproduce localization", "malformed",
       {"reproduce", "localization", "--out", "{D}/adir", "--methods", "svm"}, {"--methods", "'svm' is not a method", "phor,voting,icp"}},
      {"reproduce_localization_unknown_prior", "reproduce localization", "malformed",
       {"reproduce", "localization", "--out", "{D}/adir", "--angle-prior", "maybe"}, {"--angle-prior", "'maybe' is not allowed", "training|any"}},
      {"reproduce_localization_two_grasps", "reproduce localization", "out-of-range",
       {"reproduce", "localization", "--out", "{D}/adir", "--grasps", "2"}, {"--grasps", "'2' is out of range", "3 .. 10000"}},
      {"reproduce_localization_group_of_all_grasps", "reproduce localization", "contradictory",
       {"reproduce", "localization", "--out", "{D}/adir", "--grasps", "5", "--group-size", "5"}, {"--group-size", "must be below --grasps (5)"}},
      // render (only in builds with the renderer)
      {"render_missing_out", "render", "missing", {"render", "--scene", "scrape"}, {"missing required option --out"}},
      {"render_yaw_not_a_number", "render", "malformed", {"render", "--scene", "scrape", "--yaw", "left", "--out", "{K}"}, {"--yaw", "'left' is not a number", "-360 .. 360"}, ".png"},
      {"render_too_narrow", "render", "out-of-range", {"render", "--scene", "scrape", "--width", "8", "--out", "{K}"}, {"--width", "'8' is out of range", "16 .. 8192"}, ".png"},
      {"render_out_not_png", "render", "contradictory", {"render", "--scene", "scrape", "--out", "{D}/adir/x.jpg"}, {"--out", "must end in .png"}},
      // robot info
      {"robot_info_missing_urdf", "robot info", "missing", {"robot", "info"}, {"missing required option --urdf"}},
      {"robot_info_mesh_absent", "robot info", "missing", {"robot", "info", "--urdf", "{D}/robot_mesh_absent.urdf"},
       {"<mesh filename>: mesh file 'gone.stl' not found"}},
      {"robot_info_unknown_joint_type", "robot info", "malformed", {"robot", "info", "--urdf", "{D}/robot_ball_joint.urdf"},
       {"not a valid URDF", "[ball]", "fixed, revolute, continuous or prismatic"}},
      {"robot_info_negative_mass", "robot info", "out-of-range", {"robot", "info", "--urdf", "{D}/robot_negative_mass.urdf"},
       {"<link name=\"base\"> <inertial><mass value>: -1", "allowed: a finite mass >= 0"}},
      {"robot_info_missing_parent_link", "robot info", "contradictory", {"robot", "info", "--urdf", "{D}/robot_no_parent.urdf"},
       {"not a valid URDF", "nowhere"}},
      // robot fk
      {"robot_fk_missing_q", "robot fk", "missing", {"robot", "fk", "--urdf", "{D}/robot_ok.urdf"}, {"missing required option --q"}},
      {"robot_fk_q_not_a_number", "robot fk", "malformed", {"robot", "fk", "--urdf", "{D}/robot_ok.urdf", "--q", "x"},
       {"--q", "'x' in 'x' is not a number"}},
      {"robot_fk_q_outside_limit", "robot fk", "out-of-range", {"robot", "fk", "--urdf", "{D}/robot_ok.urdf", "--q", "0.7"},
       {"--q: value 1 (j) is 0.700000", "allowed: -0.500000 .. 0.500000"}},
      {"robot_fk_wrong_q_count", "robot fk", "contradictory", {"robot", "fk", "--urdf", "{D}/robot_ok.urdf", "--q", "0,0"},
       {"--q: 2 values given", "has 1 movable joints"}},
      {"robot_fk_unknown_link", "robot fk", "unknown", {"robot", "fk", "--urdf", "{D}/robot_ok.urdf", "--q", "0", "--link", "hand"},
       {"--link: 'hand' is not a link", "allowed: base, arm"}},
      {"sensor_synth_missing_sensor", "sensor synth-log", "missing", {"sensor", "synth-log", "--out", "{K}"}, {"missing required option --sensor"}},
      {"sensor_synth_presses_not_a_number", "sensor synth-log", "malformed", {"sensor", "synth-log", "--sensor", "thesis-8x8", "--presses", "abc", "--out", "{K}"}, {"--presses", "abc"}, ".csv"},
      {"sensor_synth_no_presses", "sensor synth-log", "out-of-range", {"sensor", "synth-log", "--sensor", "thesis-8x8", "--presses", "0", "--out", "{K}"}, {"--presses", "1 .. 100000"}, ".csv"},
      {"sensor_synth_force_range_reversed", "sensor synth-log", "contradictory", {"sensor", "synth-log", "--sensor", "thesis-8x8", "--force-range", "5,1", "--out", "{K}"}, {"--force-range", "LO <= HI"}, ".csv"},
      {"sensor_fit_missing_log", "sensor fit", "missing", {"sensor", "fit", "--sensor", "thesis-8x8", "--out", "{K}"}, {"missing required option --log"}, ".toml"},
      {"sensor_fit_iterations_not_a_number", "sensor fit", "malformed", {"sensor", "fit", "--log", "{D}/frames.csv", "--sensor", "thesis-8x8", "--iterations", "abc", "--out", "{K}"}, {"--iterations", "abc"}, ".toml"},
      {"sensor_fit_no_iterations", "sensor fit", "out-of-range", {"sensor", "fit", "--log", "{D}/frames.csv", "--sensor", "thesis-8x8", "--iterations", "0", "--out", "{K}"}, {"--iterations", "1 .. 1000"}, ".toml"},
      {"sensor_fit_frames_not_presses", "sensor fit", "contradictory", {"sensor", "fit", "--log", "{D}/frames.csv", "--sensor", "thesis-8x8", "--out", "{K}"}, {"frames.csv", "expected 'press'"}, ".toml"},
};

const std::vector<Case>& rows() {
  static const std::vector<Case> table = [] {
    std::vector<Case> out;
    for (const CaseText& t : kCaseTexts) {
      out.push_back(Case{t.id, t.command, t.kind, {t.args.begin(), t.args.end()}, {t.expect.begin(), t.expect.end()},
                         t.keep, t.open});
    }
    return out;
  }();
  return table;
}

// Commands --help lists (two-word commands like "dmp fit" included).
std::vector<std::string> listed_commands() {
  std::vector<std::string> out;
  std::istringstream in(test::read_all(fixture_dir() / "commands.txt"));
  std::string line;
  bool in_list = false;
  while (std::getline(in, line)) {
    if (line == "commands:") {
      in_list = true;
      continue;
    }
    if (!in_list || line.size() < 3 || line.rfind("  ", 0) != 0) continue;
    // "  dmp fit                 learn ..." : the name ends at the first run of two spaces
    // (headless/cli.cpp pads the name column to the longest name plus two).
    const std::string rest = line.substr(2);
    const std::size_t end = rest.find("  ");
    out.push_back(end == std::string::npos ? rest : rest.substr(0, end));
  }
  return out;
}

std::string substitute(const std::string& a, const fs::path& dir, const fs::path& keep) {
  std::string s = a;
  if (auto p = s.find("{D}/"); p != std::string::npos) s.replace(p, 4, dir.string() + "/");
  if (s == "{K}") s = keep.string();
  return s;
}

std::string shown(const std::vector<std::string>& args) {
  std::string s = "tactus-headless";
  for (const auto& a : args) s += " " + a;
  return s;
}

class Row : public ::testing::TestWithParam<std::size_t> {};

TEST_P(Row, Exit2) {
  const auto& row = rows()[GetParam()];
  if (!row.command.empty()) {
    static const std::vector<std::string> commands = listed_commands();
    if (std::find(commands.begin(), commands.end(), row.command) == commands.end()) {
      GTEST_SKIP() << "'" << row.command << "' is not a command of this build";
    }
  }
  if (!row.open.empty()) GTEST_SKIP() << "open: " << row.open;
  const fs::path dir = fixture_dir();
  const fs::path keep = dir / "keep" / (row.id + row.keep);
  const std::string good = "a good file from before: " + row.id + "\n";
  if (!row.keep.empty()) std::ofstream(keep) << good;
  std::vector<std::string> args;
  for (const auto& a : row.args) args.push_back(substitute(a, dir, keep));

  const CliResult r = run_headless(args, dir);
  EXPECT_EQ(r.signal, 0) << shown(row.args) << " died of signal " << r.signal << "\n" << r.err;
  EXPECT_EQ(r.status, 2) << shown(row.args) << "\nstderr: " << r.err << "\nstdout: " << r.out;
  if (!row.command.empty()) {
    EXPECT_EQ(r.out, "") << shown(row.args) << ": a failed command prints no result";
    EXPECT_TRUE(r.err.rfind("error: ", 0) == 0 || r.err.find("\nerror: ") != std::string::npos)
        << shown(row.args) << ": no line starting with 'error: '\n" << r.err;
  }
  for (const auto& e : row.expect) EXPECT_NE(r.err.find(e), std::string::npos) << "expected '" << e << "' in:\n" << r.err;
  if (!row.keep.empty()) {
    EXPECT_EQ(test::read_all(keep), good) << shown(row.args) << " changed its --out file";
  }
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
}

std::string row_name(const ::testing::TestParamInfo<std::size_t>& info) { return rows()[info.param].id; }

INSTANTIATE_TEST_SUITE_P(BadInput, Row, ::testing::Range<std::size_t>(0, rows().size()), row_name);

// Every command --help lists has rows of the kinds that apply to it.
TEST(BadInputTable, CoversEveryListedCommand) {
  std::map<std::string, std::set<std::string>> kinds;
  for (const auto& r : rows()) kinds[r.command].insert(r.kind);
  const std::vector<std::string> commands = listed_commands();
  ASSERT_GE(commands.size(), 10u);
  // Commands whose options cannot contradict each other.
  const std::set<std::string> no_contradiction = {"bench"};
  for (const auto& c : commands) {
    for (const std::string kind : {"missing", "malformed", "out-of-range", "contradictory"}) {
      if (kind == "contradictory" && no_contradiction.count(c)) continue;
      EXPECT_TRUE(kinds[c].count(kind)) << "no '" << kind << "' row for '" << c
                                        << "' in tests/headless/bad_input/bad_input_test.cpp: add one";
    }
  }
}

// Row ids are unique and docs/hardening.md lists every row's command line.
TEST(BadInputTable, DocsListEveryRow) {
  std::set<std::string> ids;
  for (const auto& r : rows()) EXPECT_TRUE(ids.insert(r.id).second) << "row id used twice: " << r.id;
  const fs::path doc = fs::path(TACTUS_TEST_DATA_DIR).parent_path().parent_path() / "docs" / "hardening.md";
  const std::string text = test::read_all(doc);
  ASSERT_FALSE(text.empty()) << doc << " is missing";
  for (const auto& r : rows()) {
    EXPECT_NE(text.find("`" + r.id + "`"), std::string::npos) << "docs/hardening.md does not list row " << r.id;
  }
}

// TACTUS_BAD_INPUT_TABLE=FILE writes the table as Markdown (for docs/hardening.md).
TEST(BadInputTable, WritesTheMarkdownTableOnRequest) {
  const char* out = std::getenv("TACTUS_BAD_INPUT_TABLE");
  if (out == nullptr) GTEST_SKIP() << "set TACTUS_BAD_INPUT_TABLE=FILE to write the table";
  const fs::path dir = fixture_dir();
  std::ofstream md(out);
  md << "| row | command | kind | arguments | exit | message |\n|---|---|---|---|---|---|\n";
  for (const auto& row : rows()) {
    std::string args;
    for (const auto& a : row.args) args += (args.empty() ? "" : " ") + (a == "{K}" ? "OUT" + row.keep : a);
    std::string exit = "open", msg = row.open;
    if (row.open.empty()) {
      std::vector<std::string> real;
      const fs::path keep = dir / "keep" / (row.id + row.keep);
      for (const auto& a : row.args) real.push_back(substitute(a, dir, keep));
      const CliResult r = run_headless(real, dir);
      exit = std::to_string(r.status);
      msg = r.err.substr(0, r.err.find('\n', r.err.find("error") == std::string::npos ? 0 : r.err.find("error")));
      if (const auto p = msg.find("error: "); p != std::string::npos) msg = msg.substr(p + 7);
      for (std::size_t p; (p = msg.find(dir.string() + "/")) != std::string::npos;) msg.replace(p, dir.string().size() + 1, "");
      for (std::size_t p; (p = msg.find(keep.string())) != std::string::npos;) msg.replace(p, keep.string().size(), "OUT" + row.keep);
      for (std::size_t p = 0; (p = msg.find('|', p)) != std::string::npos; p += 2) msg.replace(p, 1, "\\|");
    }
    for (std::size_t p = 0; (p = args.find('|', p)) != std::string::npos; p += 2) args.replace(p, 1, "\\|");
    md << "| `" << row.id << "` | " << (row.command.empty() ? "(none)" : row.command) << " | " << row.kind << " | `"
       << args << "` | " << exit << " | " << msg << " |\n";
  }
}

}  // namespace
}  // namespace tactus
