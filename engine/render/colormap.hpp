#pragma once
// The pressure colour scale shared by the 3D pad tint and the studio's heat maps: viridis, a
// perceptually uniform map that stays readable in grey scale. No OpenGL.
#include <Eigen/Core>

namespace tactus::render {

// Colour (RGB in 0..1) of `value` on a scale from 0 to `max_value` (clamped at both ends).
Eigen::Vector3f colormap(double value, double max_value);

}  // namespace tactus::render
