#include "engine/report/skill_figures.hpp"

#include "engine/io/plot_png.hpp"

namespace tactus::report {

void write_component_figure(const std::filesystem::path& path, const tasks::Skill& skill,
                            const tasks::SkillBuildReport& report) {
  io::Figure fig(1500, 460, 1, 3);
  std::vector<io::Series> series;
  for (std::size_t d = 0; d < report.scores.size(); ++d) {
    io::Series s;
    s.x.assign(report.times_s[d].data(), report.times_s[d].data() + report.times_s[d].size());
    for (Eigen::Index k = 0; k < report.scores[d].cols(); ++k) s.y.push_back(report.scores[d](0, k));
    s.label = "demo " + std::to_string(d);
    s.thickness = 1;
    series.push_back(std::move(s));
  }
  io::Axes a;
  a.title = "first principal component over the demonstrations";
  a.x_label = "time (s)";
  a.y_label = "score (spread units)";
  a.legend = report.scores.size() <= 8;
  fig.line_plot(0, a, series);
  const auto& layout = *skill.layout;
  const Eigen::VectorXd c = skill.pca.components.col(0);
  const double m = c.cwiseAbs().maxCoeff();
  for (int p = 0; p < std::min(2, layout.pad_count()); ++p) {
    const auto& pad = layout.pads[p];
    Eigen::MatrixXd grid(pad.rows, pad.cols);
    for (int r = 0; r < pad.rows; ++r) {
      for (int col = 0; col < pad.cols; ++col) grid(r, col) = c[layout.pad_offset(p) + r * pad.cols + col];
    }
    io::Axes h;
    h.title = "coefficients, pad " + std::to_string(p);
    h.x_label = "column";
    h.y_label = "row";
    fig.heat_map(1 + p, h, grid, std::make_pair(-m, m), "coefficient");
  }
  fig.save(path);
}

void write_phase_figure(const std::filesystem::path& path, const tasks::Skill& skill,
                        const tasks::SkillBuildReport& report) {
  // The first demonstration's block of the similarity matrix, and its phases over time.
  const auto n = report.times_s.front().size();
  io::Figure fig(900, 1180, std::vector<double>{6, 1.4, 1.4}, 1);
  io::Axes h;
  h.title = "kernel similarity of the frames of demonstration 0";
  h.x_label = "frame";
  h.y_label = "frame";
  fig.heat_map(0, h, report.similarity.topLeftCorner(n, n), std::nullopt, "K(P, Q)");
  std::vector<double> t(report.times_s.front().data(), report.times_s.front().data() + n);
  io::Axes s1;
  s1.title = "contiguous phases (used by the skill)";
  s1.x_label = "time (s)";
  fig.label_strip(1, s1, t, report.frame_phase.front(), {"moving down", "scraping", "moving back"});
  io::Axes s2;
  s2.title = "spectral clusters";
  s2.x_label = "time (s)";
  std::vector<int> clusters(report.clusters.begin(), report.clusters.begin() + n);
  std::vector<std::string> names;
  for (int k = 0; k < skill.phase_count(); ++k) names.push_back("cluster " + std::to_string(k));
  fig.label_strip(2, s2, t, clusters, names);
  fig.save(path);
}

void write_reward_figure(const std::filesystem::path& path, const std::vector<LearningCurve>& curves) {
  io::Figure fig(900, 380 * static_cast<int>(curves.size()), static_cast<int>(curves.size()), 1);
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const auto& r = curves[i].result;
    io::Series learned;
    learned.label = "REPS (mean of runs, standard error)";
    learned.markers = true;
    io::Series zero;
    zero.label = "zero feedback";
    zero.dashed = true;
    for (const auto& s : r.sets) {
      learned.x.push_back(s.set);
      learned.y.push_back(s.mean);
      learned.y_err.push_back(s.standard_error);
      zero.x.push_back(s.set);
      zero.y.push_back(r.zero_feedback_mean);
    }
    io::Axes a;
    a.title = "scraping on " + curves[i].scene;
    a.x_label = "policy updates";
    a.y_label = "mean reward";
    fig.line_plot(static_cast<int>(i), a, {learned, zero});
  }
  fig.save(path);
}

}  // namespace tactus::report
