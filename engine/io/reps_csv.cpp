#include "engine/io/reps_csv.hpp"

#include "algorithms/common/error.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/csv.hpp"

namespace tactus::io {

RepsSamples parse_reps_samples(const std::string& text, const std::string& source) {
  const CsvTable table = parse_csv(text, source);
  if (table.header[0] != "reward") {
    throw InputError(source + ": the first column must be 'reward', got '" + table.header[0] +
                     "'; expected the header reward,theta_1,...,theta_n");
  }
  if (table.header.size() < 2) {
    throw InputError(source + ": no parameter columns; expected the header reward,theta_1,...,theta_n");
  }
  if (table.values.rows() == 0) throw InputError(source + ": no episodes (rows) after the header");
  RepsSamples out;
  out.parameters.assign(table.header.begin() + 1, table.header.end());
  out.rewards = table.values.col(0);
  out.thetas = table.values.rightCols(table.values.cols() - 1);
  return out;
}

RepsSamples read_reps_samples(const std::filesystem::path& path) {
  return parse_reps_samples(read_file(path), path.string());
}

}  // namespace tactus::io
