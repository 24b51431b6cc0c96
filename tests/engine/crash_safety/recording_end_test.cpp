// Recordings say whether they ran to their end: the closing line {"end": {...}} is written by
// close(), so a killed recording is told from a finished one; version 1 files (before the closing
// line) still read, as "completeness unknown". Write failures (an injected one, and a real full
// tmpfs where mount is permitted) are InputErrors naming the file and leave no file that reads complete.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "algorithms/common/error.hpp"
#include "temp_files.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/recording.hpp"

namespace tactus {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) { return testing::fresh_test_dir("tactus-end-", name); }

using testing::slurp;

io::RecordingHeader small_header() {
  io::RecordingHeader h;
  h.task = "free";
  h.scene = "scrape";
  h.object = "spatula";
  h.layout = SensorLayout::thesis_default();
  return h;
}

io::RecordedFrame frame_at(const io::RecordingHeader& h, double t) {
  io::RecordedFrame f;
  f.sensors.t = t;
  f.sensors.pressure = TactileImage(h.layout);
  f.sensors.pressure.pressure_kpa.setConstant(2.0);
  f.sensors.accel_g = {Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, -1, 0)};
  return f;
}

// Writes `n` frames at 50 Hz (t = 0.02, 0.04, ...) and closes with `reason`.
std::string recorded_text(const fs::path& path, int n, const std::string& reason) {
  const auto h = small_header();
  io::RecordingWriter w(path, h);
  for (int i = 0; i < n; ++i) w.append(frame_at(h, 0.02 * (i + 1)));
  w.close(reason);
  return slurp(path);
}

std::string last_line(const std::string& text) {
  const std::size_t start = text.rfind('\n', text.size() - 2) + 1;
  return text.substr(start, text.size() - start - 1);
}

