#pragma once
// Small line plots drawn with ImDrawList, for what ImGui 1.86's PlotLines cannot do: several
// series on one set of axes (desired vs sensed), and points with error bars (mean reward with its
// standard error per update).
#include <imgui.h>

#include <string>
#include <vector>

#include "app/tactile_monitor.hpp"

namespace tactus::app {

struct PlotSeries {
  const Series* series = nullptr;
  ImU32 color = IM_COL32(255, 255, 255, 255);
  bool dashed = false;
};

// Overlaid ring series (oldest left), sharing one y range that covers them all. Reserves `size`.
void plot_overlaid(const char* id, const std::vector<PlotSeries>& series, ImVec2 size);

struct ErrorBarPoint {
  double x = 0.0, y = 0.0, error = 0.0;
};

// Points joined by a line, each with a vertical bar of +- error and caps; axes labelled with the
// y range. Hovering a point shows its value. Reserves `size`.
void plot_error_bars(const char* id, const std::vector<ErrorBarPoint>& points, ImVec2 size, ImU32 color,
                     const char* y_format = "%.3g");

}  // namespace tactus::app
