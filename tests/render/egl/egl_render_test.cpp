// Headless rendering through EGL surfaceless: the image shows the scene (not one colour), the
// table's colour is where the table is, the pads' pressure tint is drawn, and rendering is
// deterministic.
#include <gtest/gtest.h>

#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/render/default_view.hpp"
#include "engine/render/offscreen_renderer.hpp"
#include "engine/robot/scene_robot.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/sensors/tactile_sensor.hpp"
#include "engine/world/world.hpp"

namespace tactus::render {
namespace {

class EglRender : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    try {
      renderer_ = std::make_unique<OffscreenRenderer>();
    } catch (const std::exception& e) {
      skip_reason_ = e.what();
    }
  }
  static void TearDownTestSuite() { renderer_.reset(); }
  void SetUp() override {
    if (!renderer_) GTEST_SKIP() << "no EGL context: " << skip_reason_;
  }
  static std::unique_ptr<OffscreenRenderer> renderer_;
  static std::string skip_reason_;
};
std::unique_ptr<OffscreenRenderer> EglRender::renderer_;
std::string EglRender::skip_reason_;

cv::Vec3b pixel(const cv::Mat& img, const Eigen::Vector2d& px) {
  return img.at<cv::Vec3b>(static_cast<int>(px.y()), static_cast<int>(px.x()));
}

TEST_F(EglRender, ContextIsGl33CoreOrLater) {
  const std::string r = renderer_->gl_renderer();
  EXPECT_NE(r.find("Core Profile"), std::string::npos) << r;
}

TEST_F(EglRender, ImageShowsTheSceneWithTheTableWhereTheTableIs) {
  world::World w(scene::load_scene("scrape"), 0);
  const OrbitCamera cam = default_view(w);
  const int width = 480, height = 320;
  RenderOptions opt;
  opt.shadows = false;
  const cv::Mat img = renderer_->render(w, cam, width, height, opt);
  ASSERT_EQ(img.cols, width);
  ASSERT_EQ(img.rows, height);
  ASSERT_EQ(img.type(), CV_8UC3);

  // Not a uniform colour: many distinct colours and a real spread.
  cv::Scalar mean, stddev;
  cv::meanStdDev(img, mean, stddev);
  EXPECT_GT(stddev[0] + stddev[1] + stddev[2], 30.0);

  const Viewport vp{0, 0, width, height};
  const auto& t = w.spec().table;
  // A table point in front of the gripper, away from its grid lines: wood, R > G > B clearly.
  const auto table_px = cam.project(vp, Eigen::Vector3d(t.center_m.x() + 0.15, t.center_m.y() - 0.25, t.height_m));
  ASSERT_TRUE(table_px && vp.contains(table_px->x(), table_px->y()));
  const cv::Vec3b wood = pixel(img, *table_px);  // BGR
  EXPECT_GT(wood[2], wood[1]);
  EXPECT_GT(wood[1], wood[0]);
  EXPECT_GT(wood[2] - wood[0], 50) << "expected the table's brown at the table, got BGR " << int(wood[0]) << ","
                                   << int(wood[1]) << "," << int(wood[2]);
  // The sky above the horizon is the light background: bluish grey, brighter than the wood.
  const cv::Vec3b sky = img.at<cv::Vec3b>(2, width / 2);
  EXPECT_GE(sky[0], sky[2]);
  EXPECT_GT(sky[0] + sky[1] + sky[2], wood[0] + wood[1] + wood[2]);
  // The palm is dark grey-blue, not wood.
  const auto palm_px = cam.project(vp, w.gripper().palm().frame_pose().translation());
  ASSERT_TRUE(palm_px.has_value());
  const cv::Vec3b palm = pixel(img, *palm_px);
  EXPECT_LT(std::abs(int(palm[2]) - int(palm[0])), 40);
}

TEST_F(EglRender, SameSceneSeedAndViewGiveTheSamePixels) {
  world::World a(scene::load_scene("grasp"), 7), b(scene::load_scene("grasp"), 7);
  a.step_seconds(0.2);
  b.step_seconds(0.2);
  const cv::Mat ia = renderer_->render(a, default_view(a), 320, 200);
  const cv::Mat ib = renderer_->render(b, default_view(b), 320, 200);
  EXPECT_EQ(cv::norm(ia, ib, cv::NORM_INF), 0.0);
}

