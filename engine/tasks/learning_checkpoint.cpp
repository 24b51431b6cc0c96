#include "engine/tasks/learning_checkpoint.hpp"

#include <csignal>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "algorithms/common/error.hpp"
#include "engine/io/json_fields.hpp"

namespace tactus::tasks {

namespace jf = io::json_fields;
using Json = CheckpointJson;

CheckpointJson exact_number(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%a", x);
  return buf;
}

double exact_number_from(const Json& j, const std::string& where) {
  const std::string s = jf::text(j, where);
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(x)) {
    throw InputError(where + ": '" + s + "' is not a finite number written as a hexadecimal float");
  }
  return x;
}

namespace {

Json numbers(const double* v, std::size_t n) {
  Json a = Json::array();
  for (std::size_t i = 0; i < n; ++i) a.push_back(exact_number(v[i]));
  return a;
}
Json numbers(const std::vector<double>& v) { return numbers(v.data(), v.size()); }
Json numbers(const Eigen::VectorXd& v) { return numbers(v.data(), static_cast<std::size_t>(v.size())); }

std::vector<double> doubles_from(const Json& j, const std::string& where) {
  if (!j.is_array()) throw InputError(where + ": expected a list");
  std::vector<double> v;
  for (std::size_t i = 0; i < j.size(); ++i) v.push_back(exact_number_from(j[i], where + "[" + std::to_string(i) + "]"));
  return v;
}

Eigen::VectorXd vector_from(const Json& j, const std::string& where) {
  const std::vector<double> v = doubles_from(j, where);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

}  // namespace

Json learn_result_to_json(const LearnResult& r) {
  Json sets = Json::array();
  for (const auto& s : r.sets) {
    sets.push_back({{"set", s.set}, {"run_mean", numbers(s.run_mean)}, {"mean", exact_number(s.mean)},
                    {"standard_error", exact_number(s.standard_error)}, {"failed", s.failed}, {"kl", numbers(s.kl)}});
  }
  Json final_mean = Json::array();
  for (const auto& m : r.final_mean) final_mean.push_back(numbers(m));
  return {{"sets", sets},
          {"final_mean", final_mean},
          {"final_mean_over_runs", numbers(r.final_mean_over_runs)},
          {"final_standard_error", numbers(r.final_standard_error)},
          {"zero_feedback_mean", exact_number(r.zero_feedback_mean)},
          {"zero_feedback_standard_error", exact_number(r.zero_feedback_standard_error)},
          {"episodes_run", r.episodes_run},
          {"simulated_s", exact_number(r.simulated_s)},
          {"wall_s", exact_number(r.wall_s)}};
}

LearnResult learn_result_from_json(const Json& j, const std::string& where) {
  jf::require_object(j, where);
  LearnResult r;
  const Json& sets = jf::member(j, "sets", where);
  if (!sets.is_array()) throw InputError(where + ".sets: expected a list");
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const std::string at = where + ".sets[" + std::to_string(i) + "]";
    SetStats s;
    s.set = static_cast<int>(jf::integer(jf::member(sets[i], "set", at), 0, 1000, at + ".set"));
    s.run_mean = doubles_from(jf::member(sets[i], "run_mean", at), at + ".run_mean");
    s.mean = exact_number_from(jf::member(sets[i], "mean", at), at + ".mean");
    s.standard_error = exact_number_from(jf::member(sets[i], "standard_error", at), at + ".standard_error");
    s.failed = static_cast<int>(jf::integer(jf::member(sets[i], "failed", at), 0, 1 << 30, at + ".failed"));
    s.kl = doubles_from(jf::member(sets[i], "kl", at), at + ".kl");
    r.sets.push_back(std::move(s));
  }
  const Json& fm = jf::member(j, "final_mean", where);
  if (!fm.is_array()) throw InputError(where + ".final_mean: expected a list");
  for (std::size_t i = 0; i < fm.size(); ++i) r.final_mean.push_back(vector_from(fm[i], where + ".final_mean"));
  r.final_mean_over_runs = vector_from(jf::member(j, "final_mean_over_runs", where), where + ".final_mean_over_runs");
  r.final_standard_error = vector_from(jf::member(j, "final_standard_error", where), where + ".final_standard_error");
  r.zero_feedback_mean = exact_number_from(jf::member(j, "zero_feedback_mean", where), where + ".zero_feedback_mean");
  r.zero_feedback_standard_error =
      exact_number_from(jf::member(j, "zero_feedback_standard_error", where), where + ".zero_feedback_standard_error");
  r.episodes_run = jf::integer(jf::member(j, "episodes_run", where), 0, INT64_MAX, where + ".episodes_run");
  r.simulated_s = exact_number_from(jf::member(j, "simulated_s", where), where + ".simulated_s");
  r.wall_s = exact_number_from(jf::member(j, "wall_s", where), where + ".wall_s");
  return r;
}

