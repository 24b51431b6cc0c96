#include "engine/io/recording.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>

#include "algorithms/common/error.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/json_fields.hpp"
#include "engine/io/layout_json.hpp"

namespace tactus::io {

namespace jf = json_fields;
using Json = nlohmann::ordered_json;

namespace {

Json pose_json(const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  const Eigen::Vector3d p = pose.translation();
  return {{"position_m", {p.x(), p.y(), p.z()}}, {"quaternion_xyzw", {q.x(), q.y(), q.z(), q.w()}}};
}

Eigen::Isometry3d pose_from_json(const Json& j, const std::string& where) {
  jf::require_object(j, where);
  const Eigen::VectorXd p = jf::vector(jf::member(j, "position_m", where), where + ".position_m", 3);
  const Eigen::VectorXd q = jf::vector(jf::member(j, "quaternion_xyzw", where), where + ".quaternion_xyzw", 4);
  const double n = q.norm();
  if (n < 1e-9) throw InputError(where + ".quaternion_xyzw: zero quaternion");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond(q[3] / n, q[0] / n, q[1] / n, q[2] / n).toRotationMatrix();
  pose.translation() = p;
  return pose;
}

Json header_json(const RecordingHeader& h) {
  Json j;
  j["format"] = kRecordingFormat;
  j["version"] = kRecordingVersion;
  j["task"] = h.task;
  j["scene"] = h.scene;
  j["source"] = h.source;
  j["object"] = h.object;
  j["seed"] = h.seed ? Json(*h.seed) : Json(nullptr);
  j["physics_rate_hz"] = h.physics_rate_hz;
  j["sensor_rate_hz"] = h.sensor_rate_hz;
  j["units"] = {{"position", "m"}, {"in_hand", "cm, deg"}, {"pressure", "kPa"}, {"acceleration", "g"}, {"time", "s"}};
  j["layout"] = layout_to_json(*h.layout);
  Json info = Json::object();
  for (const auto& [k, v] : h.info) info[k] = v;
  j["info"] = info;
  if (!h.joint_names.empty()) j["robot"] = {{"urdf", h.robot_urdf}, {"joints", h.joint_names}};
  return j;
}

}  // namespace

std::string format_recording_frame(const SensorLayout& layout, const RecordedFrame& f) {
  const auto& s = f.sensors;
  Json j;
  j["t"] = s.t;
  j["hand"] = pose_json(f.hand);
  j["target"] = pose_json(f.target);
  j["object_in_hand"] = f.object_in_hand
                            ? Json{{"x_cm", f.object_in_hand->x_cm}, {"y_cm", f.object_in_hand->y_cm},
                                   {"angle_deg", f.object_in_hand->angle_deg}}
                            : Json(nullptr);
  if (f.joint_q_rad.size() > 0) j["joint_q_rad"] = std::vector<double>(f.joint_q_rad.begin(), f.joint_q_rad.end());
  j["opening_m"] = s.opening_m;
  j["accel_g"] = {{s.accel_g[0].x(), s.accel_g[0].y(), s.accel_g[0].z()}, {s.accel_g[1].x(), s.accel_g[1].y(), s.accel_g[1].z()}};
  j["normal_force_n"] = {s.normal_force_n[0], s.normal_force_n[1]};
  j["pressure_kpa"] = image_to_json(layout, s.pressure.pressure_kpa.data());
  if (s.adc.size() == layout.total_cells()) j["adc"] = image_to_json(layout, s.adc.data());
  if (s.shear_n.cols() == layout.total_cells()) {
    // Shear channels (sensors with shear): per-cell tangential force, hand-plane x and y.
    const Eigen::VectorXd sx = s.shear_n.row(0).transpose(), sy = s.shear_n.row(1).transpose();
    j["shear_x_n"] = image_to_json(layout, sx.data());
    j["shear_y_n"] = image_to_json(layout, sy.data());
    j["friction_force_n"] = {{s.friction_force_n[0].x(), s.friction_force_n[0].y()},
                             {s.friction_force_n[1].x(), s.friction_force_n[1].y()}};
  }
  return j.dump() + "\n";
}

RecordingWriter::RecordingWriter(const std::filesystem::path& path, const RecordingHeader& header,
                                 std::chrono::milliseconds flush_interval)
    : path_(path), layout_(header.layout), flush_interval_(flush_interval), start_s_(recording_start_s(header)),
      last_t_s_(start_s_) {
  if (!layout_) throw std::invalid_argument("recording header needs a sensor layout");
  const auto dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(dir)) {
    throw InputError("cannot record to '" + path.string() + "': directory '" + dir.string() + "' does not exist");
  }
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError("cannot record to '" + path.string() + "': " + std::strerror(errno));
  try {
    write_all(header_json(header).dump() + "\n");
  } catch (...) {
    ::close(fd_);
    fd_ = -1;
    ::unlink(path.c_str());  // not even the header: nothing was recorded
    throw;
  }
  last_flush_ = std::chrono::steady_clock::now();
}

