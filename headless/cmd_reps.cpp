// tactus-headless reps update / reps sample: episodic REPS on the user's own episode files.
#include <optional>

#include "algorithms/common/error.hpp"
#include "algorithms/common/rng.hpp"
#include "algorithms/learning/reps.hpp"
#include "engine/io/csv.hpp"
#include "engine/io/policy_json.hpp"
#include "engine/io/reps_csv.hpp"
#include "headless/commands.hpp"

namespace tactus::cli {

namespace {

Json list_json(const Eigen::VectorXd& v) {
  Json a = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

Json rows_json(const Eigen::MatrixXd& m) {
  Json a = Json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) a.push_back(list_json(m.row(r).transpose()));
  return a;
}

}  // namespace

Command reps_update_command() {
  CommandSpec spec{
      "reps update",
      "one episodic REPS update of a Gaussian policy from a CSV of episodes (reward, parameters)",
      "Episode CSV: a header reward,theta_1,...,theta_n and one row per episode (at least 2), all\n"
      "values finite. The temperature eta solves the dual g(eta) = eta epsilon + eta log(1/N sum\n"
      "exp(R_i / eta)) (rewards shifted by their maximum inside the exponent); the sample weights are\n"
      "d_i = exp(R_i / eta). The new mean is sum d_i theta_i / sum d_i and the new covariance is\n"
      "sum d_i (theta_i - mean)(theta_i - mean)^T / sum d_i: the normalized weights exactly as in\n"
      "section 3.5 of the thesis, with no bias correction. Eigenvalues below max(cov-floor-rel x\n"
      "largest, cov-floor-abs) are raised to that floor so the policy stays positive definite\n"
      "(floored_eigenvalues says how many). kl is the achieved KL divergence between the weights and\n"
      "uniform (= epsilon when the bound is active). When epsilon is at least log(N / number of best\n"
      "episodes), or all rewards are equal, the bound cannot be active: eta is reported as 0 and the\n"
      "weights are uniform over the best episodes.",
      {{"--samples", "FILE.csv", "episodes: reward,theta_1,...,theta_n"},
       {"--epsilon", "E", "KL bound, 1e-9 .. 50 (e.g. 0.5)"},
       {"--cov-floor-rel", "R", "covariance floor relative to the largest eigenvalue, 0 .. 0.5 (default 1e-9)"},
       {"--cov-floor-abs", "A", "absolute covariance floor, 1e-300 .. 1e6 (default 1e-12)"},
       {"--policy-out", "FILE.json", "also save the new policy (tactus.gaussian-policy) for reps sample"},
       {"--json", "", "print one JSON object"}}};
  return {spec, [](const Args& args) {
            const io::RepsSamples samples = io::read_reps_samples(args.text("--samples"));
            learning::RepsOptions options;
            options.epsilon = args.number("--epsilon", 1e-9, 50.0);
            options.cov_floor_relative = args.number_or("--cov-floor-rel", 1e-9, 0.0, 0.5);
            options.cov_floor_absolute = args.number_or("--cov-floor-abs", 1e-12, 1e-300, 1e6);
            const std::string policy_out = args.text_or("--policy-out", "");
            learning::RepsUpdate u;
            try {
              u = learning::reps_update(samples.thetas, samples.rewards, options);
            } catch (const InputError& e) {
              throw InputError(args.text("--samples") + ": " + e.what());
            }
            Json out;
            out["eta"] = u.eta;
            out["kl"] = u.kl;
            out["mean"] = list_json(u.mean);
            out["cov"] = rows_json(u.cov);
            out["epsilon"] = options.epsilon;
            out["samples"] = samples.rewards.size();
            out["parameters"] = samples.parameters;
            out["bound_active"] = u.bound_active;
            out["dual"] = u.dual;
            out["effective_samples"] = u.effective_samples;
            out["floored_eigenvalues"] = u.floored_eigenvalues;
            out["weights"] = list_json(u.weights);
            if (!policy_out.empty()) {
              io::save_policy(policy_out, io::PolicyFile{samples.parameters, u.policy()});
              out["policy_out"] = policy_out;
            }
            print_result(out, args.has("--json"));
            return 0;
          }};
}

Command reps_sample_command() {
  CommandSpec spec{
      "reps sample",
      "draw episode parameters from a Gaussian policy (seeded) into a CSV",
      "The policy comes from a file written by reps update --policy-out, or is isotropic with\n"
      "--mean and --sigma. Writes the header theta names (theta_1..theta_n for --mean) and one row\n"
      "per episode; add a reward column in front after running the episodes to feed reps update.\n"
      "Same seed, same file.",
      {{"--policy", "FILE.json", "policy file (tactus.gaussian-policy)"},
       {"--mean", "V1,V2,...", "mean of an isotropic policy (instead of --policy)"},
       {"--sigma", "S", "standard deviation of an isotropic policy, 1e-12 .. 1e12"},
       {"--count", "N", "episodes to draw, 1 .. 1000000"},
       {"--seed", "N", "seed of the draws (default 0)"},
       {"--out", "FILE.csv", "file to write (atomically)"},
       {"--json", "", "print one JSON object"}}};
  return {spec, [](const Args& args) {
            const long long count = args.integer("--count", 1, 1000000);
            const std::string out_path = args.text("--out");
            std::vector<std::string> names;
            std::optional<learning::GaussianPolicy> policy;
            if (args.has("--policy")) {
              if (args.has("--mean") || args.has("--sigma")) {
                throw InputError(args.prefix() + ": give either --policy or --mean with --sigma, not both");
              }
              io::PolicyFile f = io::load_policy(args.text("--policy"));
              names = f.parameters;
              policy.emplace(std::move(f.policy));
            } else {
              if (!args.has("--mean")) {
                throw InputError(args.prefix() + ": missing --policy FILE.json (or --mean V1,... with --sigma S)");
              }
              const std::vector<double> m = args.numbers("--mean");
              const double sigma = args.number("--sigma", 1e-12, 1e12);
              for (std::size_t i = 0; i < m.size(); ++i) names.push_back("theta_" + std::to_string(i + 1));
              policy.emplace(learning::GaussianPolicy::isotropic(
                  Eigen::Map<const Eigen::VectorXd>(m.data(), static_cast<Eigen::Index>(m.size())), sigma));
            }
            Rng rng(args.seed());
            const Eigen::MatrixXd theta = policy->sample(static_cast<Eigen::Index>(count), rng);
            io::write_csv_atomic(out_path, names, theta);
            Json out;
            out["out"] = out_path;
            out["count"] = count;
            out["parameters"] = names;
            out["seed"] = args.seed();
            print_result(out, args.has("--json"));
            return 0;
          }};
}

}  // namespace tactus::cli
