#pragma once
// Pad contacts from the foam as an elastic foundation (scene option `[physics] pad_contact =
// "foundation"`, docs/scenes.md): instead of Bullet's box-box or GJK points between the foam box
// and a tool's part, each pad presses on the tool with pressure k_A x depth over the pressed patch
// (k_A = foam_stiffness_n_per_m3), integrated over sample points fixed on the tool's faces that
// face the pad, and handed to Bullet's solver as at most four soft contacts per pad and tool (one
// per quarter of the patch, each with the stiffness of its area). The patch's extent then resists
// torsion and rolling (the gripper adds no PadTorsion rows for these points), and the normal force
// follows the pressed area as the tactile model's pressure does.
//
// Box parts get the foundation; every other pair (the backing plate, the foam against a round or
// hull part) keeps Bullet's own algorithm, one child algorithm per pair of parts whose boxes meet.
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/NarrowPhaseCollision/btManifoldPoint.h>

namespace tactus::world {

class Gripper;

// The pad's foam as a foundation: stiffness and damping per square metre of pressed area.
struct FoamFoundation {
  // The spatula's handle and neck (35 cm^2) then sink as deep under a 15 N grip as with Bullet's
  // eight points of 1500 N/m (1.3 mm).
  double stiffness_n_per_m3 = 3.45e6;
  // A tenth of what the same scaling of the points' 30 N s/m gives: with that much damping the
  // soft rows converge so slowly in 10 solver iterations that the held spatula crept 0.4 mm and
  // turned 0.9 degrees per minute; at this value 0.002 mm and 0.005 degrees (jaws: damping ratio 0.2).
  double damping_ns_per_m3 = 6.9e3;
  int samples_per_side = 4;  // per box face: samples_per_side^2 points fixed on the face
};

// A point the foundation wrote (its patch resists torsion and rolling by its extent, so the
// gripper adds no PadTorsion rows for it).
bool is_foundation_point(const btManifoldPoint& point);

// Bullet's default algorithms, except jaw-against-tool pairs when a foundation is set.
class PadCollisionConfiguration : public btDefaultCollisionConfiguration {
 public:
  PadCollisionConfiguration();
  ~PadCollisionConfiguration() override;
  PadCollisionConfiguration(const PadCollisionConfiguration&) = delete;
  PadCollisionConfiguration& operator=(const PadCollisionConfiguration&) = delete;

  // From then on, newly met jaw-tool pairs collide through the foundation (set before stepping).
  void use_foundation(const Gripper& gripper, const FoamFoundation& foundation);

  btCollisionAlgorithmCreateFunc* getCollisionAlgorithmCreateFunc(int proxy_type0, int proxy_type1) override;

 private:
  struct CreateFunc;
  CreateFunc* compound_pairs_ = nullptr;
};

}  // namespace tactus::world
