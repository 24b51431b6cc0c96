// Saves (skills, models, datasets, reports) go through io::write_file_atomic: a process killed in
// the middle of a save leaves the old complete file or the new complete file, never a mix; a normal
// save leaves no temporary file; a failed save leaves the old file as it was.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "algorithms/common/error.hpp"
#include "child_process.hpp"
#include "temp_files.hpp"
#include "engine/io/atomic_file.hpp"

namespace tactus {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) { return testing::fresh_test_dir("tactus-atomic-", name); }

using testing::slurp;

// Version v of a large file that says what it should be: "version V bytes N\n", N bytes of a
// pattern of V, "end V\n". Versions differ in size, so a mix of two is always detectable.
std::string version_text(int v) {
  const std::size_t n = (4u << 20) + static_cast<std::size_t>(v % 7) * 65536u;
  std::string body(n, '\0');
  std::uint32_t x = 2166136261u ^ static_cast<std::uint32_t>(v);
  for (auto& c : body) {
    x = x * 16777619u + 1u;
    c = static_cast<char>('a' + (x >> 27) % 26);
  }
  return "version " + std::to_string(v) + " bytes " + std::to_string(n) + "\n" + body + "end " + std::to_string(v) + "\n";
}

// The version a file holds if it is one complete version, or -1.
int complete_version(const std::string& text) {
  int v = -1;
  std::size_t n = 0;
  if (std::sscanf(text.c_str(), "version %d bytes %zu\n", &v, &n) != 2 || v < 0) return -1;
  return text == version_text(v) ? v : -1;
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(AtomicSave, KilledInTheMiddleOfSavesLeavesACompleteFile) {
  const fs::path dir = fresh_dir("kill");
  const fs::path target = dir / "model.json";
  io::write_file_atomic(target, version_text(0));
  int last_seen = 0;
  for (int round = 1; round <= 12; ++round) {
    int pipe_fd[2];
    ASSERT_EQ(::pipe(pipe_fd), 0);
    const int first = round * 1000;
    // The child saves versions first, first+1, ... forever and reports each start on the pipe.
    auto child = test::ChildProcess::fork([&] {
      ::close(pipe_fd[0]);
      for (int v = first;; ++v) {
        const std::string text = version_text(v);  // built before the save, so the kill lands in it
        const char c = 's';
        if (::write(pipe_fd[1], &c, 1) != 1) return 3;
        io::write_file_atomic(target, text);
      }
    });
    ::close(pipe_fd[1]);
    // Let it start `round % 4 + 1` saves, then kill it at once: mostly in the middle of a save.
    char c;
    for (int k = 0; k < round % 4 + 1; ++k) ASSERT_EQ(::read(pipe_fd[0], &c, 1), 1);
    child.kill_now();
    ASSERT_TRUE(child.killed_by_sigkill());
    ::close(pipe_fd[0]);
    const int v = complete_version(slurp(target));
    ASSERT_NE(v, -1) << "round " << round << ": the target is not one complete version";
    EXPECT_TRUE(v == last_seen || (v >= first && v < first + 5)) << "round " << round << ": version " << v;
    last_seen = v;
    // A killed save may leave its hidden temporary file beside the target (never in its place).
    for (const auto& name : names_in(dir)) {
      if (name != "model.json") {
        EXPECT_EQ(name.rfind(".model.json.tmp.", 0), 0u) << name;
        fs::remove(dir / name);
      }
    }
  }
  fs::remove_all(dir.parent_path());
}

TEST(AtomicSave, NormalSavesLeaveOnlyTheTarget) {
  const fs::path dir = fresh_dir("normal");
  for (int v = 0; v < 5; ++v) {
    io::write_file_atomic(dir / "a.csv", version_text(v));
    io::write_file_atomic(dir / "b.json", "{}\n");
  }
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"a.csv", "b.json"}));
  EXPECT_EQ(complete_version(slurp(dir / "a.csv")), 4);
  struct stat st {};
  ASSERT_EQ(::stat((dir / "a.csv").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);  // readable like any saved file, not mkstemp's 0600
  fs::remove_all(dir.parent_path());
}

TEST(AtomicSave, FailedSavesLeaveTheOldFileAndNoTemporary) {
  const fs::path dir = fresh_dir("fail");
  // Into a folder that does not exist: an InputError naming the path, nothing created.
  try {
    io::write_file_atomic(dir / "missing" / "x.json", "{}");
    ADD_FAILURE() << "saved into a missing folder";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(names_in(dir).empty());
  // Over a directory or a pipe: refused, and the directory or pipe is still what it was.
  fs::create_directories(dir / "sub");
  EXPECT_THROW(io::write_file_atomic(dir / "sub", "x"), InputError);
  EXPECT_TRUE(fs::is_directory(dir / "sub"));
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0644), 0);
  try {
    io::write_file_atomic(dir / "fifo", "x");
    ADD_FAILURE() << "replaced a pipe by a file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_fifo(dir / "fifo"));
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"fifo", "sub"}));
  fs::remove_all(dir.parent_path());
}

}  // namespace
}  // namespace tactus
