#include "algorithms/dmp/demonstration.hpp"

#include <cmath>
#include <cstdio>

#include "algorithms/common/error.hpp"

namespace tactus::dmp {

namespace {
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}
}  // namespace

void Demonstration::validate() const {
  const std::string who = name.empty() ? std::string("demonstration") : name;
  if (positions.rows() == 0) throw InputError(who + ": no samples; a DMP needs at least 2");
  if (positions.rows() == 1) {
    throw InputError(who + ": only one sample; a DMP needs at least 2 (a start and a goal in time)");
  }
  if (positions.cols() == 0) throw InputError(who + ": no dimensions besides time");
  if (times_s.size() != positions.rows()) {
    throw InputError(who + ": " + std::to_string(times_s.size()) + " time stamps for " +
                     std::to_string(positions.rows()) + " samples");
  }
  for (Eigen::Index i = 0; i < positions.rows(); ++i) {
    if (!std::isfinite(times_s[i])) {
      throw InputError(who + ": sample " + std::to_string(i + 1) + ": time is not finite");
    }
    if (i > 0 && !(times_s[i] > times_s[i - 1])) {
      throw InputError(who + ": sample " + std::to_string(i + 1) + ": time " + num(times_s[i]) +
                       " s does not follow " + num(times_s[i - 1]) +
                       " s; time stamps must strictly increase");
    }
    for (Eigen::Index d = 0; d < positions.cols(); ++d) {
      if (!std::isfinite(positions(i, d))) {
        throw InputError(who + ": sample " + std::to_string(i + 1) + ", dimension " +
                         std::to_string(d + 1) + ": value is not finite");
      }
    }
  }
}

}  // namespace tactus::dmp
