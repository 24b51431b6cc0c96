#pragma once
// Tactile frames as CSV: one line per frame, a time column and one column per cell, so that
// NumPy, pandas or MATLAB read recordings without Tactus and people can bring their own data.
//
//   # comment lines start with '#'
//   t,p0_r0_c0,p0_r0_c1,...,p0_r7_c7,p1_r0_c0,...,p1_r7_c7
//   0.00,0,0,...
//   0.02,0,1.75,...
//
// - `t`: time stamp in seconds, non-decreasing from line to line.
// - `p{pad}_r{row}_c{col}`: pressure of that cell in kPa (or any unit the analysis agrees on);
//   pads are numbered 0, 1, ...; each pad's columns must cover a full rows x cols grid once, in
//   any order. Pad sizes are read from the header (2 x 8 x 8 for the thesis's gripper).
// - Any other column (say `opening_m` in a recording) is ignored and listed in `ignored_columns`.
//   A name that starts like a cell ('p' and a digit) but is not one is an error, not ignored.
//
// The file holds no geometry. Cell centres come from the layout passed in or, by default, from
// default_layout(): square 20 mm cells, pad p centred at x = (p - (P-1)/2) * 10 mm, y = 0, columns
// along hand-plane x and rows along y -- for two 8 x 8 pads exactly SensorLayout::thesis_default().
//
// Other geometry (a 16 x 16 sensor, a taxel list, calibrated centres) travels in comment lines
// before the header, one per pad, which format_tactile_csv writes and the parser reads when no
// layout is passed in:
//   # cell_centers_cm p0: x0 y0 x1 y1 ...      (hand plane, cm, cells in image order)
//
// Shear channels (sensors with [shear] enabled, docs/sensors.md) follow the pressures as columns
// `shear_x_p{pad}_r{row}_c{col}` and `shear_y_p{pad}_r{row}_c{col}`: each taxel's tangential
// force, hand-plane x and y, newtons. A file has both for every cell or none (readers that do not
// know them list them as ignored columns); a file without them reads and writes as before.
//
// Errors are InputError "FILE:LINE:COLUMN: ..." (1-based; the column also by name).
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "algorithms/tactile/tactile_series.hpp"

namespace tactus::io {

// Per-taxel shear of a series: cells x frames each, hand-plane x and y, newtons.
struct ShearSeries {
  Eigen::MatrixXd x_n;
  Eigen::MatrixXd y_n;
};

struct TactileCsv {
  TactileSeries series;                      // layout, times t_s, frames (cells x n)
  std::vector<std::string> ignored_columns;  // header names that are not t, cells or shear
  std::optional<ShearSeries> shear;          // the shear columns, when the file has them
};

// Column name of a cell: "p0_r3_c5"; of its shear: "shear_x_p0_r3_c5", "shear_y_p0_r3_c5".
std::string cell_column_name(int pad, int row, int col);
std::string shear_column_name(char axis, int pad, int row, int col);
// "t" and every cell column of `layout` in image order (pad, row, col).
std::vector<std::string> tactile_csv_header(const SensorLayout& layout);

// The default geometry for pads of the given (rows, cols), described above.
std::shared_ptr<const SensorLayout> default_layout(const std::vector<std::pair<int, int>>& pad_shapes);

// `layout`, if given, must have the pads and sizes the header names; its cell centres are used.
TactileCsv parse_tactile_csv(const std::string& text, const std::string& source,
                             std::shared_ptr<const SensorLayout> layout = nullptr);
TactileCsv read_tactile_csv(const std::filesystem::path& path,
                            std::shared_ptr<const SensorLayout> layout = nullptr);

// Header and frames, numbers in shortest round-trip form (reading back gives the same doubles).
// With `shear` (cells x frames each), its columns follow the pressures; without, the bytes are
// those of a file without shear.
std::string format_tactile_csv(const TactileSeries& series, const ShearSeries* shear = nullptr);
void write_tactile_csv(const std::filesystem::path& path, const TactileSeries& series,
                       const ShearSeries* shear = nullptr);  // atomic

}  // namespace tactus::io
