// Object files (engine/scene/object_model.hpp load_object_file): TOML from a file -> ObjectModel.
#include "engine/scene/object_model.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static tactus::fuzz::InputFile file(".toml");
  const auto& path = file.write(data, size);
  tactus::fuzz::expect_clean(path.string(), [&] {
    const auto m = tactus::scene::load_object_file(path);
    tactus::fuzz::check(!m.parts.empty(), "an accepted object has no parts");
    tactus::fuzz::check(m.mass_kg() > 0.0, "an accepted object has no mass");
  });
  return 0;
}
