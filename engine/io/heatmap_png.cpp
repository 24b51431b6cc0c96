#include "engine/io/heatmap_png.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>

#include "algorithms/common/error.hpp"
#include "engine/io/atomic_file.hpp"

namespace tactus::io {

namespace {

cv::Vec3b colour(double v01) {
  cv::Mat one(1, 1, CV_8UC1, cv::Scalar(static_cast<int>(std::clamp(v01, 0.0, 1.0) * 255.0 + 0.5)));
  cv::Mat out;
  cv::applyColorMap(one, out, cv::COLORMAP_INFERNO);
  return out.at<cv::Vec3b>(0, 0);
}

// Half the cell size of a pad: grids from neighbouring centres; a taxel list (one row of
// arbitrary centres) from the closest pair of centres.
Eigen::Vector2d half_cell(const PadLayout& pad) {
  if (pad.rows > 1 || pad.cols <= 1) {
    return {0.5 * (pad.cols > 1 ? (pad.cell_centers_m(0, 1) - pad.cell_centers_m(0, 0)) : 0.02),
            0.5 * (pad.rows > 1 ? (pad.cell_centers_m(1, pad.cols) - pad.cell_centers_m(1, 0)) : 0.02)};
  }
  double d = 1e9;
  for (int i = 0; i < pad.cols; ++i) {
    for (int j = i + 1; j < pad.cols; ++j) {
      const Eigen::Vector2d v = (pad.cell_centers_m.col(i) - pad.cell_centers_m.col(j)).cwiseAbs();
      d = std::min(d, v.maxCoeff());
    }
  }
  return Eigen::Vector2d::Constant(0.5 * d);
}

}  // namespace

std::string heatmap_png(const TactileImage& image, const HeatmapStyle& style) {
  const auto& layout = *image.layout;
  double vmax = style.max_kpa;
  if (vmax <= 0) vmax = std::max(5.0, image.pressure_kpa.size() ? image.pressure_kpa.maxCoeff() : 0.0);
  const double vmin = style.min_value;
  const double span = vmax > vmin ? vmax - vmin : 1.0;
  // Common hand-plane window covering every pad's cells.
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  for (const auto& pad : layout.pads) {
    const Eigen::Vector2d half = half_cell(pad);
    const double hx = half.x(), hy = half.y();
    xmin = std::min(xmin, pad.cell_centers_m.row(0).minCoeff() - hx);
    xmax = std::max(xmax, pad.cell_centers_m.row(0).maxCoeff() + hx);
    ymin = std::min(ymin, pad.cell_centers_m.row(1).minCoeff() - hy);
    ymax = std::max(ymax, pad.cell_centers_m.row(1).maxCoeff() + hy);
  }
  const double ppm = style.pixels_per_cm * 100.0;
  const int margin = 30, top = style.title.empty() ? 34 : 58, bar = 70;
  const int pw = static_cast<int>((xmax - xmin) * ppm) + 1;
  const int ph = static_cast<int>((ymax - ymin) * ppm) + 1;
  const int npads = layout.pad_count();
  cv::Mat img(top + ph + margin, margin + npads * (pw + margin) + bar, CV_8UC3, cv::Scalar(255, 255, 255));
  if (!style.title.empty()) {
    cv::putText(img, style.title, {margin, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {0, 0, 0}, 1, cv::LINE_AA);
  }
  for (int p = 0; p < npads; ++p) {
    const auto& pad = layout.pads[p];
    const int ox = margin + p * (pw + margin);
    cv::rectangle(img, {ox - 1, top - 1}, {ox + pw, top + ph}, {200, 200, 200}, 1);
    char label[64];
    std::snprintf(label, sizeof label, "pad %d (%dx%d)", p, pad.rows, pad.cols);
    cv::putText(img, label, {ox, top - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
    const Eigen::Vector2d half = half_cell(pad);
    const double hx = half.x(), hy = half.y();
    for (int r = 0; r < pad.rows; ++r) {
      for (int c = 0; c < pad.cols; ++c) {
        const int k = r * pad.cols + c;
        const double v = image.pressure_kpa[layout.pad_offset(p) + k];
        const double cx = pad.cell_centers_m(0, k), cy = pad.cell_centers_m(1, k);
        const cv::Point a(ox + static_cast<int>((cx - hx - xmin) * ppm), top + static_cast<int>((cy - hy - ymin) * ppm));
        const cv::Point b(ox + static_cast<int>((cx + hx - xmin) * ppm) - 1, top + static_cast<int>((cy + hy - ymin) * ppm) - 1);
        const cv::Vec3b col = colour((v - vmin) / span);
        cv::rectangle(img, a, b, cv::Scalar(col[0], col[1], col[2]), cv::FILLED);
        cv::rectangle(img, a, b, {90, 90, 90}, 1);
        if (style.values && (b.x - a.x) > 28 && (v > 0 || vmin != 0.0)) {
          char txt[16];
          std::snprintf(txt, sizeof txt, style.value_format.c_str(), v);
          const cv::Scalar tc = (v - vmin) / span > 0.6 ? cv::Scalar(0, 0, 0) : cv::Scalar(255, 255, 255);
          cv::putText(img, txt, {a.x + 3, (a.y + b.y) / 2 + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.35, tc, 1, cv::LINE_AA);
        }
      }
    }
  }
  // Colour scale with kPa labels.
  const int bx = margin + npads * (pw + margin);
  for (int y = 0; y < ph; ++y) {
    const cv::Vec3b col = colour(1.0 - static_cast<double>(y) / std::max(1, ph - 1));
    cv::line(img, {bx, top + y}, {bx + 14, top + y}, cv::Scalar(col[0], col[1], col[2]));
  }
  for (int i = 0; i <= 4; ++i) {
    char txt[24];
    std::snprintf(txt, sizeof txt, style.value_format.c_str(), vmin + span * (1.0 - i / 4.0));
    cv::putText(img, txt, {bx + 18, top + 5 + i * (ph - 1) / 4}, cv::FONT_HERSHEY_SIMPLEX, 0.35, {0, 0, 0}, 1, cv::LINE_AA);
  }
  cv::putText(img, style.unit, {bx, top - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0}, 1, cv::LINE_AA);
  std::vector<unsigned char> png;
  cv::imencode(".png", img, png);
  return std::string(png.begin(), png.end());
}

void write_heatmap_png(const std::filesystem::path& path, const TactileImage& image, const HeatmapStyle& style) {
  write_file_atomic(path, heatmap_png(image, style));
}

}  // namespace tactus::io