Json learn_state_to_json(const LearnState& s) {
  Json cov = Json::array();
  for (Eigen::Index i = 0; i < s.policy_cov.rows(); ++i) {
    const Eigen::VectorXd row = s.policy_cov.row(i).transpose();
    cov.push_back(numbers(row));
  }
  Json words = Json::array();
  for (const auto w : s.rng.words) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(w));
    words.push_back(buf);
  }
  return {{"run", s.run},
          {"set", s.set},
          {"policy_mean", numbers(s.policy_mean)},
          {"policy_cov", cov},
          {"rng", {{"words", words}, {"spare_normal", exact_number(s.rng.spare_normal)}, {"has_spare_normal", s.rng.has_spare_normal}}},
          {"partial", learn_result_to_json(s.partial)},
          {"zero_means", numbers(s.zero_means)}};
}

LearnState learn_state_from_json(const Json& j, const std::string& where) {
  jf::require_object(j, where);
  LearnState s;
  s.run = static_cast<int>(jf::integer(jf::member(j, "run", where), 0, 1000, where + ".run"));
  s.set = static_cast<int>(jf::integer(jf::member(j, "set", where), 0, 1000, where + ".set"));
  s.policy_mean = vector_from(jf::member(j, "policy_mean", where), where + ".policy_mean");
  const Json& cov = jf::member(j, "policy_cov", where);
  if (!cov.is_array() || cov.size() != static_cast<std::size_t>(s.policy_mean.size())) {
    throw InputError(where + ".policy_cov: expected " + std::to_string(s.policy_mean.size()) + " rows");
  }
  s.policy_cov.resize(s.policy_mean.size(), s.policy_mean.size());
  for (std::size_t i = 0; i < cov.size(); ++i) {
    const Eigen::VectorXd row = vector_from(cov[i], where + ".policy_cov");
    if (row.size() != s.policy_mean.size()) throw InputError(where + ".policy_cov: rows of " + std::to_string(s.policy_mean.size()));
    s.policy_cov.row(static_cast<Eigen::Index>(i)) = row.transpose();
  }
  const std::string at = where + ".rng";
  const Json& rng = jf::member(j, "rng", where);
  const Json& words = jf::member(rng, "words", at);
  if (!words.is_array() || words.size() != 4) throw InputError(at + ".words: expected 4 hexadecimal words");
  for (std::size_t i = 0; i < 4; ++i) {
    const std::string w = jf::text(words[i], at + ".words");
    char* end = nullptr;
    s.rng.words[i] = std::strtoull(w.c_str(), &end, 16);
    if (w.size() != 16 || end != w.c_str() + w.size()) throw InputError(at + ".words: '" + w + "' is not 16 hexadecimal digits");
  }
  s.rng.spare_normal = exact_number_from(jf::member(rng, "spare_normal", at), at + ".spare_normal");
  s.rng.has_spare_normal = jf::boolean(jf::member(rng, "has_spare_normal", at), at + ".has_spare_normal");
  s.partial = learn_result_from_json(jf::member(j, "partial", where), where + ".partial");
  s.zero_means = doubles_from(jf::member(j, "zero_means", where), where + ".zero_means");
  return s;
}

void checkpoint_written() {
  static int written = 0;  // checkpoints are written by the command's one main thread
  const char* kill_after = std::getenv("TACTUS_KILL_AFTER_CHECKPOINT");
  if (kill_after != nullptr && ++written == std::atoi(kill_after)) ::raise(SIGKILL);
}

std::string content_hash(std::string_view bytes) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace tactus::tasks
