#include "engine/io/plot_png.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>
#include <variant>

#include "engine/io/atomic_file.hpp"

namespace tactus::io {

namespace detail {

struct LineSpec {
  Axes axes;
  std::vector<Series> series;
};

struct HeatSpec {
  Axes axes;
  Eigen::MatrixXd values;
  std::optional<std::pair<double, double>> range;
  std::string colour_bar_label;
  int colour_map = cv::COLORMAP_VIRIDIS;
};

struct StripSpec {
  Axes axes;
  std::vector<double> lo, hi;  // band edges per finite sample, in time order
  std::vector<int> labels;
  std::vector<std::string> names;
};

struct PanelSpec {
  std::variant<LineSpec, HeatSpec, StripSpec> v;
};

}  // namespace detail

namespace {

using detail::HeatSpec;
using detail::LineSpec;
using detail::PanelSpec;
using detail::StripSpec;

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kTickScale = 0.4, kLabelScale = 0.48, kTitleScale = 0.55, kLegendScale = 0.42;
constexpr int kTickLen = 4;
constexpr int kShift = 4;  // sub-pixel bits for anti-aliased lines
constexpr int kBarGap = 12, kBarWidth = 16;
const cv::Scalar kBlack(0, 0, 0), kAxisColour(60, 60, 60), kGrid(232, 232, 232),
    kWhite(255, 255, 255), kLegendBorder(185, 185, 185);

struct Range {
  double lo = 0, hi = 1;
  double span() const { return hi - lo; }
};

// A finite, ordered range of non-zero width.
Range sane(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {0, 1};
  lo = std::clamp(lo, -1e300, 1e300);
  hi = std::clamp(hi, -1e300, 1e300);
  if (lo > hi) std::swap(lo, hi);
  const double scale = std::max({std::abs(lo), std::abs(hi), 1e-300});
  if (hi - lo <= scale * 1e-12) {
    const double c = 0.5 * (lo + hi);
    const double d = c != 0 ? 0.1 * std::abs(c) : 1.0;
    return {c - d, c + d};
  }
  return {lo, hi};
}

Range sane(const std::pair<double, double>& r) { return sane(r.first, r.second); }

// ---------------------------------------------------------------- text
cv::Size text_size(const std::string& s, double scale) {
  int base = 0;
  return cv::getTextSize(s, kFont, scale, 1, &base);
}

// Text anchored at (x, y): ax = 0 left, 0.5 centre, 1 right; ay = 0 top, 0.5 middle, 1 baseline.
void put_text(cv::Mat& img, const std::string& s, double x, double y, double ax, double ay,
              double scale, const cv::Scalar& colour = kBlack) {
  if (s.empty()) return;
  const cv::Size z = text_size(s, scale);
  const cv::Point org(static_cast<int>(std::lround(x - ax * z.width)),
                      static_cast<int>(std::lround(y + (1 - ay) * z.height)));
  cv::putText(img, s, org, kFont, scale, colour, 1, cv::LINE_AA);
}

// Text turned 90 degrees counter-clockwise (reading upwards), centred on (cx, cy). Drawn dark on
// light: each pixel keeps the darker of image and text.
void put_vertical_text(cv::Mat& img, const std::string& s, double cx, double cy, double scale) {
  if (s.empty()) return;
  int base = 0;
  const cv::Size z = cv::getTextSize(s, kFont, scale, 1, &base);
  cv::Mat t(z.height + base + 4, z.width + 4, CV_8UC3, kWhite);
  cv::putText(t, s, {2, 2 + z.height}, kFont, scale, kBlack, 1, cv::LINE_AA);
  cv::Mat r;
  cv::rotate(t, r, cv::ROTATE_90_COUNTERCLOCKWISE);
  const cv::Rect dst(static_cast<int>(std::lround(cx - r.cols / 2.0)),
                     static_cast<int>(std::lround(cy - r.rows / 2.0)), r.cols, r.rows);
  const cv::Rect clip = dst & cv::Rect(0, 0, img.cols, img.rows);
  if (clip.empty()) return;
  cv::Mat roi = img(clip);
  cv::min(roi, r(clip - dst.tl()), roi);
}

// ---------------------------------------------------------------- ticks
struct Ticks {
  std::vector<double> v;
  std::vector<std::string> s;
  int max_width = 0;  // widest label, pixels
};

std::string format_tick(double v, double step, double max_abs) {
  char buf[48];
  if (max_abs >= 1e6 || step < 1e-5) {
    const int digits = std::clamp(static_cast<int>(std::ceil(std::log10(max_abs / step))) + 1, 1, 15);
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  } else {
    const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  }
  return buf;
}

// Ticks at multiples of a 1-2-5 step inside r, about `target` of them; step >= min_step.
Ticks nice_ticks(Range r, int target, double min_step = 0) {
  Ticks t;
  target = std::max(1, target);
  // The 1-2-5 step whose tick count is closest to target + 1 (ties: the larger step), >= min_step.
  auto count = [&](double st) { return std::floor(r.hi / st + 1e-9) - std::ceil(r.lo / st - 1e-9) + 1; };
  const double mag = std::pow(10.0, std::floor(std::log10(r.span() / target)));
  double step = 0, best = INFINITY;
  for (const double m : {0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0}) {
    const double st = std::max(m * mag, min_step);
    const double n = count(st);
    const double miss = std::abs(n - (target + 1)) + (n < 2 ? 100 : 0);
    if (miss <= best) {
      best = miss;
      step = st;
    }
  }
  const double max_abs = std::max(std::abs(r.lo), std::abs(r.hi));
  const double k0 = std::ceil(r.lo / step - 1e-9), k1 = std::floor(r.hi / step + 1e-9);
  if (!(step > 0) || !std::isfinite(k0) || !std::isfinite(k1) || std::abs(k0) > 1e15 ||
      k1 - k0 > 200) {
    t.v = {r.lo, r.hi};  // a range far from zero relative to its width: its two ends
    for (const double v : t.v) t.s.push_back(format_tick(v, r.span(), max_abs));
  } else {
    for (double k = k0; k <= k1; k += 1) {
      double v = k * step;
      if (std::abs(v) < step * 1e-6) v = 0.0;
      t.v.push_back(v);
      t.s.push_back(format_tick(v, step, max_abs));
    }
  }
  for (const auto& s : t.s) t.max_width = std::max(t.max_width, text_size(s, kTickScale).width);
  return t;
}

// x ticks whose labels do not collide at the given axis length.
Ticks x_ticks(Range r, int length_px, double min_step = 0) {
  int target = std::max(3, length_px / 100);
  Ticks t = nice_ticks(r, target, min_step);
  for (int i = 0; i < 12 && target > 1; ++i) {
    const double spacing = t.v.size() > 1 ? std::abs(t.v[1] - t.v[0]) / r.span() * length_px : 1e9;
    if (t.max_width + 12 <= spacing) break;
    t = nice_ticks(r, --target, min_step);
  }
  return t;
}

// ---------------------------------------------------------------- geometry
struct LegendEntry {
  int label;
  std::string name;
  cv::Point offset;  // from the panel cell's top-left corner
};

struct Geom {
  bool used = false;
  cv::Rect cell, area;
  Range x, y;
  bool y_down = false;  // heat maps: y grows downwards (row 0 on top)
  bool y_ticks = true;
  Ticks xt, yt;
  Range cb;  // heat maps: colour bar range
  Ticks cbt;
  std::vector<LegendEntry> strip_legend;
  int strip_legend_h = 0;
  int left = 0, right = 0, top = 0, bottom = 0;  // required margins
};

double map_x(const Geom& g, double x) {
  return g.area.x - 0.5 + (x - g.x.lo) / g.x.span() * g.area.width;
}
double map_y(const Geom& g, double y) {
  const double f = (y - g.y.lo) / g.y.span() * g.area.height;
  return g.y_down ? g.area.y - 0.5 + f : g.area.y + g.area.height - 0.5 - f;
}

double series_x(const Series& s, std::size_t i) { return s.x.empty() ? static_cast<double>(i) : s.x[i]; }

void line_ranges(const LineSpec& p, Range* xr, Range* yr) {
  double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
  for (const auto& s : p.series) {
    for (std::size_t i = 0; i < s.y.size(); ++i) {
      const double x = series_x(s, i), y = s.y[i];
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      xlo = std::min(xlo, x);
      xhi = std::max(xhi, x);
      ylo = std::min(ylo, y);
      yhi = std::max(yhi, y);
      if (!s.y_err.empty() && std::isfinite(s.y_err[i])) {
        const double e = std::abs(s.y_err[i]);
        if (std::isfinite(y - e)) ylo = std::min(ylo, y - e);
        if (std::isfinite(y + e)) yhi = std::max(yhi, y + e);
      }
    }
  }
  if (p.axes.x_range) {
    *xr = sane(*p.axes.x_range);
  } else if (xlo <= xhi) {
    // Lines fit x exactly; markers and error bars get 3 % room so they are not cut at the frame.
    bool glyphs = false;
    for (const auto& s : p.series) glyphs = glyphs || s.markers || !s.y_err.empty();
    const Range r = sane(xlo, xhi);
    const double pad = glyphs ? 0.03 * r.span() : 0.0;
    *xr = sane(r.lo - pad, r.hi + pad);
  } else {
    *xr = {0, 1};
  }
  if (p.axes.y_range) {
    *yr = sane(*p.axes.y_range);
  } else if (ylo <= yhi) {
    const Range r = sane(ylo, yhi);
    const double pad = 0.05 * r.span();
    *yr = sane(r.lo - pad, r.hi + pad);
  } else {
    *yr = {0, 1};
  }
}

std::string label_name(const std::vector<std::string>& names, int k) {
  if (k >= 0 && static_cast<std::size_t>(k) < names.size() && !names[k].empty()) return names[k];
  return std::to_string(k);
}

// Left margin of a panel without y ticks (label strips): room for a horizontal y label.
int strip_left(const Axes& axes) {
  return 10 + (axes.y_label.empty() ? 0 : text_size(axes.y_label, kLabelScale).width + 10);
}

// Ranges, ticks and the margins a panel needs around its plot area.
Geom measure(const PanelSpec& spec, const cv::Rect& cell) {
  Geom g;
  g.used = true;
  g.cell = cell;
  const int tick_h = text_size("0", kTickScale).height;
  const int label_h = text_size("Ag", kLabelScale).height;
  const int title_h = text_size("Ag", kTitleScale).height;
  const int approx_w = std::max(40, cell.width - 110), approx_h = std::max(20, cell.height - 70);
  const Axes* axes = nullptr;
  int right_extra = 0;

  if (const auto* p = std::get_if<LineSpec>(&spec.v)) {
    axes = &p->axes;
    line_ranges(*p, &g.x, &g.y);
    g.xt = x_ticks(g.x, approx_w);
    g.yt = nice_ticks(g.y, std::max(2, approx_h / 70));
  } else if (const auto* p = std::get_if<HeatSpec>(&spec.v)) {
    axes = &p->axes;
    const auto rows = p->values.rows(), cols = p->values.cols();
    const bool x_index = !axes->x_range, y_index = !axes->y_range;
    g.x = x_index ? Range{-0.5, std::max<double>(1, cols) - 0.5} : sane(*axes->x_range);
    g.y = y_index ? Range{-0.5, std::max<double>(1, rows) - 0.5} : sane(*axes->y_range);
    g.y_down = true;
    g.xt = x_ticks(g.x, approx_w, x_index ? 1.0 : 0.0);
    g.yt = nice_ticks(g.y, std::max(2, approx_h / 70), y_index ? 1.0 : 0.0);
    if (p->range) {
      g.cb = sane(*p->range);
    } else {
      double lo = INFINITY, hi = -INFINITY;
      for (Eigen::Index i = 0; i < p->values.size(); ++i) {
        const double v = p->values.data()[i];
        if (!std::isfinite(v)) continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
      g.cb = lo <= hi ? sane(lo, hi) : Range{0, 1};
    }
    g.cbt = nice_ticks(g.cb, std::max(2, approx_h / 60));
    right_extra = kBarGap + kBarWidth + kTickLen + 4 + g.cbt.max_width +
                  (p->colour_bar_label.empty() ? 0 : label_h + 12);
  } else if (const auto* p = std::get_if<StripSpec>(&spec.v)) {
    axes = &p->axes;
    g.x = axes->x_range ? sane(*axes->x_range)
                        : (p->lo.empty() ? Range{0, 1} : sane(p->lo.front(), p->hi.back()));
    g.y = {0, 1};
    g.y_ticks = false;
    g.xt = x_ticks(g.x, approx_w);
    // Legend row(s): one entry per label that occurs, flowing left to right.
    std::vector<int> present;
    for (const int l : p->labels) {
      if (l >= 0) present.push_back(l);
    }
    std::sort(present.begin(), present.end());
    present.erase(std::unique(present.begin(), present.end()), present.end());
    if (axes->legend && !present.empty()) {
      const int row_h = 18, x0 = strip_left(*axes), x1 = cell.width - 10;
      int x = x0, row = 0;
      for (const int l : present) {
        std::string name = label_name(p->names, l);
        const int w = 12 + 5 + text_size(name, kLegendScale).width;
        if (x > x0 && x + w > x1) {
          x = x0;
          ++row;
        }
        g.strip_legend.push_back({l, name, {x, row * row_h}});
        x += w + 16;
      }
      g.strip_legend_h = (row + 1) * row_h + 4;
    }
  }

  const bool has_title = !axes->title.empty();
  g.top = 10 + (has_title ? title_h + 12 : 0) + g.strip_legend_h;
  g.bottom = kTickLen + 6 + tick_h + 6 + (axes->x_label.empty() ? 0 : label_h + 10) + 4;
  g.left = g.y_ticks ? 10 + (axes->y_label.empty() ? 0 : label_h + 10) + g.yt.max_width + 6 + kTickLen
                     : strip_left(*axes);
  const int last_half = g.xt.s.empty() ? 0 : text_size(g.xt.s.back(), kTickScale).width / 2 + 4;
  g.right = std::max(16, last_half) + right_extra;
  return g;
}

std::vector<Geom> layout(int width, int rows, int cols, const std::vector<int>& row_top,
                         const std::vector<std::shared_ptr<const PanelSpec>>& specs) {
  std::vector<Geom> g(specs.size());
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const int i = r * cols + c;
      const int x0 = static_cast<int>(std::lround(static_cast<double>(width) * c / cols));
      const int x1 = static_cast<int>(std::lround(static_cast<double>(width) * (c + 1) / cols));
      const cv::Rect cell(x0, row_top[r], x1 - x0, row_top[r + 1] - row_top[r]);
      if (specs[i]) {
        g[i] = measure(*specs[i], cell);
      } else {
        g[i].cell = cell;
      }
    }
  }
  // Shared margins per grid column (left/right) and row (top/bottom).
  std::vector<int> left(cols, 0), right(cols, 0), top(rows, 0), bottom(rows, 0);
  for (int i = 0; i < rows * cols; ++i) {
    if (!g[i].used) continue;
    const int r = i / cols, c = i % cols;
    left[c] = std::max(left[c], g[i].left);
    right[c] = std::max(right[c], g[i].right);
    top[r] = std::max(top[r], g[i].top);
    bottom[r] = std::max(bottom[r], g[i].bottom);
  }
  for (int i = 0; i < rows * cols; ++i) {
    if (!g[i].used) continue;
    const int r = i / cols, c = i % cols;
    const cv::Rect& cell = g[i].cell;
    const int w = std::max(1, cell.width - left[c] - right[c]);
    const int h = std::max(1, cell.height - top[r] - bottom[r]);
    g[i].area = cv::Rect(cell.x + std::min(left[c], cell.width - 1), cell.y + std::min(top[r], cell.height - 1), w, h);
  }
  return g;
}

// ---------------------------------------------------------------- drawing primitives
cv::Point fixed(const cv::Point2d& p) {
  return {static_cast<int>(std::lround(p.x * (1 << kShift))),
          static_cast<int>(std::lround(p.y * (1 << kShift)))};
}

void aa_line(cv::Mat& img, const cv::Point2d& a, const cv::Point2d& b, const cv::Scalar& colour,
             int thickness) {
  cv::line(img, fixed(a), fixed(b), colour, thickness, cv::LINE_AA, kShift);
}

void aa_dot(cv::Mat& img, const cv::Point2d& c, double radius, const cv::Scalar& colour) {
  cv::circle(img, fixed(c), static_cast<int>(std::lround(radius * (1 << kShift))), colour,
             cv::FILLED, cv::LINE_AA, kShift);
}

// The part of segment a-b inside the box [x0, x1] x [y0, y1] (Liang-Barsky); false if none.
bool clip(cv::Point2d* a, cv::Point2d* b, double x0, double y0, double x1, double y1) {
  double t0 = 0, t1 = 1;
  const double dx = b->x - a->x, dy = b->y - a->y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a->x - x0, x1 - a->x, a->y - y0, y1 - a->y};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return false;
    } else {
      const double t = q[k] / p[k];
      if (p[k] < 0) {
        t0 = std::max(t0, t);
      } else {
        t1 = std::min(t1, t);
      }
    }
  }
  if (t0 > t1) return false;
  const cv::Point2d a0 = *a;
  *a = a0 + t0 * cv::Point2d(dx, dy);
  *b = a0 + t1 * cv::Point2d(dx, dy);
  return true;
}

