#include "engine/io/tactile_csv.hpp"

#include <cmath>
#include <sstream>

#include <algorithm>
#include <charconv>
#include <map>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <tuple>

#include "algorithms/common/error.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/csv.hpp"

namespace tactus::io {

namespace {

constexpr const char* kShearXPrefix = "shear_x_";
constexpr const char* kShearYPrefix = "shear_y_";
constexpr double kDefaultPitchM = 0.020;     // the thesis's 20 mm cells
constexpr double kDefaultPadShiftM = 0.010;  // neighbouring pads half a cell apart along x

struct CellName {
  int pad, row, col;
};

bool read_int(std::string_view s, std::size_t& pos, int& out) {
  const char* b = s.data() + pos;
  const char* e = s.data() + s.size();
  if (b == e || *b < '0' || *b > '9') return false;
  auto [ptr, ec] = std::from_chars(b, e, out);
  if (ec != std::errc() || out > 100000) return false;
  pos = static_cast<std::size_t>(ptr - s.data());
  return true;
}

// Parses "p{pad}_r{row}_c{col}".
std::optional<CellName> parse_cell_name(std::string_view s) {
  CellName c{};
  std::size_t pos = 0;
  const auto expect = [&](std::string_view lit) {
    if (s.substr(pos, lit.size()) != lit) return false;
    pos += lit.size();
    return true;
  };
  if (!expect("p") || !read_int(s, pos, c.pad) || !expect("_r") || !read_int(s, pos, c.row) ||
      !expect("_c") || !read_int(s, pos, c.col) || pos != s.size()) {
    return std::nullopt;
  }
  return c;
}

bool looks_like_cell(const std::string& name) {
  return name.size() >= 2 && name[0] == 'p' && name[1] >= '0' && name[1] <= '9';
}

// Line numbers (1-based) of the lines parse_csv reads as header and rows: not blank, not '#'.
std::vector<int> content_lines(const std::string& text) {
  std::vector<int> lines;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    ++line_no;
    std::size_t b = pos;
    while (b < end && (text[b] == ' ' || text[b] == '\t' || text[b] == '\r')) ++b;
    if (b < end && text[b] != '#') lines.push_back(line_no);
    if (end == text.size()) break;
    pos = end + 1;
  }
  return lines;
}

std::string where(const std::string& source, int line, std::size_t column) {
  return source + ":" + std::to_string(line) + ":" + std::to_string(column + 1);
}

}  // namespace

std::string cell_column_name(int pad, int row, int col) {
  return "p" + std::to_string(pad) + "_r" + std::to_string(row) + "_c" + std::to_string(col);
}

std::string shear_column_name(char axis, int pad, int row, int col) {
  return std::string("shear_") + axis + "_" + cell_column_name(pad, row, col);
}

std::vector<std::string> tactile_csv_header(const SensorLayout& layout) {
  std::vector<std::string> header{"t"};
  for (int p = 0; p < layout.pad_count(); ++p) {
    const PadLayout& pad = layout.pads[static_cast<std::size_t>(p)];
    for (int r = 0; r < pad.rows; ++r) {
      for (int c = 0; c < pad.cols; ++c) header.push_back(cell_column_name(p, r, c));
    }
  }
  return header;
}

std::shared_ptr<const SensorLayout> default_layout(const std::vector<std::pair<int, int>>& pad_shapes) {
  if (pad_shapes.size() == 2 && pad_shapes[0] == std::pair{8, 8} && pad_shapes[1] == std::pair{8, 8}) {
    return SensorLayout::thesis_default();
  }
  auto layout = std::make_shared<SensorLayout>();
  const double count = static_cast<double>(pad_shapes.size());
  for (std::size_t p = 0; p < pad_shapes.size(); ++p) {
    const double x = (static_cast<double>(p) - 0.5 * (count - 1.0)) * kDefaultPadShiftM;
    layout->pads.push_back(PadLayout::grid(pad_shapes[p].first, pad_shapes[p].second, kDefaultPitchM,
                                           kDefaultPitchM, x, 0.0));
  }
  return layout;
}

