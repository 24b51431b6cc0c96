#pragma once
// What the tactile analysis commands (`similarity`, `pca`, `phases`) compare: the pressures of a
// frames CSV, its shear channels, or both (`--channels pressure|shear|both`, docs/sensors.md).
//
// Shear enters as tangential traction in kPa -- each taxel's shear force over its area -- so that
// it shares the pressures' unit and the kernels' gamma_c (1/kPa^2) means the same for both. Each
// pad p of the file becomes up to three pads of the analysed layout, all with p's geometry: its
// pressure, then (after every pressure pad) its shear x, then its shear y. The kernel similarity
// pairs cells within one such pad only, so a pressure is never compared with a traction.
#include <string>
#include <vector>

#include "algorithms/tactile/tactile_series.hpp"
#include "engine/io/tactile_csv.hpp"

namespace tactus::tasks {

enum class FeatureChannels { pressure, shear, both };

// "pressure", "shear", "both"; InputError naming `where` and the allowed names otherwise.
FeatureChannels feature_channels_from_name(const std::string& name, const std::string& where);
const char* feature_channels_name(FeatureChannels channels);
std::vector<std::string> feature_channels_names();

// The sensing area of one cell of `pad`, m^2: pitch x times pitch y for a grid of at least
// 2 x 2 cells (from its cell centres), else the square of the closest spacing of two cells; a
// single cell counts as the thesis's 20 mm square.
double cell_area_m2(const PadLayout& pad);

// The series the analysis sees. `channels` pressure gives csv.series unchanged (same layout
// object, same values: today's results bit for bit). Shear or both without shear columns in the
// file is an InputError naming `source` and the columns it lacks.
TactileSeries analysis_series(const io::TactileCsv& csv, FeatureChannels channels, const std::string& source);

}  // namespace tactus::tasks
