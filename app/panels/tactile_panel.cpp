// The live tactile view: both pads as heat maps in kPa (cells drawn at their hand-plane centres,
// so the half-cell shift between the pads shows), a colour scale, a tooltip per cell, and the
// jaw opening, accelerations and normal force as numbers and scrolling plots.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "app/panels/panel.hpp"
#include "app/studio.hpp"
#include "app/tactile_monitor.hpp"
#include "engine/render/colormap.hpp"

namespace tactus::app {

namespace {

ImU32 to_imgui(const Eigen::Vector3f& c, float alpha = 1.0f) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c.x(), c.y(), c.z(), alpha));
}

class TactilePanel final : public Panel {
 public:
  const char* title() const override { return "Tactile arrays"; }

  void draw(PanelContext& ctx) override {
    Studio& s = ctx.studio;
    TactileMonitor& m = s.monitor();
    const sensors::TactileFrame* f = m.latest();
    if (f == nullptr || !f->pressure.layout) {
      ImGui::TextDisabled("waiting for the first tactile frame (the simulation is paused?)");
      return;
    }
    const SensorLayout& layout = *f->pressure.layout;
    const double scale = s.scale_max_kpa();
    const float avail = ImGui::GetContentRegionAvail().x;
    const int pads = std::min(2, layout.pad_count());
    const float gap = ImGui::GetStyle().ItemSpacing.x;
    const float cw = (avail - gap * (pads - 1)) / static_cast<float>(pads);
    const float ch = cw * 16.0f / 17.0f;
    const HeatmapLayout geo(layout, cw, ch);

    for (int pad = 0; pad < pads; ++pad) {
      if (pad > 0) ImGui::SameLine();
      ImGui::BeginGroup();
      ImGui::Text("pad %d  max %.1f kPa", pad, f->pressure.pad(pad).maxCoeff());
      const ImVec2 o = ImGui::GetCursorScreenPos();
      ImGui::PushID(pad);
      ImGui::InvisibleButton("heatmap", ImVec2(cw, ch));
      ImGui::PopID();
      ImDrawList* dl = ImGui::GetWindowDrawList();
      dl->AddRectFilled(o, ImVec2(o.x + cw, o.y + ch), IM_COL32(30, 32, 38, 255));
      for (int k = 0; k < layout.pads[pad].cells(); ++k) {
        const CellRect r = geo.cell(pad, k);
        const double kpa = f->pressure.pressure_kpa[layout.pad_offset(pad) + k];
        dl->AddRectFilled(ImVec2(o.x + float(r.x0) + 0.5f, o.y + float(r.y0) + 0.5f),
                          ImVec2(o.x + float(r.x1) - 0.5f, o.y + float(r.y1) - 0.5f),
                          to_imgui(render::colormap(kpa, scale)));
      }
      // The other pad's outline, to show the half-cell shift.
      for (int other = 0; other < pads; ++other) {
        if (other == pad) continue;
        const CellRect r = geo.pad_outline(other);
        dl->AddRect(ImVec2(o.x + float(r.x0), o.y + float(r.y0)), ImVec2(o.x + float(r.x1), o.y + float(r.y1)),
                    IM_COL32(255, 255, 255, 110), 0.0f, 0, 1.0f);
      }
      if (ImGui::IsItemHovered()) {
        const ImVec2 mp = ImGui::GetIO().MousePos;
        if (const auto cell = geo.cell_at(pad, mp.x - o.x, mp.y - o.y)) {
          const PadLayout& pl = layout.pads[pad];
          const int idx = layout.pad_offset(pad) + *cell;
          ImGui::BeginTooltip();
          ImGui::Text("pad %d, row %d, column %d", pad, *cell / pl.cols, *cell % pl.cols);
          ImGui::Text("%.2f kPa", f->pressure.pressure_kpa[idx]);
          if (f->adc.size() > idx) ImGui::Text("ADC %d counts", f->adc[idx]);
          ImGui::Text("cell centre x %.0f mm, y %.0f mm (hand plane)", 1000.0 * pl.cell_centers_m(0, *cell),
                      1000.0 * pl.cell_centers_m(1, *cell));
          ImGui::EndTooltip();
        }
      }
      ImGui::EndGroup();
    }
    ImGui::TextDisabled("seen from behind pad 0; x right, fingertips down");

    // Colour scale.
    {
      const ImVec2 o = ImGui::GetCursorScreenPos();
      const float bw = avail, bh = 10.0f;
      ImDrawList* dl = ImGui::GetWindowDrawList();
      const int n = 32;
      for (int i = 0; i < n; ++i) {
        const float x0 = o.x + bw * i / n, x1 = o.x + bw * (i + 1) / n;
        dl->AddRectFilled(ImVec2(x0, o.y), ImVec2(x1, o.y + bh), to_imgui(render::colormap((i + 0.5) / n, 1.0)));
      }
      ImGui::Dummy(ImVec2(bw, bh));
      ImGui::Text("0 kPa");
      ImGui::SameLine(avail - 70.0f);
      ImGui::Text("%.0f kPa", scale);
      ViewSettings& v = s.view();
      ImGui::Checkbox("auto", &v.auto_scale);
      ImGui::SameLine();
      float top = static_cast<float>(v.tint_max_kpa);
      ImGui::SetNextItemWidth(avail - 140.0f);
      ImGui::BeginDisabled(v.auto_scale);
      if (ImGui::SliderFloat("scale top", &top, 5.0f, 100.0f, "%.0f kPa")) v.tint_max_kpa = top;
      ImGui::EndDisabled();
    }

    ImGui::Separator();
    const double total = m.total_force_n(*f);
    ImGui::Text("t %.2f s   opening %.1f mm", f->t, 1000.0 * f->opening_m);
    ImGui::Text("normal force %.2f N sensed (truth %.2f + %.2f N)", total, f->normal_force_n[0], f->normal_force_n[1]);
    ImGui::Text("accel jaw 0  %+.2f %+.2f %+.2f g", f->accel_g[0].x(), f->accel_g[0].y(), f->accel_g[0].z());
    ImGui::Text("accel jaw 1  %+.2f %+.2f %+.2f g", f->accel_g[1].x(), f->accel_g[1].y(), f->accel_g[1].z());
    ImGui::Text("tool/gripper on the surface %.1f N", m.latest_surface_contact_n());

    const float ph = 38.0f;
    plot("opening", m.opening_mm, "%.1f mm", ph, avail);
    plot("|accel| jaw 0", m.accel0_g, "%.2f g", ph, avail);
    plot("|accel| jaw 1", m.accel1_g, "%.2f g", ph, avail);
    plot("normal force", m.force_n, "%.1f N", ph, avail);
    plot("surface contact", m.surface_contact_n, "%.1f N", ph, avail);
  }

 private:
  static void plot(const char* label, const Series& series, const char* fmt, float height, float width) {
    char overlay[64];
    char value[32];
    std::snprintf(value, sizeof value, fmt, static_cast<double>(series.latest()));
    std::snprintf(overlay, sizeof overlay, "%s  %s", label, value);
    float lo = series.min(), hi = series.max();
    if (hi - lo < 1e-3f) {
      lo -= 0.5f;
      hi += 0.5f;
    }
    ImGui::PushID(label);
    ImGui::PlotLines("##plot", series.data(), series.size(), series.offset(), overlay, lo, hi, ImVec2(width, height));
    ImGui::PopID();
  }
};

}  // namespace

std::unique_ptr<Panel> make_tactile_panel() { return std::make_unique<TactilePanel>(); }

}  // namespace tactus::app