struct ClipBox {
  double x0, y0, x1, y1;
  explicit ClipBox(const cv::Rect& r)
      : x0(r.x - 0.5), y0(r.y - 0.5), x1(r.x + r.width - 0.5), y1(r.y + r.height - 0.5) {}
  bool inside(const cv::Point2d& p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
};

// A dashed segment; `phase` carries the pattern position (pixels) from segment to segment.
void dashed_line(cv::Mat& img, cv::Point2d a, cv::Point2d b, const cv::Scalar& colour,
                 int thickness, double* phase) {
  const double on = 4.0 * thickness + 4, off = 3.0 * thickness + 2, period = on + off;
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  if (len <= 0) return;
  const cv::Point2d d = (b - a) * (1.0 / len);
  double s = 0;
  while (s < len) {
    const double in_period = std::fmod(*phase + s, period);
    if (in_period < on) {
      const double e = std::min(len, s + (on - in_period));
      aa_line(img, a + d * s, a + d * e, colour, thickness);
      s = e;
    } else {
      s += period - in_period;
    }
  }
  *phase = std::fmod(*phase + len, period);
}

// ---------------------------------------------------------------- axes
void draw_grid(cv::Mat& img, const Geom& g) {
  for (const double v : g.xt.v) {
    const int x = static_cast<int>(std::lround(map_x(g, v)));
    if (x > g.area.x && x < g.area.x + g.area.width - 1) {
      cv::line(img, {x, g.area.y}, {x, g.area.y + g.area.height - 1}, kGrid, 1);
    }
  }
  for (const double v : g.yt.v) {
    const int y = static_cast<int>(std::lround(map_y(g, v)));
    if (y > g.area.y && y < g.area.y + g.area.height - 1) {
      cv::line(img, {g.area.x, y}, {g.area.x + g.area.width - 1, y}, kGrid, 1);
    }
  }
}

void draw_frame(cv::Mat& img, const Geom& g, const Axes& axes) {
  const cv::Rect& a = g.area;
  const int tick_h = text_size("0", kTickScale).height;
  const int label_h = text_size("Ag", kLabelScale).height;
  cv::rectangle(img, {a.x - 1, a.y - 1}, {a.x + a.width, a.y + a.height}, kAxisColour, 1);
  const int base = a.y + a.height;  // first row under the area (the frame line)
  for (std::size_t i = 0; i < g.xt.v.size(); ++i) {
    const double x = map_x(g, g.xt.v[i]);
    if (x < a.x - 1 || x > a.x + a.width) continue;
    const int xi = static_cast<int>(std::lround(x));
    cv::line(img, {xi, base}, {xi, base + kTickLen}, kAxisColour, 1);
    put_text(img, g.xt.s[i], x, base + kTickLen + 5, 0.5, 0, kTickScale);
  }
  if (g.y_ticks) {
    for (std::size_t i = 0; i < g.yt.v.size(); ++i) {
      const double y = map_y(g, g.yt.v[i]);
      if (y < a.y - 1 || y > a.y + a.height) continue;
      const int yi = static_cast<int>(std::lround(y));
      cv::line(img, {a.x - 1 - kTickLen, yi}, {a.x - 1, yi}, kAxisColour, 1);
      put_text(img, g.yt.s[i], a.x - kTickLen - 5, y, 1, 0.5, kTickScale);
    }
  }
  const double cx = a.x + a.width / 2.0;
  if (!axes.x_label.empty()) {
    put_text(img, axes.x_label, cx, base + kTickLen + 6 + tick_h + 9, 0.5, 0, kLabelScale);
  }
  if (!axes.y_label.empty()) {
    if (g.y_ticks) {
      put_vertical_text(img, axes.y_label, a.x - kTickLen - 6 - g.yt.max_width - 8 - label_h / 2.0,
                        a.y + a.height / 2.0, kLabelScale);
    } else {
      put_text(img, axes.y_label, a.x - 8, a.y + a.height / 2.0, 1, 0.5, kLabelScale);
    }
  }
  if (!axes.title.empty()) {
    put_text(img, axes.title, cx, a.y - 10 - g.strip_legend_h, 0.5, 1, kTitleScale);
  }
}

// ---------------------------------------------------------------- panels
void draw_line_plot(cv::Mat& img, const Geom& g, const LineSpec& p) {
  draw_grid(img, g);
  const ClipBox box(g.area);
  for (std::size_t si = 0; si < p.series.size(); ++si) {
    const Series& s = p.series[si];
    const cv::Scalar colour = palette_colour(s.colour < 0 ? static_cast<int>(si) : s.colour);
    const int th = std::clamp(s.thickness, 1, 8);
    const std::size_t n = s.y.size();
    std::vector<cv::Point2d> pt(n);
    std::vector<char> ok(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const double x = series_x(s, i), y = s.y[i];
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      pt[i] = {map_x(g, x), map_y(g, y)};
      ok[i] = std::isfinite(pt[i].x) && std::isfinite(pt[i].y);
    }
    // Error bars with caps, under the line.
    if (!s.y_err.empty()) {
      const int eth = std::max(1, th - 1);
      const double cap = 4 + th;
      for (std::size_t i = 0; i < n; ++i) {
        if (!ok[i] || !std::isfinite(s.y_err[i])) continue;
        const double e = std::abs(s.y_err[i]);
        const cv::Point2d top(pt[i].x, map_y(g, s.y[i] + e)), bot(pt[i].x, map_y(g, s.y[i] - e));
        if (!std::isfinite(top.y) || !std::isfinite(bot.y)) continue;
        cv::Point2d a = top, b = bot;
        if (clip(&a, &b, box.x0, box.y0, box.x1, box.y1)) aa_line(img, a, b, colour, eth);
        for (const cv::Point2d& end : {top, bot}) {
          cv::Point2d l(end.x - cap, end.y), r(end.x + cap, end.y);
          if (box.inside(end) && clip(&l, &r, box.x0, box.y0, box.x1, box.y1)) {
            aa_line(img, l, r, colour, eth);
          }
        }
      }
    }
    if (s.line) {
      double phase = 0;
      for (std::size_t i = 0; i < n; ++i) {
        if (!ok[i]) continue;
        const bool prev = i > 0 && ok[i - 1], next = i + 1 < n && ok[i + 1];
        if (!prev && !next && !s.markers && box.inside(pt[i])) aa_dot(img, pt[i], th, colour);
        if (!next) {
          phase = 0;
          continue;
        }
        cv::Point2d a = pt[i], b = pt[i + 1];
        if (!clip(&a, &b, box.x0, box.y0, box.x1, box.y1)) continue;
        if (s.dashed) {
          dashed_line(img, a, b, colour, th, &phase);
        } else {
          aa_line(img, a, b, colour, th);
        }
      }
    }
    if (s.markers) {
      for (std::size_t i = 0; i < n; ++i) {
        if (ok[i] && box.inside(pt[i])) aa_dot(img, pt[i], th + 2, colour);
      }
    }
  }
  // Legend of the labelled series.
  std::vector<std::size_t> listed;
  for (std::size_t i = 0; i < p.series.size(); ++i) {
    if (!p.series[i].label.empty()) listed.push_back(i);
  }
  if (!p.axes.legend || listed.empty()) return;
  const int row_h = 18, sample_w = 26, pad = 8;
  int text_w = 0;
  for (const auto i : listed) text_w = std::max(text_w, text_size(p.series[i].label, kLegendScale).width);
  const int w = pad + sample_w + 6 + text_w + pad, h = 6 + static_cast<int>(listed.size()) * row_h + 2;
  auto box_at = [&](Corner c) {
    const bool right = c == Corner::top_right || c == Corner::bottom_right;
    const bool top = c == Corner::top_right || c == Corner::top_left;
    return cv::Rect(right ? g.area.x + g.area.width - 8 - w : g.area.x + 8,
                    top ? g.area.y + 8 : g.area.y + g.area.height - 8 - h, w, h);
  };
  Corner corner = p.axes.legend_corner;
  if (corner == Corner::automatic) {
    // The corner whose box covers the least of the data (points and lines sampled every 3 px).
    const Corner order[4] = {Corner::top_right, Corner::top_left, Corner::bottom_right, Corner::bottom_left};
    int best = -1;
    for (const Corner c : order) {
      const cv::Rect2d b(box_at(c));
      auto in = [&](const cv::Point2d& q) { return b.contains(q); };
      int hits = 0;
      for (const auto& s : p.series) {
        cv::Point2d prev;
        bool have_prev = false;
        for (std::size_t i = 0; i < s.y.size(); ++i) {
          const cv::Point2d q(map_x(g, series_x(s, i)), map_y(g, s.y[i]));
          if (!std::isfinite(q.x) || !std::isfinite(q.y)) {
            have_prev = false;
            continue;
          }
          hits += in(q);
          if (have_prev && s.line) {
            cv::Point2d a = prev, e = q;
            if (clip(&a, &e, b.x, b.y, b.x + b.width, b.y + b.height)) {
              hits += static_cast<int>(std::hypot(e.x - a.x, e.y - a.y) / 3.0) + 1;
            }
          }
          if (!s.y_err.empty() && std::isfinite(s.y_err[i])) {
            cv::Point2d a(q.x, map_y(g, s.y[i] + std::abs(s.y_err[i]))), e(q.x, map_y(g, s.y[i] - std::abs(s.y_err[i])));
            if (std::isfinite(a.y) && std::isfinite(e.y) && clip(&a, &e, b.x, b.y, b.x + b.width, b.y + b.height)) {
              hits += static_cast<int>(std::abs(e.y - a.y) / 3.0) + 1;
            }
          }
          prev = q;
          have_prev = true;
        }
      }
      if (best < 0 || hits < best) {
        best = hits;
        corner = c;
      }
    }
  }
  const cv::Rect lb = box_at(corner);
  const int bx = lb.x, by = lb.y;
  cv::rectangle(img, {bx, by}, {bx + w - 1, by + h - 1}, kWhite, cv::FILLED);
  cv::rectangle(img, {bx, by}, {bx + w - 1, by + h - 1}, kLegendBorder, 1);
  for (std::size_t k = 0; k < listed.size(); ++k) {
    const Series& s = p.series[listed[k]];
    const cv::Scalar colour = palette_colour(s.colour < 0 ? static_cast<int>(listed[k]) : s.colour);
    const int th = std::clamp(s.thickness, 1, 8);
    const double yc = by + 6 + static_cast<double>(k) * row_h + row_h / 2.0 - 1;
    const double x0 = bx + pad, x1 = x0 + sample_w, xm = 0.5 * (x0 + x1);
    if (s.line) {
      if (s.dashed) {
        aa_line(img, {x0, yc}, {x0 + 10, yc}, colour, th);
        aa_line(img, {x1 - 10, yc}, {x1, yc}, colour, th);
      } else {
        aa_line(img, {x0, yc}, {x1, yc}, colour, th);
      }
    }
    if (!s.y_err.empty()) {
      const int eth = std::max(1, th - 1);
      aa_line(img, {xm, yc - 6}, {xm, yc + 6}, colour, eth);
      aa_line(img, {xm - 4, yc - 6}, {xm + 4, yc - 6}, colour, eth);
      aa_line(img, {xm - 4, yc + 6}, {xm + 4, yc + 6}, colour, eth);
    }
    if (s.markers) aa_dot(img, {xm, yc}, th + 2, colour);
    put_text(img, s.label, x1 + 6, yc, 0, 0.5, kLegendScale);
  }
}

cv::Mat colour_lut(int colour_map) {
  cv::Mat ramp(1, 256, CV_8UC1);
  for (int i = 0; i < 256; ++i) ramp.at<uchar>(0, i) = static_cast<uchar>(i);
  cv::Mat lut;
  cv::applyColorMap(ramp, lut, colour_map);
  return lut;
}

int lut_index(double v, const Range& r) {
  return static_cast<int>(std::lround(std::clamp((v - r.lo) / r.span(), 0.0, 1.0) * 255.0));
}

void draw_heat_map(cv::Mat& img, const Geom& g, const HeatSpec& p) {
  const cv::Mat lut = colour_lut(p.colour_map);
  const cv::Rect& a = g.area;
  const auto rows = p.values.rows(), cols = p.values.cols();
  if (rows > 0 && cols > 0) {
    std::vector<int> col_of(a.width), row_of(a.height);
    for (int x = 0; x < a.width; ++x) {
      col_of[x] = std::min<int>(static_cast<int>(cols) - 1,
                                static_cast<int>((x + 0.5) / a.width * static_cast<double>(cols)));
    }
    for (int y = 0; y < a.height; ++y) {
      row_of[y] = std::min<int>(static_cast<int>(rows) - 1,
                                static_cast<int>((y + 0.5) / a.height * static_cast<double>(rows)));
    }
    for (int y = 0; y < a.height; ++y) {
      auto* out = img.ptr<cv::Vec3b>(a.y + y) + a.x;
      for (int x = 0; x < a.width; ++x) {
        const double v = p.values(row_of[y], col_of[x]);
        if (std::isfinite(v)) out[x] = lut.at<cv::Vec3b>(0, lut_index(v, g.cb));  // else: blank
      }
    }
  }
  // Colour bar with ticks, to the right of the plot area.
  const int bx = a.x + a.width + kBarGap;
  for (int y = 0; y < a.height; ++y) {
    const double v = g.cb.hi - (y + 0.5) / a.height * g.cb.span();
    const cv::Vec3b c = lut.at<cv::Vec3b>(0, lut_index(v, g.cb));
    cv::line(img, {bx, a.y + y}, {bx + kBarWidth - 1, a.y + y}, cv::Scalar(c[0], c[1], c[2]), 1);
  }
  cv::rectangle(img, {bx - 1, a.y - 1}, {bx + kBarWidth, a.y + a.height}, kAxisColour, 1);
  const int tx = bx + kBarWidth;
  for (std::size_t i = 0; i < g.cbt.v.size(); ++i) {
    const double y = a.y - 0.5 + (g.cb.hi - g.cbt.v[i]) / g.cb.span() * a.height;
    const int yi = static_cast<int>(std::lround(y));
    cv::line(img, {tx, yi}, {tx + kTickLen, yi}, kAxisColour, 1);
    put_text(img, g.cbt.s[i], tx + kTickLen + 3, y, 0, 0.5, kTickScale);
  }
  if (!p.colour_bar_label.empty()) {
    const int label_h = text_size("Ag", kLabelScale).height;
    put_vertical_text(img, p.colour_bar_label, tx + kTickLen + 3 + g.cbt.max_width + 8 + label_h / 2.0,
                      a.y + a.height / 2.0, kLabelScale);
  }
}

void draw_label_strip(cv::Mat& img, const Geom& g, const StripSpec& p) {
  const cv::Rect& a = g.area;
  for (std::size_t i = 0; i < p.labels.size(); ++i) {
    if (p.labels[i] < 0) continue;
    // Pixel columns whose centres fall in [lo, hi).
    const double e0 = map_x(g, p.lo[i]) + 0.5, e1 = map_x(g, p.hi[i]) + 0.5;  // pixel-edge coordinates
    if (!std::isfinite(e0) || !std::isfinite(e1)) continue;
    const double c0 = std::clamp(std::ceil(e0 - 0.5), static_cast<double>(a.x), static_cast<double>(a.x + a.width));
    const double c1 = std::clamp(std::ceil(e1 - 0.5), static_cast<double>(a.x), static_cast<double>(a.x + a.width));
    if (c1 <= c0) continue;
    cv::rectangle(img, {static_cast<int>(c0), a.y}, {static_cast<int>(c1) - 1, a.y + a.height - 1},
                  palette_colour(p.labels[i]), cv::FILLED);
  }
  // Legend entries were laid out from the panel's own left margin; start them at the plot area's
  // left edge instead when every entry still fits in the panel.
  int shift = a.x - (g.cell.x + g.left);
  for (const auto& e : g.strip_legend) {
    const int w = 17 + text_size(e.name, kLegendScale).width;
    if (e.offset.x + shift + w > g.cell.width - 10) shift = 0;
  }
  for (const auto& e : g.strip_legend) {
    const int x = g.cell.x + e.offset.x + shift;
    const int y = a.y - g.strip_legend_h + e.offset.y;
    cv::rectangle(img, {x, y + 2}, {x + 11, y + 13}, palette_colour(e.label), cv::FILLED);
    put_text(img, e.name, x + 17, y + 7.5, 0, 0.5, kLegendScale);
  }
}

}  // namespace

