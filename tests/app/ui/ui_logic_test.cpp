// The GUI-independent pieces of the studio window: heat map geometry, plot series, input scripts,
// command line, layout; and the ImGui panels themselves, run for real frames without any backend.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <imgui.h>

#include <cmath>

#include "algorithms/common/error.hpp"
#include "app/app_options.hpp"
#include "app/frame_timer.hpp"
#include "app/input_script.hpp"
#include "app/studio.hpp"
#include "app/tactile_monitor.hpp"
#include "app/ui.hpp"
#include "tests/app/studio_options.hpp"

namespace tactus::app {
namespace {

TEST(HeatmapLayout, PadOneIsDrawnHalfACellRightOfPadZero) {
  const auto layout = SensorLayout::thesis_default();
  const HeatmapLayout geo(*layout, 170.0, 160.0);  // 17 x 16 cm of cells: 1000 px per metre
  EXPECT_NEAR(geo.pixels_per_metre(), 1000.0, 1e-9);
  const CellRect a = geo.cell(0, 0), b = geo.cell(1, 0);
  EXPECT_NEAR(a.x1 - a.x0, 20.0, 1e-9);           // 20 mm cells
  EXPECT_NEAR(b.x0 - a.x0, 10.0, 1e-9);           // the 10 mm shift
  EXPECT_NEAR(b.y0 - a.y0, 0.0, 1e-9);
  EXPECT_NEAR(a.x0, 0.0, 1e-9);                   // pad 0 starts at the left edge
  EXPECT_NEAR(geo.pad_outline(1).x1, 170.0, 1e-9);  // pad 1 ends at the right edge
  // Row 1 is below row 0 (towards the fingertips).
  EXPECT_GT(geo.cell(0, 8).y0, a.y0);
  // Hit testing inverts the drawing.
  for (int k : {0, 9, 63}) {
    const CellRect r = geo.cell(1, k);
    EXPECT_EQ(geo.cell_at(1, 0.5 * (r.x0 + r.x1), 0.5 * (r.y0 + r.y1)), k);
  }
  EXPECT_FALSE(geo.cell_at(1, 5.0, 80.0).has_value());  // left of pad 1's grid
  EXPECT_TRUE(geo.cell_at(0, 5.0, 80.0).has_value());
}

TEST(Series, IsARingWithThePlotOffsetOfTheOldestSample) {
  Series s(4);
  for (float v : {1.f, 2.f, 3.f}) s.push(v);
  EXPECT_EQ(s.size(), 3);
  EXPECT_EQ(s.offset(), 0);
  EXPECT_FLOAT_EQ(s.latest(), 3.f);
  for (float v : {4.f, 5.f}) s.push(v);
  EXPECT_EQ(s.size(), 4);
  EXPECT_FLOAT_EQ(s.data()[s.offset()], 2.f);  // oldest
  EXPECT_FLOAT_EQ(s.latest(), 5.f);
  EXPECT_FLOAT_EQ(s.min(), 2.f);
  EXPECT_FLOAT_EQ(s.max(), 5.f);
}

TEST(InputScript, PlaysMovesGlidesButtonsKeysAndAnchors) {
  InputScript sc = InputScript::parse(
      "# a comment\n"
      "0.0 move gripper 0 10\n"
      "0.5 down left\n"
      "0.5 hold shift+ctrl\n"
      "1.0 move by 0 100 over 1.0\n"
      "2.5 key ctrl+r\n"
      "2.5 wheel -2\n"
      "3.0 up\n"
      "3.0 screenshot out.png\n"
      "4.0 quit\n",
      "t.script");
  EXPECT_EQ(sc.size(), 9u);
  const AnchorResolver anchors = [](const std::string& n) -> std::optional<Eigen::Vector2d> {
    if (n == "gripper") return Eigen::Vector2d(600, 200);
    return std::nullopt;
  };
  PointerState p;
  ScriptOutput out;
  sc.apply(0.0, p, out, anchors);
  EXPECT_TRUE(p.position_px.isApprox(Eigen::Vector2d(600, 210)));
  EXPECT_FALSE(p.left);
  sc.apply(0.6, p, out, anchors);
  EXPECT_TRUE(p.left);
  EXPECT_TRUE(p.mods.shift && p.mods.ctrl && !p.mods.alt);
  sc.apply(1.5, p, out, anchors);  // half way through the glide
  EXPECT_NEAR(p.position_px.y(), 260.0, 1e-9);
  sc.apply(2.6, p, out, anchors);
  EXPECT_NEAR(p.position_px.y(), 310.0, 1e-9);
  ASSERT_EQ(out.keys.size(), 1u);
  EXPECT_EQ(out.keys[0].key, Key::kR);
  EXPECT_TRUE(out.keys[0].mods.ctrl);
  EXPECT_DOUBLE_EQ(p.wheel, -2.0);
  sc.apply(2.7, p, out, anchors);
  EXPECT_DOUBLE_EQ(p.wheel, 0.0);  // wheel steps last one frame
  sc.apply(3.5, p, out, anchors);
  EXPECT_FALSE(p.left);
  EXPECT_EQ(out.screenshots, std::vector<std::string>{"out.png"});
  EXPECT_FALSE(out.quit);
  sc.apply(4.0, p, out, anchors);
  EXPECT_TRUE(out.quit);
  EXPECT_TRUE(sc.finished());
}

TEST(InputScript, ErrorsNameTheFileLineAndWhatIsAllowed) {
  auto message = [](const std::string& text) {
    try {
      InputScript::parse(text, "bad.script");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(message("0 move 1 2\n1 jump\n").find("line 2"), std::string::npos);
  EXPECT_NE(message("0 move 1 2\n1 jump\n").find("unknown command 'jump'"), std::string::npos);
  EXPECT_NE(message("1 down\n0.5 up\n").find("must not decrease"), std::string::npos);
  EXPECT_NE(message("x down\n").find("not a time"), std::string::npos);
  EXPECT_NE(message("0 down sideways\n").find("left, right or middle"), std::string::npos);
  EXPECT_NE(message("0 key banana\n").find("unknown key 'banana'"), std::string::npos);
  EXPECT_NE(message("0 hold meta\n").find("unknown modifiers"), std::string::npos);
  EXPECT_NE(message("0 move 1\n").find("bad.script"), std::string::npos);
}

TEST(AppOptions, ParsesAndRejectsWithClearMessages) {
  const AppOptions o = parse_app_options({"--scene", "grasp", "--frames", "10", "--screenshot", "a.PNG", "--paused"});
  EXPECT_EQ(o.scene, "grasp");
  EXPECT_EQ(o.max_frames, 10);
  EXPECT_TRUE(o.paused);
  EXPECT_EQ(o.width, 1280);
  EXPECT_EQ(o.height, 800);
  auto message = [](std::vector<std::string> args) {
    try {
      parse_app_options(args);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(message({"--width", "0"}).find("320 .. 8192"), std::string::npos);
  EXPECT_NE(message({"--bogus"}).find("unknown option '--bogus'"), std::string::npos);
  EXPECT_NE(message({"--screenshot", "a.jpg"}).find(".png"), std::string::npos);
  EXPECT_NE(message({"--frames"}).find("needs a value"), std::string::npos);
  EXPECT_NE(message({"--max-fps", "fast"}).find("not a number"), std::string::npos);
}

TEST(Layout, FitsTwelveEightyByEightHundred) {
  const UiLayout l = compute_layout(1280, 800);
  EXPECT_EQ(l.viewport.x, 300);
  EXPECT_EQ(l.viewport.width, 600);
  EXPECT_EQ(l.viewport.height, 800);
  EXPECT_FLOAT_EQ(l.left_width + l.viewport.width + l.right_width, 1280.0f);
  const UiLayout small = compute_layout(640, 480);
  EXPECT_GE(small.viewport.width, 640 / 3);
}

TEST(FrameTimer, ReportsMeanRateAndPercentiles) {
  FrameTimer t;
  for (int i = 0; i < 110; ++i) t.record({0, 0, 0, 0, 0, i < 100 ? 0.020 : 0.040});
  EXPECT_NEAR(t.mean_fps(10), 100.0 / (90 * 0.020 + 10 * 0.040), 1e-9);
  EXPECT_NEAR(t.percentile_ms(0.5), 20.0, 1e-9);
  EXPECT_NEAR(t.percentile_ms(1.0), 40.0, 1e-9);
}

// The real panels, run by ImGui without a window or renderer backend: they draw the studio's state
// and the mouse on their buttons posts intents.
class HeadlessImGui : public ::testing::Test {
 protected:
  HeadlessImGui() {
    ImGui::CreateContext();
    setup_imgui_style();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(1280, 800);
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  }
  ~HeadlessImGui() override { ImGui::DestroyContext(); }

  // One UI frame with the mouse at (x, y).
  void frame(Studio& studio, StudioUi& ui, float x, float y, bool down) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = ImVec2(x, y);
    io.MouseDown[0] = down;
    ImGui::NewFrame();
    const UiLayout layout = compute_layout(1280, 800);
    ui.draw(studio, timer, layout);
    FrameInput in;
    in.pointer.position_px = {x, y};
    in.pointer.left = down;
    in.ui_has_mouse = io.WantCaptureMouse;
    in.viewport = layout.viewport;
    in.wall_dt_s = 1.0 / 60.0;
    studio.frame(in);
    ImGui::Render();
    EXPECT_GT(ImGui::GetDrawData()->TotalVtxCount, 1000);
  }
  FrameTimer timer;
};

TEST_F(HeadlessImGui, PanelsDrawAndTheirButtonsPostIntents) {
  StudioOptions so = deterministic_options("scrape");
  Studio studio(so);
  StudioUi ui;
  for (int i = 0; i < 5; ++i) frame(studio, ui, 1000, 100, false);  // hover the heat map of pad 0: tooltip
  ASSERT_NE(studio.monitor().latest(), nullptr);
  ASSERT_TRUE(studio.session().running());
  // The first button of the Simulation panel (Play/Pause) sits below its header.
  const float header = ImGui::GetFontSize() + 2 * ImGui::GetStyle().FramePadding.y;
  const float y = ImGui::GetStyle().WindowPadding.y + header + ImGui::GetStyle().ItemSpacing.y + 0.5f * header;
  frame(studio, ui, 40, y, true);
  frame(studio, ui, 40, y, false);
  EXPECT_FALSE(studio.session().running()) << "the click on Pause paused the simulation";
  EXPECT_FALSE(studio.teach().dragging()) << "a click on a panel is not a drag in the viewport";
  // Help overlay opens and draws.
  studio.apply(intent::ToggleHelp{});
  frame(studio, ui, 600, 400, false);
  EXPECT_TRUE(studio.view().show_help);
}

TEST_F(HeadlessImGui, RecordingLearningAndLocalizationPanelsDrawInEveryRecordingState) {
  const auto dir = std::filesystem::temp_directory_path() / ("tactus_ui_rec_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  StudioOptions so = deterministic_options("scrape");
  so.recording.dir = dir;
  Studio studio(so);
  StudioUi ui;
  ui.open_all_panels();
  frame(studio, ui, 1000, 100, false);
  // A take being recorded (its timeline drawn), stopped, saved; then its replay on the heat maps.
  studio.apply(intent::ToggleRecording{});
  for (int i = 0; i < 10; ++i) frame(studio, ui, 150, 300, false);
  ASSERT_EQ(studio.recording().state(), TakeState::kRecording);
  EXPECT_GT(studio.recording().take_frames(), 0);
  studio.apply(intent::StopRecording{});
  frame(studio, ui, 150, 300, false);
  studio.apply(intent::SaveTake{});
  frame(studio, ui, 150, 300, false);
  ASSERT_EQ(studio.recording().demos().size(), 1u);
  studio.recording().open_replay(0);
  for (int i = 0; i < 5; ++i) frame(studio, ui, 1000, 100, false);
  EXPECT_EQ(studio.shown_frame(), studio.recording().replay_frame());
  EXPECT_GT(studio.recording().replay()->t_s, 0.0);  // it plays with the UI frames
  std::filesystem::remove_all(dir);
}

TEST_F(HeadlessImGui, AnArmSceneDrawsItsJointPanelWhileTheGripperIsDragged) {
  StudioOptions so = deterministic_options("scrape-arm");
  Studio studio(so);
  StudioUi ui;
  ui.open_all_panels();
  frame(studio, ui, 1000, 100, false);
  const auto px = studio.anchor_px("gripper");
  ASSERT_TRUE(px.has_value());
  const float x = static_cast<float>(px->x()), y = static_cast<float>(px->y());
  frame(studio, ui, x, y, false);
  for (int i = 0; i < 20; ++i) frame(studio, ui, x + 3.0f * static_cast<float>(i), y, true);
  EXPECT_TRUE(studio.teach().dragging()) << "the press on the arm's gripper in the viewport is a drag";
  frame(studio, ui, x + 60.0f, y, false);
  EXPECT_FALSE(studio.teach().dragging());
}

}  // namespace
}  // namespace tactus::app