namespace {

constexpr const char* kCentresComment = "# cell_centers_cm p";

// The default layout of `shapes`, with the cell centres of every pad that has a line
// "# cell_centers_cm p{pad}: x0 y0 x1 y1 ..." (hand plane, cm; written by format_tactile_csv for
// layouts that are not the default, e.g. a 16 x 16 sensor or a taxel list).
std::shared_ptr<const SensorLayout> layout_from_comments(const std::string& text, const std::string& source,
                                                         const std::vector<std::pair<int, int>>& shapes) {
  auto def = default_layout(shapes);
  if (text.find(kCentresComment) == std::string::npos) return def;
  auto layout = std::make_shared<SensorLayout>(*def);
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.rfind(kCentresComment, 0) != 0) continue;
    const auto fail = [&](const std::string& what) { return InputError(source + ":" + std::to_string(line_no) + ": " + what); };
    std::istringstream rest(line.substr(std::string(kCentresComment).size()));
    int pad = -1;
    char colon = 0;
    if (!(rest >> pad >> colon) || colon != ':' || pad < 0) throw fail("expected '# cell_centers_cm p{pad}: x0 y0 x1 y1 ...'");
    if (pad >= layout->pad_count()) throw fail("cell centres of pad " + std::to_string(pad) + ", but the header has " + std::to_string(layout->pad_count()) + " pads");
    PadLayout& pl = layout->pads[static_cast<std::size_t>(pad)];
    std::vector<double> v;
    std::string token;
    while (rest >> token) {
      std::size_t used = 0;
      double x = 0;
      try {
        x = std::stod(token, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != token.size() || !std::isfinite(x)) throw fail("'" + token + "' is not a number");
      v.push_back(0.01 * x);
    }
    if (static_cast<int>(v.size()) != 2 * pl.cells()) {
      throw fail(std::to_string(v.size()) + " numbers for pad " + std::to_string(pad) + ", expected " + std::to_string(2 * pl.cells()) +
                 " (x and y of its " + std::to_string(pl.cells()) + " cells)");
    }
    for (int k = 0; k < pl.cells(); ++k) pl.cell_centers_m.col(k) = Eigen::Vector2d(v[2 * k], v[2 * k + 1]);
  }
  return layout;
}

}  // namespace