// ---------------------------------------------------------------- public
std::vector<std::pair<double, std::string>> axis_ticks(double lo, double hi, int target_count) {
  const Ticks t = nice_ticks(sane(lo, hi), target_count);
  std::vector<std::pair<double, std::string>> out;
  for (std::size_t i = 0; i < t.v.size(); ++i) out.emplace_back(t.v[i], t.s[i]);
  return out;
}

cv::Scalar palette_colour(int index) {
  // Okabe-Ito, BGR.
  static const cv::Scalar kPalette[kPaletteSize] = {
      {178, 114, 0},   {0, 94, 213},   {115, 158, 0}, {167, 121, 204},
      {0, 159, 230},   {233, 180, 86}, {66, 228, 240}, {0, 0, 0}};
  return kPalette[((index % kPaletteSize) + kPaletteSize) % kPaletteSize];
}

Figure::Figure(int width_px, int height_px, int rows, int cols)
    : Figure(width_px, height_px, std::vector<double>(std::max(rows, 0), 1.0), cols) {}

Figure::Figure(int width_px, int height_px, std::vector<double> row_weights, int cols)
    : width_(width_px), height_(height_px), rows_(static_cast<int>(row_weights.size())), cols_(cols) {
  if (width_px < 32 || height_px < 32 || width_px > 16384 || height_px > 16384) {
    throw std::invalid_argument("Figure: size must be 32..16384 pixels each way, got " +
                                std::to_string(width_px) + " x " + std::to_string(height_px));
  }
  if (rows_ < 1 || rows_ > 64 || cols < 1 || cols > 64) {
    throw std::invalid_argument("Figure: rows and cols must be 1..64, got " + std::to_string(rows_) +
                                " x " + std::to_string(cols));
  }
  double total = 0;
  for (const double w : row_weights) {
    if (!std::isfinite(w) || w <= 0) throw std::invalid_argument("Figure: row weights must be finite and > 0");
    total += w;
  }
  row_top_.push_back(0);
  double cum = 0;
  for (const double w : row_weights) {
    cum += w;
    row_top_.push_back(static_cast<int>(std::lround(height_px * cum / total)));
  }
  row_top_.back() = height_px;
  specs_.resize(static_cast<std::size_t>(rows_) * cols_);
}

