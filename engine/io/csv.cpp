#include "engine/io/csv.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "algorithms/common/error.hpp"
#include "engine/io/atomic_file.hpp"

namespace tactus::io {

namespace {

std::string trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t' || s[b] == '\r')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r')) --e;
  return std::string(s.substr(b, e - b));
}

std::vector<std::string> split_fields(std::string_view line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= line.size(); ++i) {
    if (i == line.size() || line[i] == ',') {
      out.push_back(trim(line.substr(start, i - start)));
      start = i + 1;
    }
  }
  return out;
}

// Strict UTF-8 (no overlong forms, surrogates or code points above U+10FFFF): names end up in
// JSON (model files, --json output), which cannot hold anything else.
bool valid_utf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    int n = 0;
    unsigned cp = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if (c >= 0xC2 && c <= 0xDF) {
      n = 1, cp = c & 0x1Fu;
    } else if (c >= 0xE0 && c <= 0xEF) {
      n = 2, cp = c & 0x0Fu;
    } else if (c >= 0xF0 && c <= 0xF4) {
      n = 3, cp = c & 0x07u;
    } else {
      return false;
    }
    if (i + static_cast<std::size_t>(n) >= s.size()) return false;  // cut short
    for (int k = 1; k <= n; ++k) {
      const auto d = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
      if ((d & 0xC0u) != 0x80u) return false;
      cp = (cp << 6) | (d & 0x3Fu);
    }
    if ((n == 2 && (cp < 0x800 || (cp >= 0xD800 && cp <= 0xDFFF))) || (n == 3 && (cp < 0x10000 || cp > 0x10FFFF))) {
      return false;
    }
    i += static_cast<std::size_t>(n) + 1;
  }
  return true;
}

}  // namespace

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  std::string have;
  for (const auto& h : header) have += (have.empty() ? "" : ",") + h;
  throw InputError(source + ": missing column '" + name + "' (the header has: " + have + ")");
}

bool CsvTable::has_column(const std::string& name) const {
  for (const auto& h : header) {
    if (h == name) return true;
  }
  return false;
}

CsvTable parse_csv(const std::string& text, const std::string& source) {
  CsvTable table;
  table.source = source;
  std::vector<std::vector<double>> rows;
  std::size_t pos = 0;
  int line_no = 0;
  bool have_header = false;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + pos, end - pos);
    ++line_no;
    pos = end + 1;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') {
      if (end == text.size()) break;
      continue;
    }
    auto fields = split_fields(t);
    if (!have_header) {
      for (std::size_t i = 0; i < fields.size(); ++i) {
        if (fields[i].empty()) {
          throw InputError(source + ":" + std::to_string(line_no) + ": header column " +
                           std::to_string(i + 1) + " has no name");
        }
        if (!valid_utf8(fields[i])) {
          throw InputError(source + ":" + std::to_string(line_no) + ": header column " +
                           std::to_string(i + 1) + " is not valid UTF-8 text (save the file as UTF-8)");
        }
      }
      table.header = std::move(fields);
      have_header = true;
    } else {
      if (fields.size() != table.header.size()) {
        throw InputError(source + ":" + std::to_string(line_no) + ": " +
                         std::to_string(fields.size()) + " fields, but the header has " +
                         std::to_string(table.header.size()));
      }
      std::vector<double> row(fields.size());
      for (std::size_t i = 0; i < fields.size(); ++i) {
        const auto& f = fields[i];
        const char* b = f.data();
        const char* e = f.data() + f.size();
        if (!f.empty() && *b == '+') ++b;
        auto [ptr, ec] = std::from_chars(b, e, row[i]);
        if (f.empty() || ec != std::errc() || ptr != e || !std::isfinite(row[i])) {
          throw InputError(source + ":" + std::to_string(line_no) + ": column '" +
                           table.header[i] + "': '" + f + "' is not a finite number");
        }
      }
      rows.push_back(std::move(row));
    }
    if (end == text.size()) break;
  }
  if (!have_header) throw InputError(source + ": empty file, expected a header line");
  table.values.resize(static_cast<Eigen::Index>(rows.size()),
                      static_cast<Eigen::Index>(table.header.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < rows[r].size(); ++c) {
      table.values(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = rows[r][c];
    }
  }
  return table;
}

CsvTable read_csv(const std::filesystem::path& path) { return parse_csv(read_file(path), path.string()); }

std::string format_number(double v) {
  char buf[64];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  if (ec != std::errc()) return "nan";
  return std::string(buf, ptr);
}

std::string format_csv(const std::vector<std::string>& header, const Eigen::MatrixXd& values) {
  std::string out;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (i) out += ',';
    out += header[i];
  }
  out += '\n';
  for (Eigen::Index r = 0; r < values.rows(); ++r) {
    for (Eigen::Index c = 0; c < values.cols(); ++c) {
      if (c) out += ',';
      out += format_number(values(r, c));
    }
    out += '\n';
  }
  return out;
}

void write_csv_atomic(const std::filesystem::path& path, const std::vector<std::string>& header,
                      const Eigen::MatrixXd& values) {
  write_file_atomic(path, format_csv(header, values));
}

}  // namespace tactus::io
