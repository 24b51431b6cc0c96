// Whole skill files (engine/io/skill_json.hpp parse_skill), as `learn` and the studio load them: an
// accepted skill must be self-consistent enough to run (sizes of its parts agree) and write back to
// a document that reads the same.
#include "engine/io/skill_json.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string source = "fuzz-skill.json";
  const std::string text = tactus::fuzz::text_of(data, size);
  tactus::fuzz::expect_clean(source, [&] {
    const tactus::tasks::Skill s = tactus::io::parse_skill(text, source);
    tactus::fuzz::check(s.layout != nullptr, "no layout");
    tactus::fuzz::check(s.feedback_theta.size() == 0 || s.feedback_theta.size() == s.feedback_size(), "feedback size");
    const std::string again = tactus::io::skill_to_json(s).dump(1);
    const tactus::tasks::Skill back =
        tactus::fuzz::must_accept("reading the skill back", [&] { return tactus::io::parse_skill(again, source); });
    tactus::fuzz::check(tactus::io::skill_to_json(back).dump(1) == again, "round trip");
  });
  return 0;
}
