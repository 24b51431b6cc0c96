#include "app/tactile_monitor.hpp"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tactus::app {

void Series::push(float v) {
  values_[static_cast<std::size_t>(head_)] = v;
  head_ = (head_ + 1) % capacity();
  count_ = std::min(count_ + 1, capacity());
}

float Series::latest() const {
  if (count_ == 0) return 0.0f;
  return values_[static_cast<std::size_t>((head_ + capacity() - 1) % capacity())];
}

float Series::min() const {
  if (count_ == 0) return 0.0f;
  return *std::min_element(values_.begin(), values_.begin() + count_);
}

float Series::max() const {
  if (count_ == 0) return 0.0f;
  return *std::max_element(values_.begin(), values_.begin() + count_);
}

TactileMonitor::TactileMonitor(SimSession& session, int history)
    : opening_mm(history),
      accel0_g(history),
      accel1_g(history),
      force_n(history),
      true_force_n(history),
      surface_contact_n(history),
      session_(session) {
  attach();
}

TactileMonitor::~TactileMonitor() { detach(); }

void TactileMonitor::attach() {
  sensor_ = &session_.sensor();
  generation_ = session_.generation();
  listener_ = sensor_->add_listener([this](const sensors::TactileFrame& f) { on_frame(f); });
  have_frame_ = false;
  first_kpa_.resize(0);
  peak_kpa_.clear();
  const auto& tp = sensor_->params();
  scale_floor_kpa_ = std::max(2.0, tp.readout == sensors::ReadoutKind::kPiezo ? 2.0 * tp.electronics.threshold_kpa : 0.0);
  for (Series* s : {&opening_mm, &accel0_g, &accel1_g, &force_n, &true_force_n, &surface_contact_n}) s->clear();
}

void TactileMonitor::detach() {
  if (sensor_ != nullptr && generation_ == session_.generation()) sensor_->remove_listener(listener_);
  sensor_ = nullptr;
}

void TactileMonitor::update() {
  if (generation_ != session_.generation()) {
    sensor_ = nullptr;  // destroyed with its world
    attach();
  }
}

double TactileMonitor::cell_area_m2(int pad) const {
  if (!have_frame_ || !frame_.pressure.layout || pad >= frame_.pressure.layout->pad_count()) return 4e-4;
  return cell_size_m(frame_.pressure.layout->pads[pad]).prod();
}

Eigen::Vector2d cell_size_m(const PadLayout& pl) {
  if (pl.rows > 1 || pl.cols <= 1) {
    return {pl.cols > 1 ? std::abs(pl.cell_centers_m(0, 1) - pl.cell_centers_m(0, 0)) : 0.02,
            pl.rows > 1 ? std::abs(pl.cell_centers_m(1, pl.cols) - pl.cell_centers_m(1, 0)) : 0.02};
  }
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < pl.cols; ++i) {
    for (int j = i + 1; j < pl.cols; ++j) d = std::min(d, (pl.cell_centers_m.col(i) - pl.cell_centers_m.col(j)).cwiseAbs().maxCoeff());
  }
  return Eigen::Vector2d::Constant(d);
}

double nice_scale_top(double v) {
  const double decade = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * decade >= v * (1.0 - 1e-12)) return m * decade;
  }
  return 10.0 * decade;
}

double TactileMonitor::auto_scale_kpa() const {
  return nice_scale_top(std::max(scale_floor_kpa_, static_cast<double>(peak_kpa_.max())));
}

double TactileMonitor::total_force_n(const sensors::TactileFrame& f) const {
  if (!f.pressure.layout) return 0.0;
  double total = 0.0;
  for (int p = 0; p < f.pressure.layout->pad_count(); ++p) {
    total += 1000.0 * cell_size_m(f.pressure.layout->pads[p]).prod() * f.pressure.pad(p).sum();  // kPa * m^2 * 1000 = N
  }
  return total;
}

void TactileMonitor::on_frame(const sensors::TactileFrame& f) {
  frame_ = f;
  have_frame_ = true;
  const double total = total_force_n(f);
  const double truth = f.normal_force_n[0] + f.normal_force_n[1];
  surface_contact_latest_ = surface_contact_force_n(session_.world());
  opening_mm.push(static_cast<float>(1000.0 * f.opening_m));
  accel0_g.push(static_cast<float>(f.accel_g[0].norm()));
  accel1_g.push(static_cast<float>(f.accel_g[1].norm()));
  force_n.push(static_cast<float>(total));
  true_force_n.push(static_cast<float>(truth));
  surface_contact_n.push(static_cast<float>(surface_contact_latest_));
  peak_kpa_.push(static_cast<float>(f.pressure.pressure_kpa.size() > 0 ? f.pressure.pressure_kpa.maxCoeff() : 0.0));

  ++totals_.frames;
  const auto& p = f.pressure.pressure_kpa;
  if (p.size() > 0 && p.maxCoeff() > 0.0) ++totals_.frames_with_pressure;
  if (f.pressure.layout) {
    for (int pad = 0; pad < std::min(2, f.pressure.layout->pad_count()); ++pad) {
      totals_.max_pressure_kpa[pad] = std::max(totals_.max_pressure_kpa[pad], f.pressure.pad(pad).maxCoeff());
    }
  }
  if (first_kpa_.size() != p.size()) first_kpa_ = p;
  if (p.size() > 0) {
    totals_.max_pressure_change_kpa = std::max(totals_.max_pressure_change_kpa, (p - first_kpa_).cwiseAbs().maxCoeff());
  }
  totals_.max_total_force_n = std::max(totals_.max_total_force_n, total);
  totals_.max_true_force_n = std::max(totals_.max_true_force_n, truth);
  totals_.max_surface_contact_n = std::max(totals_.max_surface_contact_n, surface_contact_latest_);
}

