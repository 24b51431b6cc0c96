// The recording controller without a window: a take is streamed to disk (readable while it is
// still being recorded), saved as demo_NN.jsonl or discarded, and replayed on its timeline.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "algorithms/common/error.hpp"
#include "app/studio.hpp"
#include "engine/io/recording.hpp"

namespace tactus::app {
namespace {

namespace fs = std::filesystem;

class Recording : public ::testing::Test {
 protected:
  Recording() : dir(fs::temp_directory_path() / ("tactus_app_rec_" + std::to_string(::getpid()) + "_" + test_name())),
                studio(make_options()) {}
  ~Recording() override { fs::remove_all(dir); }
  static std::string test_name() { return ::testing::UnitTest::GetInstance()->current_test_info()->name(); }
  StudioOptions make_options() {
    fs::remove_all(dir);
    StudioOptions o;
    o.scene = "scrape";
    o.recording.dir = dir;
    o.recording.flush_interval_s = 0.5;
    o.clock = [this] { return now; };
    return o;
  }
  // One UI frame that steps no physics (the test steps explicitly), with `wall_dt_s` passing.
  void ui_frame(double wall_dt_s = 0.0) {
    now += wall_dt_s;
    studio.session().set_running(false);
    FrameInput in;
    in.viewport = {300, 0, 600, 800};
    in.wall_dt_s = wall_dt_s;
    studio.frame(in);
  }
  void tactile_frames(int n) { studio.session().step(20 * n); }  // 1 kHz physics, 50 Hz frames

