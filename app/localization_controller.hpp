#pragma once
// In-hand localization in the studio (thesis 4.2): a model per method (voting, ICP, PHOR) is fit in
// the background from grasps collected in the background (tasks::collect_grasps, as
// `tactus-headless grasps`) or loaded from a `localize fit` model file; a grasp at a random or
// chosen in-hand pose (tasks::perform_grasp) is performed in the background, its world becomes
// the studio's scene (so the viewport shows the held tool), and its settled tactile frame is
// localized with the chosen method. The panel draws the estimate, the second mode and the truth
// over the heat maps. No GUI code.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/background_job.hpp"
#include "app/sim_session.hpp"
#include "engine/io/grasp_dataset.hpp"
#include "engine/io/localization_model_json.hpp"
#include "engine/tasks/grasp.hpp"

namespace tactus::app {

struct LocalizationSettings {
  std::string object = "screwdriver";
  localization::Method method = localization::Method::kVoting;
  int training_grasps = 40;     // the thesis's dataset size
  double grip_force_n = 15.0;
  double threshold_kpa = 2.0;   // a cell is an observation above this (the CLI's default)
  std::uint64_t seed = 0;       // collection, the methods' draws, random grasp poses
};

// A mode's uncertainty as the heat maps draw it: the position ellipse at `sigmas` standard
// deviations (axes from the mode's x, y covariance) and the angle spread (the handle direction
// turned by -+ `sigmas` angle standard deviations). Hand-plane metres and radians.
struct ModeEllipse {
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
  double semi_major_m = 0.0, semi_minor_m = 0.0;
  double major_direction_rad = 0.0;       // of the major axis, from hand x
  double angle_rad = 0.0, angle_spread_rad = 0.0;
  double weight = 0.0;                    // the mode's share of the evidence
  std::vector<Eigen::Vector2d> outline_m; // closed polygon on the ellipse
};
// The first `max_modes` modes of an estimate (none for an invalid one).
std::vector<ModeEllipse> mode_ellipses(const localization::PoseEstimate& estimate, int max_modes = 2,
                                       double sigmas = 1.0, int outline_points = 32);

struct LocalizationShown {
  sensors::TactileFrame frame;            // the settled frame that was localized
  scene::InHandPose truth;                // simulator's ground truth after settling
  std::optional<localization::PoseEstimate> estimate;  // with the method's modes, best first
  std::vector<ModeEllipse> ellipses;      // 1-sigma ellipses of the first two modes
  localization::Method method = localization::Method::kVoting;
  double position_error_cm = 0.0, angle_error_deg = 0.0;  // of the best mode (modulo symmetry)
};

class LocalizationController {
 public:
  explicit LocalizationController(SimSession& session) : session_(session) {}

  LocalizationSettings settings;

  // Model of settings.method for settings.object: fit in the background (grasps are collected
  // first unless already collected for this object), or loaded from a file (throws InputError).
  bool fit();
  void load_model(const std::string& path);
  [[nodiscard]] bool fitting() const { return fit_job_.running(); }
  [[nodiscard]] const JobProgress* fit_progress() const { return fit_job_.progress(); }
  [[nodiscard]] std::shared_ptr<const io::LocalizationModelFile> model(localization::Method m) const;
  [[nodiscard]] bool has_model() const { return model(settings.method) != nullptr; }

  // A grasp at a random in-hand pose drawn as grasp datasets draw them, or at `pose`; then it is
  // localized with the current method's model (if there is one). Background; false while busy.
  bool grasp_random();
  bool grasp_at(const scene::InHandPose& pose);
  bool estimate_again();  // the last grasp, with the current method
  [[nodiscard]] bool grasping() const { return grasp_job_.running(); }

  void poll();  // once per UI frame
  [[nodiscard]] const std::optional<LocalizationShown>& shown() const { return shown_; }
  [[nodiscard]] const std::string& error() const { return error_; }
  [[nodiscard]] int grasps_done() const { return grasps_done_; }

 private:
  struct GraspResult {
    std::shared_ptr<tasks::GraspSession> session;  // null when only re-estimated
    LocalizationShown shown;
  };
  bool start_grasp(std::optional<scene::InHandPose> pose);

  SimSession& session_;
  std::map<std::pair<std::string, localization::Method>, std::shared_ptr<const io::LocalizationModelFile>> models_;
  std::map<std::string, std::shared_ptr<const io::GraspDataset>> datasets_;  // per object
  struct FitResult {
    std::shared_ptr<const io::GraspDataset> dataset;
    std::shared_ptr<const io::LocalizationModelFile> model;
  };
  BackgroundJob<FitResult> fit_job_;
  BackgroundJob<GraspResult> grasp_job_;
  std::optional<LocalizationShown> shown_;
  std::string error_;
  int grasps_done_ = 0;
};

// Localizes one tactile frame with a model, in the hand frame (the CLI's `localize infer` for one grasp).
localization::PoseEstimate localize_frame(const io::LocalizationModelFile& model, const TactileImage& pressure, std::uint64_t seed);

}  // namespace tactus::app