void Figure::check_panel(int panel) const {
  if (panel < 0 || panel >= panels()) {
    throw std::invalid_argument("Figure: panel " + std::to_string(panel) + " out of range 0.." +
                                std::to_string(panels() - 1));
  }
}

void Figure::line_plot(int panel, const Axes& axes, const std::vector<Series>& series) {
  check_panel(panel);
  for (std::size_t i = 0; i < series.size(); ++i) {
    const Series& s = series[i];
    if (!s.x.empty() && s.x.size() != s.y.size()) {
      throw std::invalid_argument("line_plot: series " + std::to_string(i) + " has " +
                                  std::to_string(s.x.size()) + " x but " + std::to_string(s.y.size()) + " y");
    }
    if (!s.y_err.empty() && s.y_err.size() != s.y.size()) {
      throw std::invalid_argument("line_plot: series " + std::to_string(i) + " has " +
                                  std::to_string(s.y_err.size()) + " y_err but " +
                                  std::to_string(s.y.size()) + " y");
    }
  }
  specs_[panel] = std::make_shared<const detail::PanelSpec>(detail::PanelSpec{LineSpec{axes, series}});
}

void Figure::heat_map(int panel, const Axes& axes, const Eigen::MatrixXd& values,
                      std::optional<std::pair<double, double>> range,
                      const std::string& colour_bar_label, int colour_map) {
  check_panel(panel);
  if (colour_map < 0) colour_map = cv::COLORMAP_VIRIDIS;
  if (colour_map > cv::COLORMAP_DEEPGREEN) {
    throw std::invalid_argument("heat_map: colour_map must be a cv::ColormapTypes value, got " +
                                std::to_string(colour_map));
  }
  specs_[panel] = std::make_shared<const detail::PanelSpec>(
      detail::PanelSpec{HeatSpec{axes, values, range, colour_bar_label, colour_map}});
}

