// DMP model files of `dmp fit` (engine/io/dmp_json.hpp load_dmp_model). An accepted model saves and
// loads back to the same weights.
#include "engine/io/dmp_json.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static tactus::fuzz::InputFile file(".json");
  const auto& path = file.write(data, size);
  tactus::fuzz::expect_clean(path.string(), [&] {
    const tactus::io::DmpModel m = tactus::io::load_dmp_model(path);
    tactus::fuzz::must_accept("saving the model", [&] { tactus::io::save_dmp_model(path, m); });
    const tactus::io::DmpModel back = tactus::fuzz::must_accept("loading it back", [&] { return tactus::io::load_dmp_model(path); });
    tactus::fuzz::check(back.dmp.weights() == m.dmp.weights() && back.columns == m.columns, "round trip");
  });
  return 0;
}
