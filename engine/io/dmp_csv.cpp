#include "engine/io/dmp_csv.hpp"

#include <cstdio>

#include "algorithms/common/error.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/csv.hpp"

namespace tactus::io {

std::vector<int> csv_data_lines(const std::string& text) {
  std::vector<int> lines;
  bool header = false;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    ++line_no;
    std::size_t b = pos, e = end;
    while (b < e && (text[b] == ' ' || text[b] == '\t' || text[b] == '\r')) ++b;
    while (e > b && (text[e - 1] == ' ' || text[e - 1] == '\t' || text[e - 1] == '\r')) --e;
    if (b < e && text[b] != '#') {
      if (header) lines.push_back(line_no);
      header = true;
    }
    if (end == text.size()) break;
    pos = end + 1;
  }
  return lines;
}

DemoCsv parse_demo_csv(const std::string& text, const std::string& source) {
  const CsvTable table = parse_csv(text, source);
  if (table.header.empty() || table.header[0] != "t") {
    throw InputError(source + ": the first column must be 't' (time in seconds), got '" +
                     (table.header.empty() ? std::string() : table.header[0]) + "'");
  }
  if (table.header.size() < 2) {
    throw InputError(source + ": no dimension columns; expected t,<name>,<name>,...");
  }
  for (std::size_t i = 1; i < table.header.size(); ++i) {
    for (std::size_t k = 0; k < i; ++k) {
      if (table.header[i] == table.header[k]) {
        throw InputError(source + ": column '" + table.header[i] + "' appears twice in the header");
      }
    }
  }
  const Eigen::Index n = table.values.rows();
  if (n < 2) {
    throw InputError(source + ": " + std::to_string(n) + (n == 1 ? " sample" : " samples") +
                     "; a demonstration needs at least 2 (a DMP needs a start and a goal in time)");
  }
  const std::vector<int> lines = csv_data_lines(text);
  for (Eigen::Index i = 1; i < n; ++i) {
    if (!(table.values(i, 0) > table.values(i - 1, 0))) {
      char buf[160];
      std::snprintf(buf, sizeof buf, ": t = %.9g does not follow t = %.9g; time must strictly increase",
                    table.values(i, 0), table.values(i - 1, 0));
      throw InputError(source + ":" + std::to_string(lines[static_cast<std::size_t>(i)]) + buf);
    }
  }
  DemoCsv out;
  out.columns.assign(table.header.begin() + 1, table.header.end());
  out.demo.name = source;
  out.demo.times_s = table.values.col(0);
  out.demo.positions = table.values.rightCols(table.values.cols() - 1);
  return out;
}

DemoCsv read_demo_csv(const std::filesystem::path& path) { return parse_demo_csv(read_file(path), path.string()); }

void write_trajectory_csv(const std::filesystem::path& path, const std::vector<std::string>& columns,
                          const dmp::Trajectory& tr, bool with_derivatives) {
  const Eigen::Index n = tr.times_s.size();
  const Eigen::Index d = tr.positions.cols();
  std::vector<std::string> header{"t"};
  header.insert(header.end(), columns.begin(), columns.end());
  Eigen::MatrixXd values(n, 1 + d * (with_derivatives ? 3 : 1));
  values.col(0) = tr.times_s;
  values.middleCols(1, d) = tr.positions;
  if (with_derivatives) {
    for (const auto& c : columns) header.push_back("d_" + c);
    for (const auto& c : columns) header.push_back("dd_" + c);
    values.middleCols(1 + d, d) = tr.velocities;
    values.middleCols(1 + 2 * d, d) = tr.accelerations;
  }
  write_csv_atomic(path, header, values);
}

}  // namespace tactus::io
