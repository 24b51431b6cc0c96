#pragma once
// Figures as PNG: line plots (with error bars), heat maps with a colour bar and label strips
// (a coloured band per label over time), laid out as panels in a grid. Drawn with OpenCV only
// (cv::putText, FONT_HERSHEY_SIMPLEX, anti-aliased); the same calls give the same bytes.
//
//   Figure fig(900, 420, 1, 2);
//   fig.line_plot(0, {.title = "PC 1", .x_label = "time [s]"}, {{.x = t, .y = desired, .label = "desired"},
//                                                              {.x = t, .y = sensed, .label = "sensed", .dashed = true}});
//   fig.heat_map(1, {.title = "similarity"}, S, std::pair{0.0, 1.0}, "k(i,j)");
//   fig.save("fig.png");
//
// Rules shared by every plot:
// - Panels are numbered row by row: panel = row * cols + col. Drawing a panel again replaces it.
// - Panels in the same grid column share their left/right margins and panels in the same row their
//   top/bottom margins, so plot areas line up (a label strip under a heat map spans its columns).
// - Non-finite values (NaN, +-inf) are skipped: a line breaks there, a heat-map cell stays blank.
// - Automatic ranges cover every finite value (for line plots including y +- y_err, with 5 % room
//   in y, and 3 % in x when there are markers or error bars); a range of zero width (constant
//   data, one point) is widened to c +- 10 % of |c| (c +- 1 when c = 0). Given ranges are used as
//   they are (swapped if reversed, widened if of zero width); what falls outside is clipped.
// - Ticks are 1-2-5 steps with numeric labels; their number follows the panel size.
// - Misuse (panel out of range, x/y/y_err of different sizes, labels and times of different sizes,
//   a figure smaller than 32 x 32 pixels) throws std::invalid_argument; nothing else throws except
//   save(), which throws InputError naming the path when it cannot write.
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tactus::io {

namespace detail {
struct PanelSpec;  // what one panel draws (plot_png.cpp)
}

// Fixed colour-blind-friendly palette (Okabe & Ito 2008), as BGR: 0 blue, 1 vermillion,
// 2 bluish green, 3 reddish purple, 4 orange, 5 sky blue, 6 yellow, 7 black. Any index is taken
// modulo the palette size (negative ones too).
inline constexpr int kPaletteSize = 8;
cv::Scalar palette_colour(int index);

// The ticks an axis over [lo, hi] gets: multiples of a 1, 2 or 5 x 10^k step, about target_count
// of them, each with its label ("0.25", "300", "1.5e+07"). A degenerate range is widened first.
std::vector<std::pair<double, std::string>> axis_ticks(double lo, double hi, int target_count);

struct Series {
  std::vector<double> x{};    // empty = 0, 1, 2, ... (sample index)
  std::vector<double> y{};
  std::vector<double> y_err{};  // empty, or one symmetric half-length per y: a bar y +- y_err with caps
  std::string label{};        // shown in the legend; empty = not listed
  int colour = -1;            // palette index; negative = the series' position in the plot
  bool markers = false;       // a filled circle at each point
  bool dashed = false;
  bool line = true;           // false: markers / error bars only
  int thickness = 2;          // line width in pixels (1..8)
};

// Where the legend box goes inside the plot area; automatic = the corner covering the least data.
enum class Corner { automatic, top_right, top_left, bottom_right, bottom_left };

struct Axes {
  std::string title{}, x_label{}, y_label{};
  std::optional<std::pair<double, double>> x_range{}, y_range{};  // unset = automatic
  bool legend = true;
  Corner legend_corner = Corner::automatic;
};

class Figure {
 public:
  // A width x height image split into rows x cols equal panels.
  Figure(int width_px, int height_px, int rows = 1, int cols = 1);
  // Rows of relative heights (e.g. {4, 1}: a heat map with a label strip under it).
  Figure(int width_px, int height_px, std::vector<double> row_weights, int cols = 1);

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  int panels() const { return rows_ * cols_; }

  // Lines of y over x, with optional markers, dashes and error bars; a legend of labelled series.
  void line_plot(int panel, const Axes& axes, const std::vector<Series>& series);

  // values(r, c) as a cell; row 0 on top, column 0 on the left; perceptual colour map
  // (cv::COLORMAP_VIRIDIS by default) with a colour bar of `range` (unset: finite min..max).
  // Axes: by default the cell indices (ticks on integers). axes.x_range = the data coordinates of
  // the left edge of column 0 and the right edge of the last column (e.g. a time span);
  // axes.y_range = those of the top edge of row 0 and the bottom edge of the last row.
  void heat_map(int panel, const Axes& axes, const Eigen::MatrixXd& values,
                std::optional<std::pair<double, double>> range = {},
                const std::string& colour_bar_label = "", int colour_map = -1);

  // A band coloured by labels[i] (palette colour) around each time t[i], reaching half-way to the
  // neighbouring samples; labels < 0 are left blank; a legend row names the labels that occur
  // (label_names[k], or k when there is no name). x ticks as in a line plot, no y ticks.
  void label_strip(int panel, const Axes& axes, const std::vector<double>& t,
                   const std::vector<int>& labels, const std::vector<std::string>& label_names = {});

  cv::Mat image() const;     // the rendered figure, 8-bit BGR, width x height
  std::string png() const;   // encoded PNG bytes
  void save(const std::filesystem::path& path) const;  // atomic (write_file_atomic)

  // Geometry of a drawn panel, for overlays and tests: the plot area in image pixels and where a
  // data point lands (OpenCV pixel coordinates: pixel centres on integers). An empty panel has an
  // empty area.
  cv::Rect plot_area(int panel) const;
  cv::Point2d to_pixel(int panel, double x, double y) const;

 private:
  void check_panel(int panel) const;

  int width_, height_, rows_, cols_;
  std::vector<int> row_top_;  // rows_ + 1 pixel boundaries
  std::vector<std::shared_ptr<const detail::PanelSpec>> specs_;  // null = empty panel
};

}  // namespace tactus::io
