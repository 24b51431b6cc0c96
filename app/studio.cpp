#include "app/studio.hpp"

#include <algorithm>
#include <type_traits>

#include "app/shortcuts.hpp"
#include "engine/render/default_view.hpp"

namespace tactus::app {

namespace {
template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;
}  // namespace

Studio::Studio(const StudioOptions& options)
    : session_(options.scene, options.seed, options.session, options.clock),
      teach_(session_, options.teach),
      monitor_(session_),
      recording_(session_, options.recording, options.clock),
      skill_run_(session_),
      localization_(session_),
      camera_(render::default_view(session_.world(), session_.arm())),
      scene_names_(scene::scene_names()),
      scene_shown_(session_.scene_source()) {}

std::optional<Eigen::Vector2d> Studio::anchor_px(const std::string& name) const {
  const world::World& w = session_.world();
  Eigen::Vector3d p;
  if (name == "gripper") {
    p = w.gripper().palm().frame_pose().translation();
  } else if (name == "hand") {
    p = w.gripper().hand_pose().translation();
  } else if (name == "table") {
    const auto& t = w.spec().table;
    p = Eigen::Vector3d(t.center_m.x(), t.center_m.y(), t.height_m);
  } else {
    return std::nullopt;
  }
  const auto px = camera_.project(last_viewport_, p);
  if (!px || !last_viewport_.contains(px->x(), px->y())) return std::nullopt;
  return px;
}

double Studio::scale_max_kpa() const {
  if (!view_.auto_scale) return view_.tint_max_kpa;
  return monitor_.auto_scale_kpa();  // the rule is documented in docs/sensors.md
}

render::RenderOptions Studio::render_options() const {
  render::RenderOptions o;
  o.grid = view_.grid;
  o.shadows = view_.shadows;
  o.tint_pads = view_.tint_pads;
  o.tint_max_kpa = scale_max_kpa();
  o.dragging = teach_.dragging();
  o.highlight = viewport_.hovered();
  return o;
}

const sensors::TactileFrame* Studio::shown_frame() const {
  if (const auto* f = recording_.replay_frame()) return f;
  return monitor_.latest();
}

std::vector<std::string> Studio::take_screenshot_requests() {
  std::vector<std::string> out;
  out.swap(screenshots_);
  return out;
}

void Studio::apply(const Intent& intent) {
  std::visit(Overloaded{
                 [&](const intent::Play&) { session_.set_running(true); },
                 [&](const intent::Pause&) { session_.set_running(false); },
                 [&](const intent::TogglePlay&) { session_.set_running(!session_.running()); },
                 [&](const intent::Step& s) {
                   session_.set_running(false);
                   session_.step(std::clamp(s.physics_steps, 1, 10000));
                 },
                 [&](const intent::ResetScene&) {
                   viewport_.cancel(teach_);
                   session_.reset();
                   monitor_.update();
                 },
                 [&](const intent::LoadScene& l) { session_.request_load(l.name_or_path); },
                 [&](const intent::SetSpeed& s) { session_.set_speed(s.factor); },
                 [&](const intent::ScaleSpeed& s) { session_.set_speed(session_.speed() * s.by); },
                 [&](const intent::OpenJaws& o) { teach_.open_jaws(o.opening_m); },
                 [&](const intent::CloseJaws&) { teach_.close_jaws(); },
                 [&](const intent::ToggleJaws&) { teach_.toggle_jaws(); },
                 [&](const intent::SetGripForce& g) { teach_.set_grip_force(g.force_n); },
                 [&](const intent::AdjustGripForce& g) { teach_.set_grip_force(teach_.grip_force_n() + g.delta_n); },
                 [&](const intent::CancelDrag&) {
                   if (view_.show_help) {
                     view_.show_help = false;
                   } else {
                     viewport_.cancel(teach_);
                   }
                 },
                 [&](const intent::ResetView&) { camera_ = render::default_view(session_.world(), session_.arm()); },
                 [&](const intent::ToggleTint&) { view_.tint_pads = !view_.tint_pads; },
                 [&](const intent::ToggleHelp&) { view_.show_help = !view_.show_help; },
                 [&](const intent::Screenshot& s) { screenshots_.push_back(s.path); },
                 [&](const intent::Quit&) { quit_ = true; },
                 [&](const intent::ToggleRecording&) {
                   try {
                     recording_.toggle();
                   } catch (const std::exception& e) {
                     message_ = e.what();
                   }
                 },
                 [&](const intent::StopRecording&) { recording_.stop(); },
                 [&](const intent::SaveTake&) {
                   if (auto p = recording_.save()) message_ = "saved " + p->string();
                 },
                 [&](const intent::DiscardTake&) { recording_.discard(); },
             },
             intent);
}

void Studio::frame(const FrameInput& input) {
  ++frames_;
  last_viewport_ = input.viewport;
  if (!input.ui_has_keyboard) {
    for (const auto& k : input.keys) {
      if (auto i = intent_for(k)) pending_.push_back(*i);
    }
  }
  std::vector<Intent> todo;
  todo.swap(pending_);
  for (const auto& i : todo) apply(i);

  session_.poll();
  if (session_.scene_source() != scene_shown_) {  // a newly loaded scene: look at it
    scene_shown_ = session_.scene_source();
    viewport_.cancel(teach_);
    camera_ = render::default_view(session_.world(), session_.arm());
  }
  monitor_.update();
  recording_.update(input.wall_dt_s);
  // A skill just built in the recording panel is the one the learning panel works on.
  if (const auto& built = recording_.last_skill(); built && built->skill.get() != skill_handed_over_ &&
                                                   learning_.state() != LearningState::kRunning) {
    skill_handed_over_ = built->skill.get();
    learning_.set_skill(built->skill, built->path.string());
  }
  skill_run_.update();
  learning_.poll();
  localization_.poll();
  viewport_.update(input.pointer, input.ui_has_mouse, input.viewport, camera_, teach_, session_.world(),
                   session_.arm());
  session_.advance(input.wall_dt_s);
}

}  // namespace tactus::app
