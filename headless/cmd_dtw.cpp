#include <string>
#include <vector>

#include "algorithms/common/error.hpp"
#include "algorithms/tactile/dtw.hpp"
#include "algorithms/tactile/normalization.hpp"
#include "engine/io/csv.hpp"
#include "engine/io/tactile_csv.hpp"
#include "engine/tasks/tactile_features.hpp"
#include "headless/commands.hpp"

namespace tactus::cli {

Command dtw_command() {
  CommandSpec spec{
      "dtw",
      "DTW kernel similarity matrix of tactile time series",
      "DTW(A, B) = the largest sum of kernel similarities K(A_i, B_j) over monotone alignments\n"
      "of the two series (thesis 3.4). --window W keeps |i - j| <= W frames (Sakoe-Chiba band,\n"
      "widened to the length difference when that is larger). Preprocessing, per series and in\n"
      "this order: --subtract-first (subtract the first frame), --normalize (per cell: minus its\n"
      "mean, divided by its standard deviation over the series; constant cells become 0).\n"
      "Frames CSV as for `similarity`. Output CSV: the symmetric matrix, header series_0,...",
      {{"--series", "FILE.csv", "one tactile series (give two or more)", true},
       {"--window", "W", "Sakoe-Chiba half-width in frames, 0 .. 1000000 (default: no window)"},
       {"--subtract-first", "", "subtract each series' first frame from its frames"},
       {"--normalize", "", "standardize every cell over its series"},
       {"--channels", "NAME", "pressure|shear|both: what is compared (default pressure; shear needs the files' shear columns)"},
       {"--gamma-c", "G", "intensity kernel, 1/value^2, 0 .. 1e6 (default 1)"},
       {"--gamma-p", "G", "position kernel, 1/cell^2, 0 .. 1e6 (default 2)"},
       {"--out", "M.csv", "where to write the matrix"},
       {"--json", "", "print one JSON object"}}};
  return {spec, [](const Args& args) {
            const std::vector<std::string> files = args.texts("--series");
            if (files.size() < 2) {
              throw InputError(args.prefix() + ": --series: give at least two series, got " +
                               std::to_string(files.size()));
            }
            const std::string out_path = args.text("--out");
            const int window = static_cast<int>(args.integer_or("--window", -1, 0, 1000000));
            KernelParams params;
            params.gamma_c = args.number_or("--gamma-c", params.gamma_c, 0.0, 1e6);
            params.gamma_p = args.number_or("--gamma-p", params.gamma_p, 0.0, 1e6);
            const tasks::FeatureChannels channels = tasks::feature_channels_from_name(
                args.choice_or("--channels", tasks::feature_channels_names(), "pressure"), args.prefix());
            std::vector<Eigen::MatrixXd> frames;
            std::shared_ptr<const SensorLayout> layout;
            for (const auto& f : files) {
              TactileSeries series = tasks::analysis_series(io::read_tactile_csv(f), channels, f);
              if (!layout) layout = series.layout;
              if (series.cells() != layout->total_cells()) {
                throw InputError(f + ": " + std::to_string(series.cells()) + " cells, but " +
                                 files.front() + " has " + std::to_string(layout->total_cells()));
              }
              if (args.has("--subtract-first")) subtract_first_frame(series.frames);
              if (args.has("--normalize")) standardize_cells(series.frames);
              frames.push_back(std::move(series.frames));
            }
            const KernelSimilarity kernel(*layout, params);
            const Eigen::MatrixXd m = dtw_similarity_matrix(kernel, frames, window, [](int done, int total) {
              progress("dtw: " + std::to_string(done) + "/" + std::to_string(total) + " series");
            });
            std::vector<std::string> header;
            for (std::size_t i = 0; i < files.size(); ++i) header.push_back("series_" + std::to_string(i));
            io::write_csv_atomic(out_path, header, m);
            Json out;
            Json names = Json::array();
            for (const auto& f : files) names.push_back(f);
            out["series"] = names;
            out["window"] = window < 0 ? Json(nullptr) : Json(window);
            out["subtract_first"] = args.has("--subtract-first");
            out["normalize"] = args.has("--normalize");
            if (channels != tasks::FeatureChannels::pressure) out["channels"] = tasks::feature_channels_name(channels);
            Json matrix = Json::array();
            for (Eigen::Index i = 0; i < m.rows(); ++i) {
              Json row = Json::array();
              for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
              matrix.push_back(row);
            }
            out["similarity"] = matrix;
            out["out"] = out_path;
            print_result(out, args.has("--json"));
            return 0;
          }};
}

}  // namespace tactus::cli
