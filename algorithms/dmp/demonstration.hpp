#pragma once
// One demonstrated movement (or sensory trajectory): positions sampled at increasing times, at any
// rate, uniform or not (e.g. the 50 Hz tactile frame time stamps of a recording).
#include <Eigen/Core>
#include <string>

namespace tactus::dmp {

struct Demonstration {
  std::string name;           // names the demonstration in error messages (a file name, "demo 2")
  Eigen::VectorXd times_s;    // n strictly increasing times; the first need not be 0
  Eigen::MatrixXd positions;  // n x dims

  [[nodiscard]] Eigen::Index samples() const { return positions.rows(); }
  [[nodiscard]] Eigen::Index dims() const { return positions.cols(); }
  [[nodiscard]] double duration_s() const { return times_s[times_s.size() - 1] - times_s[0]; }

  // Throws InputError (naming the demonstration, sample and value) unless there are at least two
  // samples, as many times as rows, at least one dimension, all values finite and the times
  // strictly increasing.
  void validate() const;
};

}  // namespace tactus::dmp
