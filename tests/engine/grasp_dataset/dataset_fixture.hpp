#pragma once
// Small grasp datasets of synthetic images for the dataset, model-file and evaluation tests.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "algorithms/localization/synthetic.hpp"
#include "engine/io/grasp_dataset.hpp"
#include "engine/tasks/localization_eval.hpp"

namespace tactus::test {

inline io::GraspDataset synthetic_dataset(const std::string& tool_name, int count, std::uint64_t seed,
                                          const localization::SyntheticNoise& noise = {}) {
  const auto tool = localization::synthetic_tool(tool_name);
  io::GraspDataset d;
  d.object = tool.name;
  d.symmetry_deg = tool.symmetry_deg;
  d.layout = SensorLayout::thesis_default();
  d.grip_force_n = 15.0;
  d.seed = seed;
  d.source = "synthetic";
  Rng root(seed);
  for (int i = 0; i < count; ++i) {
    Rng rng = root.split(static_cast<std::uint64_t>(i));
    const Se2 pose = localization::random_grasp_pose(tool, rng);
    io::GraspRecord g;
    g.index = i;
    g.true_pose = tasks::in_hand_from_pose(pose);
    g.frames.push_back({0.5, localization::synthetic_image(tool, pose, d.layout, noise, rng), std::nullopt, std::nullopt});
    d.grasps.push_back(std::move(g));
  }
  return d;
}

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("tactus_grasp_dataset_" + std::to_string(::getpid()) + "_" + info->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  [[nodiscard]] std::filesystem::path file(const std::string& name) const { return path_ / name; }
  [[nodiscard]] int count_files() const {
    int n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(path_)) ++n;
    return n;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace tactus::test
