// A recording in progress survives SIGKILL: `tactus-headless teach` is killed while it streams its
// recordings, and every frame flushed before the kill reads back (a cut last line is reported as
// truncated, not as an error).
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>
#include <cstdio>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "algorithms/common/error.hpp"
#include "child_process.hpp"
#include "temp_files.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/recording.hpp"

namespace tactus {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) { return testing::fresh_test_dir("tactus-crash-", name); }

long count_lines(const std::string& text) { return static_cast<long>(std::count(text.begin(), text.end(), '\n')); }

using testing::slurp;

// Complete frame lines of a recording on disk (lines after the header that end with '\n').
long complete_frames(const fs::path& p) {
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) return -1;
  return std::max(0L, count_lines(slurp(p)) - 1);
}

// Frames of one demonstration are consecutive sensor samples: nothing is missing in the middle.
void expect_consecutive(const io::Recording& rec, const std::string& name) {
  const double dt = 1.0 / rec.header.sensor_rate_hz;
  for (std::size_t i = 1; i < rec.frames.size(); ++i) {
    ASSERT_NEAR(rec.frames[i].sensors.t - rec.frames[i - 1].sensors.t, dt, 1e-6) << name << " frame " << i;
  }
  for (const auto& f : rec.frames) {
    ASSERT_EQ(f.sensors.pressure.pressure_kpa.size(), rec.header.layout->total_cells()) << name;
  }
}

