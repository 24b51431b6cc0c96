#pragma once
// A tactile skill learned from demonstrations (thesis chapter 3): how the images are aligned, the
// principal components of the aligned images, the action phases, the motion DMPs for the hand's
// x, y, z and the sensory DMPs for the desired component trajectories, and the structure of the
// tactile feedback (one weight per component, phase and motion dimension: 2 x 3 x 3 = 18).
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/common/se2.hpp"
#include "algorithms/dmp/dmp.hpp"
#include "algorithms/dmp/phase_map.hpp"
#include "algorithms/tactile/pca.hpp"
#include "algorithms/tactile/tactile_image.hpp"
#include "engine/io/localization_model_json.hpp"
#include "engine/io/recording.hpp"

namespace tactus::tasks {

// How an episode (or demonstration) finds the object's in-hand pose on its first frame, to align
// every later image with the skill's reference pose.
enum class Alignment {
  kTruePose,  // the simulator's ground truth (the "object_in_hand" of recordings)
  kNone,      // images used as recorded
  kVoting,    // the voting estimate of a localization model on the first image (as a robot would)
};
std::string alignment_name(Alignment a);
Alignment alignment_from_name(const std::string& name);  // InputError listing the choices

struct PhaseSummary {
  std::vector<double> boundaries_normalized;            // phases + 1 values in [0, 1] of the movement's duration
  std::vector<std::vector<double>> demo_boundaries_s;   // per demonstration, in its own time
};

struct Skill {
  Skill(dmp::Dmp motion_dmp, dmp::Dmp sensory_dmp, dmp::PhaseMap phase_map)
      : motion(std::move(motion_dmp)), sensory(std::move(sensory_dmp)), phases(std::move(phase_map)) {}

  std::string task = "scrape";
  std::string scene;                   // where it was demonstrated
  std::string object;
  std::vector<std::string> demonstrations;  // file names it was built from
  std::shared_ptr<const SensorLayout> layout;
  Alignment alignment = Alignment::kTruePose;
  Se2 reference_pose;                  // object frame in the hand plane that images are aligned to
  std::shared_ptr<const io::LocalizationModelFile> localizer;  // kVoting: the model, stored in the skill
  PcaModel pca;                        // on aligned images; `components` columns are used
  Eigen::VectorXd component_scale;     // standard deviation of each component's scores over the demonstrations
  dmp::Dmp motion;                     // hand position x, y, z (the impedance target, world frame)
  dmp::Dmp sensory;                    // the desired component scores, divided by component_scale
  dmp::PhaseMap phases;
  PhaseSummary phase_summary;
  Eigen::Quaterniond hand_orientation = Eigen::Quaterniond::Identity();  // kept through the movement
  Eigen::VectorXd feedback_theta;      // learned weights (empty: none learned yet)

  [[nodiscard]] int components() const { return static_cast<int>(sensory.dims()); }
  [[nodiscard]] int phase_count() const { return phases.phases(); }
  [[nodiscard]] int feedback_size() const { return components() * phase_count() * static_cast<int>(motion.dims()); }
};

struct SkillBuildOptions {
  int components = 2;
  int phases = 3;
  int kernels = 50;
  Alignment alignment = Alignment::kTruePose;
  std::shared_ptr<const io::LocalizationModelFile> localizer;  // needed by kVoting (tactus-headless localize fit)
  double smoothing_frames = 2.5;  // Gaussian smoothing of the component trajectories before the sensory fit
  double phase_smoothing_frames = 4.0;  // Gaussian smoothing of the images before the phase search
  std::uint64_t seed = 0;  // spectral clustering's k-means
};

// What the builder found on the way, for figures and reports.
struct SkillBuildReport {
  Eigen::MatrixXd similarity;                        // kernel similarity of all aligned frames (demos concatenated)
  std::vector<int> clusters;                         // spectral cluster of every frame
  std::vector<Eigen::VectorXd> times_s;              // per demonstration
  std::vector<Eigen::MatrixXd> scores;               // per demonstration: normalized scores, components x frames
  std::vector<std::vector<int>> frame_phase;         // per demonstration: contiguous phase of each frame
  std::vector<Se2> first_pose;                       // per demonstration: the in-hand pose it was aligned from
};

Skill build_skill(const std::vector<io::Recording>& demonstrations, const std::vector<std::string>& names,
                  const SkillBuildOptions& options, SkillBuildReport* report = nullptr);

// Index of a feedback weight in Skill::feedback_theta (the skill file's documented order).
inline int feedback_index(const Skill& skill, int motion_dim, int component, int phase) {
  return (motion_dim * skill.components() + component) * skill.phase_count() + phase;
}
// Mean magnitude of a phase's weights (over components and motion dimensions), per phase.
std::vector<double> mean_abs_weight_by_phase(const Skill& skill, const Eigen::VectorXd& theta);

// The motion that carries the object from `estimated` to the skill's reference pose (identity
// without alignment); warping an image by it aligns the image with the demonstrations.
Se2 alignment_motion_for(const Skill& skill, const Se2& estimated);

// The in-hand pose an execution of the skill aligns with, from its first image: `truth` for
// kTruePose, the localizer's estimate for kVoting (of its modes, the best one within 90 degrees of
// `reference_angle_rad`, since a long handle also fits turned by half a turn; without a reference
// the best mode), identity for kNone. Throws InputError when the voting model finds nothing to
// localize from.
Se2 first_image_pose(Alignment alignment, const io::LocalizationModelFile* localizer, const TactileImage& first,
                     const Se2& truth, std::optional<double> reference_angle_rad);
// The same for an execution of `skill` (its alignment, localizer and reference angle).
Se2 first_image_pose(const Skill& skill, const TactileImage& first, const Se2& truth);

// The skill's sensed vector of an aligned image: its normalized scores on the components.
// Allocates nothing.
void sensed_components(const Skill& skill, const Eigen::Ref<const Eigen::VectorXd>& aligned_kpa,
                       Eigen::Ref<Eigen::VectorXd> out);

}  // namespace tactus::tasks
