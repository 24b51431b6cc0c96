#pragma once
// One closed-loop episode of a skill (thesis 3.2, 4.4): at every control step the latest tactile
// frame is aligned, projected on the skill's components, compared with the desired trajectory of
// the sensory DMP, and the coupling term with the current feedback weights corrects the motion DMPs
// whose output is the impedance target. Episodes are independent worlds: they can run on any
// number of threads with results identical to a serial run.
//
// Reward (higher is better): R = -(1/T) sum over frames of ||y_k - y_bar(t_k)||^2 * dt_frame, with y
// the sensed (low-pass filtered) and y_bar the desired components in units of their spread over the
// demonstrations (Skill::component_scale), T the skill's duration: the mean squared deviation per
// unit time.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/scene/scene_spec.hpp"
#include "engine/tasks/skill.hpp"
#include "engine/world/world.hpp"

namespace tactus::tasks {

enum class EpisodeStatus {
  kOk,
  kDiverged,     // a non-finite or exploding state (NaN, speeds beyond any real motion)
  kLostObject,   // the tool slipped out of the grip
};
std::string episode_status_name(EpisodeStatus s);

// The divergence test of an episode: every moving body's position and velocity finite and no body
// faster than `max_speed_mps` (beyond any real motion of the hand). The studio's skill runs use it too.
bool bodies_finite_and_slow(const world::World& w, double max_speed_mps);

struct EpisodeOptions {
  double extra_s = 0.2;             // run on after the movement's duration
  // First-order low-pass on the sensed components (time constant): cells at the 1.8 kPa detection
  // threshold flicker between 0 and 1.8 kPa from frame to frame, and the desired trajectory is
  // smoothed likewise when the skill is built. 0 feeds the raw scores back.
  double sensed_filter_s = 0.05;
  double max_speed_mps = 5.0;       // a body faster than this has diverged
  double max_slip_m = 0.05;         // the tool moved this far in the hand: lost
};

struct EpisodeTrace {
  std::vector<double> t_s;          // frame times
  Eigen::MatrixXd sensed;           // components x frames (normalized)
  Eigen::MatrixXd desired;          // components x frames
  Eigen::MatrixXd hand_m;           // 3 x frames, hand position
  Eigen::MatrixXd target_m;         // 3 x frames, commanded target
  std::vector<double> normal_force_n;  // pad 0 + pad 1, per frame
};

struct EpisodeResult {
  double reward = 0.0;
  EpisodeStatus status = EpisodeStatus::kOk;
  std::string message;
  int frames = 0;
  double simulated_s = 0.0;
  EpisodeTrace trace;               // filled when asked for
};

class EpisodeRunner {
 public:
  // Throws InputError when the scene has no held object or the skill's sensor layout does not
  // match the scene's.
  EpisodeRunner(const Skill& skill, scene::SceneSpec scene, EpisodeOptions options = {});

  // Runs one episode with feedback weights theta (Skill::feedback_size() values; zeros: the
  // demonstrated movement without feedback). `seed` fixes the world's randomness (sensor noise).
  [[nodiscard]] EpisodeResult run(const Eigen::VectorXd& theta, std::uint64_t seed, bool keep_trace = false) const;

  [[nodiscard]] const Skill& skill() const { return skill_; }
  [[nodiscard]] const scene::SceneSpec& scene() const { return scene_; }

 private:
  const Skill& skill_;
  scene::SceneSpec scene_;
  EpisodeOptions options_;
};

}  // namespace tactus::tasks
