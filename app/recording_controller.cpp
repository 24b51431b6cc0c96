#include "app/recording_controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "algorithms/common/error.hpp"
#include "engine/io/skill_json.hpp"
#include "engine/tasks/demonstration.hpp"
#include "engine/report/skill_figures.hpp"

namespace tactus::app {

namespace {

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string numbered(const char* stem, int index, const char* ext) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%02d%s", stem, index, ext);
  return name;
}

// "demo_07.jsonl" -> 7; anything else -> -1.
int index_of(const std::filesystem::path& p, const std::string& stem) {
  const std::string name = p.filename().string();
  if (name.rfind(stem + "_", 0) != 0) return -1;
  try {
    return std::stoi(name.substr(stem.size() + 1));
  } catch (const std::exception&) {
    return -1;
  }
}

Demonstration describe(const std::filesystem::path& path, const io::Recording& rec) {
  Demonstration d;
  d.path = path;
  d.frames = static_cast<int>(rec.frames.size());
  d.duration_s = rec.frames.empty() ? 0.0 : rec.frames.back().sensors.t - rec.frames.front().sensors.t;
  for (const auto& f : rec.frames) {
    if (f.sensors.pressure.pressure_kpa.size() > 0) d.max_kpa = std::max(d.max_kpa, f.sensors.pressure.pressure_kpa.maxCoeff());
  }
  d.completeness = io::completeness(rec);
  d.complete = io::is_complete(rec) || rec.version < 2;
  d.selected = d.complete;  // as `skill build` does: an incomplete one only when the user asks
  return d;
}

}  // namespace

int Replay::frame_index() const {
  const auto& fr = recording.frames;
  if (fr.empty()) return -1;
  const double t = fr.front().sensors.t + t_s;
  const auto it = std::upper_bound(fr.begin(), fr.end(), t, [](double v, const io::RecordedFrame& f) { return v < f.sensors.t; });
  return std::max(0, static_cast<int>(it - fr.begin()) - 1);
}

double Replay::duration_s() const {
  const auto& fr = recording.frames;
  return fr.empty() ? 0.0 : fr.back().sensors.t - fr.front().sensors.t;
}

RecordingController::RecordingController(SimSession& session, RecordingSettings settings, Clock clock)
    : session_(session), settings_(std::move(settings)), clock_(clock ? std::move(clock) : Clock(steady_seconds)) {
  attach();
}

RecordingController::~RecordingController() {
  if (state_ == TakeState::kRecording) stop();  // the take stays on disk, complete
  if (sensor_ != nullptr && generation_ == session_.generation()) sensor_->remove_listener(listener_);
}

void RecordingController::attach() {
  sensor_ = &session_.sensor();
  generation_ = session_.generation();
  listener_ = sensor_->add_listener([this](const sensors::TactileFrame& f) { on_frame(f); });
}

int RecordingController::next_index() const {
  int next = 0;
  std::error_code ec;
  if (std::filesystem::is_directory(settings_.dir, ec)) {
    for (const auto& e : std::filesystem::directory_iterator(settings_.dir, ec)) {
      for (const char* stem : {"demo", "take", "skill"}) next = std::max(next, index_of(e.path(), stem) + 1);
    }
  }
  return next;
}

void RecordingController::start() {
  if (state_ == TakeState::kRecording) return;
  if (state_ == TakeState::kStopped) discard();  // an unsaved take is replaced (the panel asks first)
  std::error_code ec;
  std::filesystem::create_directories(settings_.dir, ec);
  if (!std::filesystem::is_directory(settings_.dir)) {
    throw InputError("recording: cannot create the folder '" + settings_.dir.string() + "'");
  }
  take_index_ = next_index();
  take_path_ = settings_.dir / numbered("take", take_index_, ".jsonl");
  const world::World& w = session_.world();
  io::RecordingHeader header = tasks::recording_header(w.spec(), settings_.task, "person", session_.seed(), *sensor_->layout(),
                                                         session_.arm());
  header.info["grip_force_n"] = w.gripper().grip_force_n();
  header.info["start_time_s"] = w.time_s();
  // Flushing by wall time is the writer's job as frames come; update() flushes too, so that a
  // paused simulation (no frames) leaves nothing in the buffer.
  error_.clear();
  take_complete_ = true;
  writer_ = std::make_unique<io::RecordingWriter>(
      take_path_, header, std::chrono::milliseconds(static_cast<long long>(1000 * settings_.flush_interval_s)));
  timeline_.clear();
  last_flush_s_ = clock_();
  state_ = TakeState::kRecording;
}