RecordingWriter::~RecordingWriter() {
  // Still open here means the code recording it did not reach its end (an exception unwound
  // past the writer): say so in the file rather than leave it looking killed.
  abandon(std::uncaught_exceptions() > 0 ? "interrupted by an error" : "closed before its end");
}

void RecordingWriter::abandon(const std::string& what) noexcept {
  if (fd_ < 0) return;
  try {
    close("error: " + what);
  } catch (...) {
    // The disk refused even the closing line: the file ends without one and reads as killed.
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    buffer_.clear();
  }
}

void RecordingWriter::write_all(const std::string& bytes) {
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = injected_write_failure(path_) ? (errno = ENOSPC, -1) : ::write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      broken_ = true;  // the file may end inside a line now: nothing more is appended to it
      throw InputError("cannot write recording '" + path_.string() + "': " + std::strerror(errno));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

void RecordingWriter::append(const RecordedFrame& frame) {
  if (fd_ < 0) throw std::logic_error("recording '" + path_.string() + "' is closed");
  buffer_ += format_recording_frame(*layout_, frame);
  ++frames_;
  last_t_s_ = frame.sensors.t;
  if (std::chrono::steady_clock::now() - last_flush_ >= flush_interval_ || buffer_.size() > (1u << 20)) flush();
}

void RecordingWriter::flush() {
  if (fd_ < 0 || buffer_.empty()) return;
  if (broken_) throw InputError("cannot write recording '" + path_.string() + "': an earlier write failed");
  write_all(buffer_);
  buffer_.clear();
  last_flush_ = std::chrono::steady_clock::now();
}

void RecordingWriter::close(const std::string& reason) {
  if (fd_ < 0) return;
  if (broken_) {  // a write failed: the file stays without a closing line and reads as incomplete
    ::close(fd_);
    fd_ = -1;
    buffer_.clear();
    return;
  }
  Json end;
  end["end"] = {{"frames", frames_}, {"duration_s", frames_ > 0 ? last_t_s_ - start_s_ : 0.0}, {"reason", reason}};
  buffer_ += end.dump() + "\n";
  const int fd = fd_;
  try {
    flush();
  } catch (...) {
    ::close(fd);
    fd_ = -1;
    buffer_.clear();
    throw;
  }
  fd_ = -1;
  const bool synced = ::fsync(fd) == 0;
  const std::string why = synced ? "" : std::strerror(errno);
  const bool closed = ::close(fd) == 0;
  if (!synced || !closed) {
    throw InputError("cannot write recording '" + path_.string() + "': " + (synced ? std::strerror(errno) : why));
  }
}

double recording_start_s(const RecordingHeader& header) {
  const auto it = header.info.find("start_time_s");
  return it == header.info.end() ? 0.0 : it->second;
}

double recorded_duration_s(const Recording& r) {
  return r.frames.empty() ? 0.0 : r.frames.back().sensors.t - recording_start_s(r.header);
}

bool is_complete(const Recording& r) {
  return r.end && (r.end->reason == "finished" || r.end->reason == "stopped");
}

std::string completeness(const Recording& r) {
  if (is_complete(r)) return "complete";
  if (!r.end && r.version < 2) return "no closing line: completeness unknown";
  char span[96];
  std::snprintf(span, sizeof span, " after %zu frames, %.2f s", r.frames.size(), recorded_duration_s(r));
  return "incomplete: " + (r.end ? r.end->reason : std::string("killed")) + span;
}

Recording parse_recording(const std::string& text, const std::string& source) {
  Recording rec;
  std::size_t pos = 0;
  int line_no = 0;
  bool have_header = false;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    const bool complete = end != std::string::npos;
    if (!complete) end = text.size();
    const std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = source + ":" + std::to_string(line_no);
    Json j;
    try {
      j = Json::parse(line);
    } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for a number beyond double
      if (!complete && have_header) {  // cut off by a kill while writing: keep what came before
        rec.truncated = true;
        break;
      }
      throw InputError(where + ": not valid JSON: " + e.what());
    }
    if (!have_header) {
      const std::string got = jf::text(jf::member(j, "format", where), where + ": format");
      if (got != kRecordingFormat) throw InputError(where + ": format is '" + got + "'; expected '" + kRecordingFormat + "'");
      rec.version = static_cast<int>(jf::integer(jf::member(j, "version", where), 0, 1000000, where + ": version"));
      if (rec.version < kRecordingOldestVersion || rec.version > kRecordingVersion) {
        throw InputError(where + ": version " + std::to_string(rec.version) + " is not supported; this build reads versions " +
                         std::to_string(kRecordingOldestVersion) + " to " + std::to_string(kRecordingVersion));
      }
      RecordingHeader& h = rec.header;
      h.task = jf::text(jf::member(j, "task", where), where + ": field 'task'");
      h.scene = jf::text(jf::member(j, "scene", where), where + ": field 'scene'");
      h.source = jf::text(jf::member(j, "source", where), where + ": field 'source'");
      h.object = jf::text(jf::member(j, "object", where), where + ": field 'object'");
      const Json& seed = jf::member(j, "seed", where);
      if (!seed.is_null()) h.seed = static_cast<std::uint64_t>(jf::integer(seed, 0, INT64_MAX, where + ": field 'seed'"));
      h.physics_rate_hz = jf::finite_number(jf::member(j, "physics_rate_hz", where), where + ": field 'physics_rate_hz'");
      h.sensor_rate_hz = jf::finite_number(jf::member(j, "sensor_rate_hz", where), where + ": field 'sensor_rate_hz'");
      if (h.sensor_rate_hz <= 0 || h.physics_rate_hz <= 0) throw InputError(where + ": rates must be positive");
      h.layout = layout_from_json(jf::member(j, "layout", where), where + ": field 'layout'");
      if (j.contains("info")) {
        jf::require_object(j["info"], where + ": field 'info'");
        for (const auto& [k, v] : j["info"].items()) h.info[k] = jf::finite_number(v, where + ": field 'info." + k + "'");
      }
      if (j.contains("robot")) {
        const std::string at = where + ": field 'robot'";
        const Json& r = j["robot"];
        jf::require_object(r, at);
        h.robot_urdf = jf::text(jf::member(r, "urdf", at), at + ".urdf");
        const Json& names = jf::member(r, "joints", at);
        if (!names.is_array() || names.empty()) throw InputError(at + ".joints: expected a non-empty array of joint names");
        for (std::size_t i = 0; i < names.size(); ++i) {
          h.joint_names.push_back(jf::text(names[i], at + ".joints[" + std::to_string(i) + "]"));
        }
      }
      have_header = true;
      continue;
    }
    if (rec.end) throw InputError(where + ": a line after the closing line (\"end\"); the closing line must be the last");
    if (rec.version >= 2 && j.is_object() && j.contains("end")) {
      const std::string at = where + ": field 'end'";
      const Json& e = j["end"];
      jf::require_object(e, at);
      RecordingEnd end;
      end.frames = jf::integer(jf::member(e, "frames", at), 0, INT64_MAX, at + ".frames");
      end.duration_s = jf::finite_number(jf::member(e, "duration_s", at), at + ".duration_s");
      end.reason = jf::text(jf::member(e, "reason", at), at + ".reason");
      if (end.frames != static_cast<long long>(rec.frames.size())) {
        throw InputError(at + ": says " + std::to_string(end.frames) + " frames but the file holds " +
                         std::to_string(rec.frames.size()));
      }
      rec.end = std::move(end);
      continue;
    }
    const auto& layout = *rec.header.layout;
    RecordedFrame f;
    f.sensors.t = jf::finite_number(jf::member(j, "t", where), where + ": field 't'");
    if (!rec.frames.empty() && f.sensors.t < rec.frames.back().sensors.t) {
      throw InputError(where + ": field 't': time goes backwards (" + std::to_string(f.sensors.t) + " after " +
                       std::to_string(rec.frames.back().sensors.t) + ")");
    }
    f.hand = pose_from_json(jf::member(j, "hand", where), where + ": field 'hand'");
    f.target = pose_from_json(jf::member(j, "target", where), where + ": field 'target'");
    const Json& oih = jf::member(j, "object_in_hand", where);
    if (!oih.is_null()) {
      const std::string at = where + ": field 'object_in_hand'";
      f.object_in_hand = scene::InHandPose{jf::finite_number(jf::member(oih, "x_cm", at), at + ".x_cm"),
                                           jf::finite_number(jf::member(oih, "y_cm", at), at + ".y_cm"),
                                           jf::finite_number(jf::member(oih, "angle_deg", at), at + ".angle_deg")};
    }
    if (j.contains("joint_q_rad")) {
      const std::string at = where + ": field 'joint_q_rad'";
      const auto& names = rec.header.joint_names;
      if (names.empty()) throw InputError(at + ": joint angles, but the header names no robot joints (field 'robot')");
      f.joint_q_rad = jf::vector(j["joint_q_rad"], at, static_cast<int>(names.size()));
    }
    f.sensors.opening_m = jf::finite_number(jf::member(j, "opening_m", where), where + ": field 'opening_m'");
    const Eigen::MatrixXd acc = jf::matrix(jf::member(j, "accel_g", where), where + ": field 'accel_g'", 2, 3);
    f.sensors.accel_g = {Eigen::Vector3d(acc.row(0).transpose()), Eigen::Vector3d(acc.row(1).transpose())};
    const Eigen::VectorXd fn = jf::vector(jf::member(j, "normal_force_n", where), where + ": field 'normal_force_n'", 2);
    f.sensors.normal_force_n = {fn[0], fn[1]};
    Eigen::VectorXd kpa;
    image_from_json(jf::member(j, "pressure_kpa", where), layout, where + ": field 'pressure_kpa'", kpa);
    f.sensors.pressure = TactileImage(rec.header.layout, kpa);
    if (j.contains("adc")) {
      Eigen::VectorXd adc;
      image_from_json(j["adc"], layout, where + ": field 'adc'", adc);
      // Whole counts that fit an int (casting anything else is undefined behaviour).
      for (Eigen::Index i = 0; i < adc.size(); ++i) {
        if (adc[i] != std::floor(adc[i]) || std::abs(adc[i]) > 2147483647.0) {
          throw InputError(where + ": field 'adc': " + std::to_string(adc[i]) + " is not a whole ADC count");
        }
      }
      f.sensors.adc = adc.cast<int>();
    }
    if (j.contains("shear_x_n") || j.contains("shear_y_n")) {
      Eigen::VectorXd sx, sy;
      image_from_json(jf::member(j, "shear_x_n", where), layout, where + ": field 'shear_x_n'", sx);
      image_from_json(jf::member(j, "shear_y_n", where), layout, where + ": field 'shear_y_n'", sy);
      f.sensors.shear_n.resize(2, sx.size());
      f.sensors.shear_n.row(0) = sx.transpose();
      f.sensors.shear_n.row(1) = sy.transpose();
      if (j.contains("friction_force_n")) {
        const Eigen::MatrixXd ff = jf::matrix(j["friction_force_n"], where + ": field 'friction_force_n'", 2, 2);
        f.sensors.friction_force_n = {Eigen::Vector2d(ff.row(0).transpose()), Eigen::Vector2d(ff.row(1).transpose())};
      }
    }
    rec.frames.push_back(std::move(f));
  }
  if (!have_header) throw InputError(source + ": empty recording, expected a header line");
  return rec;
}

Recording read_recording(const std::filesystem::path& path) { return parse_recording(read_file(path), path.string()); }

std::vector<std::filesystem::path> recording_files(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) throw InputError("'" + dir.string() + "' is not a directory of recordings");
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().extension() == ".jsonl") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError("'" + dir.string() + "' holds no recordings (*.jsonl)");
  return files;
}

}  // namespace tactus::io