std::string error_of(const std::string& text) {
  try {
    (void)io::parse_recording(text, "r.jsonl");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RecordingEnd, TheClosingLineIsTheLastLineAndSaysFramesDurationAndReason) {
  const fs::path dir = fresh_dir("close");
  const std::string text = recorded_text(dir / "r.jsonl", 4, "finished");
  EXPECT_EQ(last_line(text), R"({"end":{"frames":4,"duration_s":0.08,"reason":"finished"}})");
  EXPECT_NE(text.find(R"("version":2)"), std::string::npos);
  const io::Recording r = io::parse_recording(text, "r.jsonl");
  EXPECT_EQ(r.version, 2);
  ASSERT_TRUE(r.end);
  EXPECT_EQ(r.end->frames, 4);
  EXPECT_DOUBLE_EQ(r.end->duration_s, 0.08);
  EXPECT_EQ(r.end->reason, "finished");
  EXPECT_EQ(r.frames.size(), 4u);
  EXPECT_TRUE(io::is_complete(r));
  EXPECT_EQ(io::completeness(r), "complete");
  fs::remove_all(dir.parent_path());
}

TEST(RecordingEnd, StoppedIsCompleteAnErrorIsNot) {
  const fs::path dir = fresh_dir("reasons");
  const io::Recording stopped = io::parse_recording(recorded_text(dir / "a.jsonl", 2, "stopped"), "a.jsonl");
  EXPECT_EQ(io::completeness(stopped), "complete");
  const io::Recording failed = io::parse_recording(recorded_text(dir / "b.jsonl", 3, "error: disk full"), "b.jsonl");
  EXPECT_FALSE(io::is_complete(failed));
  EXPECT_EQ(io::completeness(failed), "incomplete: error: disk full after 3 frames, 0.06 s");
  fs::remove_all(dir.parent_path());
}

TEST(RecordingEnd, WithoutTheClosingLineAVersion2RecordingWasKilled) {
  const fs::path dir = fresh_dir("killed");
  const std::string text = recorded_text(dir / "r.jsonl", 7, "finished");
  const std::string no_end = text.substr(0, text.rfind('\n', text.size() - 2) + 1);
  const io::Recording r = io::parse_recording(no_end, "r.jsonl");
  EXPECT_FALSE(r.truncated);
  EXPECT_FALSE(r.end);
  EXPECT_FALSE(io::is_complete(r));
  EXPECT_EQ(io::completeness(r), "incomplete: killed after 7 frames, 0.14 s");
  // Header only: killed before the first frame.
  const std::string header = text.substr(0, text.find('\n') + 1);
  EXPECT_EQ(io::completeness(io::parse_recording(header, "r.jsonl")), "incomplete: killed after 0 frames, 0.00 s");
  fs::remove_all(dir.parent_path());
}

TEST(RecordingEnd, Version1FilesStillReadWithCompletenessUnknown) {
  const fs::path dir = fresh_dir("v1");
  std::string text = recorded_text(dir / "r.jsonl", 3, "finished");
  text = text.substr(0, text.rfind('\n', text.size() - 2) + 1);  // version 1 had no closing line
  const std::size_t v = text.find(R"("version":2)");
  ASSERT_NE(v, std::string::npos);
  text.replace(v, 11, R"("version":1)");
  const io::Recording r = io::parse_recording(text, "old.jsonl");
  EXPECT_EQ(r.version, 1);
  EXPECT_EQ(r.frames.size(), 3u);
  EXPECT_FALSE(io::is_complete(r));
  EXPECT_EQ(io::completeness(r), "no closing line: completeness unknown");
  // A version from the future is refused with the versions this build reads.
  std::string v3 = text;
  v3.replace(v, 11, R"("version":3)");
  EXPECT_NE(error_of(v3).find("version 3 is not supported; this build reads versions 1 to 2"), std::string::npos) << error_of(v3);
  fs::remove_all(dir.parent_path());
}

TEST(RecordingEnd, AClosingLineThatDisagreesOrIsNotLastIsAnError) {
  const fs::path dir = fresh_dir("bad");
  const std::string text = recorded_text(dir / "r.jsonl", 3, "finished");
  const std::size_t end_start = text.rfind('\n', text.size() - 2) + 1;
  std::string wrong = text.substr(0, end_start) + R"({"end": {"frames": 5, "duration_s": 0.1, "reason": "finished"}})" + "\n";
  EXPECT_NE(error_of(wrong).find("r.jsonl:5: field 'end': says 5 frames but the file holds 3"), std::string::npos)
      << error_of(wrong);
  const std::string after = text + text.substr(text.find('\n') + 1, end_start - text.find('\n') - 1);  // frames after the end
  EXPECT_NE(error_of(after).find("r.jsonl:6: a line after the closing line"), std::string::npos) << error_of(after);
  const std::string no_reason = text.substr(0, end_start) + R"({"end": {"frames": 3, "duration_s": 0.06}})" + "\n";
  EXPECT_NE(error_of(no_reason).find("reason"), std::string::npos) << error_of(no_reason);
  fs::remove_all(dir.parent_path());
}

// Scenes with an arm record its joint angles: the header names the joints, each frame their angles
// in that order; angles without named joints, or of another count, are errors naming the line.
TEST(RecordingEnd, ArmJointAnglesRoundTripAndMustMatchTheNamedJoints) {
  const fs::path dir = fresh_dir("joints");
  io::RecordingHeader h = small_header();
  h.robot_urdf = "lwr4_arm.urdf";
  h.joint_names = {"a1", "a2"};
  {
    io::RecordingWriter w(dir / "r.jsonl", h);
    io::RecordedFrame f = frame_at(h, 0.02);
    f.joint_q_rad = Eigen::Vector2d(0.1, -2.0 / 3.0);
    w.append(f);
    w.close("finished");
  }
  const std::string text = slurp(dir / "r.jsonl");
  const io::Recording r = io::parse_recording(text, "r.jsonl");
  EXPECT_EQ(r.header.robot_urdf, "lwr4_arm.urdf");
  EXPECT_EQ(r.header.joint_names, (std::vector<std::string>{"a1", "a2"}));
  ASSERT_EQ(r.frames.size(), 1u);
  EXPECT_EQ(r.frames[0].joint_q_rad, Eigen::Vector2d(0.1, -2.0 / 3.0));  // exact: JSON keeps every bit

  std::string three = text;
  const std::string q = "\"joint_q_rad\":[0.1,";
  ASSERT_NE(three.find(q), std::string::npos) << text;
  three.replace(three.find(q), q.size(), q + "0.5,");
  EXPECT_NE(error_of(three).find("r.jsonl:2: field 'joint_q_rad'"), std::string::npos) << error_of(three);
  std::string no_robot = text;
  const std::size_t robot_at = no_robot.find(",\"robot\":");
  no_robot.erase(robot_at, no_robot.find('}', robot_at) + 1 - robot_at);
  EXPECT_NE(error_of(no_robot).find("names no robot joints"), std::string::npos) << error_of(no_robot);
  fs::remove_all(dir.parent_path());
}

// The studio's takes start at the simulation's clock (info.start_time_s): durations count from there.
TEST(RecordingEnd, DurationCountsFromTheRecordingsStart) {
  const fs::path dir = fresh_dir("start");
  auto h = small_header();
  h.info["start_time_s"] = 10.0;
  {
    io::RecordingWriter w(dir / "r.jsonl", h);
    for (int i = 1; i <= 25; ++i) w.append(frame_at(h, 10.0 + 0.02 * i));
    w.close("stopped");
  }
  const io::Recording r = io::read_recording(dir / "r.jsonl");
  ASSERT_TRUE(r.end);
  EXPECT_NEAR(r.end->duration_s, 0.5, 1e-9);
  EXPECT_NEAR(io::recorded_duration_s(r), 0.5, 1e-9);
  fs::remove_all(dir.parent_path());
}

// A writer unwound by an exception closes with an error reason: not complete, and not "killed".
TEST(RecordingEnd, AWriterLeftByAnExceptionSaysSo) {
  const fs::path dir = fresh_dir("unwound");
  const auto h = small_header();
  try {
    io::RecordingWriter w(dir / "r.jsonl", h);
    w.append(frame_at(h, 0.02));
    throw std::runtime_error("the simulation failed");
  } catch (const std::runtime_error&) {
  }
  const io::Recording r = io::read_recording(dir / "r.jsonl");
  EXPECT_EQ(io::completeness(r), "incomplete: error: interrupted by an error after 1 frames, 0.02 s");
  fs::remove_all(dir.parent_path());
}

// The test hook: TACTUS_FAIL_WRITE=NAME fails every write to a file whose name contains NAME.
class InjectedWriteFailure : public ::testing::Test {
 protected:
  void TearDown() override { ::unsetenv("TACTUS_FAIL_WRITE"); }
};

TEST_F(InjectedWriteFailure, ARecordingThatCannotWriteItsHeaderLeavesNoFile) {
  const fs::path dir = fresh_dir("inject");
  ::setenv("TACTUS_FAIL_WRITE", "r.jsonl", 1);
  try {
    io::RecordingWriter w(dir / "r.jsonl", small_header());
    ADD_FAILURE() << "the write did not fail";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write recording '" + (dir / "r.jsonl").string() + "': No space left on device"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "r.jsonl"));
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir.parent_path());
}

TEST_F(InjectedWriteFailure, AtomicSavesFailNamingTheFileAndLeaveTheOldOne) {
  const fs::path dir = fresh_dir("inject-atomic");
  io::write_file_atomic(dir / "skill.json", "old\n");
  ::setenv("TACTUS_FAIL_WRITE", "skill.json", 1);
  try {
    io::write_file_atomic(dir / "skill.json", "new\n");
    ADD_FAILURE() << "the write did not fail";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write '" + (dir / "skill.json").string() + "': No space left on device");
  }
  EXPECT_EQ(slurp(dir / "skill.json"), "old\n");
  io::write_file_atomic(dir / "other.json", "x\n");  // other names are untouched by the hook
  EXPECT_EQ(slurp(dir / "other.json"), "x\n");
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 2u);  // no temporary left
  fs::remove_all(dir.parent_path());
}

