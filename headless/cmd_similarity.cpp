#include <string>
#include <vector>

#include "algorithms/tactile/similarity.hpp"
#include "engine/io/csv.hpp"
#include "engine/io/tactile_csv.hpp"
#include "engine/tasks/tactile_features.hpp"
#include "headless/commands.hpp"

namespace tactus::cli {

Command similarity_command() {
  CommandSpec spec{
      "similarity",
      "kernel similarity matrix of the tactile frames of a CSV file",
      "K(P,Q) = sum over pads and cell pairs (z, z') of one pad of\n"
      "exp(-gamma_c (P(z) - Q(z'))^2) exp(-gamma_p |z - z'|^2), z in cell units (thesis 3.3.2).\n"
      "Frames CSV: header t,p0_r0_c0,...,p1_r7_c7 (any pads and sizes; other columns ignored),\n"
      "one line per frame, pressures in kPa; see docs/tactile-analysis.md.\n"
      "Output CSV: an n x n matrix with header frame_0,...,frame_{n-1}; row i is frame i.",
      {{"--frames", "FILE.csv", "tactile frames"},
       {"--channels", "NAME", "pressure|shear|both: what is compared (default pressure; shear needs the file's shear columns)"},
       {"--gamma-c", "G", "intensity kernel, 1/kPa^2, 0 .. 1e6 (default 1)"},
       {"--gamma-p", "G", "position kernel, 1/cell^2, 0 .. 1e6 (default 2)"},
       {"--exact", "", "sum all cell pairs (default: skip pairs of position weight < 1e-16)"},
       {"--out", "S.csv", "where to write the matrix"},
       {"--json", "", "print one JSON object"}}};
  return {spec, [](const Args& args) {
            const std::string frames_path = args.text("--frames");
            const std::string out_path = args.text("--out");
            KernelParams params;
            params.gamma_c = args.number_or("--gamma-c", params.gamma_c, 0.0, 1e6);
            params.gamma_p = args.number_or("--gamma-p", params.gamma_p, 0.0, 1e6);
            if (args.has("--exact")) params.position_cutoff = 0.0;
            const tasks::FeatureChannels channels = tasks::feature_channels_from_name(
                args.choice_or("--channels", tasks::feature_channels_names(), "pressure"), args.prefix());
            const TactileSeries series = tasks::analysis_series(io::read_tactile_csv(frames_path), channels, frames_path);
            const KernelSimilarity kernel(*series.layout, params);
            const Eigen::MatrixXd s = kernel.matrix(series.frames);
            std::vector<std::string> header;
            for (int i = 0; i < series.size(); ++i) header.push_back("frame_" + std::to_string(i));
            io::write_csv_atomic(out_path, header, s);
            Json out;
            out["frames"] = series.size();
            out["cells"] = series.cells();
            if (channels != tasks::FeatureChannels::pressure) out["channels"] = tasks::feature_channels_name(channels);
            out["gamma_c"] = params.gamma_c;
            out["gamma_p"] = params.gamma_p;
            out["cell_pairs"] = kernel.pair_count();
            out["min"] = s.minCoeff();
            out["max"] = s.maxCoeff();
            out["out"] = out_path;
            print_result(out, args.has("--json"));
            return 0;
          }};
}

}  // namespace tactus::cli
