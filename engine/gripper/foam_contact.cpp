#include "engine/gripper/foam_contact.hpp"

#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <btBulletDynamicsCommon.h>

#include <array>
#include <memory>
#include <new>
#include <vector>

#include "engine/gripper/gripper.hpp"
#include "engine/world/bullet_util.hpp"

namespace tactus::world {

namespace {

constexpr int kFoamChild = 0;  // the jaw's compound: foam box, then backing plate (Gripper)
constexpr int kQuarters = 4;   // contact points per pad and tool: Bullet's manifold holds four
// Marks the foundation's points in their manifold (Bullet's own points carry part ids >= -1).
constexpr int kFoundationPartId = -7;

// One sample of the foundation: a point fixed on a tool face that faces the pad, in the pad frame.
struct Sample {
  Eigen::Vector3d p;
  double force_n;  // k_A x depth x the sample's share of the face, projected on the pad
  double area_m2;  // that share
};

struct Quarter {
  double force_n = 0;     // k_A x sum of depth x area
  double area_m2 = 0;
  Eigen::Vector2d moment = Eigen::Vector2d::Zero();  // sum of force x (x, y)
};

// One jaw and one tool. Kept apart from the Bullet algorithm object below, which Bullet allocates
// from a pool sized for its own algorithms.
class FoamPair {
 public:
  FoamPair(btDispatcher* dispatcher, const SimBody& jaw, const SimBody& tool, double inward, const GripperParams& pad,
           const FoamFoundation& foundation)
      : dispatcher_(dispatcher),
        jaw_(jaw),
        tool_(tool),
        inward_(inward),
        half_pad_m_(0.5 * pad.pad_size_x_m, 0.5 * pad.pad_size_y_m),
        foundation_(foundation) {
    children_.resize(2 * tool.parts.size());
  }

  ~FoamPair() {
    for (ChildPair& c : children_) drop(c);
    if (manifold_ != nullptr) dispatcher_->releaseManifold(manifold_);
  }

  FoamPair(const FoamPair&) = delete;
  FoamPair& operator=(const FoamPair&) = delete;

  void process(const btCollisionObjectWrapper* w0, const btCollisionObjectWrapper* w1, const btDispatcherInfo& info,
               btManifoldResult* result) {
    const bool jaw_first = w0->getCollisionObject() == jaw_.body.get();
    const btCollisionObjectWrapper* jaw_wrap = jaw_first ? w0 : w1;
    const btCollisionObjectWrapper* tool_wrap = jaw_first ? w1 : w0;
    press_foam(jaw_wrap->getWorldTransform(), tool_wrap->getWorldTransform());
    collide_other_parts(jaw_wrap, tool_wrap, jaw_first, info, result);
  }

  void manifolds(btManifoldArray& out) const {
    if (manifold_ != nullptr) out.push_back(manifold_);
    for (const ChildPair& c : children_) {
      if (c.manifold != nullptr) out.push_back(c.manifold);
    }
  }

 private:
  struct ChildPair {
    btCollisionAlgorithm* algorithm = nullptr;
    btPersistentManifold* manifold = nullptr;
  };

  [[nodiscard]] bool is_box(std::size_t part) const { return tool_.parts[part].shape == scene::PartShape::kBox; }