TEST_F(EglRender, PadsAreTintedByPressure) {
  world::World w(scene::load_scene("grasp"), 0);
  sensors::TactileSensor sensor(w);
  const sensors::TactileFrame& frame = sensor.read_now();
  ASSERT_GT(frame.pressure.pressure_kpa.maxCoeff(), 0.0);
  const OrbitCamera cam = default_view(w);
  RenderOptions plain, tinted;
  plain.tint_pads = false;
  tinted.tint_pads = true;
  tinted.tint_max_kpa = 10.0;
  const cv::Mat a = renderer_->render(w, cam, 480, 320, plain, &frame);
  const cv::Mat b = renderer_->render(w, cam, 480, 320, tinted, &frame);
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  cv::Mat grey;
  cv::cvtColor(diff, grey, cv::COLOR_BGR2GRAY);
  EXPECT_GT(cv::countNonZero(grey > 20), 200) << "the tinted cells should change a visible area";
  // The tint sits on the jaws: the pixel of jaw 0's outer face centre changes.
  const Viewport vp{0, 0, 480, 320};
  const Eigen::Isometry3d pad0 = w.gripper().pad_surface_pose(0);
  const double back = w.gripper().params().foam_thickness_m + w.gripper().params().backing_thickness_m;
  const Eigen::Vector3d outer = pad0 * Eigen::Vector3d(0, 0, -back);
  const auto px = cam.project(vp, outer);
  ASSERT_TRUE(px.has_value());
  // Either jaw 0's back faces the camera (tint visible there) or jaw 1's does.
  const Eigen::Isometry3d pad1 = w.gripper().pad_surface_pose(1);
  const auto px1 = cam.project(vp, pad1 * Eigen::Vector3d(0, 0, back));
  ASSERT_TRUE(px1.has_value());
  const int d0 = grey.at<unsigned char>(int(px->y()), int(px->x()));
  const int d1 = grey.at<unsigned char>(int(px1->y()), int(px1->x()));
  EXPECT_GT(std::max(d0, d1), 10);
}

TEST_F(EglRender, TheArmIsDrawnInItsMaterialsWhereItsLinksAre) {
  world::World w(scene::load_scene("scrape-arm"), 0);
  const auto arm = robot::attach_scene_robot(w);
  ASSERT_NE(arm, nullptr);
  w.step_seconds(0.1);
  OrbitCamera cam = default_view(w);
  cam.distance_m = 2.6;  // the whole arm in view
  const int width = 480, height = 320;
  const Viewport vp{0, 0, width, height};
  RenderOptions opt;
  opt.shadows = false;
  const cv::Mat without = renderer_->render(w, cam, width, height, opt);
  const cv::Mat with = renderer_->render(w, cam, width, height, opt, nullptr, 4, arm.get());
  EXPECT_EQ(cv::norm(with, renderer_->render(w, cam, width, height, opt, nullptr, 4, arm.get()), cv::NORM_INF), 0.0);

  // At the centre of each link's visual the arm is drawn in the link's material: the file's orange
  // links (red well above blue) and grey ones (red and blue alike).
  const std::vector<Eigen::Isometry3d> poses = arm->link_world_poses();
  int drawn = 0;
  for (std::size_t l = 0; l < poses.size(); ++l) {
    const auto& link = arm->model().links[l];
    if (link.visuals.empty()) continue;
    const auto px = cam.project(vp, poses[l] * link.visuals[0].origin.translation());
    ASSERT_TRUE(px.has_value()) << link.name;
    const cv::Vec3b a = pixel(with, *px), b = pixel(without, *px);
    if (cv::norm(a, b, cv::NORM_INF) < 30) continue;  // hidden behind the gripper or another link
    ++drawn;
    const Eigen::Vector4f rgba = link.visuals[0].rgba;
    const int red_minus_blue = int(a[2]) - int(a[0]);
    if (rgba.x() - rgba.z() > 0.5f) {
      EXPECT_GT(red_minus_blue, 60) << link.name << " should be orange at " << px->transpose();
    } else {
      EXPECT_LT(std::abs(red_minus_blue), 30) << link.name << " should be grey at " << px->transpose();
    }
  }
  EXPECT_GE(drawn, 6) << "of the arm's 8 links with visuals";
}

}  // namespace
}  // namespace tactus::render
