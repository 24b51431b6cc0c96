#include <string>
#include <vector>

#include "algorithms/common/error.hpp"
#include "algorithms/tactile/action_phases.hpp"
#include "engine/io/csv.hpp"
#include "engine/io/tactile_csv.hpp"
#include "engine/tasks/tactile_features.hpp"
#include "headless/commands.hpp"

namespace tactus::cli {

Command phases_command() {
  CommandSpec spec{
      "phases",
      "action phases of tactile series: spectral clusters and contiguous phases in time",
      "Kernel similarity of all frames -> affinity -> Shi-Malik spectral clustering into K clusters\n"
      "(k-means++ with restarts, seeded). Each file is a time-ordered series (e.g. one\n"
      "demonstration); it is also split into K contiguous phases, in time order, by the minimum\n"
      "normalized cut over contiguous segments, so that phase s covers [t_s, t_s+1) even when two\n"
      "phases look alike. Affinity: local-scaling (default; kernel-induced distance with\n"
      "self-tuning scales) or kernel (the raw similarity, as in the thesis); see\n"
      "docs/tactile-analysis.md. --out writes series,row,t,cluster,phase per frame.",
      {{"--frames", "FILE.csv", "tactile frames of one series", true},
       {"--channels", "NAME", "pressure|shear|both: what is compared (default pressure; shear needs the file's shear columns)"},
       {"--k", "K", "number of phases, 1 .. frames of the shortest series"},
       {"--seed", "N", "seed of the k-means++ seeding (default 0)"},
       {"--affinity", "NAME", "local-scaling|kernel (default local-scaling)"},
       {"--neighbor", "N", "local scale = distance to the N-th nearest frame, 1 .. 1000 (default 7)"},
       {"--restarts", "R", "k-means restarts, 1 .. 1000 (default 10)"},
       {"--gamma-c", "G", "intensity kernel, 1/kPa^2, 0 .. 1e6 (default 1)"},
       {"--gamma-p", "G", "position kernel, 1/cell^2, 0 .. 1e6 (default 2)"},
       {"--out", "LABELS.csv", "write the cluster and phase of every frame"},
       {"--json", "", "print one JSON object"}}};
  return {spec, [](const Args& args) {
            const std::vector<std::string> files = args.texts("--frames");
            if (files.empty()) {
              throw InputError(args.prefix() + ": missing required option --frames FILE.csv");
            }
            const tasks::FeatureChannels channels = tasks::feature_channels_from_name(
                args.choice_or("--channels", tasks::feature_channels_names(), "pressure"), args.prefix());
            PhaseOptions options;
            options.seed = args.seed();
            options.kernel.gamma_c = args.number_or("--gamma-c", options.kernel.gamma_c, 0.0, 1e6);
            options.kernel.gamma_p = args.number_or("--gamma-p", options.kernel.gamma_p, 0.0, 1e6);
            options.affinity.kind = affinity_kind_from_name(
                args.choice_or("--affinity", {"local-scaling", "kernel"}, "local-scaling"));
            options.affinity.scale_neighbor = static_cast<int>(args.integer_or("--neighbor", 7, 1, 1000));
            options.kmeans.restarts = static_cast<int>(args.integer_or("--restarts", 10, 1, 1000));
            std::vector<TactileSeries> series;
            int shortest = 0;
            for (const auto& f : files) {
              series.push_back(tasks::analysis_series(io::read_tactile_csv(f), channels, f));
              if (series.back().cells() != series.front().cells()) {
                throw InputError(f + ": " + std::to_string(series.back().cells()) + " cells, but " +
                                 files.front() + " has " + std::to_string(series.front().cells()));
              }
              shortest = series.size() == 1 ? series.back().size() : std::min(shortest, series.back().size());
            }
            const int k = static_cast<int>(args.integer("--k", 1, shortest));
            const ActionPhases result = find_action_phases(series, k, options);

            Json out;
            out["k"] = k;
            out["affinity"] = affinity_kind_name(options.affinity.kind);
            if (channels != tasks::FeatureChannels::pressure) out["channels"] = tasks::feature_channels_name(channels);
            out["seed"] = options.seed;
            Json eig = Json::array();
            for (Eigen::Index i = 0; i < result.eigenvalues.size(); ++i) eig.push_back(result.eigenvalues[i]);
            out["eigenvalues"] = eig;
            Json list = Json::array();
            Eigen::MatrixXd rows(result.clusters.size(), 5);
            Eigen::Index start = 0, row = 0;
            for (std::size_t s = 0; s < series.size(); ++s) {
              const SeriesPhases& sp = result.series[s];
              Json js;
              js["file"] = files[s];
              js["frames"] = series[s].size();
              Json phases = Json::array();
              for (std::size_t p = 0; p < sp.phases.size(); ++p) {
                const PhaseSegment& seg = sp.phases[p];
                Json jp;
                jp["phase"] = static_cast<int>(p);
                jp["first_row"] = seg.first_frame;
                jp["last_row"] = seg.end_frame - 1;
                jp["start_s"] = seg.start_s;
                jp["end_s"] = seg.end_s;
                jp["cluster"] = seg.cluster;
                jp["cluster_share"] = seg.cluster_share;
                phases.push_back(jp);
              }
              js["phases"] = phases;
              Json bounds = Json::array();
              for (double b : sp.boundaries_s) bounds.push_back(b);
              js["boundaries_s"] = bounds;
              Json clusters = Json::array(), phase_of = Json::array();
              for (int f = 0; f < series[s].size(); ++f) {
                const int c = result.clusters[static_cast<std::size_t>(start + f)];
                const int ph = sp.phase_of_frame(f);
                clusters.push_back(c);
                phase_of.push_back(ph);
                rows.row(row++) << static_cast<double>(s), f, series[s].t_s[f], c, ph;
              }
              js["clusters"] = clusters;
              js["phase_of_row"] = phase_of;
              list.push_back(js);
              start += series[s].size();
            }
            out["series"] = list;
            if (args.has("--out")) {
              io::write_csv_atomic(args.text("--out"), {"series", "row", "t", "cluster", "phase"}, rows);
              out["out"] = args.text("--out");
            }
            print_result(out, args.has("--json"));
            return 0;
          }};
}

}  // namespace tactus::cli
