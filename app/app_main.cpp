#include "app/app_main.hpp"

#include <imgui.h>
#include <imgui_impl_opengl3.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <future>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "algorithms/common/error.hpp"
#include "app/frame_timer.hpp"
#include "app/glfw_window.hpp"
#include "app/input_script.hpp"
#include "app/joint_table.hpp"
#include "app/studio.hpp"
#include "app/ui.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/render/framebuffer.hpp"
#include "engine/render/gl.hpp"
#include "engine/render/image_file.hpp"
#include "engine/render/scene_renderer.hpp"

namespace tactus::app {

namespace {

// SIGTERM / SIGINT end the app like closing the window: the last frame's screenshot and the
// summary are still written.
volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }

using Json = nlohmann::ordered_json;
using SteadyClock = std::chrono::steady_clock;
constexpr long long kStartupFrames = 10;  // shader compilation, first uploads: not steady state

double seconds_between(SteadyClock::time_point a, SteadyClock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// CPU time of this process so far (all threads: the UI, llvmpipe's rasterizers, scene loading).
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Age of this process (since exec) from /proc, in seconds; nullopt where /proc is missing.
std::optional<double> process_age_s() {
  std::ifstream stat("/proc/self/stat");
  std::ifstream uptime("/proc/uptime");
  std::string s;
  double up = 0;
  if (!std::getline(stat, s) || !(uptime >> up)) return std::nullopt;
  const auto close = s.rfind(')');
  if (close == std::string::npos) return std::nullopt;
  std::istringstream rest(s.substr(close + 2));
  std::string field;
  for (int i = 3; i <= 22 && rest >> field; ++i) {
    if (i == 22) return up - std::stod(field) / static_cast<double>(sysconf(_SC_CLK_TCK));
  }
  return std::nullopt;
}

Json px_json(const std::optional<Eigen::Vector2d>& p) {
  if (!p) return nullptr;
  return Json::array({static_cast<int>(std::lround(p->x())), static_cast<int>(std::lround(p->y()))});
}

}  // namespace

int run_app(const AppOptions& o, SteadyClock::time_point launched) {
  // Everything that can be wrong with the input is checked before a window opens.
  std::optional<InputScript> script;
  std::unique_ptr<Studio> studio;
  try {
    if (!o.input_script.empty()) script = InputScript::load(o.input_script);
    StudioOptions so;
    so.scene = o.scene;
    so.seed = o.seed;
    so.recording.dir = o.record_dir;
    studio = std::make_unique<Studio>(so);
  } catch (const InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  if (o.paused) studio->session().set_running(false);
  std::signal(SIGTERM, on_stop_signal);
  std::signal(SIGINT, on_stop_signal);

  std::unique_ptr<GlfwWindow> window;
  try {
    window = std::make_unique<GlfwWindow>(o.width, o.height, "Tactus studio - " + studio->session().spec().name,
                                          o.msaa, o.vsync);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tactus: %s\n", e.what());
    return 1;
  }
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  setup_imgui_style();
  window->init_imgui();
  std::unique_ptr<render::SceneRenderer> renderer;
  try {
    renderer = std::make_unique<render::SceneRenderer>();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tactus: %s\n", e.what());
    window->shutdown_imgui();
    ImGui::DestroyContext();
    return 1;
  }
  StudioUi ui;
  FrameTimer timer;
  PointerState script_pointer;
  std::vector<std::string> saved_screenshots;
  int screenshot_counter = 0;
  std::vector<std::pair<std::string, std::future<std::string>>> pending_shots;  // path, error ("" = saved)
  auto finish_shot = [&](std::pair<std::string, std::future<std::string>>& shot) {
    const std::string error = shot.second.get();
    if (error.empty()) {
      saved_screenshots.push_back(shot.first);
      studio->set_message("screenshot saved to " + shot.first);
    } else {
      studio->set_message("screenshot failed: " + error);
      std::fprintf(stderr, "tactus: screenshot failed: %s\n", error.c_str());
    }
  };
  std::optional<double> first_frame_s, first_frame_age_s;
  SteadyClock::time_point first_frame_start{};
  bool status_written = false;
  int exit_code = 0;
  long long real_key_presses = 0;          // from the window system (not the script)
  double behind_at_startup_s = 0.0;        // simulated time dropped during the first frames
  double cpu_at_startup_s = 0.0;           // CPU time used by then
  SteadyClock::time_point wall_at_startup{};
  SteadyClock::time_point next_deadline{};  // frame limiter
  // TACTUS_PROFILE=1: finish the GPU work after each stage, so the summary's phase times are real
  // (costs a little frame rate).
  const char* profile_env = std::getenv("TACTUS_PROFILE");
  const bool profile = profile_env != nullptr && std::string(profile_env) == "1";

  SteadyClock::time_point prev = SteadyClock::now();
  for (long long frame = 0;; ++frame) {
    const SteadyClock::time_point start = SteadyClock::now();
    if (frame == 0) first_frame_start = start;
    const double wall_dt = frame == 0 ? 0.0 : seconds_between(prev, start);
    prev = start;
    const double t_run = seconds_between(first_frame_start, start);

    window->poll_events();
    PointerState pointer = window->pointer();
    std::vector<KeyPress> keys = window->take_key_presses();
    real_key_presses += static_cast<long long>(keys.size());
    std::vector<std::string> shots;
    bool quit = window->should_close() || g_stop_signal != 0;
    if (script) {
      ScriptOutput out;
      try {
        script->apply(t_run, script_pointer, out, [&](const std::string& n) { return studio->anchor_px(n); });
      } catch (const InputError& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        exit_code = 2;
        out.quit = true;
      }
      pointer = script_pointer;
      keys.insert(keys.end(), out.keys.begin(), out.keys.end());
      shots.insert(shots.end(), out.screenshots.begin(), out.screenshots.end());
      quit = quit || out.quit;
    }

    const SteadyClock::time_point ui_start = SteadyClock::now();
    window->imgui_new_frame();
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = ImVec2(static_cast<float>(pointer.position_px.x()), static_cast<float>(pointer.position_px.y()));
    if (script) {
      io.MouseDown[0] = pointer.left;
      io.MouseDown[1] = pointer.right;
      io.MouseDown[2] = pointer.middle;
      io.MouseWheel = static_cast<float>(pointer.wheel);
      io.KeyShift = pointer.mods.shift;
      io.KeyCtrl = pointer.mods.ctrl;
      io.KeyAlt = pointer.mods.alt;
    }
    ImGui::NewFrame();
    const Eigen::Vector2i win = window->window_size();
    const UiLayout layout = compute_layout(win.x(), win.y());
    ui.draw(*studio, timer, layout);
    FrameInput in;
    in.pointer = pointer;
    in.ui_has_mouse = io.WantCaptureMouse;
    in.ui_has_keyboard = io.WantTextInput;
    in.keys = std::move(keys);
    in.viewport = layout.viewport;
    in.wall_dt_s = wall_dt;
    studio->frame(in);
    const double physics_s = studio->session().last_advance().work_s;
    ImGui::Render();
    const SteadyClock::time_point render_start = SteadyClock::now();

    // The 3D view, then the panels over it.
    const Eigen::Vector2i fb = window->framebuffer_size();
    const double sx = win.x() > 0 ? static_cast<double>(fb.x()) / win.x() : 1.0;
    const double sy = win.y() > 0 ? static_cast<double>(fb.y()) / win.y() : 1.0;
    const render::Viewport vp_fb{static_cast<int>(layout.viewport.x * sx), static_cast<int>(layout.viewport.y * sy),
                                 static_cast<int>(layout.viewport.width * sx),
                                 static_cast<int>(layout.viewport.height * sy)};
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fb.x(), fb.y());
    // The panels' background is cleared here, not blended by ImGui (llvmpipe blends on the CPU).
    const ImVec4 bg = ImGui::GetStyleColorVec4(ImGuiCol_WindowBg);
    glClearColor(bg.x, bg.y, bg.z, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    renderer->draw(studio->session().world(), studio->camera(), vp_fb, fb.y(), studio->render_options(),
                   studio->shown_frame(), studio->session().arm());
    if (profile) glFinish();
    const SteadyClock::time_point scene_end = SteadyClock::now();
    glViewport(0, 0, fb.x(), fb.y());
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (profile) glFinish();

    // Quit now? Then this frame is the last: the exit screenshot is taken from it.
    quit = quit || studio->quit_requested() || (o.max_frames > 0 && frame + 1 >= o.max_frames) ||
           (o.max_seconds > 0 && t_run >= o.max_seconds);
    for (auto& s : studio->take_screenshot_requests()) shots.push_back(s);
    if (quit && !o.screenshot.empty()) shots.push_back(o.screenshot);
    if (!shots.empty()) {
      glFinish();
      glReadBuffer(GL_BACK);
      const cv::Mat image = render::read_pixels_bgr(fb.x(), fb.y());
      for (std::string path : shots) {
        if (path.empty()) {
          char name[64];
          std::snprintf(name, sizeof name, "tactus-screenshot-%03d.png", ++screenshot_counter);
          path = (std::filesystem::path(o.screenshot_dir) / name).string();
        }
        // PNG encoding takes tens of milliseconds: off the UI thread.
        pending_shots.push_back({path, std::async(std::launch::async, [path, image] {
                                   try {
                                     render::write_png(path, image);
                                     return std::string();
                                   } catch (const std::exception& e) {
                                     return std::string(e.what());
                                   }
                                 })});
        studio->set_message("saving screenshot " + path + " ...");
      }
    }
    for (auto it = pending_shots.begin(); it != pending_shots.end();) {
      if (it->second.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
        ++it;
        continue;
      }
      finish_shot(*it);
      it = pending_shots.erase(it);
    }
    const SteadyClock::time_point render_end = SteadyClock::now();
    window->swap_buffers();
    const SteadyClock::time_point swap_end = SteadyClock::now();

    if (frame == 0) {
      glFinish();
      first_frame_s = seconds_between(launched, SteadyClock::now());
      first_frame_age_s = process_age_s();
    }
    if (!status_written && frame >= 1 && !o.status.empty()) {
      Json st;
      st["scene"] = studio->session().spec().name;
      st["window"] = {win.x(), win.y()};
      st["window_pos"] = {window->window_position().x(), window->window_position().y()};
      st["framebuffer"] = {fb.x(), fb.y()};
      st["viewport"] = {layout.viewport.x, layout.viewport.y, layout.viewport.width, layout.viewport.height};
      st["gripper_px"] = px_json(studio->anchor_px("gripper"));
      st["hand_px"] = px_json(studio->anchor_px("hand"));
      st["table_px"] = px_json(studio->anchor_px("table"));
      st["pid"] = static_cast<long long>(getpid());
      try {
        io::write_file_atomic(o.status, st.dump() + "\n");  // one line: easy for shell scripts
      } catch (const std::exception& e) {
        std::fprintf(stderr, "tactus: %s\n", e.what());
      }
      status_written = true;
    }

    if (frame == kStartupFrames) {
      behind_at_startup_s = studio->session().behind_s();
      cpu_at_startup_s = cpu_seconds();
      wall_at_startup = SteadyClock::now();
    }
    FramePhases ph;
    ph.ui_s = seconds_between(ui_start, render_start) - physics_s;
    ph.physics_s = physics_s;
    ph.render_s = seconds_between(render_start, render_end);
    ph.scene_s = seconds_between(render_start, scene_end);
    ph.swap_s = seconds_between(render_end, swap_end);
    if (quit) {
      ph.frame_s = seconds_between(start, SteadyClock::now());
      timer.record(ph);
      break;
    }
    if (o.max_fps > 0) {
      // A fixed schedule of frame deadlines, not "start + period": a late wake-up (a busy machine)
      // shortens the next wait instead of adding up.
      const auto period = std::chrono::duration_cast<SteadyClock::duration>(std::chrono::duration<double>(1.0 / o.max_fps));
      if (frame == 0) next_deadline = start;
      next_deadline += period;
      const SteadyClock::time_point now = SteadyClock::now();
      if (next_deadline < now - period) {
        next_deadline = now;  // far behind: start a new schedule rather than rush to catch up
      } else if (next_deadline > now) {
        std::this_thread::sleep_until(next_deadline);
      }
    }
    ph.frame_s = seconds_between(start, SteadyClock::now());
    timer.record(ph);
  }

  for (auto& shot : pending_shots) finish_shot(shot);  // wait for the last screenshots
  pending_shots.clear();

  if (!o.summary.empty()) {
    const SimSession& sim = studio->session();
    const TactileTotals& tt = studio->monitor().totals();
    const DragStats& ds = studio->teach().stats();
    Json s;
    s["scene"] = sim.spec().name;
    s["seed"] = sim.seed();
    s["renderer"] = window->gl_renderer();
    s["window"] = {window->window_size().x(), window->window_size().y()};
    s["frames"] = timer.frames();
    s["wall_s"] = seconds_between(first_frame_start, SteadyClock::now());
    s["launch_to_first_frame_s"] = first_frame_s ? *first_frame_s : -1.0;
    s["process_age_at_first_frame_s"] = first_frame_age_s ? *first_frame_age_s : -1.0;
    s["max_fps_limit"] = o.max_fps;
    s["fps_mean"] = timer.mean_fps();
    s["frame_ms_p50"] = timer.percentile_ms(0.5);
    s["frame_ms_p95"] = timer.percentile_ms(0.95);
    // CPU per frame after start-up (all threads of this process; the X server's copy is not in it):
    // a figure that does not depend on how busy the machine is.
    const long long steady_frames = timer.frames() - kStartupFrames - 1;
    s["cpu_ms_per_frame"] = steady_frames > 0 ? 1000.0 * (cpu_seconds() - cpu_at_startup_s) / static_cast<double>(steady_frames) : 0.0;
    s["cpu_cores_used"] = steady_frames > 0 ? (cpu_seconds() - cpu_at_startup_s) / seconds_between(wall_at_startup, SteadyClock::now()) : 0.0;
    s["ui_ms_mean"] = timer.mean_phase_ms(&FramePhases::ui_s);
    s["physics_ms_mean"] = timer.mean_phase_ms(&FramePhases::physics_s);
    s["render_ms_mean"] = timer.mean_phase_ms(&FramePhases::render_s);
    s["scene_ms_mean"] = timer.mean_phase_ms(&FramePhases::scene_s);
    s["swap_ms_mean"] = timer.mean_phase_ms(&FramePhases::swap_s);
    s["profiled"] = profile;
    s["sim_time_s"] = sim.world().time_s();
    s["sim_behind_s"] = sim.behind_s();
    s["sim_frames_behind"] = sim.frames_behind();
    s["sim_behind_after_startup_s"] = timer.frames() > kStartupFrames ? sim.behind_s() - behind_at_startup_s : 0.0;
    s["key_presses"] = real_key_presses;
    s["help_open_at_exit"] = studio->view().show_help;
    s["tactile"] = {{"frames", tt.frames},
                    {"frames_with_pressure", tt.frames_with_pressure},
                    {"max_pressure_kpa", {tt.max_pressure_kpa[0], tt.max_pressure_kpa[1]}},
                    {"max_pressure_change_kpa", tt.max_pressure_change_kpa},
                    {"max_total_force_n", tt.max_total_force_n},
                    {"max_true_force_n", tt.max_true_force_n},
                    {"max_surface_contact_n", tt.max_surface_contact_n}};
    s["drag"] = {{"drags", ds.drags},
                 {"max_desired_offset_m", ds.max_desired_offset_m},
                 {"max_lead_m", ds.max_lead_m}};
    const Eigen::Vector3d hand = sim.world().gripper().hand_pose().translation();
    s["final_hand_m"] = {hand.x(), hand.y(), hand.z()};
    s["arm"] = nullptr;
    if (const robot::ArmSim* arm = sim.arm()) {
      Json joints = Json::array();
      for (const JointRow& r : joint_rows(*arm)) {
        joints.push_back({{"name", r.name}, {"angle_deg", r.angle_deg}, {"lower_deg", r.lower_deg},
                          {"upper_deg", r.upper_deg}, {"torque_nm", r.torque_nm}, {"effort_nm", r.effort_nm}});
      }
      s["arm"] = {{"name", arm->model().name}, {"joints", joints}};
    }
    s["screenshots"] = saved_screenshots;
    {
      RecordingController& rec = studio->recording();
      Json demos = Json::array();
      for (const auto& d : rec.demos()) demos.push_back({{"file", d.path.string()}, {"frames", d.frames}, {"max_kpa", d.max_kpa}, {"completeness", d.completeness}});
      s["recording"] = {{"dir", rec.settings().dir.string()},
                        {"demonstrations", demos},
                        {"take", rec.take_path().string()},  // "" unless a take was left unsaved
                        {"take_frames", rec.take_frames()}};
    }
    try {
      io::write_file_atomic(o.summary, s.dump(2) + "\n");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "tactus: %s\n", e.what());
      if (exit_code == 0) exit_code = 1;
    }
  }

  renderer.reset();
  window->shutdown_imgui();
  ImGui::DestroyContext();
  window.reset();
  return exit_code;
}

}  // namespace tactus::app