void RecordingController::stop() {
  if (state_ != TakeState::kRecording) return;
  writer_->close("stopped");
  writer_.reset();
  state_ = TakeState::kStopped;
}

std::optional<std::filesystem::path> RecordingController::save() {
  if (state_ == TakeState::kRecording) stop();
  if (state_ != TakeState::kStopped) return std::nullopt;
  const auto path = settings_.dir / numbered("demo", take_index_, ".jsonl");
  std::error_code ec;
  std::filesystem::rename(take_path_, path, ec);  // same folder: atomic
  if (ec) {
    error_ = "cannot save " + take_path_.string() + " as " + path.string() + ": " + ec.message();
    return std::nullopt;  // the take stays, stopped, on disk
  }
  if (!take_complete_) {  // the writer gave up: what the file says, as any reader will see it
    try {
      demos_.push_back(describe(path, io::read_recording(path)));
    } catch (const std::exception& e) {
      error_ = std::string("saved ") + path.string() + ", but it does not read: " + e.what();
      Demonstration d;
      d.path = path;
      d.completeness = "unreadable";
      d.complete = d.selected = false;
      demos_.push_back(d);
    }
    state_ = TakeState::kIdle;
    take_path_.clear();
    return path;
  }
  Demonstration d;
  d.path = path;
  d.frames = static_cast<int>(timeline_.t_s.size());
  d.duration_s = timeline_.duration_s();
  d.max_kpa = timeline_.max_kpa.empty() ? 0.0 : *std::max_element(timeline_.max_kpa.begin(), timeline_.max_kpa.end());
  demos_.push_back(d);
  state_ = TakeState::kIdle;
  take_path_.clear();
  return path;
}

void RecordingController::discard() {
  if (state_ == TakeState::kRecording) stop();
  if (state_ != TakeState::kStopped) return;
  std::error_code ec;
  std::filesystem::remove(take_path_, ec);
  state_ = TakeState::kIdle;
  take_path_.clear();
  timeline_.clear();
}

void RecordingController::on_frame(const sensors::TactileFrame& f) {
  if (state_ != TakeState::kRecording) return;
  try {
    writer_->append(tasks::recorded_frame(session_.world(), f, session_.arm()));
  } catch (const std::exception& e) {
    // A full disk or a vanished folder must not take the simulation down: the take ends here,
    // with what reached the file.
    fail_take(e.what());
    return;
  }
  timeline_.t_s.push_back(static_cast<float>(f.t));
  timeline_.max_kpa.push_back(f.pressure.pressure_kpa.size() > 0 ? static_cast<float>(f.pressure.pressure_kpa.maxCoeff()) : 0.0f);
  timeline_.force_n.push_back(static_cast<float>(f.normal_force_n[0] + f.normal_force_n[1]));
}

void RecordingController::fail_take(const std::string& what) {
  error_ = "recording stopped: " + what;
  writer_->abandon(what);  // the closing line says why, if the disk still takes it
  take_complete_ = false;
  writer_.reset();
  state_ = TakeState::kStopped;
}

void RecordingController::add_file(const std::filesystem::path& file) {
  for (const auto& d : demos_) {
    if (std::filesystem::equivalent(d.path, file)) return;
  }
  demos_.push_back(describe(file, io::read_recording(file)));
}

int RecordingController::add_folder(const std::filesystem::path& folder) {
  const std::size_t before = demos_.size();
  for (const auto& f : io::recording_files(folder)) {
    if (index_of(f, "take") >= 0) continue;  // an unsaved (or crashed) take is not a demonstration yet
    add_file(f);
  }
  return static_cast<int>(demos_.size() - before);
}

