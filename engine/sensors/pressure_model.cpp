#include "engine/sensors/pressure_model.hpp"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>

#include "engine/world/bullet_util.hpp"

namespace tactus::sensors {

namespace {

std::vector<double> gaussian_kernel(double sigma_samples) {
  if (sigma_samples <= 1e-9) return {1.0};
  const int radius = static_cast<int>(std::ceil(3.0 * sigma_samples));
  std::vector<double> k(static_cast<std::size_t>(2 * radius + 1));
  double sum = 0;
  for (int i = -radius; i <= radius; ++i) {
    k[static_cast<std::size_t>(i + radius)] = std::exp(-0.5 * (i * i) / (sigma_samples * sigma_samples));
    sum += k[static_cast<std::size_t>(i + radius)];
  }
  for (auto& v : k) v /= sum;
  return k;
}

// A contact point closer than this counts as touching for the purposes of the ray casts.
constexpr double kTouchDistance = 0.0005;

}  // namespace

PressureModel::PressureModel(const world::World& world, const TactileSensorParams& params) : params_(params) {
  const auto& gp = world.gripper().params();
  foam_m_ = gp.foam_thickness_m;
  pad_half_size_m_ = Eigen::Vector2d(0.5 * gp.pad_size_x_m, 0.5 * gp.pad_size_y_m);
  layout_ = make_layout(params_, gp.pad_shift_m);
  for (int p = 0; p < 2; ++p) {
    const PadGrid& g = params_.pads[p];
    PadState& st = pads_[p];
    st.rows = g.layout_rows();
    st.cols = g.layout_cols();
    st.border = params_.border_cells;
    st.s = params_.samples_per_cell;
    st.dx = g.pitch_x_m / st.s;
    st.dy = g.pitch_y_m / st.s;
    if (!g.explicit_centers()) {
      st.nx = (g.cols + 2 * st.border) * st.s;
      st.ny = (g.rows + 2 * st.border) * st.s;
      st.x0 = g.offset_m.x() - 0.5 * st.nx * st.dx + 0.5 * st.dx;
      st.y0 = g.offset_m.y() - 0.5 * st.ny * st.dy + 0.5 * st.dy;
    } else {
      // A field over the taxels' bounding box (whole taxel widths) plus the border; each taxel
      // averages the s x s samples nearest its area.
      Eigen::Vector2d lo = g.centers_m.front(), hi = g.centers_m.front();
      for (const auto& c : g.centers_m) {
        lo = lo.cwiseMin(c);
        hi = hi.cwiseMax(c);
      }
      const int wx = static_cast<int>(std::ceil((hi.x() - lo.x()) / g.pitch_x_m - 1e-9)) + 1;
      const int wy = static_cast<int>(std::ceil((hi.y() - lo.y()) / g.pitch_y_m - 1e-9)) + 1;
      st.nx = (wx + 2 * st.border) * st.s;
      st.ny = (wy + 2 * st.border) * st.s;
      const Eigen::Vector2d mid = g.offset_m + 0.5 * (lo + hi);
      st.x0 = mid.x() - 0.5 * st.nx * st.dx + 0.5 * st.dx;
      st.y0 = mid.y() - 0.5 * st.ny * st.dy + 0.5 * st.dy;
      for (const auto& c : g.centers_m) {
        const double left = g.offset_m.x() + c.x() - 0.5 * g.pitch_x_m;
        const double bottom = g.offset_m.y() + c.y() - 0.5 * g.pitch_y_m;
        st.block_i.push_back(std::clamp(static_cast<int>(std::lround((left - (st.x0 - 0.5 * st.dx)) / st.dx)), 0, st.nx - st.s));
        st.block_j.push_back(std::clamp(static_cast<int>(std::lround((bottom - (st.y0 - 0.5 * st.dy)) / st.dy)), 0, st.ny - st.s));
      }
    }
    st.cell_area = g.pitch_x_m * g.pitch_y_m;
    st.penetration = Eigen::MatrixXd::Zero(st.ny, st.nx);
    st.spread = Eigen::MatrixXd::Zero(st.ny, st.nx);
    st.scratch = Eigen::MatrixXd::Zero(st.ny, st.nx);
    // Samples whose centres lie on the physical foam; the rest of the field stays empty.
    st.foam_i0 = std::max(0, static_cast<int>(std::ceil((-pad_half_size_m_.x() - st.x0) / st.dx - 1e-9)));
    st.foam_i1 = std::min(st.nx - 1, static_cast<int>(std::floor((pad_half_size_m_.x() - st.x0) / st.dx + 1e-9)));
    st.foam_j0 = std::max(0, static_cast<int>(std::ceil((-pad_half_size_m_.y() - st.y0) / st.dy - 1e-9)));
    st.foam_j1 = std::min(st.ny - 1, static_cast<int>(std::floor((pad_half_size_m_.y() - st.y0) / st.dy + 1e-9)));
    st.kernel_x = gaussian_kernel(params_.spread_m / st.dx);
    st.kernel_y = gaussian_kernel(params_.spread_m / st.dy);
  }
  for (const auto& b : world.bodies()) ray_parts_.emplace(b.get(), make_ray_parts(b->parts));
  touching_.reserve(16);
  contact_points_.reserve(64);
}

void PressureModel::penetration_from_body(int pad, const world::SimBody& body, const Eigen::Isometry3d& pad_pose) {
  PadState& st = pads_[pad];
  const double h = foam_m_;
  // Pad frame: the foam of pad 0 fills z in [-h, 0] and is pressed along +z; pad 1 mirrors it.
  const double inward = pad == 0 ? 1.0 : -1.0;
  const Eigen::Vector3d n(0, 0, inward);
  const double z_backing = -inward * h;
  const Eigen::Isometry3d body_in_pad = pad_pose.inverse() * body.frame_pose();
  for (const RayPart& part : ray_parts_.at(&body)) {
    const Eigen::Isometry3d part_in_pad = body_in_pad * part.pose_in_body;
    const Eigen::Vector3d c = part_in_pad.translation();
    const double r = part.bounding_radius;
    // The part must reach into the foam layer (between backing and surface).
    if (inward * c.z() - r > 0.0 || inward * c.z() + r < -h) continue;
    const int i0 = std::max(st.foam_i0, static_cast<int>(std::floor((c.x() - r - st.x0) / st.dx)));
    const int i1 = std::min(st.foam_i1, static_cast<int>(std::ceil((c.x() + r - st.x0) / st.dx)));
    const int j0 = std::max(st.foam_j0, static_cast<int>(std::floor((c.y() - r - st.y0) / st.dy)));
    const int j1 = std::min(st.foam_j1, static_cast<int>(std::ceil((c.y() + r - st.y0) / st.dy)));
    if (i0 > i1 || j0 > j1) continue;
    const Eigen::Isometry3d pad_in_part = part_in_pad.inverse();
    const Eigen::Vector3d d = pad_in_part.linear() * n;
    const Eigen::Vector3d du = pad_in_part.linear().col(0) * st.dx;
    const Eigen::Vector3d dv = pad_in_part.linear().col(1) * st.dy;
    const Eigen::Vector3d origin = pad_in_part * Eigen::Vector3d(st.x0 + i0 * st.dx, st.y0 + j0 * st.dy, z_backing);
    for (int j = j0; j <= j1; ++j) {
      Eigen::Vector3d o = origin + (j - j0) * dv;
      for (int i = i0; i <= i1; ++i, o += du) {
        double t_in = 0, t_out = 0;
        // Only the foam's depth matters: a mesh part skips its triangles beyond it.
        if (!intersect_line(part, o, d, t_in, t_out, h)) continue;
        if (t_out <= 0.0 || t_in >= h) continue;
        const double depth = h - std::max(t_in, 0.0);
        double& cell = st.penetration(j, i);
        cell = std::max(cell, depth);
      }
    }
  }
}

namespace {

// Index reflected into [lo, hi] (the foam's samples), so spreading conserves the load.
int reflect(int i, int lo, int hi) {
  while (i < lo || i > hi) {
    if (i < lo) i = 2 * lo - i - 1;
    if (i > hi) i = 2 * hi - i + 1;
  }
  return i;
}

// One output of a 1-D kernel pass of radius r: sum over k of kernel[k + r] * sample(c + k, reflected
// into [lo, hi]). Inside the foam no index folds, so the direct loop makes the same sum.
template <class Sample>
inline double kernel_sum(const double* kernel, int r, int c, int lo, int hi, const Sample& sample) {
  double acc = 0;
  if (c - r >= lo && c + r <= hi) {
    for (int k = -r; k <= r; ++k) acc += kernel[k + r] * sample(c + k);
  } else {
    for (int k = -r; k <= r; ++k) acc += kernel[k + r] * sample(reflect(c + k, lo, hi));
  }
  return acc;
}

}  // namespace

void PressureModel::spread_field(PadState& st) {
  // Separable Gaussian over the foam's samples, reflected at its edges: rows into scratch, then
  // columns into spread. Samples off the foam stay zero. A pressed patch covers a few of the
  // pad's samples, so sums that can only meet zeros are skipped (they would be exactly zero).
  st.scratch.setZero();
  st.spread.setZero();
  if (st.foam_i0 > st.foam_i1 || st.foam_j0 > st.foam_j1) return;
  const int rx = static_cast<int>(st.kernel_x.size() / 2);
  const int ry = static_cast<int>(st.kernel_y.size() / 2);
  st.row_loaded.assign(static_cast<std::size_t>(st.ny), 0);
  st.col_loaded.assign(static_cast<std::size_t>(st.nx), 0);
  bool any = false;
  for (int j = st.foam_j0; j <= st.foam_j1; ++j) {
    for (int i = st.foam_i0; i <= st.foam_i1; ++i) {
      if (st.penetration(j, i) != 0.0) {
        st.row_loaded[static_cast<std::size_t>(j)] = 1;
        st.col_loaded[static_cast<std::size_t>(i)] = 1;
        any = true;
      }
    }
  }
  if (!any) return;
  const auto reached = [](const std::vector<char>& loaded, int lo, int hi, int r, std::vector<char>& out) {
    out.assign(loaded.size(), 0);
    for (int i = lo; i <= hi; ++i) {
      for (int k = -r; k <= r && out[static_cast<std::size_t>(i)] == 0; ++k) {
        out[static_cast<std::size_t>(i)] = loaded[static_cast<std::size_t>(reflect(i + k, lo, hi))];
      }
    }
  };
  reached(st.col_loaded, st.foam_i0, st.foam_i1, rx, st.col_reached);
  reached(st.row_loaded, st.foam_j0, st.foam_j1, ry, st.row_reached);
  for (int j = st.foam_j0; j <= st.foam_j1; ++j) {
    if (st.row_loaded[static_cast<std::size_t>(j)] == 0) continue;
    for (int i = st.foam_i0; i <= st.foam_i1; ++i) {
      if (st.col_reached[static_cast<std::size_t>(i)] == 0) continue;
      st.scratch(j, i) = kernel_sum(st.kernel_x.data(), rx, i, st.foam_i0, st.foam_i1, [&st, j](int x) { return st.penetration(j, x); });
    }
  }
  for (int j = st.foam_j0; j <= st.foam_j1; ++j) {
    if (st.row_reached[static_cast<std::size_t>(j)] == 0) continue;
    for (int i = st.foam_i0; i <= st.foam_i1; ++i) {
      if (st.col_reached[static_cast<std::size_t>(i)] == 0) continue;
      st.spread(j, i) = kernel_sum(st.kernel_y.data(), ry, j, st.foam_j0, st.foam_j1, [&st, i](int y) { return st.scratch(y, i); });
    }
  }
}

void PressureModel::compute(const world::World& world, Eigen::VectorXd& pressure_kpa,
                            std::array<double, 2>& normal_force_n) {
  const world::Gripper& g = world.gripper();
  btDispatcher* dispatcher = const_cast<world::World&>(world).dynamics().getDispatcher();
  const double dt = world.dt();
  for (int p = 0; p < 2; ++p) {
    PadState& st = pads_[p];
    const world::SimBody& jaw = g.jaw(p);
    const Eigen::Isometry3d pad_pose = jaw.frame_pose();
    const Eigen::Isometry3d pad_inv = pad_pose.inverse();
    const Eigen::Vector3d n_world = g.pad_inward_normal(p);
    const double inward = p == 0 ? 1.0 : -1.0;

    touching_.clear();
    contact_points_.clear();
    double force = 0;
    Eigen::Vector3d friction_world = Eigen::Vector3d::Zero();
    for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
      const btPersistentManifold* man = dispatcher->getManifoldByIndexInternal(m);
      const bool jaw_is_0 = man->getBody0() == jaw.body.get();
      if (!jaw_is_0 && man->getBody1() != jaw.body.get()) continue;
      const btCollisionObject* other = jaw_is_0 ? man->getBody1() : man->getBody0();
      const auto* other_body = static_cast<const world::SimBody*>(other->getUserPointer());
      if (other_body == nullptr || other_body == &g.palm()) continue;
      bool touches = false;
      for (int k = 0; k < man->getNumContacts(); ++k) {
        const btManifoldPoint& pt = man->getContactPoint(k);
        if (pt.getDistance() > kTouchDistance) continue;
        touches = true;
        const btVector3& on_jaw = jaw_is_0 ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB();
        const Eigen::Vector3d local = pad_inv * world::to_eigen(on_jaw);
        const bool on_foam = std::abs(local.x()) <= pad_half_size_m_.x() + 0.001 &&
                             std::abs(local.y()) <= pad_half_size_m_.y() + 0.001 &&
                             inward * local.z() >= -foam_m_ - 0.001 && inward * local.z() <= 0.001;
        if (!on_foam) continue;
        const double f = pt.getAppliedImpulse() / dt * std::abs(world::to_eigen(pt.m_normalWorldOnB).dot(n_world));
        force += f;
        contact_points_.emplace_back(local.x(), local.y(), f);
        // The whole contact force on the jaw (Bullet applies the impulses to body A along
        // +normalWorldOnB and +lateralFrictionDir); its in-plane part is the pad's tangential
        // force, which includes the tilt of contact normals on curved or edged bodies.
        const Eigen::Vector3d impulse = pt.getAppliedImpulse() * world::to_eigen(pt.m_normalWorldOnB) +
                                        pt.m_appliedImpulseLateral1 * world::to_eigen(pt.m_lateralFrictionDir1) +
                                        pt.m_appliedImpulseLateral2 * world::to_eigen(pt.m_lateralFrictionDir2);
        friction_world += (jaw_is_0 ? 1.0 : -1.0) * impulse / dt;
      }
      if (touches && std::find(touching_.begin(), touching_.end(), other_body) == touching_.end()) {
        touching_.push_back(other_body);
      }
    }
    normal_force_n[p] = force;
    st.friction_n = (pad_inv.linear() * friction_world).head<2>();

    st.penetration.setZero();
    for (const world::SimBody* b : touching_) penetration_from_body(p, *b, pad_pose);
    if (st.penetration.sum() <= 0.0 && force > 0.0) {
      // Touching within the collision margin: put the force at the contact points.
      for (const auto& c : contact_points_) {
        const int i = static_cast<int>(std::lround((c.x() - st.x0) / st.dx));
        const int j = static_cast<int>(std::lround((c.y() - st.y0) / st.dy));
        if (i >= 0 && i < st.nx && j >= 0 && j < st.ny) st.penetration(j, i) += c.z();
      }
    }
    spread_field(st);

    // Cell means of the spread field, then the scale that makes sum(p * area) = force.
    const int s = st.s;
    const double inv_samples = 1.0 / (s * s);
    double total = 0;
    if (!st.block_i.empty()) total = st.spread.sum() * inv_samples;
    for (int r = 0; r < (st.block_i.empty() ? st.rows + 2 * st.border : 0); ++r) {
      for (int c = 0; c < st.cols + 2 * st.border; ++c) {
        total += st.spread.block(r * s, c * s, s, s).sum() * inv_samples;
      }
    }
    const double scale_kpa = (total > 0.0 && force > 0.0) ? force / (total * st.cell_area) / 1000.0 : 0.0;
    const int offset = layout_->pad_offset(p);
    for (std::size_t k = 0; k < st.block_i.size(); ++k) {
      const double mean = st.spread.block(st.block_j[k], st.block_i[k], s, s).sum() * inv_samples;
      pressure_kpa[offset + static_cast<int>(k)] = mean * scale_kpa;
    }
    for (int r = 0; r < (st.block_i.empty() ? st.rows : 0); ++r) {
      for (int c = 0; c < st.cols; ++c) {
        const double mean = st.spread.block((r + st.border) * s, (c + st.border) * s, s, s).sum() * inv_samples;
        pressure_kpa[offset + r * st.cols + c] = mean * scale_kpa;
      }
    }
  }
}

}  // namespace tactus::sensors
