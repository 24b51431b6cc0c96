#include "headless/commands.hpp"

namespace tactus::cli {

const std::vector<Command>& all_commands() {
  static const std::vector<Command> commands = {
      simulate_command(),
      grasp_command(),
      calibrate_command(),
      teach_command(),
      grasps_command(),
      skill_build_command(),
      learn_command(),
      bench_command(),
      similarity_command(),
      pca_command(),
      phases_command(),
      dtw_command(),
      dmp_fit_command(),
      dmp_rollout_command(),
      reps_update_command(),
      reps_sample_command(),
      localize_command(),
      localize_fit_command(),
      localize_infer_command(),
      localize_synth_command(),
      reproduce_localization_command(),
      actions_command(),
      reproduce_all_command(),
      reproduce_timeseries_command(),
      robot_info_command(),
      robot_fk_command(),
      sensor_synth_log_command(),
      sensor_fit_command(),
#ifdef TACTUS_HAVE_RENDER
      render_command(),
#endif
  };
  return commands;
}

}  // namespace tactus::cli
