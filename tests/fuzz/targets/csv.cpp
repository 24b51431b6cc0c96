// Numeric CSV inputs of the CLI: the generic table (engine/io/csv.hpp parse_csv), demonstrations of
// `dmp fit` (engine/io/dmp_csv.hpp) and episodes of `reps update` (engine/io/reps_csv.hpp), all on
// the same text. An accepted table formats back to the same numbers.
#include "engine/io/csv.hpp"
#include "engine/io/dmp_csv.hpp"
#include "engine/io/reps_csv.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string source = "fuzz-table.csv";
  const std::string text = tactus::fuzz::text_of(data, size);
  tactus::fuzz::expect_clean(source, [&] {
    const tactus::io::CsvTable t = tactus::io::parse_csv(text, source);
    tactus::fuzz::check(t.values.cols() == static_cast<Eigen::Index>(t.header.size()), "column count");
    const tactus::io::CsvTable back = tactus::fuzz::must_accept(
        "reading the table back", [&] { return tactus::io::parse_csv(tactus::io::format_csv(t.header, t.values), source); });
    tactus::fuzz::check(back.header == t.header && back.values == t.values, "round trip");
  });
  tactus::fuzz::expect_clean(source, [&] { (void)tactus::io::parse_demo_csv(text, source); });
  tactus::fuzz::expect_clean(source, [&] { (void)tactus::io::parse_reps_samples(text, source); });
  return 0;
}