  // Samples on the face of a box part that faces the pad and lies in the foam and over the pad.
  void sample_box(const scene::ObjectPart& part, const Eigen::Isometry3d& part_in_pad, std::vector<Sample>& out) const {
    const Eigen::Vector3d& he = part.half_extents_m;
    const Eigen::Matrix3d& r = part_in_pad.linear();
    const Eigen::Vector3d c = part_in_pad.translation();
    // Nothing of the part reaches below the foam's surface or over the pad.
    if (-inward_ * c.z() + he.norm() <= 0.0) return;
    if (std::abs(c.x()) - he.norm() > half_pad_m_.x() || std::abs(c.y()) - he.norm() > half_pad_m_.y()) return;
    int k = 0;
    for (int a = 1; a < 3; ++a) {
      if (std::abs(r(2, a)) > std::abs(r(2, k))) k = a;
    }
    const double s = -inward_ * r(2, k) >= 0.0 ? 1.0 : -1.0;  // the face whose outward normal points at the pad
    const int u = (k + 1) % 3;
    const int v = (k + 2) % 3;
    const int n = foundation_.samples_per_side;
    const double area = (2.0 * he[u] / n) * (2.0 * he[v] / n) * std::abs(r(2, k));
    const Eigen::Vector3d face = c + s * he[k] * r.col(k);
    const Eigen::Vector3d du = (2.0 * he[u] / n) * r.col(u);
    const Eigen::Vector3d dv = (2.0 * he[v] / n) * r.col(v);
    const Eigen::Vector3d corner = face - he[u] * r.col(u) - he[v] * r.col(v) + 0.5 * (du + dv);
    // The face is flat: when none of its outermost samples reaches into the foam or over the
    // pad, none of the others does.
    const Eigen::Vector3d far_u = (n - 1) * du;
    const Eigen::Vector3d far_v = (n - 1) * dv;
    const std::array<Eigen::Vector3d, 4> ends = {corner, corner + far_u, corner + far_v, corner + far_u + far_v};
    bool reaches = false;
    Eigen::Vector2d lo = corner.head<2>(), hi = corner.head<2>();
    for (const Eigen::Vector3d& e : ends) {
      reaches = reaches || -inward_ * e.z() > 0.0;
      lo = lo.cwiseMin(e.head<2>());
      hi = hi.cwiseMax(e.head<2>());
    }
    if (!reaches || (lo.array() > half_pad_m_.array()).any() || (hi.array() < -half_pad_m_.array()).any()) {
      return;
    }
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const Eigen::Vector3d p = corner + i * du + j * dv;
        const double depth = -inward_ * p.z();
        if (depth <= 0.0 || std::abs(p.x()) > half_pad_m_.x() || std::abs(p.y()) > half_pad_m_.y()) continue;
        out.push_back({p, foundation_.stiffness_n_per_m3 * depth * area, area});
      }
    }
  }

  // The foundation's pressure on the tool's box parts as four soft contacts, one per quarter of
  // the pressed patch about its centre of pressure.
  void press_foam(const btTransform& jaw_com, const btTransform& tool_com) {
    const Eigen::Isometry3d pad = to_eigen(jaw_com) * jaw_.frame_in_com;
    const Eigen::Isometry3d tool_in_pad = pad.inverse() * to_eigen(tool_com) * tool_.frame_in_com;
    samples_.clear();
    for (std::size_t i = 0; i < tool_.parts.size(); ++i) {
      if (is_box(i)) sample_box(tool_.parts[i], tool_in_pad * tool_.parts[i].pose, samples_);
    }
    double total = 0;
    Eigen::Vector2d moment = Eigen::Vector2d::Zero();
    for (const Sample& s : samples_) {
      total += s.force_n;
      moment += s.force_n * s.p.head<2>();
    }
    std::array<Quarter, kQuarters> quarters{};
    if (total > 0.0) {
      const Eigen::Vector2d centre = moment / total;
      for (const Sample& s : samples_) {
        const int q = (s.p.x() >= centre.x() ? 1 : 0) + (s.p.y() >= centre.y() ? 2 : 0);
        quarters[q].force_n += s.force_n;
        quarters[q].area_m2 += s.area_m2;
        quarters[q].moment += s.force_n * s.p.head<2>();
      }
    }
    write_quarters(quarters, pad, jaw_com, tool_com);
  }

  void write_quarters(const std::array<Quarter, kQuarters>& quarters, const Eigen::Isometry3d& pad,
                      const btTransform& jaw_com, const btTransform& tool_com) {
    if (manifold_ == nullptr) {
      bool any = false;
      for (const Quarter& q : quarters) any = any || q.force_n > 0.0;
      if (!any) return;
      manifold_ = dispatcher_->getNewManifold(jaw_.body.get(), tool_.body.get());
    }
    // The normal on the tool (Bullet's B) points at the jaw (A), against the pad's inward normal.
    const btVector3 normal = to_bt(Eigen::Vector3d(-inward_ * pad.linear().col(2)));
    const btScalar friction = btManifoldResult::calculateCombinedFriction(jaw_.body.get(), tool_.body.get());
    const btScalar restitution = btManifoldResult::calculateCombinedRestitution(jaw_.body.get(), tool_.body.get());
    const btTransform jaw_inv = jaw_com.inverse();
    const btTransform tool_inv = tool_com.inverse();
    for (int q = 0; q < kQuarters; ++q) {
      int index = -1;
      for (int k = 0; k < manifold_->getNumContacts(); ++k) {
        const btManifoldPoint& pt = manifold_->getContactPoint(k);
        if (pt.m_partId1 == kFoundationPartId && pt.m_index1 == q) index = k;
      }
      const Quarter& quarter = quarters[static_cast<std::size_t>(q)];
      if (quarter.force_n <= 0.0) {
        if (index >= 0) manifold_->removeContactPoint(index);
        continue;
      }
      const double depth = quarter.force_n / (foundation_.stiffness_n_per_m3 * quarter.area_m2);
      const Eigen::Vector2d at = quarter.moment / quarter.force_n;
      const btVector3 on_jaw = to_bt(Eigen::Vector3d(pad * Eigen::Vector3d(at.x(), at.y(), 0.0)));
      const btVector3 on_tool = to_bt(Eigen::Vector3d(pad * Eigen::Vector3d(at.x(), at.y(), -inward_ * depth)));
      btManifoldPoint fresh;
      btManifoldPoint& pt = index >= 0 ? manifold_->getContactPoint(index) : fresh;
      pt.m_localPointA = jaw_inv * on_jaw;
      pt.m_localPointB = tool_inv * on_tool;
      pt.m_positionWorldOnA = on_jaw;
      pt.m_positionWorldOnB = on_tool;
      pt.m_normalWorldOnB = normal;
      pt.m_distance1 = -depth;
      pt.m_combinedFriction = friction;
      pt.m_combinedRestitution = restitution;
      pt.m_combinedRollingFriction = 0;
      pt.m_combinedSpinningFriction = 0;
      pt.m_combinedContactStiffness1 = foundation_.stiffness_n_per_m3 * quarter.area_m2;
      pt.m_combinedContactDamping1 = foundation_.damping_ns_per_m3 * quarter.area_m2;
      pt.m_contactPointFlags |= BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING;
      pt.m_partId0 = -1;
      pt.m_index0 = kFoamChild;
      pt.m_partId1 = kFoundationPartId;
      pt.m_index1 = q;
      if (index >= 0) {
        ++pt.m_lifeTime;
      } else {
        manifold_->addManifoldPoint(pt);
      }
    }
  }

