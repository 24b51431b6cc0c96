// Tactile frames as CSV (engine/io/tactile_csv.hpp parse_tactile_csv), with the default geometry and
// with the thesis layout required. An accepted file formats back to the same frames.
#include "engine/io/tactile_csv.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string source = "fuzz-frames.csv";
  const std::string text = tactus::fuzz::text_of(data, size);
  tactus::fuzz::expect_clean(source, [&] {
    const tactus::io::TactileCsv c = tactus::io::parse_tactile_csv(text, source);
    const auto& s = c.series;
    tactus::fuzz::check(s.frames.rows() == s.layout->total_cells() && s.frames.cols() == s.t_s.size(), "sizes");
    const tactus::io::TactileCsv back = tactus::fuzz::must_accept(
        "reading the frames back", [&] { return tactus::io::parse_tactile_csv(tactus::io::format_tactile_csv(s), source); });
    tactus::fuzz::check(back.series.frames == s.frames && back.series.t_s == s.t_s, "round trip");
  });
  tactus::fuzz::expect_clean(source, [&] {
    (void)tactus::io::parse_tactile_csv(text, source, tactus::SensorLayout::thesis_default());
  });
  return 0;
}
