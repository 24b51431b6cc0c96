#pragma once
// The episode file of `tactus-headless reps update`: a header `reward,theta_1,...,theta_n`
// (the parameter columns may carry other names; their order is the parameter order), one row per
// episode.
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace tactus::io {

struct RepsSamples {
  std::vector<std::string> parameters;  // header names after `reward`
  Eigen::VectorXd rewards;              // N
  Eigen::MatrixXd thetas;               // N x n
};

// Throws InputError naming the file when the first column is not `reward`, there is no parameter
// column, or there are no rows (values are checked by parse_csv: finite numbers only, FILE:LINE).
RepsSamples parse_reps_samples(const std::string& text, const std::string& source);
RepsSamples read_reps_samples(const std::filesystem::path& path);

}  // namespace tactus::io
