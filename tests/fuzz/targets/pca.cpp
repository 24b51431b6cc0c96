// PCA model files of `pca --out` (engine/io/pca_json.hpp load_pca_model).
#include "engine/io/pca_json.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static tactus::fuzz::InputFile file(".json");
  const auto& path = file.write(data, size);
  tactus::fuzz::expect_clean(path.string(), [&] {
    const tactus::PcaModel m = tactus::io::load_pca_model(path);
    tactus::fuzz::must_accept("saving the model", [&] { tactus::io::save_pca_model(path, m); });
    const tactus::PcaModel back = tactus::fuzz::must_accept("loading it back", [&] { return tactus::io::load_pca_model(path); });
    tactus::fuzz::check(back.mean == m.mean && back.components == m.components, "round trip");
  });
  return 0;
}