  // Bullet's algorithms for every other pair of parts (the backing plate; the foam against parts
  // that are not boxes) whose bounding boxes come within the contact distance.
  void collide_other_parts(const btCollisionObjectWrapper* jaw_wrap, const btCollisionObjectWrapper* tool_wrap,
                           bool jaw_first, const btDispatcherInfo& info, btManifoldResult* result) {
    const auto* jaw_shape = static_cast<const btCompoundShape*>(jaw_.body->getCollisionShape());
    const auto* tool_shape = static_cast<const btCompoundShape*>(tool_.body->getCollisionShape());
    const btScalar reach = jaw_.body->getContactProcessingThreshold() + gContactBreakingThreshold;
    const btCollisionObjectWrapper* saved0 = result->getBody0Wrap();
    const btCollisionObjectWrapper* saved1 = result->getBody1Wrap();
    for (int c = 0; c < 2; ++c) {
      const btTransform jaw_child = jaw_wrap->getWorldTransform() * jaw_shape->getChildTransform(c);
      btVector3 jaw_lo, jaw_hi;
      jaw_shape->getChildShape(c)->getAabb(jaw_child, jaw_lo, jaw_hi);
      jaw_lo -= btVector3(reach, reach, reach);
      jaw_hi += btVector3(reach, reach, reach);
      for (int p = 0; p < tool_shape->getNumChildShapes(); ++p) {
        ChildPair& pair = children_[static_cast<std::size_t>(2 * p + c)];
        if (c == kFoamChild && is_box(static_cast<std::size_t>(p))) continue;
        const btTransform tool_child = tool_wrap->getWorldTransform() * tool_shape->getChildTransform(p);
        btVector3 lo, hi;
        tool_shape->getChildShape(p)->getAabb(tool_child, lo, hi);
        if (!TestAabbAgainstAabb2(jaw_lo, jaw_hi, lo, hi)) {
          drop(pair);
          continue;
        }
        const btCollisionObjectWrapper jaw_part(jaw_wrap, jaw_shape->getChildShape(c), jaw_.body.get(), jaw_child, -1, c);
        const btCollisionObjectWrapper tool_part(tool_wrap, tool_shape->getChildShape(p), tool_.body.get(), tool_child, -1, p);
        const btCollisionObjectWrapper* a = jaw_first ? &jaw_part : &tool_part;
        const btCollisionObjectWrapper* b = jaw_first ? &tool_part : &jaw_part;
        if (pair.algorithm == nullptr) {
          pair.manifold = dispatcher_->getNewManifold(jaw_.body.get(), tool_.body.get());
          pair.algorithm = dispatcher_->findAlgorithm(a, b, pair.manifold, BT_CONTACT_POINT_ALGORITHMS);
        }
        result->setBody0Wrap(a);
        result->setBody1Wrap(b);
        result->setShapeIdentifiersA(-1, jaw_first ? c : p);
        result->setShapeIdentifiersB(-1, jaw_first ? p : c);
        result->setPersistentManifold(pair.manifold);
        result->refreshContactPoints();
        pair.algorithm->processCollision(a, b, info, result);
      }
    }
    result->setBody0Wrap(saved0);
    result->setBody1Wrap(saved1);
    result->setPersistentManifold(nullptr);
  }

