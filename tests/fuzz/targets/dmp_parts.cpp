// The JSON forms skill files will be made of (engine/io/dmp_json.hpp): a DMP, a phase map and
// feedback weights, each read from the member of the same name of one JSON document (or from the
// whole document when it has no such member).
#include "engine/io/dmp_json.hpp"
#include "engine/io/json_fields.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace io = tactus::io;
  const std::string source = "fuzz-skill.json";
  nlohmann::ordered_json doc;
  if (!tactus::fuzz::expect_clean(source, [&] { doc = io::json_fields::parse(tactus::fuzz::text_of(data, size), source); })) {
    return 0;
  }
  const auto part = [&](const char* key) -> const nlohmann::ordered_json& {
    return doc.is_object() && doc.contains(key) ? doc[key] : doc;
  };
  tactus::fuzz::expect_clean(source, [&] {
    const auto d = io::dmp_from_json(part("dmp"), source + ": dmp");
    const auto back = tactus::fuzz::must_accept("reading the DMP back", [&] { return io::dmp_from_json(io::dmp_to_json(d), source); });
    tactus::fuzz::check(back.weights() == d.weights(), "dmp round trip");
  });
  tactus::fuzz::expect_clean(source, [&] {
    const auto m = io::phase_map_from_json(part("phases"), source + ": phases");
    const auto back = tactus::fuzz::must_accept("reading the phase map back",
                                                [&] { return io::phase_map_from_json(io::phase_map_to_json(m), source); });
    tactus::fuzz::check(back.phase_of_kernel() == m.phase_of_kernel(), "phase map round trip");
  });
  tactus::fuzz::expect_clean(source, [&] {
    const auto w = io::feedback_from_json(part("feedback"), source + ": feedback");
    const auto back = tactus::fuzz::must_accept("reading the feedback weights back",
                                                [&] { return io::feedback_from_json(io::feedback_to_json(w), source); });
    tactus::fuzz::check(back.matrix() == w.matrix(), "feedback round trip");
  });
  return 0;
}
