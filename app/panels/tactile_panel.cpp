// The live tactile view: both pads as heat maps in kPa (cells drawn at their hand-plane centres,
// so the half-cell shift between the pads shows), a colour scale, a tooltip per cell, and the
// jaw opening, accelerations and normal force as numbers and scrolling plots.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include <cmath>

#include "app/panels/panel.hpp"
#include "app/panels/plot.hpp"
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
    const sensors::TactileFrame* f = s.shown_frame();
    if (const Replay* r = s.recording().replay()) {
      ImGui::TextColored(ImVec4(0.5f, 0.8f, 1.0f, 1.0f), "replay: %s  %.2f / %.2f s",
                         s.recording().demos()[static_cast<std::size_t>(r->demo)].path.filename().string().c_str(), r->t_s,
                         r->duration_s());
    }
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
      draw_shear(*f, layout, geo, pad, o, dl);
      // The other pad's outline, to show the half-cell shift.
      for (int other = 0; other < pads; ++other) {
        if (other == pad) continue;
        const CellRect r = geo.pad_outline(other);
        dl->AddRect(ImVec2(o.x + float(r.x0), o.y + float(r.y0)), ImVec2(o.x + float(r.x1), o.y + float(r.y1)),
                    IM_COL32(255, 255, 255, 110), 0.0f, 0, 1.0f);
      }
      draw_poses(s, geo, o, dl);
      if (ImGui::IsItemHovered()) {
        const ImVec2 mp = ImGui::GetIO().MousePos;
        if (const auto cell = geo.cell_at(pad, mp.x - o.x, mp.y - o.y)) {
          const PadLayout& pl = layout.pads[pad];
          const int idx = layout.pad_offset(pad) + *cell;
          ImGui::BeginTooltip();
          ImGui::Text("pad %d, row %d, column %d", pad, *cell / pl.cols, *cell % pl.cols);
          ImGui::Text("%.2f kPa", f->pressure.pressure_kpa[idx]);
          if (f->adc.size() > idx) ImGui::Text("ADC %d counts", f->adc[idx]);
          if (f->shear_n.cols() > idx) ImGui::Text("shear x %+.3f N, y %+.3f N", f->shear_n(0, idx), f->shear_n(1, idx));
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
    if (f->shear_n.cols() > 0) {
      ImGui::Text("shear (arrows) pad 0 %+.2f %+.2f N, pad 1 %+.2f %+.2f N", f->friction_force_n[0].x(), f->friction_force_n[0].y(),
                  f->friction_force_n[1].x(), f->friction_force_n[1].y());
    }
    ImGui::Text("accel jaw 0  %+.2f %+.2f %+.2f g", f->accel_g[0].x(), f->accel_g[0].y(), f->accel_g[0].z());
    ImGui::Text("accel jaw 1  %+.2f %+.2f %+.2f g", f->accel_g[1].x(), f->accel_g[1].y(), f->accel_g[1].z());
    ImGui::Text("tool/gripper on the surface %.1f N", m.latest_surface_contact_n());

    draw_skill_run(s, avail);

    const float ph = 38.0f;
    plot("opening", m.opening_mm, "%.1f mm", ph, avail);
    plot("|accel| jaw 0", m.accel0_g, "%.2f g", ph, avail);
    plot("|accel| jaw 1", m.accel1_g, "%.2f g", ph, avail);
    plot("normal force", m.force_n, "%.1f N", ph, avail);
    plot("surface contact", m.surface_contact_n, "%.1f N", ph, avail);
  }

 private:
  // Shear channels as arrows from the cell centres (hand-plane x right, y down, as the maps); the
  // largest arrow of the frame is 0.9 of a cell, the pad's friction force is printed below.
  static void draw_shear(const sensors::TactileFrame& f, const SensorLayout& layout, const HeatmapLayout& geo, int pad,
                         ImVec2 o, ImDrawList* dl) {
    if (f.shear_n.cols() != layout.total_cells()) return;
    const int off = layout.pad_offset(pad);
    const int n = layout.pads[pad].cells();
    const double biggest = f.shear_n.middleCols(off, n).colwise().norm().maxCoeff();
    if (biggest <= 1e-9) return;
    const CellRect c0 = geo.cell(pad, 0);
    const double cell_px = std::min(c0.x1 - c0.x0, c0.y1 - c0.y0);
    const double px_per_n = 0.9 * cell_px / biggest;
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d v = f.shear_n.col(off + k) * px_per_n;
      if (v.norm() < 2.0) continue;
      const CellRect r = geo.cell(pad, k);
      const ImVec2 a(o.x + float(0.5 * (r.x0 + r.x1)), o.y + float(0.5 * (r.y0 + r.y1)));
      const ImVec2 b(a.x + float(v.x()), a.y + float(v.y()));
      const ImU32 col = IM_COL32(90, 220, 255, 230);
      dl->AddLine(a, b, col, 1.5f);
      const Eigen::Vector2d u = v.normalized() * std::min(6.0, 0.4 * v.norm());
      const Eigen::Vector2d side(-u.y() * 0.6, u.x() * 0.6);
      dl->AddTriangleFilled(b, ImVec2(b.x - float(u.x() + side.x()), b.y - float(u.y() + side.y())),
                            ImVec2(b.x - float(u.x() - side.x()), b.y - float(u.y() - side.y())), col);
    }
  }

  // The localization panel's grasp: truth, estimate and second mode as the object's frame (a dot
  // at its origin, a line along its x axis: the handle direction) over both maps.
  static void draw_poses(Studio& s, const HeatmapLayout& geo, ImVec2 o, ImDrawList* dl) {
    const auto& shown = s.localization().shown();
    if (!shown || !s.view().show_localization) return;
    // Keep the marks on this pad's map (a far mode would cross into the other map).
    dl->PushClipRect(o, ImVec2(o.x + float(geo.width()), o.y + float(geo.height())), true);
    auto pose_marker = [&](double x_m, double y_m, double theta_rad, ImU32 color, float radius) {
      const Eigen::Vector2d c = geo.canvas_point({x_m, y_m});
      const Eigen::Vector2d tip = geo.canvas_point({x_m + 0.04 * std::cos(theta_rad), y_m + 0.04 * std::sin(theta_rad)});
      const ImVec2 a(o.x + float(c.x()), o.y + float(c.y())), b(o.x + float(tip.x()), o.y + float(tip.y()));
      dl->AddLine(a, b, color, 2.0f);
      dl->AddCircle(a, radius, color, 16, 2.0f);
    };
    const auto& t = shown->truth;
    pose_marker(0.01 * t.x_cm, 0.01 * t.y_cm, t.angle_deg * 3.14159265358979 / 180.0, IM_COL32(80, 255, 80, 255), 6.0f);
    // Each mode's 1-sigma position ellipse and its angle spread (the handle direction -+ one sd).
    for (std::size_t k = 0; k < shown->ellipses.size(); ++k) {
      const ModeEllipse& el = shown->ellipses[k];
      const ImU32 color = k == 0 ? IM_COL32(255, 60, 200, 200) : IM_COL32(255, 170, 60, 170);
      std::vector<ImVec2> pts;
      for (const auto& q : el.outline_m) {
        const Eigen::Vector2d c = geo.canvas_point(q);
        pts.push_back(ImVec2(o.x + float(c.x()), o.y + float(c.y())));
      }
      if (pts.size() > 2) dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), color, ImDrawFlags_Closed, 1.5f);
      const Eigen::Vector2d c0 = geo.canvas_point(el.center_m);
      for (double side : {-1.0, 1.0}) {
        const double a = el.angle_rad + side * el.angle_spread_rad;
        const Eigen::Vector2d tip = geo.canvas_point(el.center_m + 0.03 * Eigen::Vector2d(std::cos(a), std::sin(a)));
        dl->AddLine(ImVec2(o.x + float(c0.x()), o.y + float(c0.y())), ImVec2(o.x + float(tip.x()), o.y + float(tip.y())), color, 1.0f);
      }
    }
    if (shown->estimate && shown->estimate->valid) {
      const auto& modes = shown->estimate->modes;
      if (modes.size() > 1) pose_marker(modes[1].pose.x, modes[1].pose.y, modes[1].pose.theta, IM_COL32(255, 170, 60, 220), 4.0f);
      pose_marker(shown->estimate->pose.x, shown->estimate->pose.y, shown->estimate->pose.theta, IM_COL32(255, 60, 200, 255), 5.0f);
    }
    dl->PopClipRect();
  }

  // During (and after) a skill run: each component's desired (dashed) and sensed trajectory.
  static void draw_skill_run(Studio& s, float width) {
    const SkillRunController& run = s.skill_run();
    if (run.components() == 0) return;
    ImGui::Separator();
    if (run.running()) {
      ImGui::Text("skill run '%s': %.0f %%", run.label().c_str(), 100.0 * run.progress());
    } else {
      ImGui::Text("last skill run '%s'", run.label().c_str());
    }
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.55f, 0.8f, 1.0f, 1.0f), "sensed");
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "- - desired");
    for (int c = 0; c < run.components(); ++c) {
      ImGui::Text("component %d (normalized)", c + 1);
      ImGui::PushID(c);
      plot_overlaid("##run", {{&run.sensed()[static_cast<std::size_t>(c)], IM_COL32(140, 205, 255, 255), false},
                              {&run.desired()[static_cast<std::size_t>(c)], IM_COL32(255, 190, 80, 255), true}},
                    ImVec2(width, 48.0f));
      ImGui::PopID();
    }
  }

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
