// Grasp datasets (engine/io/grasp_dataset.hpp parse_grasp_dataset): JSON Lines -> GraspDataset. An
// accepted dataset must be one the writer accepts too, and read back the same.
#include "engine/io/grasp_dataset.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string source = "fuzz-grasps.jsonl";
  const std::string text = tactus::fuzz::text_of(data, size);
  tactus::fuzz::expect_clean(source, [&] {
    const tactus::io::GraspDataset d = tactus::io::parse_grasp_dataset(text, source);
    const std::string again = tactus::fuzz::must_accept("writing the dataset", [&] { return tactus::io::format_grasp_dataset(d); });
    const tactus::io::GraspDataset back =
        tactus::fuzz::must_accept("reading it back", [&] { return tactus::io::parse_grasp_dataset(again, source); });
    tactus::fuzz::check(back.grasps.size() == d.grasps.size(), "round trip grasp count");
    for (std::size_t g = 0; g < d.grasps.size(); ++g) {
      tactus::fuzz::check(back.grasps[g].frames.size() == d.grasps[g].frames.size(), "round trip frames");
      for (std::size_t f = 0; f < d.grasps[g].frames.size(); ++f) {
        tactus::fuzz::check(back.grasps[g].frames[f].pressure.pressure_kpa == d.grasps[g].frames[f].pressure.pressure_kpa,
                            "round trip pressure");
      }
    }
  });
  return 0;
}
