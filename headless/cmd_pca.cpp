#include <string>
#include <vector>

#include "algorithms/common/error.hpp"
#include "algorithms/tactile/pca.hpp"
#include "engine/io/pca_json.hpp"
#include "engine/io/tactile_csv.hpp"
#include "engine/tasks/tactile_features.hpp"
#include "headless/commands.hpp"

namespace tactus::cli {

namespace {

Json vector_list(const Eigen::VectorXd& v) {
  Json a = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

}  // namespace

Command pca_command() {
  CommandSpec spec{
      "pca",
      "principal components of tactile frames (mean, directions, explained variance)",
      "The frames of all files (same pads and sizes) are pooled; they should be aligned already.\n"
      "Variances are of the data along each direction (divided by frames - 1); each direction's\n"
      "largest entry is positive. Frames CSV as for `similarity` (docs/tactile-analysis.md).",
      {{"--frames", "FILE.csv", "tactile frames", true},
       {"--channels", "NAME", "pressure|shear|both: what is compared (default pressure; shear needs the file's shear columns)"},
       {"--components", "K", "number of components, 1 .. min(frames, cells)"},
       {"--out", "PCA.json", "also save the model (format tactus.pca-model)"},
       {"--json", "", "print one JSON object"}}};
  return {spec, [](const Args& args) {
            std::vector<TactileSeries> series;
            const std::vector<std::string> files = args.texts("--frames");
            const tasks::FeatureChannels channels = tasks::feature_channels_from_name(
                args.choice_or("--channels", tasks::feature_channels_names(), "pressure"), args.prefix());
            if (files.empty()) {
              throw InputError(args.prefix() + ": missing required option --frames FILE.csv");
            }
            for (const auto& f : files) {
              series.push_back(tasks::analysis_series(io::read_tactile_csv(f), channels, f));
              if (series.back().cells() != series.front().cells()) {
                throw InputError(f + ": " + std::to_string(series.back().cells()) + " cells, but " +
                                 files.front() + " has " + std::to_string(series.front().cells()));
              }
            }
            const Eigen::MatrixXd frames = concatenate_frames(series);
            const long long most = std::min<long long>(frames.cols(), frames.rows());
            if (frames.cols() < 2) {
              throw InputError("tactus-headless pca: needs at least 2 frames, got " +
                               std::to_string(frames.cols()));
            }
            const int k = static_cast<int>(args.integer("--components", 1, most));
            const PcaModel model = fit_pca(frames, k);
            if (args.has("--out")) io::save_pca_model(args.text("--out"), model);
            Json out;
            out["frames"] = model.sample_count;
            out["cells"] = model.dims();
            if (channels != tasks::FeatureChannels::pressure) out["channels"] = tasks::feature_channels_name(channels);
            out["total_variance"] = model.total_variance;
            out["explained_variance"] = vector_list(model.explained_variance);
            out["explained_variance_ratio"] = vector_list(model.explained_variance_ratio());
            out["mean"] = vector_list(model.mean);
            Json comps = Json::array();
            for (int c = 0; c < model.count(); ++c) comps.push_back(vector_list(model.components.col(c)));
            out["components"] = comps;
            if (args.has("--out")) out["out"] = args.text("--out");
            print_result(out, args.has("--json"));
            return 0;
          }};
}

}  // namespace tactus::cli
