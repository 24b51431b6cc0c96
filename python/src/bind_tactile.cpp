// tactus.tactile: the tactile analysis of algorithms/tactile (kernel similarity, normalization,
// alignment, PCA, action phases, DTW), the code behind `tactus-headless similarity / pca / phases / dtw`.
// Frames are numpy arrays with one frame per row: (n, cells) in the layout's cell order or
// (n, pads, rows, cols); results are new arrays.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "algorithms/common/error.hpp"
#include "algorithms/common/se2.hpp"
#include "algorithms/tactile/action_phases.hpp"
#include "algorithms/tactile/alignment.hpp"
#include "algorithms/tactile/dtw.hpp"
#include "algorithms/tactile/normalization.hpp"
#include "algorithms/tactile/pca.hpp"
#include "algorithms/tactile/similarity.hpp"
#include "bindings.hpp"
#include "engine/io/pca_json.hpp"
#include "engine/io/tactile_csv.hpp"
#include "py_world.hpp"

namespace tactus::python {

namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

std::shared_ptr<const SensorLayout> layout_arg(const std::optional<PyLayout>& l) {
  return l ? l->layout : SensorLayout::thesis_default();
}

// frames (n, cells) or (n, pads, rows, cols) -> the algorithms' cells x n matrix.
Eigen::MatrixXd frames_arg(const py::handle& obj, const SensorLayout& layout, const std::string& what) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!a) throw py::type_error(what + ": expected an array of frames (n, cells) or (n, pads, rows, cols)");
  if (a.ndim() != 2 && a.ndim() != 4) {
    value_error(what + ": expected (n, cells) or (n, pads, rows, cols), got " + std::to_string(a.ndim()) + " dimensions");
  }
  py::ssize_t cells = 1;
  for (py::ssize_t d = 1; d < a.ndim(); ++d) cells *= a.shape(d);
  if (cells != layout.total_cells()) {
    value_error(what + ": " + std::to_string(cells) + " cells per frame; the layout has " + std::to_string(layout.total_cells()));
  }
  const Eigen::Map<const RowMatrix> rows(a.data(), a.shape(0), cells);
  return rows.transpose();
}

// The algorithms' cells x n matrix back to the caller's shape (n, ...).
py::array frames_result(const Eigen::MatrixXd& cells_by_n, const py::handle& like) {
  RowMatrix rows = cells_by_n.transpose();
  py::array out = py::cast(rows);
  const auto a = py::array::ensure(like);
  if (a && a.ndim() == 4) {
    return out.attr("reshape")(rows.rows(), a.shape(1), a.shape(2), a.shape(3));
  }
  return out;
}

KernelParams kernel_params(double gamma_c, double gamma_p, bool exact, const std::string& where) {
  KernelParams p;
  p.gamma_c = checked_number(where, "gamma_c", gamma_c, 0.0, 1e6);
  p.gamma_p = checked_number(where, "gamma_p", gamma_p, 0.0, 1e6);
  if (exact) p.position_cutoff = 0.0;
  return p;
}

Se2 se2_arg(const std::tuple<double, double, double>& t) { return {std::get<0>(t), std::get<1>(t), std::get<2>(t)}; }

}  // namespace