// A real full file system: a 64 KiB tmpfs. Needs mount permission (root, CI); skipped elsewhere.
TEST(FullDisk, ARecordingOnAFullTmpfsFailsNamingTheFileAndDoesNotReadComplete) {
  const fs::path dir = fresh_dir("tmpfs");
  if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=64k") != 0) {
    GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno) << "); the injected failures cover this";
  }
  const fs::path path = dir / "r.jsonl";
  const auto h = small_header();
  std::string error;
  long long appended = 0;
  try {
    io::RecordingWriter w(path, h, std::chrono::milliseconds(0));
    for (int i = 1; i <= 100000; ++i, ++appended) w.append(frame_at(h, 0.02 * i));
    w.close();
  } catch (const InputError& e) {
    error = e.what();
  }
  EXPECT_NE(error.find("cannot write recording '" + path.string() + "': No space left on device"), std::string::npos) << error;
  EXPECT_GT(appended, 0);
  const io::Recording r = io::read_recording(path);  // what reached the disk reads, and says it is not complete
  EXPECT_FALSE(io::is_complete(r)) << io::completeness(r);
  EXPECT_EQ(io::completeness(r).rfind("incomplete: killed after ", 0), 0u) << io::completeness(r);
  EXPECT_LE(static_cast<long long>(r.frames.size()), appended);
  ::umount(dir.c_str());
  fs::remove_all(dir.parent_path());
}

TEST(FullDisk, AnAtomicSaveOnAFullTmpfsLeavesTheOldFileAndNoTemporary) {
  const fs::path dir = fresh_dir("tmpfs-atomic");
  if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=64k") != 0) {
    GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno) << "); the injected failures cover this";
  }
  io::write_file_atomic(dir / "model.json", "old\n");
  try {
    io::write_file_atomic(dir / "model.json", std::string(200000, 'x'));
    ADD_FAILURE() << "a 200 kB save fitted a 64 KiB tmpfs";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write '" + (dir / "model.json").string() + "': No space left on device");
  }
  EXPECT_EQ(slurp(dir / "model.json"), "old\n");
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 1u);
  ::umount(dir.c_str());
  fs::remove_all(dir.parent_path());
}

}  // namespace
}  // namespace tactus
