// In-hand localization model files of `localize fit` (engine/io/localization_model_json.hpp).
#include "engine/io/localization_model_json.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static tactus::fuzz::InputFile file(".json");
  const auto& path = file.write(data, size);
  tactus::fuzz::expect_clean(path.string(), [&] {
    const tactus::io::LocalizationModelFile m = tactus::io::read_localization_model(path);
    tactus::fuzz::must_accept("saving the model", [&] { tactus::io::write_localization_model(path, m); });
    const tactus::io::LocalizationModelFile back =
        tactus::fuzz::must_accept("loading it back", [&] { return tactus::io::read_localization_model(path); });
    tactus::fuzz::check(tactus::localization::model_method(back.model) == tactus::localization::model_method(m.model),
                        "round trip method");
  });
  return 0;
}