void bind_tactile(py::module_& m) {
  py::module_ t = m.def_submodule("tactile", "Tactile analysis (algorithms/tactile).");

  t.def(
      "read_frames_csv",
      [](const std::filesystem::path& path, bool with_shear) -> py::tuple {
        const io::TactileCsv csv = io::read_tactile_csv(path);
        py::tuple out = py::make_tuple(csv.series.t_s, frames_result(csv.series.frames, py::none()), PyLayout{csv.series.layout});
        if (!with_shear) return out;
        py::object shear = py::none();
        if (csv.shear) {
          // (n, cells, 2): x and y of each cell, as TactileFrame.shear_n flattened over the pads.
          const auto n = static_cast<py::ssize_t>(csv.series.size());
          const auto cells = static_cast<py::ssize_t>(csv.series.cells());
          py::array_t<double> a({n, cells, py::ssize_t{2}});
          double* d = a.mutable_data();
          for (py::ssize_t f = 0; f < n; ++f) {
            for (py::ssize_t k = 0; k < cells; ++k) {
              d[(f * cells + k) * 2] = csv.shear->x_n(k, f);
              d[(f * cells + k) * 2 + 1] = csv.shear->y_n(k, f);
            }
          }
          shear = a;
        }
        return py::make_tuple(py::object(out[0]), py::object(out[1]), py::object(out[2]), shear);
      },
      py::arg("path"), py::arg("with_shear") = false,
      "A frames CSV (t, p0_r0_c0, ...) as (t (n,), frames (n, cells), Layout), checked as the CLI does.\n"
      "with_shear=True adds a fourth item: the shear columns (shear_x_p0_r0_c0, ...) as (n, cells, 2) N, or None.");

  t.def(
      "similarity",
      [](const py::object& frames, std::optional<PyLayout> layout, double gamma_c, double gamma_p, bool exact) {
        const auto L = layout_arg(layout);
        const Eigen::MatrixXd f = frames_arg(frames, *L, "tactus.tactile.similarity: frames");
        const KernelSimilarity kernel(*L, kernel_params(gamma_c, gamma_p, exact, "tactus.tactile.similarity"));
        py::gil_scoped_release release;
        return Eigen::MatrixXd(kernel.matrix(f));
      },
      py::arg("frames"), py::arg("layout") = py::none(), py::arg("gamma_c") = 1.0, py::arg("gamma_p") = 2.0,
      py::arg("exact") = false,
      "n x n kernel similarity of the frames, as `similarity` (thesis 3.3.2; gamma_c 1/kPa^2, gamma_p 1/cell^2;\n"
      "exact=True sums every cell pair). layout: default the thesis's two 8 x 8 pads.");
  t.def(
      "similarity_cross",
      [](const py::object& a, const py::object& b, std::optional<PyLayout> layout, double gamma_c, double gamma_p, bool exact) {
        const auto L = layout_arg(layout);
        const Eigen::MatrixXd fa = frames_arg(a, *L, "tactus.tactile.similarity_cross: a");
        const Eigen::MatrixXd fb = frames_arg(b, *L, "tactus.tactile.similarity_cross: b");
        const KernelSimilarity kernel(*L, kernel_params(gamma_c, gamma_p, exact, "tactus.tactile.similarity_cross"));
        py::gil_scoped_release release;
        return Eigen::MatrixXd(kernel.cross(fa, fb));
      },
      py::arg("a"), py::arg("b"), py::arg("layout") = py::none(), py::arg("gamma_c") = 1.0, py::arg("gamma_p") = 2.0,
      py::arg("exact") = false, "len(a) x len(b) kernel similarity between two sets of frames.");

  t.def(
      "cell_statistics",
      [](const py::object& frames, std::optional<PyLayout> layout) {
        const auto L = layout_arg(layout);
        const CellStatistics s = cell_statistics(frames_arg(frames, *L, "tactus.tactile.cell_statistics: frames"));
        return py::make_tuple(s.mean, s.std);
      },
      py::arg("frames"), py::arg("layout") = py::none(), "(mean, std) of every cell over the frames (new arrays).");
  t.def(
      "standardize",
      [](const py::object& frames, std::optional<PyLayout> layout, double min_std) {
        const auto L = layout_arg(layout);
        Eigen::MatrixXd f = frames_arg(frames, *L, "tactus.tactile.standardize: frames");
        standardize_cells(f, checked_number("tactus.tactile.standardize", "min_std", min_std, 0.0, 1e300));
        return frames_result(f, frames);
      },
      py::arg("frames"), py::arg("layout") = py::none(), py::arg("min_std") = 1e-9,
      "Each cell to zero mean and unit standard deviation over the frames (a new array).");
  t.def(
      "subtract_first_frame",
      [](const py::object& frames, std::optional<PyLayout> layout) {
        const auto L = layout_arg(layout);
        Eigen::MatrixXd f = frames_arg(frames, *L, "tactus.tactile.subtract_first_frame: frames");
        subtract_first_frame(f);
        return frames_result(f, frames);
      },
      py::arg("frames"), py::arg("layout") = py::none(), "Every frame minus the first (a new array).");

  t.def(
      "warp",
      [](const py::object& frames, const std::tuple<double, double, double>& motion, std::optional<PyLayout> layout) {
        const auto L = layout_arg(layout);
        const Eigen::MatrixXd f = frames_arg(frames, *L, "tactus.tactile.warp: frames");
        const ImageWarper warper(L);
        return frames_result(warper.warp_frames(f, se2_arg(motion)), frames);
      },
      py::arg("frames"), py::arg("motion"), py::arg("layout") = py::none(),
      "The frames as seen after the object moved by motion = (x_m, y_m, angle_rad) in the hand plane (bilinear).");
  t.def(
      "alignment_motion",
      [](const std::tuple<double, double, double>& estimated, const std::tuple<double, double, double>& reference) {
        const Se2 s = alignment_motion(se2_arg(estimated), se2_arg(reference));
        return py::make_tuple(s.x, s.y, s.theta);
      },
      py::arg("estimated"), py::arg("reference"),
      "The motion (x_m, y_m, angle_rad) that warps images of an object at `estimated` to the pose `reference`.");

  py::class_<PcaModel>(t, "Pca", "Principal components of tactile frames (format tactus.pca-model).")
      .def_readonly("mean", &PcaModel::mean)
      .def_property_readonly("components", [](const PcaModel& p) { return Eigen::MatrixXd(p.components.transpose()); },
                             "k x cells: unit directions by decreasing variance (a new array)")
      .def_readonly("explained_variance", &PcaModel::explained_variance)
      .def_property_readonly("explained_variance_ratio", &PcaModel::explained_variance_ratio)
      .def_readonly("total_variance", &PcaModel::total_variance)
      .def_readonly("sample_count", &PcaModel::sample_count)
      .def(
          "project",
          [](const PcaModel& p, const py::object& frames, std::optional<int> k) {
            auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(frames);
            if (!a) throw py::type_error("Pca.project: expected an array of frames");
            py::ssize_t cells = 1;
            for (py::ssize_t d = 1; d < a.ndim(); ++d) cells *= a.shape(d);
            if (a.ndim() < 2 || cells != p.dims()) value_error("Pca.project: frames need " + std::to_string(p.dims()) + " cells each");
            const int kk = static_cast<int>(checked_integer("Pca.project", "k", k.value_or(p.count()), 1, p.count()));
            const Eigen::MatrixXd f = Eigen::Map<const RowMatrix>(a.data(), a.shape(0), cells).transpose();
            return Eigen::MatrixXd(p.project_frames(f, kk).transpose());
          },
          py::arg("frames"), py::arg("k") = py::none(), "(n, k) scores of the frames (a new array)")
      .def("save", [](const PcaModel& p, const std::filesystem::path& path) { io::save_pca_model(path, p); }, py::arg("path"),
           "Writes the model as `pca --out` (atomically).");
  t.def(
      "pca",
      [](const py::object& frames, int components, std::optional<PyLayout> layout) {
        const auto L = layout_arg(layout);
        const Eigen::MatrixXd f = frames_arg(frames, *L, "tactus.tactile.pca: frames");
        if (f.cols() < 2) value_error("tactus.tactile.pca: needs at least 2 frames, got " + std::to_string(f.cols()));
        const long long most = std::min<long long>(f.cols(), f.rows());
        checked_integer("tactus.tactile.pca", "components", components, 1, most);
        py::gil_scoped_release release;
        return fit_pca(f, components);
      },
      py::arg("frames"), py::arg("components"), py::arg("layout") = py::none(),
      "PCA of the frames as `pca --components K` (1 .. min(frames, cells)).");
  t.def("load_pca", &io::load_pca_model, py::arg("path"), "A tactus.pca-model file.");

  t.def(
      "phases",
      [](const py::list& series, int k, std::optional<PyLayout> layout, double gamma_c, double gamma_p,
         const std::string& affinity, int neighbor, int restarts, long long seed) {
        const std::string where = "tactus.tactile.phases";
        const auto L = layout_arg(layout);
        PhaseOptions options;
        options.seed = static_cast<std::uint64_t>(checked_integer(where, "seed", seed, 0, std::numeric_limits<long long>::max()));
        options.kernel = kernel_params(gamma_c, gamma_p, false, where);
        options.affinity.kind = affinity_kind_from_name(affinity);
        options.affinity.scale_neighbor = static_cast<int>(checked_integer(where, "neighbor", neighbor, 1, 1000));
        options.kmeans.restarts = static_cast<int>(checked_integer(where, "restarts", restarts, 1, 1000));
        if (series.empty()) value_error(where + ": series: give at least one (t, frames) pair");
        std::vector<TactileSeries> ss;
        int shortest = 0;
        for (std::size_t i = 0; i < series.size(); ++i) {
          const std::string what = where + ": series[" + std::to_string(i) + "]";
          if (!py::isinstance<py::tuple>(series[i]) || py::len(series[i]) != 2) {
            throw py::type_error(what + ": expected a tuple (t (n,), frames)");
          }
          const auto pair = series[i].cast<py::tuple>();
          Eigen::MatrixXd f = frames_arg(pair[1], *L, what + "[1]");
          auto ta = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(pair[0]);
          if (!ta || ta.ndim() != 1 || ta.shape(0) != f.cols()) value_error(what + "[0]: expected one time per frame");
          ss.emplace_back(L, Eigen::Map<const Eigen::VectorXd>(ta.data(), ta.shape(0)), std::move(f));
          shortest = i == 0 ? ss.back().size() : std::min(shortest, ss.back().size());
        }
        checked_integer(where, "k", k, 1, shortest);
        ActionPhases r;
        {
          py::gil_scoped_release release;
          r = find_action_phases(ss, k, options);
        }
        py::dict out;
        out["k"] = k;
        out["eigenvalues"] = r.eigenvalues;
        out["clusters"] = r.clusters;
        out["similarity"] = r.similarity;
        out["affinity"] = r.affinity;
        py::list per;
        for (const auto& sp : r.series) {
          py::list phases;
          for (const auto& seg : sp.phases) {
            py::dict jp;
            jp["first_row"] = seg.first_frame;
            jp["last_row"] = seg.end_frame - 1;
            jp["start_s"] = seg.start_s;
            jp["end_s"] = seg.end_s;
            jp["cluster"] = seg.cluster;
            jp["cluster_share"] = seg.cluster_share;
            phases.append(jp);
          }
          py::dict js;
          js["phases"] = phases;
          js["boundaries_s"] = sp.boundaries_s;
          per.append(js);
        }
        out["series"] = per;
        return out;
      },
      py::arg("series"), py::arg("k"), py::arg("layout") = py::none(), py::arg("gamma_c") = 1.0, py::arg("gamma_p") = 2.0,
      py::arg("affinity") = "local-scaling", py::arg("neighbor") = 7, py::arg("restarts") = 10, py::arg("seed") = 0,
      "Action phases of one or more series [(t, frames), ...] by spectral clustering, as `phases --k K`.");

  t.def(
      "dtw",
      [](const py::object& frame_similarity, int window) {
        auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(frame_similarity);
        if (!a || a.ndim() != 2) throw py::type_error("tactus.tactile.dtw: frame_similarity must be a 2-D array");
        if (a.shape(0) < 1 || a.shape(1) < 1) value_error("tactus.tactile.dtw: frame_similarity is empty");
        const Eigen::MatrixXd s = Eigen::Map<const RowMatrix>(a.data(), a.shape(0), a.shape(1));
        const DtwAlignment al = dtw_align(s, window);
        return py::make_tuple(al.similarity, al.path);
      },
      py::arg("frame_similarity"), py::arg("window") = -1,
      "DTW of an n x m frame similarity matrix (window in frames, -1: none): (similarity, path [(i, j), ...]).");
  t.def(
      "dtw_matrix",
      [](const py::list& series, std::optional<PyLayout> layout, double gamma_c, double gamma_p, int window) {
        const auto L = layout_arg(layout);
        const KernelSimilarity kernel(*L, kernel_params(gamma_c, gamma_p, false, "tactus.tactile.dtw_matrix"));
        std::vector<Eigen::MatrixXd> ss;
        for (std::size_t i = 0; i < series.size(); ++i) {
          ss.push_back(frames_arg(series[i], *L, "tactus.tactile.dtw_matrix: series[" + std::to_string(i) + "]"));
        }
        if (ss.size() < 2) value_error("tactus.tactile.dtw_matrix: series: give at least 2 series of frames");
        py::gil_scoped_release release;
        return Eigen::MatrixXd(dtw_similarity_matrix(kernel, ss, window));
      },
      py::arg("series"), py::arg("layout") = py::none(), py::arg("gamma_c") = 1.0, py::arg("gamma_p") = 2.0,
      py::arg("window") = -1, "DTW similarity between every pair of series of frames, as `dtw`.");
}

}  // namespace tactus::python
