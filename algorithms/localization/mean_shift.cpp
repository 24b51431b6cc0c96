#include "algorithms/localization/mean_shift.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tactus::localization {

namespace {

// Runs of mean shift sum over the particles near them only: those within the cutoff plus a
// margin of the point where the list was taken. While the run stays within the margin of that
// point, every particle within the cutoff of the current point is in the list (triangle
// inequality of the normalized distance), so each step is bit for bit the full step: the same
// terms in the same (ascending index) order, whichever superset the list is.
constexpr double kCandidateMargin = 0.5;  // bandwidths

// The candidate lists taken so far by the runs of one find_modes call: a run that needs a list
// where one was already taken (within the margin of its centre) reuses it instead of scanning
// every particle again; most runs start and end in the few basins of the strong modes.
class CandidateLists {
 public:
  explicit CandidateLists(const Se2Kde& kde) : kde_(kde) {}
  // The index of a list valid at `at` (taking a new one if none is).
  std::size_t at(const Se2& at) {
    const double margin2 = kCandidateMargin * kCandidateMargin;
    for (std::size_t i = 0; i < centers_.size(); ++i) {
      if (kde_.distance2(at, centers_[i]) <= margin2) return i;
    }
    centers_.push_back(at);
    lists_.emplace_back();
    // A relative slack keeps rounding in the distances from dropping a particle at the edge.
    kde_.particles_within(at, (kde_.cutoff() + kCandidateMargin) * (1.0 + 1e-9), lists_.back());
    return lists_.size() - 1;
  }
  [[nodiscard]] const Se2& center(std::size_t i) const { return centers_[i]; }
  [[nodiscard]] const std::vector<std::uint32_t>& list(std::size_t i) const { return lists_[i]; }

 private:
  const Se2Kde& kde_;
  std::vector<Se2> centers_;
  std::vector<std::vector<std::uint32_t>> lists_;
};

class LocalRun {
 public:
  LocalRun(const Se2Kde& kde, CandidateLists& lists) : kde_(kde), lists_(lists) {}
  Se2 step(const Se2& at) { return kde_.mean_shift_step(at, candidates(at)); }
  double density(const Se2& at) { return kde_.density(at, candidates(at)); }

 private:
  const std::vector<std::uint32_t>& candidates(const Se2& at) {
    if (!have_ || kde_.distance2(at, lists_.center(current_)) > kCandidateMargin * kCandidateMargin) {
      current_ = lists_.at(at);
      have_ = true;
    }
    return lists_.list(current_);
  }
  const Se2Kde& kde_;
  CandidateLists& lists_;
  std::size_t current_ = 0;
  bool have_ = false;
};

// Mean shift from `start`; stops early next to one of `found` (see MeanShiftParams::join_distance)
// and then returns that end point, with its index in `found` in `joined` (else -1).
Se2 run_mean_shift(const Se2Kde& kde, LocalRun& run, const Se2& start, const MeanShiftParams& params,
                   const std::vector<Se2>& found, int& joined) {
  Se2 x = start;
  joined = -1;
  const double tol2 = params.tolerance * params.tolerance;
  const double join2 = params.join_distance * params.join_distance;
  for (int it = 0; it < params.max_iterations; ++it) {
    if (join2 > 0.0) {
      for (std::size_t f = 0; f < found.size(); ++f) {
        if (kde.distance2(x, found[f]) < join2) {
          joined = static_cast<int>(f);
          return found[f];
        }
      }
    }
    const Se2 next = run.step(x);
    const double moved2 = kde.distance2(next, x);
    x = next;
    if (moved2 < tol2) break;
  }
  return x;
}

}  // namespace

Se2 mean_shift(const Se2Kde& kde, const Se2& start, const MeanShiftParams& params) {
  CandidateLists lists(kde);
  LocalRun run(kde, lists);
  int joined = -1;
  return run_mean_shift(kde, run, start, params, {}, joined);
}

std::vector<std::size_t> mean_shift_starts(const Se2Kde& kde, const MeanShiftParams& params) {
  std::vector<std::size_t> order(kde.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return kde.weight(a) > kde.weight(b); });
  const double spacing2 = params.start_spacing * params.start_spacing;
  std::vector<std::size_t> starts;
  for (std::size_t i : order) {
    if (params.max_starts > 0 && static_cast<int>(starts.size()) >= params.max_starts) break;
    const Se2 p = kde.particle(i);
    bool near_taken = false;
    for (std::size_t s : starts) {
      if (kde.distance2(kde.particle(s), p) < spacing2) {
        near_taken = true;
        break;
      }
    }
    if (!near_taken) starts.push_back(i);
  }
  return starts;
}

std::vector<PoseMode> find_modes(const Se2Kde& kde, const MeanShiftParams& params) {
  std::vector<PoseMode> ends;
  std::vector<Se2> found;  // end points, for joining (found[i] is ends[i]'s pose)
  CandidateLists lists(kde);
  for (std::size_t s : mean_shift_starts(kde, params)) {
    LocalRun run(kde, lists);
    int joined = -1;
    const Se2 m = run_mean_shift(kde, run, kde.particle(s), params, found, joined);
    // A joined run ends on an end already found: its density is that end's, bit for bit.
    ends.push_back({m, joined >= 0 ? ends[static_cast<std::size_t>(joined)].score : run.density(m), 1});
    found.push_back(m);
  }
  // Strongest end points first, so each merged mode keeps its best representative.
  std::stable_sort(ends.begin(), ends.end(),
                   [](const PoseMode& a, const PoseMode& b) { return a.score > b.score; });
  const double merge2 = params.merge_distance * params.merge_distance;
  std::vector<PoseMode> modes;
  for (const auto& e : ends) {
    bool merged = false;
    for (auto& m : modes) {
      if (kde.distance2(m.pose, e.pose) < merge2) {
        ++m.support;
        merged = true;
        break;
      }
    }
    if (!merged) modes.push_back(e);
  }
  return modes;
}

}  // namespace tactus::localization
