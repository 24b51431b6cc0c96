#pragma once
// One factory per subcommand; each lives in its own cmd_*.cpp file.
#include "headless/cli.hpp"

namespace tactus::cli {

Command simulate_command();
Command grasp_command();
Command calibrate_command();
Command teach_command();
Command grasps_command();
Command skill_build_command();
Command learn_command();
Command bench_command();
Command similarity_command();  // cmd_similarity.cpp: tactile kernel similarity matrix
Command pca_command();         // cmd_pca.cpp: PCA of tactile frames
Command phases_command();      // cmd_phases.cpp: action phases (spectral clustering)
Command dtw_command();         // cmd_dtw.cpp: DTW similarity of tactile series
Command dmp_fit_command();      // cmd_dmp.cpp: DMP from demonstration CSVs
Command dmp_rollout_command();  // cmd_dmp.cpp: run a saved DMP into a CSV
Command reps_update_command();  // cmd_reps.cpp: one episodic REPS update
Command reps_sample_command();  // cmd_reps.cpp: draw episode parameters from a policy
Command localize_command();         // cmd_localize.cpp: cross-validate in-hand localization
Command localize_fit_command();     // cmd_localize.cpp: fit and save a localization model
Command localize_infer_command();   // cmd_localize.cpp: apply a saved model to grasps
Command localize_synth_command();   // cmd_localize.cpp: synthetic grasp dataset
Command reproduce_localization_command();  // cmd_reproduce_localization.cpp: Tables 4.1/4.2, Fig. 2.3
Command actions_command();             // cmd_actions.cpp: in-hand push / pull recordings
Command reproduce_all_command();       // cmd_reproduce.cpp: every experiment, one report
Command reproduce_timeseries_command();  // cmd_reproduce.cpp: the time-series experiment (Fig. 4.3)
Command robot_info_command();  // cmd_robot.cpp: a URDF robot's links, joints, pads
Command robot_fk_command();    // cmd_robot.cpp: forward kinematics of a URDF robot
Command sensor_synth_log_command();    // cmd_sensor.cpp: a press log of a known sensor
Command sensor_fit_command();          // cmd_sensor.cpp: calibrate a sensor file from a press log
#ifdef TACTUS_HAVE_RENDER
Command render_command();  // cmd_render.cpp: needs the renderer (built with the app)
#endif

}  // namespace tactus::cli
