#include "algorithms/dmp/transformation_system.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "algorithms/common/error.hpp"

namespace tactus::dmp {

void check_step(const DmpGains& gains, double tau, double dt_s) {
  char buf[200];
  if (!(tau > 0.0) || !std::isfinite(tau)) {
    std::snprintf(buf, sizeof buf, "DMP tau %.9g is not allowed; tau must be a positive number (1/s)",
                  tau);
    throw InputError(buf);
  }
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    std::snprintf(buf, sizeof buf, "DMP step %.9g s is not allowed; the step must be positive", dt_s);
    throw InputError(buf);
  }
  const double max_dt = max_stable_step_s(gains, tau);
  if (dt_s > max_dt) {
    std::snprintf(buf, sizeof buf,
                  "DMP step %.9g s is too large for tau %.9g: the spring-damper would be unstable or "
                  "inaccurate; use a step of at most %.9g s (1 / (tau alpha_x))",
                  dt_s, tau, max_dt);
    throw InputError(buf);
  }
}

}  // namespace tactus::dmp