TactileCsv parse_tactile_csv(const std::string& text, const std::string& source,
                             std::shared_ptr<const SensorLayout> layout) {
  const CsvTable table = parse_csv(text, source);
  const std::vector<int> lines = content_lines(text);
  const int header_line = lines.empty() ? 1 : lines.front();
  const auto header_error = [&](std::size_t col, const std::string& what) {
    return InputError(where(source, header_line, col) + ": " + what);
  };

  // Header: the time column, the cells, and the rest.
  std::optional<std::size_t> time_col;
  std::map<std::tuple<int, int, int>, std::size_t> cell_cols;
  std::map<int, std::pair<int, int>> pad_extent;  // pad -> (max row + 1, max col + 1)
  std::map<std::tuple<char, int, int, int>, std::size_t> shear_cols;  // (axis, pad, row, col) -> column
  TactileCsv out;
  for (std::size_t i = 0; i < table.header.size(); ++i) {
    const std::string& name = table.header[i];
    if (name == "t") {
      if (time_col) throw header_error(i, "column 't' appears twice");
      time_col = i;
      continue;
    }
    if (name.rfind(kShearXPrefix, 0) == 0 || name.rfind(kShearYPrefix, 0) == 0) {
      const char axis = name[6];
      const auto cell = parse_cell_name(std::string_view(name).substr(8));
      if (!cell) {
        throw header_error(i, "column '" + name + "' is not a shear column; expected shear_x_p{pad}_r{row}_c{col} or "
                              "shear_y_p{pad}_r{row}_c{col}, e.g. shear_x_p0_r3_c5");
      }
      if (!shear_cols.emplace(std::tuple{axis, cell->pad, cell->row, cell->col}, i).second) {
        throw header_error(i, "column '" + name + "' appears twice");
      }
      continue;
    }
    if (!looks_like_cell(name)) {
      out.ignored_columns.push_back(name);
      continue;
    }
    const auto cell = parse_cell_name(name);
    if (!cell) {
      throw header_error(i, "column '" + name +
                                "' is not a cell name; expected p{pad}_r{row}_c{col}, e.g. p0_r3_c5");
    }
    if (!cell_cols.emplace(std::tuple{cell->pad, cell->row, cell->col}, i).second) {
      throw header_error(i, "column '" + name + "' appears twice");
    }
    auto& extent = pad_extent[cell->pad];
    extent.first = std::max(extent.first, cell->row + 1);
    extent.second = std::max(extent.second, cell->col + 1);
  }
  if (!time_col) {
    throw header_error(0, "no time column 't'; the header must name t and the cells "
                          "p{pad}_r{row}_c{col} (e.g. t,p0_r0_c0,...,p1_r7_c7)");
  }
  if (cell_cols.empty()) {
    throw header_error(0, "no cell columns p{pad}_r{row}_c{col} (e.g. t,p0_r0_c0,...,p1_r7_c7)");
  }
  // Pads 0 .. P-1, each a full grid.
  std::vector<std::pair<int, int>> shapes;
  for (const auto& [pad, extent] : pad_extent) {
    if (pad != static_cast<int>(shapes.size())) {
      throw header_error(0, "pads must be numbered from 0 without gaps; pad " +
                                std::to_string(shapes.size()) + " has no columns but pad " +
                                std::to_string(pad) + " has");
    }
    for (int r = 0; r < extent.first; ++r) {
      for (int c = 0; c < extent.second; ++c) {
        if (!cell_cols.count({pad, r, c})) {
          throw header_error(0, "pad " + std::to_string(pad) + " has cells up to row " +
                                    std::to_string(extent.first - 1) + " and column " +
                                    std::to_string(extent.second - 1) + ", but column '" +
                                    cell_column_name(pad, r, c) + "' is missing");
        }
      }
    }
    shapes.push_back(extent);
  }
  if (layout) {
    bool same = layout->pad_count() == static_cast<int>(shapes.size());
    for (std::size_t p = 0; same && p < shapes.size(); ++p) {
      same = layout->pads[p].rows == shapes[p].first && layout->pads[p].cols == shapes[p].second;
    }
    if (!same) {
      std::string named;
      for (std::size_t p = 0; p < shapes.size(); ++p) {
        named += (p ? ", " : "") + std::to_string(shapes[p].first) + "x" + std::to_string(shapes[p].second);
      }
      throw header_error(0, "the header names pads of " + named +
                                " cells, which is not the layout expected here");
    }
  } else {
    layout = layout_from_comments(text, source, shapes);
  }

  // Rows: times in order, values into image order.
  const Eigen::Index n = table.values.rows();
  if (n == 0) throw InputError(source + ": no frames after the header");
  std::vector<Eigen::Index> source_col;  // image index -> CSV column
  for (int p = 0; p < layout->pad_count(); ++p) {
    for (int r = 0; r < layout->pads[static_cast<std::size_t>(p)].rows; ++r) {
      for (int c = 0; c < layout->pads[static_cast<std::size_t>(p)].cols; ++c) {
        source_col.push_back(static_cast<Eigen::Index>(cell_cols.at({p, r, c})));
      }
    }
  }
  const auto tc = static_cast<Eigen::Index>(*time_col);
  Eigen::VectorXd t = table.values.col(tc);
  for (Eigen::Index f = 1; f < n; ++f) {
    if (t[f] < t[f - 1]) {
      throw InputError(where(source, lines[static_cast<std::size_t>(f) + 1], *time_col) +
                       ": column 't': " + format_number(t[f]) + " is before the previous frame's " +
                       format_number(t[f - 1]) + "; frames must be in time order");
    }
  }
  Eigen::MatrixXd frames(static_cast<Eigen::Index>(source_col.size()), n);
  for (Eigen::Index k = 0; k < frames.rows(); ++k) {
    frames.row(k) = table.values.col(source_col[static_cast<std::size_t>(k)]).transpose();
  }
  if (!shear_cols.empty()) {
    // Shear is all or nothing: both axes of every cell, and no cell the pressures do not have.
    ShearSeries shear{Eigen::MatrixXd(frames.rows(), n), Eigen::MatrixXd(frames.rows(), n)};
    Eigen::Index k = 0;
    for (int p = 0; p < layout->pad_count(); ++p) {
      const PadLayout& pl = layout->pads[static_cast<std::size_t>(p)];
      for (int r = 0; r < pl.rows; ++r) {
        for (int c = 0; c < pl.cols; ++c, ++k) {
          for (const char axis : {'x', 'y'}) {
            const auto it = shear_cols.find({axis, p, r, c});
            if (it == shear_cols.end()) {
              throw header_error(0, "the file has shear columns, but column '" + shear_column_name(axis, p, r, c) +
                                        "' is missing; shear needs shear_x_ and shear_y_ columns for every cell");
            }
            (axis == 'x' ? shear.x_n : shear.y_n).row(k) =
                table.values.col(static_cast<Eigen::Index>(it->second)).transpose();
            shear_cols.erase(it);
          }
        }
      }
    }
    if (!shear_cols.empty()) {
      const std::size_t col = shear_cols.begin()->second;
      throw header_error(col, "column '" + table.header[col] + "' is the shear of a cell that has no pressure column");
    }
    out.shear = std::move(shear);
  }
  out.series = TactileSeries(layout, std::move(t), std::move(frames));
  return out;
}

