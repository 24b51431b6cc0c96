#pragma once
// Heat maps of both pads side by side as a PNG (OpenCV colour map, labelled, with a kPa scale).
// Each pad is drawn at its cells' hand-plane positions on a common axis, so the half-cell shift
// between the pads shows.
#include <filesystem>
#include <string>

#include "algorithms/tactile/tactile_image.hpp"

namespace tactus::io {

struct HeatmapStyle {
  double max_kpa = 0.0;      // colour scale top; 0 = the image's maximum (at least 5 kPa)
  int pixels_per_cm = 24;
  bool values = true;        // print each cell's value
  std::string title;
  // For maps that are not pressures (e.g. the per-taxel gains of `sensor fit --report`).
  std::string unit = "kPa";
  double min_value = 0.0;            // colour scale bottom
  std::string value_format = "%.0f"; // printf format of the cell values and scale labels
};

// Encodes the heat maps (PNG bytes).
std::string heatmap_png(const TactileImage& image, const HeatmapStyle& style = {});
// Writes them atomically; throws InputError naming the path when it cannot.
void write_heatmap_png(const std::filesystem::path& path, const TactileImage& image, const HeatmapStyle& style = {});

}  // namespace tactus::io
