#include "app/panels/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace tactus::app {

namespace {

struct Range {
  float lo = std::numeric_limits<float>::infinity();
  float hi = -std::numeric_limits<float>::infinity();
  void add(float v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  void finish() {
    if (!(lo <= hi)) lo = 0.0f, hi = 1.0f;
    if (hi - lo < 1e-6f) lo -= 0.5f, hi += 0.5f;
    const float pad = 0.05f * (hi - lo);
    lo -= pad, hi += pad;
  }
};

void frame(ImDrawList* dl, ImVec2 o, ImVec2 size) {
  dl->AddRectFilled(o, ImVec2(o.x + size.x, o.y + size.y), ImGui::GetColorU32(ImGuiCol_FrameBg));
}

}  // namespace

void plot_overlaid(const char* id, const std::vector<PlotSeries>& series, ImVec2 size) {
  const ImVec2 o = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton(id, size);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  frame(dl, o, size);
  Range r;
  int capacity = 1;
  for (const auto& s : series) {
    capacity = std::max(capacity, s.series->capacity());
    for (int i = 0; i < s.series->size(); ++i) r.add(s.series->data()[i]);
  }
  r.finish();
  auto y_px = [&](float v) { return o.y + size.y - (v - r.lo) / (r.hi - r.lo) * size.y; };
  if (r.lo < 0.0f && r.hi > 0.0f) {  // the zero line
    dl->AddLine(ImVec2(o.x, y_px(0.0f)), ImVec2(o.x + size.x, y_px(0.0f)), IM_COL32(120, 120, 120, 120));
  }
  const float dx = size.x / static_cast<float>(std::max(1, capacity - 1));
  for (const auto& s : series) {
    const Series& v = *s.series;
    const int n = v.size();
    for (int i = 1; i < n; ++i) {
      if (s.dashed && (i / 3) % 2 == 1) continue;
      const float a = v.data()[(v.offset() + i - 1) % v.capacity()];
      const float b = v.data()[(v.offset() + i) % v.capacity()];
      dl->AddLine(ImVec2(o.x + dx * static_cast<float>(i - 1), y_px(a)), ImVec2(o.x + dx * static_cast<float>(i), y_px(b)), s.color,
                  1.5f);
    }
  }
  char label[64];
  std::snprintf(label, sizeof label, "%.2f", static_cast<double>(r.hi));
  dl->AddText(ImVec2(o.x + 2, o.y), IM_COL32(200, 200, 200, 200), label);
  std::snprintf(label, sizeof label, "%.2f", static_cast<double>(r.lo));
  dl->AddText(ImVec2(o.x + 2, o.y + size.y - ImGui::GetTextLineHeight()), IM_COL32(200, 200, 200, 200), label);
}

void plot_error_bars(const char* id, const std::vector<ErrorBarPoint>& points, ImVec2 size, ImU32 color, const char* y_format) {
  const ImVec2 o = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton(id, size);
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  frame(dl, o, size);
  if (points.empty()) return;
  Range ry;
  double x_lo = points.front().x, x_hi = points.front().x;
  for (const auto& p : points) {
    ry.add(static_cast<float>(p.y - p.error));
    ry.add(static_cast<float>(p.y + p.error));
    x_lo = std::min(x_lo, p.x);
    x_hi = std::max(x_hi, p.x);
  }
  ry.finish();
  if (x_hi - x_lo < 1.0) x_hi = x_lo + 1.0;
  const float margin = 10.0f;
  auto px = [&](double x) { return o.x + margin + static_cast<float>((x - x_lo) / (x_hi - x_lo)) * (size.x - 2 * margin); };
  auto py = [&](double y) { return o.y + size.y - (static_cast<float>(y) - ry.lo) / (ry.hi - ry.lo) * size.y; };
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    const float x = px(p.x);
    if (i > 0) dl->AddLine(ImVec2(px(points[i - 1].x), py(points[i - 1].y)), ImVec2(x, py(p.y)), color, 1.5f);
    if (p.error > 0) {  // the standard-error bar with caps
      const float top = py(p.y + p.error), bottom = py(p.y - p.error);
      dl->AddLine(ImVec2(x, top), ImVec2(x, bottom), color);
      dl->AddLine(ImVec2(x - 4, top), ImVec2(x + 4, top), color);
      dl->AddLine(ImVec2(x - 4, bottom), ImVec2(x + 4, bottom), color);
    }
    dl->AddCircleFilled(ImVec2(x, py(p.y)), 3.0f, color);
  }
  char label[64];
  std::snprintf(label, sizeof label, y_format, static_cast<double>(ry.hi));
  dl->AddText(ImVec2(o.x + 2, o.y), IM_COL32(200, 200, 200, 200), label);
  std::snprintf(label, sizeof label, y_format, static_cast<double>(ry.lo));
  dl->AddText(ImVec2(o.x + 2, o.y + size.y - ImGui::GetTextLineHeight()), IM_COL32(200, 200, 200, 200), label);
  if (hovered) {
    const float mx = ImGui::GetIO().MousePos.x;
    const auto nearest = std::min_element(points.begin(), points.end(), [&](const auto& a, const auto& b) {
      return std::abs(px(a.x) - mx) < std::abs(px(b.x) - mx);
    });
    ImGui::SetTooltip("update %.0f: %.4g +- %.2g", nearest->x, nearest->y, nearest->error);
  }
}

}  // namespace tactus::app