  void drop(ChildPair& pair) {
    if (pair.algorithm != nullptr) {
      pair.algorithm->~btCollisionAlgorithm();
      dispatcher_->freeCollisionAlgorithm(pair.algorithm);
    }
    if (pair.manifold != nullptr) dispatcher_->releaseManifold(pair.manifold);
    pair = {};
  }

  btDispatcher* dispatcher_;
  const SimBody& jaw_;
  const SimBody& tool_;
  const double inward_;  // +1 for pad 0 (pressed along its +z), -1 for pad 1
  const Eigen::Vector2d half_pad_m_;  // the pad's half sizes along its x and y
  const FoamFoundation foundation_;
  btPersistentManifold* manifold_ = nullptr;  // the foundation's points
  std::vector<ChildPair> children_;            // jaw child c against tool part p at 2 p + c
  std::vector<Sample> samples_;
};

class FoamContactAlgorithm : public btCollisionAlgorithm {
 public:
  FoamContactAlgorithm(const btCollisionAlgorithmConstructionInfo& ci, std::unique_ptr<FoamPair> pair)
      : btCollisionAlgorithm(ci), pair_(std::move(pair)) {}

  void processCollision(const btCollisionObjectWrapper* w0, const btCollisionObjectWrapper* w1,
                        const btDispatcherInfo& info, btManifoldResult* result) override {
    pair_->process(w0, w1, info, result);
  }
  btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&,
                                 btManifoldResult*) override {
    return 1.0;
  }
  void getAllContactManifolds(btManifoldArray& out) override { pair_->manifolds(out); }

 private:
  std::unique_ptr<FoamPair> pair_;
};

}  // namespace

bool is_foundation_point(const btManifoldPoint& point) { return point.m_partId1 == kFoundationPartId; }

struct PadCollisionConfiguration::CreateFunc : btCollisionAlgorithmCreateFunc {
  btCollisionAlgorithmCreateFunc* fallback = nullptr;
  const Gripper* gripper = nullptr;
  FoamFoundation foundation;

  btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* w0,
                                                 const btCollisionObjectWrapper* w1) override {
    if (gripper != nullptr) {
      const auto* a = static_cast<const SimBody*>(w0->getCollisionObject()->getUserPointer());
      const auto* b = static_cast<const SimBody*>(w1->getCollisionObject()->getUserPointer());
      for (int pad = 0; pad < 2 && a != nullptr && b != nullptr; ++pad) {
        const SimBody& jaw = gripper->jaw(pad);
        const SimBody* tool = a == &jaw && b->kind == BodyKind::kObject   ? b
                              : b == &jaw && a->kind == BodyKind::kObject ? a
                                                                          : nullptr;
        if (tool == nullptr) continue;
        static_assert(sizeof(FoamContactAlgorithm) <= sizeof(btCollisionAlgorithm) + sizeof(void*));
        void* memory = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(FoamContactAlgorithm));
        return new (memory) FoamContactAlgorithm(
            ci, std::make_unique<FoamPair>(ci.m_dispatcher1, jaw, *tool, pad == 0 ? 1.0 : -1.0, gripper->params(), foundation));
      }
    }
    return fallback->CreateCollisionAlgorithm(ci, w0, w1);
  }
};

PadCollisionConfiguration::PadCollisionConfiguration() : compound_pairs_(new CreateFunc) {
  compound_pairs_->fallback = btDefaultCollisionConfiguration::getCollisionAlgorithmCreateFunc(
      COMPOUND_SHAPE_PROXYTYPE, COMPOUND_SHAPE_PROXYTYPE);
}

PadCollisionConfiguration::~PadCollisionConfiguration() { delete compound_pairs_; }

void PadCollisionConfiguration::use_foundation(const Gripper& gripper, const FoamFoundation& foundation) {
  compound_pairs_->gripper = &gripper;
  compound_pairs_->foundation = foundation;
}

btCollisionAlgorithmCreateFunc* PadCollisionConfiguration::getCollisionAlgorithmCreateFunc(int proxy_type0,
                                                                                           int proxy_type1) {
  if (proxy_type0 == COMPOUND_SHAPE_PROXYTYPE && proxy_type1 == COMPOUND_SHAPE_PROXYTYPE) return compound_pairs_;
  return btDefaultCollisionConfiguration::getCollisionAlgorithmCreateFunc(proxy_type0, proxy_type1);
}

}  // namespace tactus::world
