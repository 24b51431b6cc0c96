#pragma once
// JSON forms shared by Tactus's tactile file formats (recordings, grasp datasets):
//   layout: {"pads": [{"rows": 8, "cols": 8, "cell_centers_cm": [[x, y], ...]}, ...]}
//   image:  [pad 0 as rows x cols lists, pad 1 ...]   (kPa, or ADC counts)
#include <Eigen/Core>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "algorithms/tactile/tactile_image.hpp"

namespace tactus::io {

// `cm_decimals` >= 0 rounds the cell centres to that many decimals of a centimetre (grasp
// datasets use 9, so a grid written from metres reads "-7.5" rather than "-7.500000000000001");
// -1 writes them at full precision (recordings).
nlohmann::ordered_json layout_to_json(const SensorLayout& layout, int cm_decimals = -1);
// `where` prefixes messages ("FILE:3: field 'layout'"). `strict`: fields other than the
// documented ones are an error ("unknown field 'x' (allowed: ...)") instead of being ignored.
std::shared_ptr<const SensorLayout> layout_from_json(const nlohmann::ordered_json& j, const std::string& where,
                                                     bool strict = false);

nlohmann::ordered_json image_to_json(const SensorLayout& layout, const double* values);
nlohmann::ordered_json image_to_json(const SensorLayout& layout, const int* values);
// Reads an image of `layout`'s shape into `out` (resized to the layout's cell count).
void image_from_json(const nlohmann::ordered_json& j, const SensorLayout& layout, const std::string& where,
                     Eigen::VectorXd& out);

}  // namespace tactus::io
