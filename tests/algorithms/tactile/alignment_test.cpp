#include "algorithms/tactile/alignment.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>

#include "algorithms/common/angles.hpp"
#include "synthetic_tactile.hpp"

namespace tactus {
namespace {

constexpr double kPitch = 0.02;

std::shared_ptr<const SensorLayout> centred_pad(int rows, int cols) {
  auto layout = std::make_shared<SensorLayout>();
  layout->pads.push_back(PadLayout::grid(rows, cols, kPitch, kPitch, 0.0, 0.0));
  return layout;
}

Eigen::VectorXd ramp(int n) { return Eigen::VectorXd::LinSpaced(n, 1.0, static_cast<double>(n)); }

TEST(ImageWarper, IdentityKeepsTheImage) {
  const auto layout = SensorLayout::thesis_default();
  const ImageWarper w(layout);
  const TactileImage in(layout, ramp(128));
  EXPECT_TRUE(w.warp(in, Se2::identity()).pressure_kpa.isApprox(in.pressure_kpa, 1e-14));
}

TEST(ImageWarper, WholeCellTranslationShiftsColumns) {
  const auto layout = centred_pad(4, 5);
  const ImageWarper w(layout);
  const TactileImage in(layout, ramp(20));
  // +1 pitch along x moves every value one column right; column 0 comes from off the pad.
  const TactileImage out = w.warp(in, {kPitch, 0.0, 0.0});
  for (int r = 0; r < 4; ++r) {
    EXPECT_NEAR(out.at(0, r, 0), 0.0, 1e-12);
    for (int c = 1; c < 5; ++c) EXPECT_NEAR(out.at(0, r, c), in.at(0, r, c - 1), 1e-12);
  }
  // -1 pitch along y moves rows up (row r takes row r + 1).
  const TactileImage up = w.warp(in, {0.0, -kPitch, 0.0});
  for (int c = 0; c < 5; ++c) {
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(up.at(0, r, c), in.at(0, r + 1, c), 1e-12);
    EXPECT_NEAR(up.at(0, 3, c), 0.0, 1e-12);
  }
}

TEST(ImageWarper, HalfCellTranslationAveragesNeighbours) {
  const auto layout = centred_pad(3, 3);
  const ImageWarper w(layout);
  const TactileImage in(layout, ramp(9));
  const TactileImage out = w.warp(in, {0.5 * kPitch, 0.0, 0.0});
  for (int r = 0; r < 3; ++r) {
    EXPECT_NEAR(out.at(0, r, 0), 0.5 * in.at(0, r, 0), 1e-12);  // half from off the pad (0)
    EXPECT_NEAR(out.at(0, r, 1), 0.5 * (in.at(0, r, 0) + in.at(0, r, 1)), 1e-12);
    EXPECT_NEAR(out.at(0, r, 2), 0.5 * (in.at(0, r, 1) + in.at(0, r, 2)), 1e-12);
  }
}

TEST(ImageWarper, QuarterTurnAboutThePadCentre) {
  // (x, y) -> (-y, x): cell (r, c) lands on cell (c, 7 - r) of a centred 8 x 8 pad.
  const auto layout = centred_pad(8, 8);
  const ImageWarper w(layout);
  const TactileImage in(layout, ramp(64));
  const TactileImage out = w.warp(in, {0.0, 0.0, kPi / 2});
  for (int r = 0; r < 8; ++r) {
    for (int c = 0; c < 8; ++c) EXPECT_NEAR(out.at(0, c, 7 - r), in.at(0, r, c), 1e-9);
  }
}

TEST(ImageWarper, LinearFieldOnBothShiftedPads) {
  // Bilinear interpolation reproduces a linear field exactly, so away from the pad borders the
  // warped image is the field at motion^-1(cell centre) -- on each pad at its own cell centres
  // (the thesis pads sit 10 mm apart along x).
  const auto layout = SensorLayout::thesis_default();
  const ImageWarper w(layout);
  const auto field = [](const Eigen::Vector2d& x) { return 10.0 + 100.0 * x.x() - 60.0 * x.y(); };
  TactileImage in(layout);
  for (int p = 0; p < 2; ++p) {
    for (int k = 0; k < 64; ++k) in.pressure_kpa[p * 64 + k] = field(layout->pads[p].cell_centers_m.col(k));
  }
  const Se2 motion{0.013, -0.007, deg_to_rad(12.0)};
  const TactileImage out = w.warp(in, motion);
  int checked = 0;
  for (int p = 0; p < 2; ++p) {
    const PadLayout& pad = layout->pads[p];
    const Eigen::Vector2d lo = pad.cell_centers_m.rowwise().minCoeff();
    const Eigen::Vector2d hi = pad.cell_centers_m.rowwise().maxCoeff();
    for (int k = 0; k < 64; ++k) {
      const Eigen::Vector2d src = motion.inverse().apply(pad.cell_centers_m.col(k));
      if ((src.array() < lo.array()).any() || (src.array() > hi.array()).any()) continue;
      EXPECT_NEAR(out.pressure_kpa[p * 64 + k], field(src), 1e-9) << "pad " << p << " cell " << k;
      ++checked;
    }
  }
  EXPECT_GT(checked, 60);
}

TEST(ImageWarper, AgreesWithOpenCvWarpAffine) {
  // Independent check: OpenCV's warpAffine with the equivalent pixel map (its bilinear weights are
  // quantized to 1/32 pixel, hence the tolerance).
  const auto layout = centred_pad(8, 8);
  const ImageWarper w(layout);
  TactileImage in(layout);
  for (int r = 0; r < 8; ++r) {
    for (int c = 0; c < 8; ++c) in.at(0, r, c) = 10.0 * std::exp(-((r - 3.2) * (r - 3.2) + (c - 4.1) * (c - 4.1)) / 4.0);
  }
  const Se2 motion{0.007, 0.004, deg_to_rad(-23.0)};
  const TactileImage out = w.warp(in, motion);
  // Pixel (c, r) has hand-plane centre ((c - 3.5) p, (r - 3.5) p); the source pixel of a
  // destination pixel is motion^-1 of its centre, mapped back to pixels.
  const auto to_pixel = [](const Eigen::Vector2d& x) { return Eigen::Vector2d(x.x() / kPitch + 3.5, x.y() / kPitch + 3.5); };
  const auto from_pixel = [](double c, double r) { return Eigen::Vector2d((c - 3.5) * kPitch, (r - 3.5) * kPitch); };
  const Se2 inv = motion.inverse();
  const Eigen::Vector2d o = to_pixel(inv.apply(from_pixel(0, 0)));
  const Eigen::Vector2d ex = to_pixel(inv.apply(from_pixel(1, 0))) - o;
  const Eigen::Vector2d ey = to_pixel(inv.apply(from_pixel(0, 1))) - o;
  cv::Mat map = (cv::Mat_<double>(2, 3) << ex.x(), ey.x(), o.x(), ex.y(), ey.y(), o.y());
  cv::Mat src(8, 8, CV_64F), dst;
  for (int r = 0; r < 8; ++r) {
    for (int c = 0; c < 8; ++c) src.at<double>(r, c) = in.at(0, r, c);
  }
  cv::warpAffine(src, dst, map, src.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                 cv::BORDER_CONSTANT, cv::Scalar(0));
  for (int r = 0; r < 8; ++r) {
    for (int c = 0; c < 8; ++c) EXPECT_NEAR(out.at(0, r, c), dst.at<double>(r, c), 0.15) << r << "," << c;
  }
}

TEST(ImageWarper, AlignmentMotionBringsAGraspToTheReference) {
  // The same smooth contact seen at two poses: warping the first by alignment_motion(estimated,
  // reference) gives, up to interpolation on the 20 mm grid, the image taken at the reference
  // pose, on every cell whose source lies on the pad.
  const auto layout = SensorLayout::thesis_default();
  const ImageWarper w(layout);
  const Se2 reference{0.0, 0.0, deg_to_rad(90.0)};
  const Se2 estimated{0.006, -0.004, deg_to_rad(75.0)};
  const auto image_at = [&](const Se2& pose) {
    TactileImage img(layout);
    for (int p = 0; p < 2; ++p) {
      for (int k = 0; k < 64; ++k) {
        const Eigen::Vector2d l = pose.inverse().apply(layout->pads[p].cell_centers_m.col(k));
        img.pressure_kpa[p * 64 + k] = 20.0 * std::exp(-0.5 * (l.x() * l.x() / 0.0016 + l.y() * l.y() / 0.0064));
      }
    }
    return img;
  };
  const TactileImage ref = image_at(reference), seen = image_at(estimated);
  const Se2 motion = alignment_motion(estimated, reference);
  const TactileImage aligned = w.warp(seen, motion);
  double before = 0.0, after = 0.0;
  for (int p = 0; p < 2; ++p) {
    const PadLayout& pad = layout->pads[p];
    const Eigen::Vector2d lo = pad.cell_centers_m.rowwise().minCoeff();
    const Eigen::Vector2d hi = pad.cell_centers_m.rowwise().maxCoeff();
    for (int k = 0; k < 64; ++k) {
      const Eigen::Vector2d src = motion.inverse().apply(pad.cell_centers_m.col(k));
      if ((src.array() < lo.array()).any() || (src.array() > hi.array()).any()) continue;
      const double r = ref.pressure_kpa[p * 64 + k];
      before += std::pow(seen.pressure_kpa[p * 64 + k] - r, 2);
      after += std::pow(aligned.pressure_kpa[p * 64 + k] - r, 2);
    }
  }
  EXPECT_LT(std::sqrt(after), 0.25 * std::sqrt(before));
  // Warping the other way makes it worse, not better.
  const TactileImage wrong = w.warp(seen, motion.inverse());
  EXPECT_GT((wrong.pressure_kpa - ref.pressure_kpa).norm(), (aligned.pressure_kpa - ref.pressure_kpa).norm());
  // And the motion maps the estimated pose onto the reference exactly.
  const Se2 moved = motion * estimated;
  EXPECT_NEAR(moved.x, reference.x, 1e-15);
  EXPECT_NEAR(moved.y, reference.y, 1e-15);
  EXPECT_NEAR(angle_diff(moved.theta, reference.theta), 0.0, 1e-15);
}

TEST(ImageWarper, RejectsIrregularLayouts) {
  auto layout = std::make_shared<SensorLayout>();
  layout->pads.push_back(PadLayout::grid(3, 3, kPitch, kPitch, 0.0, 0.0));
  layout->pads[0].cell_centers_m(0, 4) += 0.005;
  EXPECT_THROW(ImageWarper{layout}, std::invalid_argument);
  auto single = std::make_shared<SensorLayout>();
  single->pads.push_back(PadLayout::grid(1, 1, kPitch, kPitch, 0.0, 0.0));
  EXPECT_THROW(ImageWarper{single}, std::invalid_argument);
}

TEST(ImageWarper, OneRowPadsWork) {
  const auto layout = centred_pad(1, 4);
  const ImageWarper w(layout);
  const TactileImage in(layout, ramp(4));
  const TactileImage out = w.warp(in, {-kPitch, 0.0, 0.0});
  EXPECT_NEAR(out.at(0, 0, 0), 2.0, 1e-12);
  EXPECT_NEAR(out.at(0, 0, 3), 0.0, 1e-12);
}

}  // namespace
}  // namespace tactus