void Figure::label_strip(int panel, const Axes& axes, const std::vector<double>& t,
                         const std::vector<int>& labels, const std::vector<std::string>& label_names) {
  check_panel(panel);
  if (t.size() != labels.size()) {
    throw std::invalid_argument("label_strip: " + std::to_string(t.size()) + " times but " +
                                std::to_string(labels.size()) + " labels");
  }
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (std::isfinite(t[i])) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return t[a] < t[b]; });
  StripSpec s{axes, {}, {}, {}, label_names};
  const std::size_t n = order.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double tk = t[order[k]];
    const double before = k > 0 ? 0.5 * (tk - t[order[k - 1]]) : (n > 1 ? 0.5 * (t[order[1]] - tk) : 0.5);
    const double after = k + 1 < n ? 0.5 * (t[order[k + 1]] - tk) : (n > 1 ? 0.5 * (tk - t[order[k - 1]]) : 0.5);
    s.lo.push_back(tk - before);
    s.hi.push_back(tk + after);
    s.labels.push_back(labels[order[k]]);
  }
  specs_[panel] = std::make_shared<const detail::PanelSpec>(detail::PanelSpec{std::move(s)});
}

cv::Mat Figure::image() const {
  const std::vector<Geom> geoms = layout(width_, rows_, cols_, row_top_, specs_);
  cv::Mat img(height_, width_, CV_8UC3, kWhite);
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    if (!specs_[i]) continue;
    const Geom& g = geoms[i];
    const Axes* axes = nullptr;
    if (const auto* p = std::get_if<LineSpec>(&specs_[i]->v)) {
      draw_line_plot(img, g, *p);
      axes = &p->axes;
    } else if (const auto* p = std::get_if<HeatSpec>(&specs_[i]->v)) {
      draw_heat_map(img, g, *p);
      axes = &p->axes;
    } else if (const auto* p = std::get_if<StripSpec>(&specs_[i]->v)) {
      draw_label_strip(img, g, *p);
      axes = &p->axes;
    }
    draw_frame(img, g, *axes);
  }
  return img;
}

std::string Figure::png() const {
  std::vector<uchar> buf;
  cv::imencode(".png", image(), buf);
  return std::string(buf.begin(), buf.end());
}

void Figure::save(const std::filesystem::path& path) const { write_file_atomic(path, png()); }

cv::Rect Figure::plot_area(int panel) const {
  check_panel(panel);
  const std::vector<Geom> g = layout(width_, rows_, cols_, row_top_, specs_);
  return g[panel].used ? g[panel].area : cv::Rect();
}

cv::Point2d Figure::to_pixel(int panel, double x, double y) const {
  check_panel(panel);
  const std::vector<Geom> g = layout(width_, rows_, cols_, row_top_, specs_);
  if (!g[panel].used) return {NAN, NAN};
  return {map_x(g[panel], x), map_y(g[panel], y)};
}

}  // namespace tactus::io