TEST(RecordingKill, TeachKilledWhileRecordingKeepsEveryFlushedFrame) {
  const fs::path dir = fresh_dir("teach");
  const fs::path log = dir.parent_path() / "teach.log";
  auto child = test::ChildProcess::exec(
      {TACTUS_HEADLESS_BIN, "teach", "--task", "scrape", "--demos", "20", "--out", dir.string()}, log.string());
  ASSERT_TRUE(child.started());
  // Kill once the second demonstration has frames on disk: demo_00 is then complete and closed,
  // demo_01 is being written. (The limit only keeps a broken build from hanging the suite.)
  const fs::path first = dir / "demo_00.jsonl";
  const fs::path second = dir / "demo_01.jsonl";
  long seen_second = 0;
  for (int i = 0; i < 60000 && child.running(); ++i) {
    seen_second = complete_frames(second);
    if (seen_second >= 1) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_GE(seen_second, 1) << "teach never got to a second recording; log:\n" << slurp(log);
  child.kill_now();
  ASSERT_TRUE(child.killed_by_sigkill()) << "teach ended by itself before the kill; log:\n" << slurp(log);

  // On a busy machine the kill can land a demonstration or more later than the poll saw: the
  // folder then holds demo_00 .. demo_K, K >= 1, written one after another. Every one but the
  // last is complete; the last was in progress.
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  ASSERT_GE(names.size(), 2u);
  for (std::size_t i = 0; i < names.size(); ++i) {
    char expected[32];
    std::snprintf(expected, sizeof expected, "demo_%02zu.jsonl", i);
    // Recordings are written in place, not through temporary files: nothing else is left behind.
    EXPECT_EQ(names[i], expected);
  }
  const io::Recording a = io::read_recording(first);
  for (std::size_t i = 0; i + 1 < names.size(); ++i) {
    const io::Recording done = io::read_recording(dir / names[i]);
    EXPECT_FALSE(done.truncated) << names[i];
    EXPECT_EQ(done.header.task, "scrape");
    EXPECT_GT(done.frames.size(), 100u) << names[i];
    EXPECT_EQ(io::completeness(done), "complete") << names[i];
    ASSERT_TRUE(done.end) << names[i];
    EXPECT_EQ(done.end->reason, "finished");
    EXPECT_EQ(done.end->frames, static_cast<long long>(done.frames.size()));
    EXPECT_NEAR(done.end->duration_s, done.frames.back().sensors.t, 1e-12);
    expect_consecutive(done, names[i]);
  }

  // The one in progress holds every frame that was on disk before the kill, and more may have come.
  const fs::path last = dir / names.back();
  const std::string text = slurp(last);
  const io::Recording b = io::read_recording(last);
  EXPECT_EQ(b.header.task, "scrape");
  if (b.end) {
    // On a fast machine the kill can land after a recording's closing line and before the next
    // file exists: then the last file is complete, like the ones before it (and the poll may have
    // counted its closing line as a frame).
    if (last == second) {
      EXPECT_GE(static_cast<long>(b.frames.size()) + 1, seen_second);
    }
    EXPECT_EQ(io::completeness(b), "complete") << names.back();
    EXPECT_EQ(b.end->frames, static_cast<long long>(b.frames.size())) << names.back();
    expect_consecutive(b, names.back());
    return;
  }
  if (last == second) {
    EXPECT_GE(static_cast<long>(b.frames.size()), seen_second);
  }
  EXPECT_EQ(static_cast<long>(b.frames.size()), count_lines(text) - 1);  // every complete line is a frame
  EXPECT_EQ(b.truncated, !text.empty() && text.back() != '\n');
  // No closing line: the readers say it was killed, and how far it got.
  char expected_state[96];
  std::snprintf(expected_state, sizeof expected_state, "incomplete: killed after %zu frames, %.2f s", b.frames.size(),
                b.frames.empty() ? 0.0 : b.frames.back().sensors.t);
  EXPECT_EQ(io::completeness(b), expected_state);
  expect_consecutive(b, names.back());
  if (!b.frames.empty()) EXPECT_NEAR(b.frames.front().sensors.t, a.frames.front().sensors.t, 1e-9);  // both start at the first sample
  fs::remove_all(dir.parent_path());
}

// Where a kill can cut the last line is anywhere in it: each cut reads as the frames before it.
TEST(RecordingKill, EveryCutOfTheLastLineReadsAsTheFramesBeforeIt) {
  const fs::path dir = fresh_dir("cut");
  const fs::path path = dir / "r.jsonl";
  io::RecordingHeader h;
  h.task = "scrape";
  h.scene = "scrape";
  h.object = "spatula";
  h.layout = SensorLayout::thesis_default();
  {
    io::RecordingWriter w(path, h);
    for (int i = 0; i < 3; ++i) {
      io::RecordedFrame f;
      f.sensors.t = 0.02 * (i + 1);
      f.sensors.pressure = TactileImage(h.layout);
      f.sensors.pressure.pressure_kpa.setConstant(1.5 * i);
      f.sensors.accel_g = {Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, -1, 0)};
      f.sensors.normal_force_n = {1.0 * i, 2.0 * i};
      w.append(f);
    }
    w.close();
  }
  const std::string full = slurp(path);
  // The closing line is the last: cut anywhere in it, the three frames stay and the end is gone.
  const std::size_t end_start = full.rfind('\n', full.size() - 2) + 1;
  ASSERT_EQ(full.compare(end_start, 7, "{\"end\":"), 0) << full.substr(end_start);
  for (std::size_t cut = end_start + 1; cut < full.size() - 1; ++cut) {
    const io::Recording r = io::parse_recording(full.substr(0, cut), "r.jsonl");
    ASSERT_TRUE(r.truncated) << "cut at " << cut;
    ASSERT_EQ(r.frames.size(), 3u) << "cut at " << cut;
    ASSERT_FALSE(r.end) << "cut at " << cut;
    ASSERT_EQ(io::completeness(r), "incomplete: killed after 3 frames, 0.06 s") << "cut at " << cut;
  }
  // Cut in the last frame's line: the frames before it.
  const std::string frames = full.substr(0, end_start);
  const std::size_t last_start = frames.rfind('\n', frames.size() - 2) + 1;
  const std::size_t last_end = frames.size() - 1;  // the last '\n'
  for (std::size_t cut = last_start + 1; cut < last_end; ++cut) {
    const io::Recording r = io::parse_recording(frames.substr(0, cut), "r.jsonl");
    ASSERT_TRUE(r.truncated) << "cut at " << cut;
    ASSERT_EQ(r.frames.size(), 2u) << "cut at " << cut;
    EXPECT_DOUBLE_EQ(r.frames.back().sensors.t, 0.04);
  }
  const io::Recording whole = io::parse_recording(full.substr(0, full.size() - 1), "r.jsonl");  // only the '\n' is missing
  EXPECT_FALSE(whole.truncated);
  EXPECT_EQ(whole.frames.size(), 3u);
  EXPECT_EQ(io::completeness(whole), "complete");
  // A bad line in the middle is an error naming the file and line, not a truncation.
  std::string middle = full;
  middle.insert(last_start - 1, "\n{\"t\": 0.07");
  try {
    (void)io::parse_recording(middle, "r.jsonl");
    ADD_FAILURE() << "a cut line in the middle was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("r.jsonl:4"), std::string::npos) << e.what();
  }
  fs::remove_all(dir.parent_path());
}

// Frames reach the kernel while the writer is still open: with a zero flush interval after every
// append, with the default (250 ms, at most a second's loss) at the latest on the next append after it.
TEST(RecordingKill, FramesAreOnDiskBeforeTheWriterCloses) {
  const fs::path dir = fresh_dir("flush");
  const fs::path path = dir / "r.jsonl";
  io::RecordingHeader h;
  h.task = "free";
  h.layout = SensorLayout::thesis_default();
  io::RecordingWriter w(path, h, std::chrono::milliseconds(0));
  EXPECT_EQ(complete_frames(path), 0);  // the header is there at once
  for (int i = 0; i < 5; ++i) {
    io::RecordedFrame f;
    f.sensors.t = 0.02 * i;
    f.sensors.pressure = TactileImage(h.layout);
    w.append(f);
    EXPECT_EQ(complete_frames(path), i + 1);
    EXPECT_EQ(io::read_recording(path).frames.size(), static_cast<std::size_t>(i + 1));
  }
  w.close();
  fs::remove_all(dir.parent_path());
}

}  // namespace
}  // namespace tactus
