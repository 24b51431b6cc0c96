#pragma once
// Numeric CSV files with a header line: the exchange format of the CLI for people who bring their
// own data. Lines starting with '#' are comments; fields are separated by commas.
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace tactus::io {

struct CsvTable {
  std::string source;                // file name, for messages
  std::vector<std::string> header;   // column names
  Eigen::MatrixXd values;            // rows x header.size()

  // Index of a column; throws InputError naming the file and the columns it has.
  [[nodiscard]] int column(const std::string& name) const;
  [[nodiscard]] bool has_column(const std::string& name) const;
};

// Parses CSV text; `source` names it in messages ("FILE:LINE: ..."). Every row must have as many
// fields as the header, each a finite number.
CsvTable parse_csv(const std::string& text, const std::string& source);
CsvTable read_csv(const std::filesystem::path& path);

// Formats a table with full round-trip precision (%.17g), so reading it back gives the same bits.
std::string format_csv(const std::vector<std::string>& header, const Eigen::MatrixXd& values);
void write_csv_atomic(const std::filesystem::path& path, const std::vector<std::string>& header,
                      const Eigen::MatrixXd& values);

// Shortest decimal text that reads back to the same double.
std::string format_number(double v);

}  // namespace tactus::io