TactileCsv read_tactile_csv(const std::filesystem::path& path, std::shared_ptr<const SensorLayout> layout) {
  return parse_tactile_csv(read_file(path), path.string(), std::move(layout));
}

std::string format_tactile_csv(const TactileSeries& series, const ShearSeries* shear) {
  const Eigen::Index cells = series.cells();
  if (shear && (shear->x_n.rows() != cells || shear->y_n.rows() != cells || shear->x_n.cols() != series.size() ||
                shear->y_n.cols() != series.size())) {
    throw std::invalid_argument("format_tactile_csv: shear of " + std::to_string(shear->x_n.rows()) + " x " +
                                std::to_string(shear->x_n.cols()) + " for " + std::to_string(cells) + " cells x " +
                                std::to_string(series.size()) + " frames");
  }
  Eigen::MatrixXd values(series.size(), (shear ? 3 : 1) * cells + 1);
  values.col(0) = series.t_s;
  values.middleCols(1, cells) = series.frames.transpose();
  if (shear) {
    values.middleCols(1 + cells, cells) = shear->x_n.transpose();
    values.middleCols(1 + 2 * cells, cells) = shear->y_n.transpose();
  }
  // Geometry that the header cannot imply (anything but default_layout) goes into comment lines.
  const SensorLayout& layout = *series.layout;
  std::vector<std::pair<int, int>> shapes;
  for (const auto& pad : layout.pads) shapes.emplace_back(pad.rows, pad.cols);
  const auto def = default_layout(shapes);
  std::string comments;
  for (int p = 0; p < layout.pad_count(); ++p) {
    const auto& pad = layout.pads[static_cast<std::size_t>(p)];
    if (pad.cell_centers_m == def->pads[static_cast<std::size_t>(p)].cell_centers_m) continue;
    comments += kCentresComment + std::to_string(p) + ":";
    for (int k = 0; k < pad.cells(); ++k) {
      comments += " " + format_number(100.0 * pad.cell_centers_m(0, k)) + " " + format_number(100.0 * pad.cell_centers_m(1, k));
    }
    comments += "\n";
  }
  std::vector<std::string> header = tactile_csv_header(layout);
  if (shear) {
    for (const char axis : {'x', 'y'}) {
      for (int p = 0; p < layout.pad_count(); ++p) {
        const PadLayout& pl = layout.pads[static_cast<std::size_t>(p)];
        for (int r = 0; r < pl.rows; ++r) {
          for (int c = 0; c < pl.cols; ++c) header.push_back(shear_column_name(axis, p, r, c));
        }
      }
    }
  }
  return comments + format_csv(header, values);
}

void write_tactile_csv(const std::filesystem::path& path, const TactileSeries& series, const ShearSeries* shear) {
  write_file_atomic(path, format_tactile_csv(series, shear));
}

}  // namespace tactus::io
