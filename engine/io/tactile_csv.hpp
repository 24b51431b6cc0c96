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
// Errors are InputError "FILE:LINE:COLUMN: ..." (1-based; the column also by name).
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "algorithms/tactile/tactile_series.hpp"

namespace tactus::io {

struct TactileCsv {
  TactileSeries series;                      // layout, times t_s, frames (cells x n)
  std::vector<std::string> ignored_columns;  // header names that are not t or cells
};

// Column name of a cell: "p0_r3_c5".
std::string cell_column_name(int pad, int row, int col);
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
std::string format_tactile_csv(const TactileSeries& series);
void write_tactile_csv(const std::filesystem::path& path, const TactileSeries& series);  // atomic

}  // namespace tactus::io
