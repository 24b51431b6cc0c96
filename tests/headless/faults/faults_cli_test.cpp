// Faults as a user meets them (issue 21, docs/hardening.md "Resume" and "Write failures"):
// `skill build` refuses demonstrations that did not run to their end; `learn` killed with SIGKILL
// between updates, between scenes and inside a set continues with --resume DIR and ends with the
// same bytes as a run never interrupted; every kind of result whose write fails (an injected
// ENOSPC, TACTUS_FAIL_WRITE) ends the command with exit 2 naming the file and the reason, and
// leaves no file that looks finished.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "../bad_input/cli_process.hpp"

namespace tactus {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

fs::path scratch() {
  static const fs::path d = fs::temp_directory_path() / ("tactus_faults_cli_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

test::CliResult run(const std::vector<std::string>& args) { return test::run_headless(args, scratch()); }

// Runs tactus-headless with `env` added (NAME=VALUE) to this process's environment.
test::CliResult run_with_env(const std::vector<std::string>& args, const std::string& name, const std::string& value) {
  ::setenv(name.c_str(), value.c_str(), 1);
  const auto r = run(args);
  ::unsetenv(name.c_str());
  return r;
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

// Two demonstrations and a small skill, made once per test process (about 3 s of CPU).
class Faults : public ::testing::Test {
 public:
  static fs::path demos() { return scratch() / "demos"; }
  static fs::path skill() { return scratch() / "skill.json"; }

 protected:
  static void SetUpTestSuite() {
    if (fs::exists(skill())) return;  // made for an earlier suite of this program
    const auto t = run({"teach", "--task", "scrape", "--demos", "2", "--seed", "5", "--out", demos().string()});
    ASSERT_EQ(t.status, 0) << t.err;
    const auto b = run({"skill", "build", "--demos", demos().string(), "--out", skill().string(), "--kernels", "10", "--no-figures"});
    ASSERT_EQ(b.status, 0) << b.err;
  }
};

// ------------------------------------------------------------------ complete or not

TEST_F(Faults, SkillBuildRefusesAKilledDemonstrationNamingItUnlessAllowed) {
  const fs::path dir = scratch() / "cut_demos";
  fs::create_directories(dir);
  for (const char* n : {"demo_00.jsonl", "demo_01.jsonl"}) fs::copy_file(demos() / n, dir / n, fs::copy_options::overwrite_existing);
  // demo_01 as a kill leaves it: the closing line and the frames after the 100th gone, the last line cut.
  const std::string text = test::read_all(dir / "demo_01.jsonl");
  std::size_t pos = 0;
  for (int line = 0; line < 101; ++line) pos = text.find('\n', pos) + 1;  // header + 100 frames
  write_text(dir / "demo_01.jsonl", text.substr(0, pos + 40));
  const fs::path out = scratch() / "cut_skill.json";

  const auto refused = run({"skill", "build", "--demos", dir.string(), "--out", out.string(), "--kernels", "10", "--no-figures"});
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_NE(refused.err.find((dir / "demo_01.jsonl").string() + ": incomplete: killed after 100 frames, 2.00 s"), std::string::npos)
      << refused.err;
  EXPECT_NE(refused.err.find("--allow-incomplete"), std::string::npos) << refused.err;
  EXPECT_EQ(refused.err.find("demo_00.jsonl:"), std::string::npos) << "a complete demonstration was named:\n" << refused.err;
  EXPECT_FALSE(fs::exists(out));

  const auto allowed = run({"skill", "build", "--demos", dir.string(), "--out", out.string(), "--kernels", "10", "--no-figures",
                            "--allow-incomplete", "--json"});
  ASSERT_EQ(allowed.status, 0) << allowed.err;
  EXPECT_NE(allowed.err.find("skill build: using 2 demonstrations"), std::string::npos) << allowed.err;
  EXPECT_NE(allowed.err.find((dir / "demo_00.jsonl").string() + ": complete"), std::string::npos) << allowed.err;
  const Json j = Json::parse(allowed.out);
  ASSERT_EQ(j["demonstrations_used"].size(), 2u);
  EXPECT_EQ(j["demonstrations_used"][0]["completeness"], "complete");
  EXPECT_EQ(j["demonstrations_used"][1]["completeness"], "incomplete: killed after 100 frames, 2.00 s");
  EXPECT_TRUE(fs::exists(out));
}

TEST_F(Faults, SkillBuildUsesVersion1RecordingsAndSaysTheirCompletenessIsUnknown) {
  const fs::path dir = scratch() / "old_demos";
  fs::create_directories(dir);
  for (const char* n : {"demo_00.jsonl", "demo_01.jsonl"}) {
    std::string text = test::read_all(demos() / n);
    text = text.substr(0, text.rfind('\n', text.size() - 2) + 1);  // no closing line, as before version 2
    const auto v = text.find("\"version\":2");
    ASSERT_NE(v, std::string::npos);
    text.replace(v, 11, "\"version\":1");
    write_text(dir / n, text);
  }
  const auto r = run({"skill", "build", "--demos", dir.string(), "--out", (scratch() / "old_skill.json").string(), "--kernels", "10",
                      "--no-figures", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(Json::parse(r.out)["demonstrations_used"][1]["completeness"], "no closing line: completeness unknown");
}

// ------------------------------------------------------------------ resume

// Every file of a learn --out folder but timing.json (the wall clock), by name.
std::map<std::string, std::string> result_files(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename() == "timing.json") continue;
    files[e.path().filename().string()] = test::read_all(e.path());
  }
  return files;
}

std::vector<std::string> learn_args(const fs::path& out_flag_dir, const std::string& flag) {
  return {"learn", "--skill", Faults::skill().string(), "--scene", "scrape-ramp", "--scene", "scrape-elevated", "--updates", "1",
          "--episodes", "2", "--runs", "1", "--threads", "1", "--seed", "7", flag, out_flag_dir.string()};
}

// Starts learn with TACTUS_KILL_AFTER_CHECKPOINT=n; it SIGKILLs itself right after its n-th checkpoint.
test::CliResult learn_killed_after_checkpoint(const fs::path& out, int n) {
  return run_with_env(learn_args(out, "--out"), "TACTUS_KILL_AFTER_CHECKPOINT", std::to_string(n));
}

// The uninterrupted run every resumed one is compared with.
fs::path reference_dir() { return scratch() / "learn_reference"; }

void expect_same_results(const fs::path& dir) {
  const auto want = result_files(reference_dir());
  const auto got = result_files(dir);
  ASSERT_EQ(want.size(), 7u);  // learning, rewards and skill per scene, and fig4_4.png; no checkpoint left
  ASSERT_EQ(got.size(), want.size());
  for (const auto& [name, bytes] : want) {
    ASSERT_EQ(got.count(name), 1u) << name;
    EXPECT_TRUE(got.at(name) == bytes) << name << " differs from the uninterrupted run's";
  }
  EXPECT_TRUE(fs::exists(dir / "timing.json"));
  EXPECT_FALSE(fs::exists(dir / "learn.checkpoint.json"));
}

// Checkpoint 1 follows the first policy update (set 0 of scrape-ramp): a kill between updates.
void killed_between_updates() {
  const fs::path dir = scratch() / "learn_between_updates";
  const auto killed = learn_killed_after_checkpoint(dir, 1);
  ASSERT_EQ(killed.signal, SIGKILL) << killed.err;
  ASSERT_TRUE(fs::exists(dir / "learn.checkpoint.json"));
  const Json c = Json::parse(test::read_all(dir / "learn.checkpoint.json"));
  EXPECT_EQ(c["current"]["run"], 0);
  EXPECT_EQ(c["current"]["set"], 1);
  EXPECT_EQ(c["done"].size(), 0u);
  EXPECT_FALSE(fs::exists(dir / "fig4_4.png"));
  const auto resumed = run(learn_args(dir, "--resume"));
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("learn: resuming"), std::string::npos) << resumed.err;
  expect_same_results(dir);
}

// Per scene: 2 sets and the baseline (3 checkpoints), then one as the scene is done: checkpoint 4
// is the first scene finished, the second not started.
void killed_between_scenes() {
  const fs::path dir = scratch() / "learn_between_scenes";
  const auto killed = learn_killed_after_checkpoint(dir, 4);
  ASSERT_EQ(killed.signal, SIGKILL) << killed.err;
  const Json c = Json::parse(test::read_all(dir / "learn.checkpoint.json"));
  EXPECT_EQ(c["done"].size(), 1u);
  EXPECT_FALSE(c.contains("current"));
  const auto resumed = run(learn_args(dir, "--resume"));
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  expect_same_results(dir);
}

// A kill at a moment of the machine's choosing: once two checkpoints are on disk the process is
// running the episodes of a set (a checkpoint takes milliseconds, a set about half a second).
void killed_inside_a_set() {
  const fs::path dir = scratch() / "learn_inside_a_set";
  fs::create_directories(dir);
  const std::string log = (scratch() / "inside.log").string();
  const auto args = learn_args(dir, "--out");
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv{const_cast<char*>(TACTUS_HEADLESS_BIN)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (std::freopen(log.c_str(), "w", stderr) == nullptr) ::_exit(126);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  const fs::path ckpt = dir / "learn.checkpoint.json";
  std::string seen;
  int changes = 0;
  for (int i = 0; i < 60000 && changes < 2; ++i) {  // the limit only keeps a broken build from hanging
    std::error_code ec;
    if (fs::exists(ckpt, ec)) {
      const std::string now = test::read_all(ckpt);
      if (!now.empty() && now != seen) {
        seen = now;
        ++changes;
      }
    }
    if (changes < 2) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ::kill(pid, SIGKILL);
  int st = 0;
  ::waitpid(pid, &st, 0);
  ASSERT_TRUE(WIFSIGNALED(st)) << "learn ended by itself before the kill:\n" << test::read_all(log);
  ASSERT_EQ(changes, 2);
  EXPECT_FALSE(fs::exists(dir / "fig4_4.png"));
  const auto resumed = run(learn_args(dir, "--resume"));
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  expect_same_results(dir);
}

void resume_refuses_other_settings_and_a_finished_folder() {
  const fs::path dir = scratch() / "learn_other_settings";
  ASSERT_EQ(learn_killed_after_checkpoint(dir, 1).signal, SIGKILL);
  auto args = learn_args(dir, "--resume");
  args[args.size() - 3] = "8";  // --seed 8
  const auto other_seed = run(args);
  EXPECT_EQ(other_seed.status, 2);
  EXPECT_NE(other_seed.err.find("the checkpoint was made with seed 7, this command has 8"), std::string::npos) << other_seed.err;
  auto both = learn_args(dir, "--resume");
  both.push_back("--out");
  both.push_back((scratch() / "elsewhere").string());
  const auto two_folders = run(both);
  EXPECT_EQ(two_folders.status, 2);
  EXPECT_NE(two_folders.err.find("names another folder"), std::string::npos) << two_folders.err;
  const auto finished = run(learn_args(reference_dir(), "--resume"));
  EXPECT_EQ(finished.status, 2);
  EXPECT_NE(finished.err.find("no checkpoint"), std::string::npos) << finished.err;
}

// One test (ctest runs each in a process of its own): the reference run is made once.
TEST_F(Faults, LearnKilledBetweenUpdatesBetweenScenesOrInsideASetResumesToTheSameBytes) {
  const auto r = run(learn_args(reference_dir(), "--out"));
  ASSERT_EQ(r.status, 0) << r.err;
  {
    SCOPED_TRACE("killed between updates");
    killed_between_updates();
  }
  {
    SCOPED_TRACE("killed between scenes");
    killed_between_scenes();
  }
  {
    SCOPED_TRACE("killed inside a set");
    killed_inside_a_set();
  }
  {
    SCOPED_TRACE("refusals");
    resume_refuses_other_settings_and_a_finished_folder();
  }
}

// ------------------------------------------------------------------ write failures

struct WriteFailure {
  std::string what;                // which kind of result
  std::vector<std::string> args;   // {S}: a fresh folder for this case
  std::string failing;             // the file name TACTUS_FAIL_WRITE names
};

// No file in `dir` (recursively) that looks like a finished result named `failing`: neither the
// file (a save keeps the old one; here there is none) nor a temporary beside it.
void expect_no_result_named(const fs::path& dir, const std::string& failing) {
  if (!fs::exists(dir)) return;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << "temporary left: " << e.path();
    if (name == failing) {
      // A recording that could not be written to its end may stay, but says so.
      ASSERT_EQ(e.path().extension(), ".jsonl") << "a finished-looking " << e.path() << " is left";
      const std::string text = test::read_all(e.path());
      EXPECT_EQ(text.find("{\"end\":"), std::string::npos) << e.path() << " has a closing line";
    }
  }
}

// The learn cases run learn_args' seed: with that seed no set of the small skill loses the tool in
// every episode (some seeds do, and learn then ends with exit 2 before it writes anything).
TEST_F(Faults, EveryKindOfResultWhoseWriteFailsEndsWithExit2NamingTheFile) {
  const std::string skill = Faults::skill().string(), demos = Faults::demos().string();
  const std::vector<WriteFailure> cases = {
      {"recording (teach)", {"teach", "--task", "scrape", "--demos", "2", "--out", "{S}"}, "demo_01.jsonl"},
      {"recording (in-hand actions)", {"actions", "--object", "screwdriver", "--count", "1", "--out", "{S}"}, "push_00.jsonl"},
      {"dataset (grasps)", {"grasps", "--object", "hammer", "--count", "2", "--out", "{S}/grasps.jsonl"}, "grasps.jsonl"},
      {"skill", {"skill", "build", "--demos", demos, "--out", "{S}/skill.json", "--kernels", "10", "--no-figures"}, "skill.json"},
      {"figure (skill build)", {"skill", "build", "--demos", demos, "--out", "{S}/skill.json", "--kernels", "10"}, "skill_fig3_2.png"},
      {"model (localize fit)", {"localize", "fit", "--data", "{S}/../grasps_for_fit.jsonl", "--method", "voting", "--out", "{S}/voting.json"},
       "voting.json"},
      {"report (learn)", {"learn", "--skill", skill, "--scene", "scrape-ramp", "--updates", "1", "--episodes", "2", "--runs", "1", "--seed", "7", "--out", "{S}"},
       "learning_scrape-ramp.json"},
      {"figure (learn)", {"learn", "--skill", skill, "--scene", "scrape-ramp", "--updates", "1", "--episodes", "2", "--runs", "1", "--seed", "7", "--out", "{S}"},
       "fig4_4.png"},
      {"checkpoint (learn)", {"learn", "--skill", skill, "--scene", "scrape-ramp", "--updates", "1", "--episodes", "2", "--runs", "1", "--seed", "7", "--out", "{S}"},
       "learn.checkpoint.json"},
  };
  ASSERT_EQ(run({"localize", "synth", "--tool", "handle", "--count", "12", "--out", (scratch() / "grasps_for_fit.jsonl").string()}).status, 0);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto& c = cases[i];
    const fs::path s = scratch() / ("fail_" + std::to_string(i));
    fs::create_directories(s);
    std::vector<std::string> args;
    for (std::string a : c.args) {
      const auto at = a.find("{S}");
      if (at != std::string::npos) a.replace(at, 3, s.string());
      args.push_back(a);
    }
    const auto r = run_with_env(args, "TACTUS_FAIL_WRITE", c.failing);
    EXPECT_EQ(r.status, 2) << c.what << ": " << r.err;
    EXPECT_NE(r.err.find(c.failing + "': No space left on device"), std::string::npos) << c.what << ": " << r.err;
    EXPECT_EQ(r.err.find("terminate"), std::string::npos) << c.what << ": " << r.err;
    expect_no_result_named(s, c.failing);
  }
}

// The scratch folder goes when the program ends.
struct RemoveScratch : ::testing::Environment {
  void TearDown() override { fs::remove_all(scratch()); }
};
const auto* const remove_scratch = ::testing::AddGlobalTestEnvironment(new RemoveScratch);

}  // namespace
}  // namespace tactus
