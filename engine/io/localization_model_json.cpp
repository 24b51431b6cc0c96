#include "engine/io/localization_model_json.hpp"

#include <cmath>
#include <stdexcept>

#include "algorithms/common/error.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/json_fields.hpp"

namespace tactus::io {

namespace {

namespace jf = json_fields;
namespace loc = localization;
using Json = jf::Json;

double positive(const Json& obj, const std::string& key, const std::string& where) {
  const std::string at = where + "." + key;
  const double v = jf::finite_number(jf::member(obj, key, where), at);
  if (!(v > 0.0)) throw InputError(at + ": must be > 0");
  return v;
}

double non_negative(const Json& obj, const std::string& key, const std::string& where) {
  const std::string at = where + "." + key;
  const double v = jf::finite_number(jf::member(obj, key, where), at);
  if (v < 0.0) throw InputError(at + ": must be >= 0");
  return v;
}

int int_in(const Json& obj, const std::string& key, int lo, int hi, const std::string& where) {
  return static_cast<int>(jf::integer(jf::member(obj, key, where), lo, hi, where + "." + key));
}

Json mean_shift_json(const loc::MeanShiftParams& p) {
  return {{"max_iterations", p.max_iterations}, {"tolerance", p.tolerance}, {"max_starts", p.max_starts},
          {"start_spacing", p.start_spacing},   {"merge_distance", p.merge_distance}};
}

loc::MeanShiftParams mean_shift_from(const Json& j, const std::string& where) {
  loc::MeanShiftParams p;
  p.max_iterations = int_in(j, "max_iterations", 1, 100000, where);
  p.tolerance = positive(j, "tolerance", where);
  p.max_starts = int_in(j, "max_starts", 0, 100000000, where);
  p.start_spacing = non_negative(j, "start_spacing", where);
  p.merge_distance = non_negative(j, "merge_distance", where);
  return p;
}

loc::Se2Bandwidth bandwidth_from(const Json& j, const std::string& where) {
  return {positive(j, "bandwidth_position_m", where), positive(j, "bandwidth_angle_rad", where)};
}

Json pose_list(const Se2& p) { return Json::array({p.x, p.y, p.theta}); }

Json angle_prior_json(const loc::AnglePriorParams& p) {
  return {{"from_training", p.from_training}, {"margin_rad", p.margin_rad}, {"fill_gap_rad", p.fill_gap_rad}};
}

// Optional (absent in files written before it existed: every angle is reachable there).
loc::AnglePriorParams angle_prior_from(const Json& params, const std::string& where) {
  loc::AnglePriorParams p;
  if (!params.is_object() || !params.contains("angle_prior")) {
    p.from_training = false;
    return p;
  }
  const std::string at = where + ".angle_prior";
  const Json& j = params.at("angle_prior");
  p.from_training = jf::boolean(jf::member(j, "from_training", at), at + ".from_training");
  p.margin_rad = non_negative(j, "margin_rad", at);
  p.fill_gap_rad = non_negative(j, "fill_gap_rad", at);
  return p;
}

// The training angles of a model's reachable set (absent or empty: every angle).
Json reachable_json(const loc::ReachableAngles& r) { return r.angles(); }

loc::ReachableAngles reachable_from(const Json& data, const loc::AnglePriorParams& prior, const std::string& where) {
  if (!prior.from_training || !data.is_object() || !data.contains("reachable_angles_rad")) return {};
  const Eigen::VectorXd a = jf::vector(data.at("reachable_angles_rad"), where + ".reachable_angles_rad");
  return {std::vector<double>(a.data(), a.data() + a.size()), prior.margin_rad, prior.fill_gap_rad};
}

Se2 pose_from(const Eigen::VectorXd& v) { return {v[0], v[1], v[2]}; }

loc::VotingParams voting_params_from(const Json& j, const std::string& where) {
  loc::VotingParams p;
  p.neighbors = int_in(j, "neighbors", 1, 100000, where);
  p.epsilon_kpa = positive(j, "epsilon_kpa", where);
  p.bandwidth = bandwidth_from(j, where);
  p.use_patch_orientation = jf::boolean(jf::member(j, "use_patch_orientation", where), where + ".use_patch_orientation");
  p.grid_rotations = int_in(j, "grid_rotations", 1, 4, where);
  p.mean_shift = mean_shift_from(jf::member(j, "mean_shift", where), where + ".mean_shift");
  p.prior = angle_prior_from(j, where);
  return p;
}

loc::IcpParams icp_params_from(const Json& j, const std::string& where) {
  loc::IcpParams p;
  p.appearance_weight_cm_per_kpa = non_negative(j, "appearance_weight_cm_per_kpa", where);
  p.max_iterations = int_in(j, "max_iterations", 1, 100000, where);
  p.tolerance_cm = non_negative(j, "tolerance_cm", where);
  p.threshold_cm = non_negative(j, "threshold_cm", where);
  const std::string init = jf::text(jf::member(j, "init", where), where + ".init");
  try {
    p.init = loc::icp_init_from_name(init);
  } catch (const std::invalid_argument& e) {
    throw InputError(where + ".init: " + e.what());
  }
  p.starts = int_in(j, "starts", 1, 100000, where);
  p.merge_position_m = non_negative(j, "merge_position_m", where);
  p.merge_angle_rad = non_negative(j, "merge_angle_rad", where);
  p.prior = angle_prior_from(j, where);
  return p;
}

loc::PhorParams phor_params_from(const Json& j, const std::string& where) {
  loc::PhorParams p;
  p.codebook_size = int_in(j, "codebook_size", 1, 100000, where);
  p.kmeans_iterations = int_in(j, "kmeans_iterations", 1, 100000, where);
  p.particles = int_in(j, "particles", 1, 10000000, where);
  p.bandwidth = bandwidth_from(j, where);
  p.mean_shift = mean_shift_from(jf::member(j, "mean_shift", where), where + ".mean_shift");
  p.prior = angle_prior_from(j, where);
  return p;
}

Json matrix_of_columns(const Eigen::MatrixXd& m) { return jf::matrix_json(m.transpose()); }

}  // namespace

Json voting_params_json(const loc::VotingParams& p) {
  return {{"neighbors", p.neighbors},
          {"epsilon_kpa", p.epsilon_kpa},
          {"bandwidth_position_m", p.bandwidth.position_m},
          {"bandwidth_angle_rad", p.bandwidth.angle_rad},
          {"use_patch_orientation", p.use_patch_orientation},
          {"grid_rotations", p.grid_rotations},
          {"mean_shift", mean_shift_json(p.mean_shift)},
          {"angle_prior", angle_prior_json(p.prior)}};
}

Json icp_params_json(const loc::IcpParams& p) {
  return {{"appearance_weight_cm_per_kpa", p.appearance_weight_cm_per_kpa},
          {"max_iterations", p.max_iterations},
          {"tolerance_cm", p.tolerance_cm},
          {"threshold_cm", p.threshold_cm},
          {"init", loc::icp_init_name(p.init)},
          {"starts", p.starts},
          {"merge_position_m", p.merge_position_m},
          {"merge_angle_rad", p.merge_angle_rad},
          {"angle_prior", angle_prior_json(p.prior)}};
}

Json phor_params_json(const loc::PhorParams& p) {
  return {{"codebook_size", p.codebook_size},
          {"kmeans_iterations", p.kmeans_iterations},
          {"particles", p.particles},
          {"bandwidth_position_m", p.bandwidth.position_m},
          {"bandwidth_angle_rad", p.bandwidth.angle_rad},
          {"mean_shift", mean_shift_json(p.mean_shift)},
          {"angle_prior", angle_prior_json(p.prior)}};
}

Json localization_model_to_json(const LocalizationModelFile& f) {
  Json doc;
  doc["format"] = kLocalizationModelFormat;
  doc["version"] = kLocalizationModelVersion;
  doc["method"] = loc::method_name(loc::model_method(f.model));
  doc["object"] = f.object;
  doc["symmetry_deg"] = f.symmetry_deg;
  doc["features"] = {{"threshold_kpa", f.features.threshold_kpa}, {"frames", frame_choice_name(f.frames)}};
  if (f.frames == FrameChoice::kFuse) {
    Json phases = Json::array();
    for (const FramePhase p : f.fuse_phases) phases.push_back(frame_phase_name(p));
    doc["features"]["fuse_phases"] = std::move(phases);
  }
  doc["trained_on"] = {{"file", f.trained_on_file}, {"grasps", f.trained_on_grasps}};
  if (f.spread_scale) {
    const SpreadScaleRecord& s = *f.spread_scale;
    doc["spread_scale"] = {{"position", s.position}, {"angle", s.angle}, {"trials", s.trials}, {"folds", s.folds}};
  }
  Json data;
  if (const auto* v = std::get_if<loc::VotingModel>(&f.model)) {
    doc["params"] = voting_params_json(v->params);
    Eigen::MatrixXd rel(v->size(), 3);
    for (int i = 0; i < v->size(); ++i) {
      rel.row(i) << v->rel_position_m(0, i), v->rel_position_m(1, i), v->rel_theta[static_cast<std::size_t>(i)];
    }
    data["appearance_kpa"] = matrix_of_columns(v->appearances.points());
    data["relative_pose"] = jf::matrix_json(rel);
    data["reachable_angles_rad"] = reachable_json(v->reachable);
  } else if (const auto* i = std::get_if<loc::IcpModel>(&f.model)) {
    doc["params"] = icp_params_json(i->params);
    data["points_m"] = matrix_of_columns(i->points_m);
    data["appearance_kpa"] = matrix_of_columns(i->appearances_kpa);
    data["reachable_angles_rad"] = reachable_json(i->reachable);
  } else {
    const auto& p = std::get<loc::PhorModel>(f.model);
    doc["params"] = phor_params_json(p.params);
    data["codebook_kpa"] = matrix_of_columns(p.codebook_kpa);
    data["correction"] = pose_list(p.correction);
    Json nodes = Json::array();
    for (const auto& n : p.nodes) {
      Json parts = Json::array();
      for (const auto& t : n.to_parent) parts.push_back(pose_list(t));
      nodes.push_back({{"children", n.children}, {"parent", n.parent}, {"to_parent", parts}});
    }
    data["nodes"] = std::move(nodes);
    data["reachable_angles_rad"] = reachable_json(p.reachable);
  }
  doc["model"] = std::move(data);
  return doc;
}

LocalizationModelFile localization_model_from_json(const Json& doc, const std::string& source) {
  jf::require_format(doc, kLocalizationModelFormat, kLocalizationModelVersion, source);
  LocalizationModelFile f;
  const std::string method_name = jf::text(jf::member(doc, "method", source), source + ": method");
  loc::Method method;
  try {
    method = loc::method_from_name(method_name);
  } catch (const std::invalid_argument& e) {
    throw InputError(source + ": method: " + e.what());
  }
  f.object = jf::text(jf::member(doc, "object", source), source + ": object");
  f.symmetry_deg = jf::finite_number(jf::member(doc, "symmetry_deg", source), source + ": symmetry_deg");
  const std::string fw = source + ": features";
  const Json& features = jf::member(doc, "features", source);
  f.features.threshold_kpa = jf::finite_number(jf::member(features, "threshold_kpa", fw), fw + ".threshold_kpa");
  const std::string frames = jf::text(jf::member(features, "frames", fw), fw + ".frames");
  try {
    f.frames = frame_choice_from_name(frames);
  } catch (const InputError& e) {
    throw InputError(fw + ".frames: " + e.what());
  }
  if (f.frames == FrameChoice::kFuse && features.contains("fuse_phases")) {
    const std::string at = fw + ".fuse_phases";
    const Json& list = features.at("fuse_phases");
    if (!list.is_array() || list.empty()) throw InputError(at + ": expected a non-empty list of phase names");
    f.fuse_phases.clear();
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string item = at + "[" + std::to_string(i) + "]";
      const std::string name = jf::text(list[i], item);
      try {
        f.fuse_phases.push_back(frame_phase_from_name(name));
      } catch (const InputError& e) {
        throw InputError(item + ": " + e.what());
      }
    }
  }
  if (doc.contains("spread_scale")) {
    const std::string sw = source + ": spread_scale";
    const Json& sc = doc.at("spread_scale");
    if (!sc.is_object()) throw InputError(sw + ": expected an object {position, angle, trials, folds}");
    SpreadScaleRecord r;
    r.position = positive(sc, "position", sw);
    r.angle = positive(sc, "angle", sw);
    r.trials = int_in(sc, "trials", 0, 100000000, sw);
    r.folds = int_in(sc, "folds", 0, 100, sw);
    f.spread_scale = r;
  }
  const std::string tw = source + ": trained_on";
  const Json& trained = jf::member(doc, "trained_on", source);
  f.trained_on_file = jf::text(jf::member(trained, "file", tw), tw + ".file");
  f.trained_on_grasps = int_in(trained, "grasps", 0, 100000000, tw);
  const std::string pw = source + ": params";
  const Json& params = jf::member(doc, "params", source);
  const std::string mw = source + ": model";
  const Json& data = jf::member(doc, "model", source);
  try {
    switch (method) {
      case loc::Method::kVoting: {
        const loc::VotingParams p = voting_params_from(params, pw);
        const Eigen::MatrixXd app = jf::matrix(jf::member(data, "appearance_kpa", mw), mw + ".appearance_kpa", -1, loc::kPatchCells);
        const Eigen::MatrixXd rel = jf::matrix(jf::member(data, "relative_pose", mw), mw + ".relative_pose", app.rows(), 3);
        Eigen::Matrix2Xd rel_pos = rel.leftCols(2).transpose();
        std::vector<double> rel_theta(rel.col(2).data(), rel.col(2).data() + rel.rows());
        f.model = loc::make_voting_model(p, app.transpose(), std::move(rel_pos), std::move(rel_theta),
                                         reachable_from(data, p.prior, mw));
        break;
      }
      case loc::Method::kIcp: {
        const loc::IcpParams p = icp_params_from(params, pw);
        const Eigen::MatrixXd pts = jf::matrix(jf::member(data, "points_m", mw), mw + ".points_m", -1, 2);
        const Eigen::MatrixXd app = jf::matrix(jf::member(data, "appearance_kpa", mw), mw + ".appearance_kpa", pts.rows(), loc::kPatchCells);
        f.model = loc::make_icp_model(p, pts.transpose(), app.transpose(), reachable_from(data, p.prior, mw));
        break;
      }
      case loc::Method::kPhor: {
        loc::PhorModel m;
        m.params = phor_params_from(params, pw);
        m.codebook_kpa = jf::matrix(jf::member(data, "codebook_kpa", mw), mw + ".codebook_kpa", -1, loc::kPatchCells).transpose();
        m.correction = pose_from(jf::vector(jf::member(data, "correction", mw), mw + ".correction", 3));
        const Json& nodes = jf::member(data, "nodes", mw);
        if (!nodes.is_array()) throw InputError(mw + ".nodes: expected a list of nodes");
        for (std::size_t n = 0; n < nodes.size(); ++n) {
          const std::string at = mw + ".nodes[" + std::to_string(n) + "]";
          loc::PhorNode node;
          const Json& children = jf::member(nodes[n], "children", at);
          if (!children.is_array()) throw InputError(at + ".children: expected a list of node indices");
          for (std::size_t c = 0; c < children.size(); ++c) {
            node.children.push_back(static_cast<int>(
                jf::integer(children[c], 0, 100000000, at + ".children[" + std::to_string(c) + "]")));
          }
          node.parent = int_in(nodes[n], "parent", -1, 100000000, at);
          const Eigen::MatrixXd t = jf::matrix(jf::member(nodes[n], "to_parent", at), at + ".to_parent", -1, 3);
          for (Eigen::Index r = 0; r < t.rows(); ++r) node.to_parent.push_back({t(r, 0), t(r, 1), t(r, 2)});
          m.nodes.push_back(std::move(node));
        }
        m.reachable = reachable_from(data, m.params.prior, mw);
        loc::validate_phor_model(m);
        f.model = std::move(m);
        break;
      }
    }
  } catch (const std::invalid_argument& e) {
    throw InputError(mw + ": " + e.what());
  }
  return f;
}

void write_localization_model(const std::filesystem::path& path, const LocalizationModelFile& file) {
  write_file_atomic(path, localization_model_to_json(file).dump() + "\n");
}

LocalizationModelFile read_localization_model(const std::filesystem::path& path) {
  const std::string source = path.string();
  return localization_model_from_json(jf::parse(read_file(path), source), source);
}

}  // namespace tactus::io
