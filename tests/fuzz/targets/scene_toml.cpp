// Scene files (engine/scene/scene_spec.hpp parse_scene): TOML text -> SceneSpec. Objects are named
// by their assets/objects name, so a scene may also load object files.
#include "engine/scene/scene_spec.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string source = "fuzz-scene.toml";
  const std::string text = tactus::fuzz::text_of(data, size);
  tactus::fuzz::expect_clean(source, [&] {
    const auto s = tactus::scene::parse_scene(text, source);
    tactus::fuzz::check(s.sensor_rate_hz <= s.physics.rate_hz, "sensor rate above the physics rate");
    tactus::fuzz::check(s.gripper.position_m.z() > s.table.height_m, "gripper below the table top");
  });
  return 0;
}
