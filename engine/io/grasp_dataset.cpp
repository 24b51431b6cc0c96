#include "engine/io/grasp_dataset.hpp"

#include <cmath>
#include <set>

#include "algorithms/common/error.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/json_fields.hpp"
#include "engine/io/layout_json.hpp"

namespace tactus::io {

namespace {

namespace jf = json_fields;
using Json = jf::Json;

// Cell centres are written in cm rounded to 1e-9 cm (0.1 nm), so a grid written from metres
// reads as "-7.5" instead of "-7.500000000000001"; far below any calibration's precision.
constexpr int kCellCentreDecimals = 9;


bool valid_symmetry(double deg) {
  if (deg == 0.0) return true;
  if (!(deg > 0.0 && deg <= 360.0)) return false;
  const double n = 360.0 / deg;
  return std::abs(n - std::round(n)) < 1e-9;
}

Json info_json(const std::map<std::string, double>& info) {
  Json j = Json::object();
  for (const auto& [k, v] : info) j[k] = v;
  return j;
}

std::map<std::string, double> info_from_json(const Json& j, const std::string& where) {
  jf::require_object(j, where);
  std::map<std::string, double> out;
  for (const auto& [k, v] : j.items()) out[k] = jf::finite_number(v, where + "." + k);
  return out;
}

void check_info(const std::map<std::string, double>& info, const std::string& where) {
  for (const auto& [k, v] : info) {
    if (k.empty()) throw InputError(where + ": info names must not be empty");
    if (!std::isfinite(v)) throw InputError(where + ": info '" + k + "' is not a finite number");
  }
}

Json pose_json(const scene::InHandPose& p) {
  return {{"x_cm", p.x_cm}, {"y_cm", p.y_cm}, {"angle_deg", p.angle_deg}};
}

scene::InHandPose read_pose(const Json& j, const std::string& at) {
  jf::require_known_keys(j, {"x_cm", "y_cm", "angle_deg"}, at);
  scene::InHandPose p;
  p.x_cm = jf::finite_number(jf::member(j, "x_cm", at), at + ".x_cm");
  p.y_cm = jf::finite_number(jf::member(j, "y_cm", at), at + ".y_cm");
  p.angle_deg = jf::finite_number(jf::member(j, "angle_deg", at), at + ".angle_deg");
  return p;
}

}  // namespace

std::string frame_choice_name(FrameChoice c) {
  switch (c) {
    case FrameChoice::kLast: return "last";
    case FrameChoice::kMean: return "mean";
    case FrameChoice::kFuse: return "fuse";
  }
  return "?";
}

FrameChoice frame_choice_from_name(const std::string& name) {
  if (name == "last") return FrameChoice::kLast;
  if (name == "mean") return FrameChoice::kMean;
  if (name == "fuse") return FrameChoice::kFuse;
  throw InputError("frames '" + name + "' is not allowed; choose last|mean|fuse");
}

std::string frame_phase_name(FramePhase p) {
  switch (p) {
    case FramePhase::kClosing: return "closing";
    case FramePhase::kSettling: return "settling";
    case FramePhase::kRest: return "rest";
    case FramePhase::kLift: return "lift";
  }
  return "?";
}

FramePhase frame_phase_from_name(const std::string& name) {
  for (FramePhase p : {FramePhase::kClosing, FramePhase::kSettling, FramePhase::kRest, FramePhase::kLift}) {
    if (name == frame_phase_name(p)) return p;
  }
  throw InputError("unknown frame phase '" + name + "'; choose closing|settling|rest|lift");
}

namespace {

bool same_pose(const std::optional<scene::InHandPose>& a, const std::optional<scene::InHandPose>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (a->x_cm == b->x_cm && a->y_cm == b->y_cm && a->angle_deg == b->angle_deg);
}

}  // namespace

std::vector<GraspStage> grasp_stages(const GraspRecord& grasp) {
  if (grasp.frames.empty()) throw InputError("grasp " + std::to_string(grasp.index) + " has no tactile frame");
  std::vector<GraspStage> stages(1);
  stages[0].true_pose = grasp.true_pose;
  std::optional<scene::InHandPose> run_hand;
  for (std::size_t f = 0; f < grasp.frames.size(); ++f) {
    const GraspFrame& fr = grasp.frames[f];
    if (!fr.hand_pose) {
      stages[0].frames.push_back(static_cast<int>(f));
      continue;
    }
    // One stage per commanded hand pose: the object's measured pose drifts by micrometres from
    // frame to frame while it rests, which must not split the stage.
    if (stages.size() == 1 || !same_pose(run_hand, fr.hand_pose)) {
      GraspStage s;
      s.hand_pose = *fr.hand_pose;
      stages.push_back(s);
      run_hand = fr.hand_pose;
    }
    // The stage's true pose: its last frame's (the most settled).
    stages.back().true_pose = fr.true_pose ? fr.true_pose : grasp.true_pose;
    stages.back().frames.push_back(static_cast<int>(f));
  }
  return stages;
}

std::vector<int> stage_rest_frames(const GraspRecord& grasp, const GraspStage& stage) {
  std::vector<int> rest;
  for (int f : stage.frames) {
    if (grasp.frames[static_cast<std::size_t>(f)].phase == FramePhase::kRest) rest.push_back(f);
  }
  return rest.empty() ? stage.frames : rest;
}

TactileImage stage_image(const GraspRecord& grasp, const GraspStage& stage) {
  if (stage.frames.empty()) throw InputError("grasp " + std::to_string(grasp.index) + ": a stage without frames");
  const std::vector<int> used = stage_rest_frames(grasp, stage);
  TactileImage mean = grasp.frames[static_cast<std::size_t>(used.front())].pressure;
  for (std::size_t k = 1; k < used.size(); ++k) {
    mean.pressure_kpa += grasp.frames[static_cast<std::size_t>(used[k])].pressure.pressure_kpa;
  }
  mean.pressure_kpa /= static_cast<double>(used.size());
  return mean;
}

TactileImage grasp_image(const GraspRecord& grasp, FrameChoice choice) {
  if (grasp.frames.empty()) throw InputError("grasp " + std::to_string(grasp.index) + " has no tactile frame");
  const GraspStage first = grasp_stages(grasp).front();
  if (choice == FrameChoice::kLast) {
    return grasp.frames[static_cast<std::size_t>(stage_rest_frames(grasp, first).back())].pressure;
  }
  return stage_image(grasp, first);
}

void validate_grasp_dataset(const GraspDataset& d) {
  const std::string where = "grasp dataset '" + d.object + "'";
  if (d.object.empty()) throw InputError("grasp dataset: the object name is empty");
  if (!valid_symmetry(d.symmetry_deg)) {
    throw InputError(where + ": symmetry_deg must be 0 or a divisor of 360, got " + std::to_string(d.symmetry_deg));
  }
  if (!d.layout || d.layout->pad_count() == 0) throw InputError(where + ": no sensor layout");
  for (int p = 0; p < d.layout->pad_count(); ++p) {
    const auto& pl = d.layout->pads[p];
    if (pl.cell_centers_m.cols() != pl.cells() || !pl.cell_centers_m.allFinite()) {
      throw InputError(where + ": pad " + std::to_string(p) + " needs " + std::to_string(pl.cells()) +
                       " finite cell centres");
    }
  }
  if (!std::isfinite(d.grip_force_n) || d.grip_force_n < 0.0) throw InputError(where + ": grip_force_n must be >= 0");
  if (d.source.empty()) throw InputError(where + ": source is empty");
  check_info(d.info, where);
  std::set<int> seen;
  for (const auto& g : d.grasps) {
    const std::string at = where + ": grasp " + std::to_string(g.index);
    if (g.index < 0) throw InputError(at + ": index must be >= 0");
    if (!seen.insert(g.index).second) throw InputError(at + ": index used twice");
    if (g.true_pose && !(std::isfinite(g.true_pose->x_cm) && std::isfinite(g.true_pose->y_cm) &&
                         std::isfinite(g.true_pose->angle_deg))) {
      throw InputError(at + ": true pose is not finite");
    }
    if (g.frames.empty()) throw InputError(at + ": no tactile frame");
    if (g.frames.front().hand_pose) {
      throw InputError(at + ", frame 0: has a hand_pose; the first frame defines the grasp's hand plane");
    }
    for (std::size_t f = 0; f < g.frames.size(); ++f) {
      const auto& fr = g.frames[f];
      const std::string af = at + ", frame " + std::to_string(f);
      if (!std::isfinite(fr.t_s)) throw InputError(af + ": time is not finite");
      for (const auto* p : {&fr.hand_pose, &fr.true_pose}) {
        if (*p && !(std::isfinite((*p)->x_cm) && std::isfinite((*p)->y_cm) && std::isfinite((*p)->angle_deg))) {
          throw InputError(af + ": hand_pose or true_pose is not finite");
        }
      }
      if (fr.true_pose && !fr.hand_pose && fr.phase == FramePhase::kRest) {
        throw InputError(af + ": true_pose without hand_pose on a rest frame; rest frames of the grasp's own hand plane use the grasp's true_pose");
      }
      if (fr.hand_pose && fr.phase != FramePhase::kRest) {
        throw InputError(af + ": a " + frame_phase_name(fr.phase) + " frame with a hand_pose; exploratory frames are at rest");
      }
      if (!fr.pressure.layout || fr.pressure.pressure_kpa.size() != d.layout->total_cells()) {
        throw InputError(af + ": expected " + std::to_string(d.layout->total_cells()) + " pressure values");
      }
      if (!fr.pressure.pressure_kpa.allFinite()) throw InputError(af + ": a pressure is not finite");
    }
    check_info(g.info, at);
  }
}

std::string format_grasp_dataset(const GraspDataset& d) {
  validate_grasp_dataset(d);
  Json header;
  header["format"] = kGraspDatasetFormat;
  header["version"] = kGraspDatasetVersion;
  header["object"] = d.object;
  header["symmetry_deg"] = d.symmetry_deg;
  header["grip_force_n"] = d.grip_force_n;
  header["seed"] = d.seed ? Json(*d.seed) : Json(nullptr);
  header["source"] = d.source;
  header["grasp_count"] = d.grasps.size();
  header["units"] = {{"position", "cm"}, {"angle", "deg"}, {"pressure", "kPa"}, {"time", "s"}};
  header["layout"] = layout_to_json(*d.layout, kCellCentreDecimals);
  if (!d.notes.empty()) header["notes"] = d.notes;
  if (!d.info.empty()) header["info"] = info_json(d.info);
  std::string out = header.dump() + "\n";
  for (const auto& g : d.grasps) {
    Json line;
    line["index"] = g.index;
    line["true_pose"] = g.true_pose ? pose_json(*g.true_pose) : Json(nullptr);
    Json frames = Json::array();
    for (const auto& f : g.frames) {
      // The image is written in the dataset's layout (same cell count, checked above).
      const TactileImage img(d.layout, f.pressure.pressure_kpa);
      Json fj = {{"t", f.t_s}, {"pressure_kpa", image_to_json(*img.layout, img.pressure_kpa.data())}};
      if (f.hand_pose) fj["hand_pose"] = pose_json(*f.hand_pose);
      if (f.true_pose) fj["true_pose"] = pose_json(*f.true_pose);
      if (f.phase != FramePhase::kRest) fj["phase"] = frame_phase_name(f.phase);
      frames.push_back(std::move(fj));
    }
    line["frames"] = std::move(frames);
    if (!g.info.empty()) line["info"] = info_json(g.info);
    out += line.dump() + "\n";
  }
  return out;
}

void write_grasp_dataset(const std::filesystem::path& path, const GraspDataset& dataset) {
  write_file_atomic(path, format_grasp_dataset(dataset));
}

GraspDataset parse_grasp_dataset(const std::string& text, const std::string& source) {
  GraspDataset d;
  bool have_header = false;
  long long declared_count = 0;
  std::set<int> seen;
  std::size_t pos = 0;
  int line_no = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    const std::string where = source + ":" + std::to_string(line_no);
    const Json j = jf::parse(line, where);
    if (!j.is_object()) throw InputError(where + ": expected a JSON object on every line");
    if (!have_header) {
      jf::require_format(j, kGraspDatasetFormat, kGraspDatasetVersion, where);
      jf::require_known_keys(j, {"format", "version", "object", "symmetry_deg", "grip_force_n", "seed", "source",
                     "grasp_count", "units", "layout", "notes", "info"},
                 where);
      d.object = jf::text(jf::member(j, "object", where), where + ": object");
      if (d.object.empty()) throw InputError(where + ": object: must not be empty");
      d.symmetry_deg = jf::finite_number(jf::member(j, "symmetry_deg", where), where + ": symmetry_deg");
      if (!valid_symmetry(d.symmetry_deg)) {
        throw InputError(where + ": symmetry_deg: must be 0 or a divisor of 360 (180 for a roll of tape)");
      }
      d.grip_force_n = jf::finite_number(jf::member(j, "grip_force_n", where), where + ": grip_force_n");
      if (d.grip_force_n < 0.0) throw InputError(where + ": grip_force_n: must be >= 0");
      const Json& seed = jf::member(j, "seed", where);
      if (!seed.is_null()) {
        d.seed = static_cast<std::uint64_t>(
            jf::integer(seed, 0, 9223372036854775807LL, where + ": seed (an integer or null)"));
      }
      d.source = jf::text(jf::member(j, "source", where), where + ": source");
      declared_count = jf::integer(jf::member(j, "grasp_count", where), 0, 100000000, where + ": grasp_count");
      const Json& units = jf::member(j, "units", where);
      const std::vector<std::pair<std::string, std::string>> expected = {
          {"position", "cm"}, {"angle", "deg"}, {"pressure", "kPa"}, {"time", "s"}};
      jf::require_known_keys(units, {"position", "angle", "pressure", "time"}, where + ": units");
      for (const auto& [k, v] : expected) {
        const std::string got = jf::text(jf::member(units, k, where + ": units"), where + ": units." + k);
        if (got != v) {
          throw InputError(where + ": units." + k + " is '" + got + "'; this version needs '" + v + "'");
        }
      }
      d.layout = layout_from_json(jf::member(j, "layout", where), where + ": layout", /*strict=*/true);
      if (j.contains("notes")) d.notes = jf::text(j["notes"], where + ": notes");
      if (j.contains("info")) d.info = info_from_json(j["info"], where + ": info");
      have_header = true;
      continue;
    }
    jf::require_known_keys(j, {"index", "true_pose", "frames", "info"}, where);
    GraspRecord g;
    g.index = static_cast<int>(jf::integer(jf::member(j, "index", where), 0, 2147483647, where + ": index"));
    if (!seen.insert(g.index).second) {
      throw InputError(where + ": index: grasp " + std::to_string(g.index) + " appears twice");
    }
    const Json& tp = jf::member(j, "true_pose", where);
    if (!tp.is_null()) g.true_pose = read_pose(tp, where + ": true_pose");
    const Json& frames = jf::member(j, "frames", where);
    if (!frames.is_array() || frames.empty()) {
      throw InputError(where + ": frames: expected a non-empty list of frames");
    }
    for (std::size_t f = 0; f < frames.size(); ++f) {
      const std::string at = where + ": frames[" + std::to_string(f) + "]";
      jf::require_known_keys(frames[f], {"t", "pressure_kpa", "hand_pose", "true_pose", "phase"}, at);
      GraspFrame fr;
      fr.t_s = jf::finite_number(jf::member(frames[f], "t", at), at + ".t");
      if (frames[f].contains("hand_pose")) fr.hand_pose = read_pose(frames[f]["hand_pose"], at + ".hand_pose");
      if (frames[f].contains("true_pose")) fr.true_pose = read_pose(frames[f]["true_pose"], at + ".true_pose");
      if (f == 0 && fr.hand_pose) {
        throw InputError(at + ".hand_pose: not allowed on the first frame (it defines the grasp's hand plane)");
      }
      if (frames[f].contains("phase")) {
        const Json& ph = frames[f]["phase"];
        if (!ph.is_string()) throw InputError(at + ".phase: expected one of \"closing\", \"settling\", \"rest\", \"lift\"");
        try {
          fr.phase = frame_phase_from_name(ph.get<std::string>());
        } catch (const InputError& e) {
          throw InputError(at + ".phase: " + e.what());
        }
      }
      if (fr.true_pose && !fr.hand_pose && fr.phase == FramePhase::kRest) {
        throw InputError(at + ".true_pose: only with a hand_pose or on a closing, settling or lift frame (rest frames of the grasp's own hand plane use the grasp's true_pose)");
      }
      if (fr.hand_pose && fr.phase != FramePhase::kRest) {
        throw InputError(at + ".phase: '" + frame_phase_name(fr.phase) + "' with a hand_pose; exploratory frames are at rest");
      }
      const Json& pads = jf::member(frames[f], "pressure_kpa", at);
      const int pad_count = d.layout->pad_count();
      if (!pads.is_array() || static_cast<int>(pads.size()) != pad_count) {
        throw InputError(at + ".pressure_kpa: expected one image (rows x cols) per pad, " + std::to_string(pad_count) + " pads");
      }
      fr.pressure = TactileImage(d.layout);
      for (int p = 0; p < pad_count; ++p) {
        const auto& pl = d.layout->pads[p];
        const Eigen::MatrixXd m = jf::matrix(pads[static_cast<std::size_t>(p)],
                                             at + ".pressure_kpa[" + std::to_string(p) + "]", pl.rows, pl.cols);
        for (int r = 0; r < pl.rows; ++r) {
          for (int c = 0; c < pl.cols; ++c) fr.pressure.at(p, r, c) = m(r, c);
        }
      }
      g.frames.push_back(std::move(fr));
    }
    if (j.contains("info")) g.info = info_from_json(j["info"], where + ": info");
    d.grasps.push_back(std::move(g));
  }
  if (!have_header) throw InputError(source + ": empty file; expected a " + std::string(kGraspDatasetFormat) + " header line");
  if (static_cast<long long>(d.grasps.size()) != declared_count) {
    throw InputError(source + ": the header declares grasp_count " + std::to_string(declared_count) + " but the file has " +
                     std::to_string(d.grasps.size()) + " grasp lines (truncated file?)");
  }
  return d;
}

GraspDataset read_grasp_dataset(const std::filesystem::path& path) {
  return parse_grasp_dataset(read_file(path), path.string());
}

}  // namespace tactus::io