double surface_contact_force_n(const world::World& world) {
  // Which Bullet objects are surfaces, and which are the gripper or a tool near the hand.
  const btCollisionObject* surfaces[8] = {};
  int n_surfaces = 0;
  const btCollisionObject* movers[16] = {};
  int n_movers = 0;
  const Eigen::Vector3d hand = world.gripper().hand_pose().translation();
  for (const auto& b : world.bodies()) {
    if (b->kind == world::BodyKind::kStatic) {  // scenery; kinematic pushers are neither surface nor hand
      if (!b->body->isKinematicObject() && b->name != "floor" && n_surfaces < 8) surfaces[n_surfaces++] = b->body.get();
    } else if (b->kind == world::BodyKind::kObject && (b->frame_pose().translation() - hand).norm() > 0.15) {
      continue;  // a tool lying elsewhere is not the hand's contact
    } else if (n_movers < 16) {
      movers[n_movers++] = b->body.get();
    }
  }
  auto in = [](const btCollisionObject* o, const btCollisionObject* const* set, int n) {
    return std::find(set, set + n, o) != set + n;
  };
  auto& dyn = const_cast<world::World&>(world).dynamics();
  btDispatcher* d = dyn.getDispatcher();
  double total = 0.0;
  for (int i = 0; i < d->getNumManifolds(); ++i) {
    const btPersistentManifold* m = d->getManifoldByIndexInternal(i);
    const bool a_surface = in(m->getBody0(), surfaces, n_surfaces), b_surface = in(m->getBody1(), surfaces, n_surfaces);
    const bool a_mover = in(m->getBody0(), movers, n_movers), b_mover = in(m->getBody1(), movers, n_movers);
    if (!((a_surface && b_mover) || (b_surface && a_mover))) continue;
    for (int k = 0; k < m->getNumContacts(); ++k) total += m->getContactPoint(k).getAppliedImpulse();
  }
  return total / world.dt();
}

HeatmapLayout::HeatmapLayout(const SensorLayout& layout, double width_px, double height_px)
    : layout_(layout), width_(width_px), height_(height_px) {
  double x_max = -std::numeric_limits<double>::infinity(), y_max = x_max;
  x_min_ = y_min_ = std::numeric_limits<double>::infinity();
  for (const auto& pl : layout.pads) {
    const Eigen::Vector2d pitch = cell_size_m(pl);
    pitch_.push_back(pitch);
    for (int k = 0; k < pl.cells(); ++k) {
      x_min_ = std::min(x_min_, pl.cell_centers_m(0, k) - 0.5 * pitch.x());
      x_max = std::max(x_max, pl.cell_centers_m(0, k) + 0.5 * pitch.x());
      y_min_ = std::min(y_min_, pl.cell_centers_m(1, k) - 0.5 * pitch.y());
      y_max = std::max(y_max, pl.cell_centers_m(1, k) + 0.5 * pitch.y());
    }
  }
  const double w = std::max(1e-6, x_max - x_min_), h = std::max(1e-6, y_max - y_min_);
  scale_ = std::min(width_px / w, height_px / h);
  offset_x_ = 0.5 * (width_px - scale_ * w);
  offset_y_ = 0.5 * (height_px - scale_ * h);
}

CellRect HeatmapLayout::cell(int pad, int index) const {
  const PadLayout& pl = layout_.pads[pad];
  const Eigen::Vector2d c = pl.cell_centers_m.col(index);
  const Eigen::Vector2d& pitch = pitch_[pad];
  const double x0 = offset_x_ + scale_ * (c.x() - 0.5 * pitch.x() - x_min_);
  const double y0 = offset_y_ + scale_ * (c.y() - 0.5 * pitch.y() - y_min_);
  return {x0, y0, x0 + scale_ * pitch.x(), y0 + scale_ * pitch.y()};
}

Eigen::Vector2d HeatmapLayout::canvas_point(const Eigen::Vector2d& hand_m) const {
  return {offset_x_ + scale_ * (hand_m.x() - x_min_), offset_y_ + scale_ * (hand_m.y() - y_min_)};
}

CellRect HeatmapLayout::pad_outline(int pad) const {
  CellRect r{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
             -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (int k = 0; k < layout_.pads[pad].cells(); ++k) {
    const CellRect c = cell(pad, k);
    r = {std::min(r.x0, c.x0), std::min(r.y0, c.y0), std::max(r.x1, c.x1), std::max(r.y1, c.y1)};
  }
  return r;
}

std::optional<int> HeatmapLayout::cell_at(int pad, double x, double y) const {
  for (int k = 0; k < layout_.pads[pad].cells(); ++k) {
    const CellRect c = cell(pad, k);
    if (x >= c.x0 && x < c.x1 && y >= c.y0 && y < c.y1) return k;
  }
  return std::nullopt;
}

}  // namespace tactus::app
