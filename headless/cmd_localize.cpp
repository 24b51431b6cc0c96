#include <algorithm>
// tactus-headless localize, localize fit, localize infer, localize synth: in-hand localization
// (docs/localization.md).
#include <string>
#include <vector>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "algorithms/common/rng.hpp"
#include "algorithms/localization/pose_error.hpp"
#include "algorithms/localization/synthetic.hpp"
#include "engine/io/grasp_dataset.hpp"
#include "engine/io/localization_model_json.hpp"
#include "engine/report/localization_report.hpp"
#include "engine/tasks/localization_eval.hpp"
#include "headless/commands.hpp"

namespace tactus::cli {

namespace {

namespace loc = localization;

constexpr double kCmPerM = 100.0;

const std::vector<std::string> kMethods = {"voting", "icp", "phor"};

// Options of the features and of every method; a method ignores the others' options.
std::vector<OptionSpec> method_options() {
  return {
      {"--threshold-kpa", "T", "a cell is an observation above T kPa, 0 .. 1000 (default 2)"},
      {"--frames", "last|mean|fuse", "image of a grasp: its last frame, the mean of its frames, or fuse: every frame votes (models from the mean) (default last)"},
      {"--explore", "", "also use the grasps' exploratory frames (a re-grasp further along the handle: `grasps --regrasp-cm`), tracked by the commanded hand motion"},
      {"--fuse-phases", "LIST", "with --frames fuse: the phases whose frames vote, comma-separated from closing,settling,rest,lift (default rest: the most accurate, docs/localization.md; files without `grasps --phases` have rest frames only)"},
      {"--neighbors", "K", "voting: nearest appearances per patch, 1 .. 1000 (default 5)"},
      {"--bandwidth-cm", "H", "voting, phor: kernel bandwidth of positions, 0.01 .. 100 (default voting 2, phor 1)"},
      {"--bandwidth-deg", "A", "voting, phor: kernel bandwidth of angles, 0.1 .. 180 (default voting 20, phor 15)"},
      {"--relative-pose", "patch|hand", "voting: relative poses in the patch's frame or, as the thesis writes, in hand axes (default patch)"},
      {"--grid-rotations", "1|2|4", "voting: also store each training patch turned by quarter/half turns (default 4; 1 with --relative-pose hand)"},
      {"--mean-shift-starts", "N", "voting, phor: mean-shift starts, 0 = from every particle, 0 .. 1000000 (default 64)"},
      {"--angle-prior", "training|any", "every method: only angles within the margin of a training grasp's angle are reachable (default training; any = the thesis)"},
      {"--angle-margin-deg", "M", "margin of the reachable angles beyond the training angles, 0 .. 180 (default 20)"},
      {"--angle-gap-deg", "G", "gaps between neighbouring training angles up to G wide are reachable too, 0 .. 360 (default 120)"},
      {"--icp-init", "identity|centroid|multistart", "icp: initialization (default multistart; identity is the thesis's)"},
      {"--icp-starts", "N", "icp: rotations tried by multistart, 1 .. 360 (default 12)"},
      {"--icp-weight", "W", "icp: appearance weight w, cm per kPa, 0 .. 1000 (default 0.001)"},
      {"--icp-iterations", "N", "icp: iteration cap, 1 .. 10000 (default 50)"},
      {"--codebook", "K", "phor: appearance codebook size, 1 .. 10000 (default 32)"},
      {"--particles", "M", "phor: particles per density and message, 10 .. 100000 (default 1000)"},
      {"--calibration-folds", "F", "scale the reported spread by an inner cross-validation (localize: on each fold's training grasps; localize fit: on all grasps, stored in the model file), F inner folds, 0 = the methods' raw spread, 0 .. 100 (default 5)"},
      {"--calibration-trials", "N", "training grasps localized by the inner cross-validation, 1 .. 100000 (default 20)"},
      {"--seed", "N", "seed of every random choice (default 0)"},
  };
}

std::vector<OptionSpec> with(std::vector<OptionSpec> head, const std::vector<OptionSpec>& tail) {
  head.insert(head.end(), tail.begin(), tail.end());
  return head;
}

loc::Method method_arg(const Args& args) { return loc::method_from_name(args.choice("--method", kMethods)); }

// A method's own options given with another method would be silently ignored; say so instead.
void reject_options_of_other_methods(const Args& args, loc::Method method) {
  struct Scope {
    const char* flag;
    std::vector<loc::Method> methods;
    const char* names;
  };
  using M = loc::Method;
  const Scope scopes[] = {
      {"--neighbors", {M::kVoting}, "voting"},
      {"--relative-pose", {M::kVoting}, "voting"},
      {"--grid-rotations", {M::kVoting}, "voting"},
      {"--bandwidth-cm", {M::kVoting, M::kPhor}, "voting and phor"},
      {"--bandwidth-deg", {M::kVoting, M::kPhor}, "voting and phor"},
      {"--mean-shift-starts", {M::kVoting, M::kPhor}, "voting and phor"},
      {"--icp-init", {M::kIcp}, "icp"},
      {"--icp-starts", {M::kIcp}, "icp"},
      {"--icp-weight", {M::kIcp}, "icp"},
      {"--icp-iterations", {M::kIcp}, "icp"},
      {"--codebook", {M::kPhor}, "phor"},
      {"--particles", {M::kPhor}, "phor"},
  };
  for (const auto& sc : scopes) {
    if (!args.has(sc.flag)) continue;
    if (std::find(sc.methods.begin(), sc.methods.end(), method) != sc.methods.end()) continue;
    throw InputError(args.prefix() + ": " + sc.flag + " applies to " + sc.names + " only, not to --method " + loc::method_name(method));
  }
}

tasks::LocalizationSetup setup_from(const Args& args, loc::Method method) {
  tasks::LocalizationSetup s;
  s.method = method;
  s.seed = args.seed();
  s.features.threshold_kpa = args.number_or("--threshold-kpa", 2.0, 0.0, 1000.0);
  s.frames = io::frame_choice_from_name(args.choice_or("--frames", {"last", "mean", "fuse"}, "last"));
  s.explore = args.has("--explore");
  if (args.has("--fuse-phases")) {
    if (s.frames != io::FrameChoice::kFuse) throw InputError(args.prefix() + ": --fuse-phases needs --frames fuse");
    s.fuse_phases.clear();
    std::string list = args.text("--fuse-phases");
    std::size_t start = 0;
    while (start <= list.size()) {
      const std::size_t end = std::min(list.find(',', start), list.size());
      const std::string name = list.substr(start, end - start);
      try {
        s.fuse_phases.push_back(io::frame_phase_from_name(name));
      } catch (const InputError& e) {
        throw InputError(args.prefix() + ": --fuse-phases: " + e.what());
      }
      start = end + 1;
    }
  }
  s.calibration_folds = static_cast<int>(args.integer_or("--calibration-folds", 5, 0, 100));
  s.calibration_trials = static_cast<int>(args.integer_or("--calibration-trials", 20, 1, 100000));
  auto& v = s.params.voting;
  v.bandwidth = {0.02, deg_to_rad(20.0)};
  v.neighbors = static_cast<int>(args.integer_or("--neighbors", 5, 1, 1000));
  const std::string rel = args.choice_or("--relative-pose", {"patch", "hand"}, "patch");
  v.use_patch_orientation = rel == "patch";
  v.grid_rotations = static_cast<int>(args.integer_or("--grid-rotations", v.use_patch_orientation ? 4 : 1, 1, 4));
  if (v.grid_rotations == 3) {
    throw InputError(args.prefix() + ": --grid-rotations: '3' is not allowed; choose 1|2|4");
  }
  if (v.grid_rotations > 1 && !v.use_patch_orientation) {
    throw InputError(args.prefix() + ": --grid-rotations " + std::to_string(v.grid_rotations) +
                     " needs --relative-pose patch (turned patches keep their pose only in the patch's frame)");
  }
  auto& p = s.params.phor;
  const bool voting = method == loc::Method::kVoting;
  const double h_cm = args.number_or("--bandwidth-cm", voting ? 2.0 : 1.0, 0.01, 100.0);
  const double h_deg = args.number_or("--bandwidth-deg", voting ? 20.0 : 15.0, 0.1, 180.0);
  v.bandwidth = {h_cm / kCmPerM, deg_to_rad(h_deg)};
  p.bandwidth = v.bandwidth;
  const int starts = static_cast<int>(args.integer_or("--mean-shift-starts", 64, 0, 1000000));
  v.mean_shift.max_starts = starts;
  p.mean_shift.max_starts = starts;
  p.codebook_size = static_cast<int>(args.integer_or("--codebook", 32, 1, 10000));
  p.particles = static_cast<int>(args.integer_or("--particles", 1000, 10, 100000));
  loc::AnglePriorParams prior;
  prior.from_training = args.choice_or("--angle-prior", {"training", "any"}, "training") == "training";
  prior.margin_rad = deg_to_rad(args.number_or("--angle-margin-deg", 20.0, 0.0, 180.0));
  prior.fill_gap_rad = deg_to_rad(args.number_or("--angle-gap-deg", 120.0, 0.0, 360.0));
  v.prior = prior;
  p.prior = prior;
  s.params.icp.prior = prior;
  reject_options_of_other_methods(args, method);
  auto& i = s.params.icp;
  i.init = loc::icp_init_from_name(args.choice_or("--icp-init", {"identity", "centroid", "multistart"}, "multistart"));
  i.starts = static_cast<int>(args.integer_or("--icp-starts", 12, 1, 360));
  i.appearance_weight_cm_per_kpa = args.number_or("--icp-weight", 0.001, 0.0, 1000.0);
  i.max_iterations = static_cast<int>(args.integer_or("--icp-iterations", 50, 1, 10000));
  return s;
}

int modes_arg(const Args& args) { return static_cast<int>(args.integer_or("--modes", 3, 0, 1000)); }

const OptionSpec kModesOption{"--modes", "N", "modes listed per estimate, 0 .. 1000 (default 3)"};
const OptionSpec kJsonOption{"--json", "", "print one JSON object"};

// ------------------------------------------------------------------ localize (cross-validation)

Command evaluate_command() {
  CommandSpec spec{
      "localize",
      "cross-validate an in-hand localization method on a grasp dataset (loo or l10o)",
      "loo: a model from all grasps but one localizes that one, for every grasp. l10o: the grasps\n"
      "are shuffled with --seed and cut into groups of --group-size; a model from the other grasps\n"
      "localizes each group's observations combined, every grasp mapped into the hand plane of the\n"
      "group's first grasp by the known relative motion (the same pose observed ten times).\n"
      "Errors: position in cm, angle in degrees modulo the object's symmetry. The dataset format\n"
      "is described in docs/localization.md.",
      with({{"--data", "FILE", "grasp dataset (JSON Lines, format tactus.grasp-dataset)"},
            {"--method", "voting|icp|phor", "localization method"},
            {"--cv", "loo|l10o", "cross-validation scheme"},
            {"--group-size", "N", "l10o: grasps per held-out group, 1 .. grasps - 1 (default 10)"},
            kModesOption,
            kJsonOption},
           method_options())};
  return {spec, [](const Args& args) {
            const std::string path = args.text("--data");
            const loc::Method method = method_arg(args);
            const std::string cv_name = args.choice("--cv", {"loo", "l10o"});
            const auto setup = setup_from(args, method);
            const int group_size = static_cast<int>(args.integer_or("--group-size", 10, 1, 100000000));
            if (cv_name == "loo" && args.has("--group-size")) {
              throw InputError(args.prefix() + ": --group-size applies to --cv l10o only (leave-one-out holds out one grasp)");
            }
            const int max_modes = modes_arg(args);
            const io::GraspDataset data = io::read_grasp_dataset(path);
            const auto cv = cv_name == "loo" ? tasks::CrossValidation::kLeaveOneOut : tasks::CrossValidation::kLeaveGroupOut;
            progress("localize: " + loc::method_name(method) + " " + cv_name + " on " + std::to_string(data.grasps.size()) +
                     " grasps of " + data.object);
            const auto ev = tasks::evaluate_localization(data, setup, cv, group_size);
            const Json out = report::localization_evaluation_json(path, data, setup, ev, cv_name, max_modes);
            print_result(out, args.has("--json"));
            return 0;
          }};
}

// ------------------------------------------------------------------ localize fit

Command fit_command() {
  CommandSpec spec{
      "localize fit",
      "build an in-hand localization model from every grasp of a dataset and save it",
      "Every grasp needs its true pose. The model file (format tactus.localization-model) keeps\n"
      "the method, its parameters and the feature settings, so `localize infer` applies it as fit,\n"
      "and the spread scale fitted by an inner cross-validation on the grasps (--calibration-folds),\n"
      "by which `localize infer` scales every mode's covariance.",
      with({{"--data", "FILE", "grasp dataset (JSON Lines, format tactus.grasp-dataset)"},
            {"--method", "voting|icp|phor", "localization method"},
            {"--out", "MODEL", "model file to write (JSON)"},
            kJsonOption},
           method_options())};
  return {spec, [](const Args& args) {
            const std::string path = args.text("--data");
            const loc::Method method = method_arg(args);
            const std::string out_path = args.text("--out");
            const auto setup = setup_from(args, method);
            const io::GraspDataset data = io::read_grasp_dataset(path);
            if (data.grasps.empty()) throw InputError(path + ": no grasps to build a model from");
            const Json out = report::fit_localization_model(path, data, setup, out_path);
            print_result(out, args.has("--json"));
            return 0;
          }};
}

// ------------------------------------------------------------------ localize infer

Command infer_command() {
  CommandSpec spec{
      "localize infer",
      "estimate the in-hand pose of every grasp of a dataset with a saved model",
      "Each grasp is localized on its own, with the model's feature settings. Every mode's cov is\n"
      "scaled by the model file's spread_scale (a file without one: factor 1); `spread_scale` in\n"
      "the output says which. Where the file has true poses, errors are printed too (angle modulo\n"
      "the model's object symmetry).",
      {{"--model", "MODEL", "model file from `localize fit`"},
       {"--data", "FILE", "grasp dataset (true poses optional)"},
       {"--explore", "", "also use the grasps' exploratory frames (re-grasp), mapped by their commanded hand motion"},
       kModesOption,
       {"--seed", "N", "seed of PHOR's sampling (default 0)"},
       kJsonOption}};
  return {spec, [](const Args& args) {
            const std::string model_path = args.text("--model");
            const std::string path = args.text("--data");
            const int max_modes = modes_arg(args);
            const io::LocalizationModelFile file = io::read_localization_model(model_path);
            const io::GraspDataset data = io::read_grasp_dataset(path);
            if (data.object != file.object) {
              throw InputError(path + ": the grasps are of '" + data.object + "' but " + model_path +
                               " was fit on '" + file.object + "'");
            }
            const Json out = report::infer_localization(model_path, file, path, data, max_modes, args.seed(), args.has("--explore"));
            print_result(out, args.has("--json"));
            return 0;
          }};
}

// ------------------------------------------------------------------ localize synth

Command synth_command() {
  std::string tools;
  for (const auto& n : loc::synthetic_tool_names()) tools += (tools.empty() ? "" : "|") + n;
  CommandSpec spec{
      "localize synth",
      "write a grasp dataset of synthetic tactile images (no physics) to try the localization",
      "Each grasp puts the tool at a random in-hand pose (its grip point within 2 cm of the hand\n"
      "origin, a random angle) and samples a parabolic pressure profile at the cells of the\n"
      "thesis's two pads, with Gaussian noise and per-cell gain errors. Tools: tapered-handle\n"
      "(no symmetry), knob-handle, handle (uniform: 180-degree ambiguities), tape (symmetric).",
      {{"--tool", tools, "synthetic tool"},
       {"--count", "N", "number of grasps, 1 .. 100000"},
       {"--out", "FILE", "dataset file to write (JSON Lines)"},
       {"--noise-kpa", "S", "additive pressure noise (standard deviation), 0 .. 100 (default 0.5)"},
       {"--gain-sd", "G", "relative per-cell gain error, 0 .. 1 (default 0.05)"},
       {"--seed", "N", "seed of the poses and the noise (default 0)"},
       kJsonOption}};
  return {spec, [](const Args& args) {
            const loc::SyntheticTool tool = loc::synthetic_tool(args.choice("--tool", loc::synthetic_tool_names()));
            const int count = static_cast<int>(args.integer("--count", 1, 100000));
            const std::string out_path = args.text("--out");
            loc::SyntheticNoise noise;
            noise.pressure_sd_kpa = args.number_or("--noise-kpa", 0.5, 0.0, 100.0);
            noise.gain_sd = args.number_or("--gain-sd", 0.05, 0.0, 1.0);
            const std::uint64_t seed = args.seed();
            io::GraspDataset d;
            d.object = tool.name;
            d.symmetry_deg = tool.symmetry_deg;
            d.layout = SensorLayout::thesis_default();
            d.grip_force_n = 0.0;
            d.seed = seed;
            d.source = "synthetic";
            d.notes = "synthetic images (algorithms/localization/synthetic.hpp), no physics; grip_force_n is not modelled";
            d.info = {{"noise_kpa", noise.pressure_sd_kpa}, {"gain_sd", noise.gain_sd}};
            const Rng root(seed);
            for (int i = 0; i < count; ++i) {
              Rng rng = root.split(static_cast<std::uint64_t>(i));
              const Se2 pose = loc::random_grasp_pose(tool, rng);
              io::GraspRecord g;
              g.index = i;
              g.true_pose = tasks::in_hand_from_pose(pose);
              g.frames.push_back({0.0, loc::synthetic_image(tool, pose, d.layout, noise, rng), std::nullopt, std::nullopt});
              d.grasps.push_back(std::move(g));
            }
            io::write_grasp_dataset(out_path, d);
            Json out;
            out["out"] = out_path;
            out["tool"] = tool.name;
            out["grasps"] = count;
            out["symmetry_deg"] = tool.symmetry_deg;
            out["seed"] = seed;
            print_result(out, args.has("--json"));
            return 0;
          }};
}

}  // namespace

Command localize_command() { return evaluate_command(); }
Command localize_fit_command() { return fit_command(); }
Command localize_infer_command() { return infer_command(); }
Command localize_synth_command() { return synth_command(); }

}  // namespace tactus::cli