void RecordingController::open_replay(int demo) {
  if (demo < 0 || demo >= static_cast<int>(demos_.size())) throw InputError("replay: no demonstration " + std::to_string(demo));
  Replay r;
  r.demo = demo;
  r.recording = io::read_recording(demos_[static_cast<std::size_t>(demo)].path);
  if (r.recording.frames.empty()) throw InputError("replay: " + demos_[static_cast<std::size_t>(demo)].path.string() + " has no frames");
  r.playing = true;
  replay_ = std::move(r);
}

const sensors::TactileFrame* RecordingController::replay_frame() const {
  if (!replay_) return nullptr;
  const int i = replay_->frame_index();
  return i < 0 ? nullptr : &replay_->recording.frames[static_cast<std::size_t>(i)].sensors;
}

bool RecordingController::build_skill(const tasks::SkillBuildOptions& options) {
  std::vector<std::filesystem::path> files;
  for (const auto& d : demos_) {
    if (d.selected) files.push_back(d.path);
  }
  if (files.empty() || build_.running()) return false;
  std::error_code ec;
  std::filesystem::create_directories(settings_.dir, ec);
  const auto out = settings_.dir / numbered("skill", next_index(), ".json");
  build_error_.clear();
  const bool figures = settings_.figures;
  return build_.start([files, options, out, figures](JobProgress& p) { return build_and_save_skill(files, options, out, figures, &p); });
}

void RecordingController::update(double wall_dt_s) {
  if (generation_ != session_.generation()) {
    // The world was replaced (reset, another scene): the take ends with the world it recorded.
    sensor_ = nullptr;
    stop();
    attach();
  }
  if (state_ == TakeState::kRecording && clock_() - last_flush_s_ >= settings_.flush_interval_s) {
    try {
      writer_->flush();
    } catch (const std::exception& e) {
      fail_take(e.what());
    }
    last_flush_s_ = clock_();
    ++flushes_;
  }
  if (replay_ && replay_->playing) {
    replay_->t_s += std::clamp(wall_dt_s, 0.0, 0.25);
    if (replay_->t_s >= replay_->duration_s()) {
      replay_->t_s = replay_->duration_s();
      replay_->playing = false;
    }
  }
  if (build_.finished()) {
    if (auto r = build_.take_result()) {
      last_skill_ = std::move(*r);
    } else {
      build_error_ = build_.error();
    }
  }
}

SkillBuildOutcome build_and_save_skill(const std::vector<std::filesystem::path>& files, const tasks::SkillBuildOptions& options,
                                       const std::filesystem::path& out, bool figures, JobProgress* progress) {
  std::vector<io::Recording> demos;
  std::vector<std::string> names;
  const double steps = static_cast<double>(files.size()) + 2.0;  // reading each, building, saving
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (progress != nullptr) {
      if (progress->cancel.load()) throw std::runtime_error("skill build cancelled");
      progress->set(static_cast<double>(i) / steps, "reading " + files[i].filename().string());
    }
    demos.push_back(io::read_recording(files[i]));
    names.push_back(files[i].string());  // as `skill build` names them: the path it was given
  }
  if (progress != nullptr) progress->set(static_cast<double>(files.size()) / steps, "alignment, PCA, phases, DMPs");
  tasks::SkillBuildReport report;
  auto skill = std::make_shared<tasks::Skill>(tasks::build_skill(demos, names, options, &report));
  if (progress != nullptr) progress->set((steps - 1.0) / steps, "saving");
  io::save_skill(out, *skill);
  if (figures) {
    const auto base = (out.parent_path() / out.stem()).string();
    report::write_component_figure(base + "_fig3_1.png", *skill, report);
    report::write_phase_figure(base + "_fig3_2.png", *skill, report);
  }
  if (progress != nullptr) progress->set(1.0, "done");
  SkillBuildOutcome o;
  o.path = out;
  o.skill = std::move(skill);
  o.demonstrations = static_cast<int>(files.size());
  o.frames = static_cast<int>(report.clusters.size());
  return o;
}

}  // namespace tactus::app