  fs::path dir;
  double now = 0.0;
  Studio studio;
};

TEST_F(Recording, TheTakeOnDiskIsReadableWhileItIsRecorded) {
  RecordingController& rec = studio.recording();
  studio.post(intent::ToggleRecording{});
  ui_frame();
  ASSERT_EQ(rec.state(), TakeState::kRecording);
  const fs::path take = rec.take_path();
  EXPECT_EQ(take.filename(), "take_00.jsonl");
  tactile_frames(30);
  ui_frame(0.6);  // past the flush interval: everything recorded so far is on disk
  EXPECT_GE(rec.flushes(), 1);
  // Read the file as another process would after a SIGKILL now: the header and all 30 frames.
  const io::Recording mid = io::read_recording(take);
  EXPECT_EQ(mid.header.source, "person");
  EXPECT_EQ(mid.header.task, "scrape");
  EXPECT_EQ(mid.header.scene, "scrape");
  EXPECT_FALSE(mid.truncated);
  ASSERT_EQ(mid.frames.size(), 30u);
  EXPECT_EQ(io::completeness(mid).rfind("incomplete: killed after 30 frames, ", 0), 0u) << io::completeness(mid);  // no closing line yet
  EXPECT_EQ(rec.take_frames(), 30);
  // The held spatula presses on the pads; the simulator's in-hand pose is recorded with each frame.
  EXPECT_GT(mid.frames.back().sensors.pressure.pressure_kpa.maxCoeff(), 0.0);
  EXPECT_TRUE(mid.frames.back().object_in_hand.has_value());
  EXPECT_GT(mid.frames.back().sensors.t, mid.frames.front().sensors.t);
  ASSERT_EQ(rec.timeline().t_s.size(), 30u);

  tactile_frames(20);
  studio.post(intent::StopRecording{});
  ui_frame();
  EXPECT_EQ(rec.state(), TakeState::kStopped);
  const io::Recording closed = io::read_recording(take);
  EXPECT_EQ(closed.frames.size(), 50u);
  ASSERT_TRUE(closed.end);
  EXPECT_EQ(closed.end->reason, "stopped");
  EXPECT_EQ(io::completeness(closed), "complete");
  studio.post(intent::SaveTake{});
  ui_frame();
  EXPECT_EQ(rec.state(), TakeState::kIdle);
  EXPECT_FALSE(fs::exists(take));
  ASSERT_EQ(rec.demos().size(), 1u);
  EXPECT_EQ(rec.demos()[0].path, dir / "demo_00.jsonl");
  EXPECT_EQ(rec.demos()[0].frames, 50);
  EXPECT_EQ(rec.demos()[0].completeness, "complete");
  EXPECT_EQ(io::read_recording(dir / "demo_00.jsonl").frames.size(), 50u);
}

// A person's take in an arm scene holds the arm's joint angles, as teach's recordings do.
TEST(RecordingWithTheArm, ATakeHoldsTheJointAnglesTheArmHad) {
  const fs::path dir = fs::temp_directory_path() / ("tactus_app_rec_arm_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  double now = 0.0;
  StudioOptions o;
  o.scene = "scrape-arm";
  o.recording.dir = dir;
  o.clock = [&now] { return now; };
  Studio studio(o);
  const auto frame = [&] {
    studio.session().set_running(false);
    FrameInput in;
    in.viewport = {300, 0, 600, 800};
    studio.frame(in);
  };
  ASSERT_NE(studio.session().arm(), nullptr);
  studio.post(intent::ToggleRecording{});
  frame();
  studio.session().step(20 * 10);  // 10 tactile frames
  const Eigen::VectorXd q_now = studio.session().arm()->q();
  studio.post(intent::StopRecording{});
  frame();
  const io::Recording take = io::read_recording(studio.recording().take_path());
  EXPECT_EQ(take.header.robot_urdf, "lwr4_arm.urdf");
  ASSERT_EQ(take.header.joint_names.size(), 7u);
  ASSERT_EQ(take.frames.size(), 10u);
  for (const auto& f : take.frames) ASSERT_EQ(f.joint_q_rad.size(), 7);
  EXPECT_EQ(take.frames.back().joint_q_rad, q_now);  // the last frame came at the last step
  fs::remove_all(dir);
}

TEST_F(Recording, DiscardDeletesTheTakeAndNumbersNeverCollide) {
  RecordingController& rec = studio.recording();
  rec.start();
  tactile_frames(5);
  rec.save();
  rec.start();
  EXPECT_EQ(rec.take_path().filename(), "take_01.jsonl");
  tactile_frames(5);
  const fs::path take = rec.take_path();
  studio.post(intent::DiscardTake{});
  ui_frame();
  EXPECT_FALSE(fs::exists(take));
  EXPECT_EQ(rec.state(), TakeState::kIdle);
  EXPECT_EQ(rec.demos().size(), 1u);
  // Saving and discarding do nothing without a take.
  EXPECT_FALSE(rec.save().has_value());
  rec.discard();
  EXPECT_EQ(rec.demos().size(), 1u);
}

TEST_F(Recording, ResettingTheSceneEndsTheTakeWithItsWorld) {
  RecordingController& rec = studio.recording();
  rec.start();
  tactile_frames(7);
  studio.post(intent::ResetScene{});
  ui_frame();
  EXPECT_EQ(rec.state(), TakeState::kStopped);
  tactile_frames(7);  // the new world's frames do not go into the old take
  EXPECT_EQ(io::read_recording(rec.take_path()).frames.size(), 7u);
}

TEST_F(Recording, ReplayShowsTheRecordedFramesOnTheTimeline) {
  RecordingController& rec = studio.recording();
  rec.start();
  tactile_frames(40);
  rec.save();
  const io::Recording saved = io::read_recording(rec.demos()[0].path);
  rec.open_replay(0);
  ASSERT_NE(rec.replay(), nullptr);
  EXPECT_EQ(rec.replay()->frame_index(), 0);
  EXPECT_EQ(studio.shown_frame(), rec.replay_frame());  // the heat maps show the replay
  ui_frame(0.1);  // 100 ms of replay at 50 Hz: frame 5
  EXPECT_EQ(rec.replay()->frame_index(), 5);
  EXPECT_EQ(rec.replay_frame()->pressure.pressure_kpa, saved.frames[5].sensors.pressure.pressure_kpa);
  for (int i = 0; i < 20; ++i) ui_frame(0.1);  // runs to the end and stops there
  EXPECT_FALSE(rec.replay()->playing);
  EXPECT_EQ(rec.replay()->frame_index(), 39);
  rec.close_replay();
  EXPECT_EQ(studio.shown_frame(), studio.monitor().latest());
  EXPECT_THROW(rec.open_replay(3), InputError);
}

TEST_F(Recording, AnUnwritableFolderIsAClearError) {
  RecordingSettings s;
  s.dir = "/proc/tactus-no-such-folder";
  RecordingController rec(studio.session(), s, [] { return 0.0; });
  try {
    rec.start();
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/tactus-no-such-folder"), std::string::npos);
  }
  EXPECT_EQ(rec.state(), TakeState::kIdle);
}

// The disk fails in the middle of a take (TACTUS_FAIL_WRITE, docs/hardening.md "Write failures"):
// the simulation goes on, the take stops with the file's name and the reason, and once saved the
// demonstration is listed as incomplete and left out of the next skill build.
TEST_F(Recording, AWriteFailureStopsTheTakeAndTheDemonstrationIsListedIncomplete) {
  RecordingController& rec = studio.recording();
  studio.post(intent::ToggleRecording{});
  ui_frame();
  ASSERT_EQ(rec.state(), TakeState::kRecording);
  tactile_frames(10);
  ui_frame(0.6);  // flushed: 10 frames on disk
  ::setenv("TACTUS_FAIL_WRITE", "take_", 1);
  tactile_frames(10);
  ui_frame(0.6);  // the next flush fails
  ::unsetenv("TACTUS_FAIL_WRITE");
  EXPECT_EQ(rec.state(), TakeState::kStopped);
  EXPECT_NE(rec.error().find("take_00.jsonl': No space left on device"), std::string::npos) << rec.error();
  studio.post(intent::SaveTake{});
  ui_frame();
  ASSERT_EQ(rec.demos().size(), 1u);
  const Demonstration& d = rec.demos()[0];
  EXPECT_EQ(d.completeness.rfind("incomplete: killed after 10 frames, ", 0), 0u) << d.completeness;
  EXPECT_FALSE(d.complete);
  EXPECT_FALSE(d.selected);
}

}  // namespace
}  // namespace tactus::app
