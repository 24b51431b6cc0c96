// Gaussian policy files of `reps` (engine/io/policy_json.hpp load_policy).
#include "engine/io/policy_json.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static tactus::fuzz::InputFile file(".json");
  const auto& path = file.write(data, size);
  tactus::fuzz::expect_clean(path.string(), [&] {
    const tactus::io::PolicyFile p = tactus::io::load_policy(path);
    tactus::fuzz::must_accept("saving the policy", [&] { tactus::io::save_policy(path, p); });
    const tactus::io::PolicyFile back = tactus::fuzz::must_accept("loading it back", [&] { return tactus::io::load_policy(path); });
    tactus::fuzz::check(back.policy.mean() == p.policy.mean() && back.policy.cov() == p.policy.cov(), "round trip");
  });
  return 0;
}
