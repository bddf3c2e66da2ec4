#include "simulation/events.hpp"

#include <algorithm>
#include <cmath>

namespace sitfly::simulation {

double EventLocator::locate(const Step& step, double level, StateVector* x_at) const {
  double a = 0.0, fa = altitude_m(step.t0, step.x0) - level;
  double b = step.h, fb = altitude_m(step.t1, step.x1) - level;
  StateVector xb = StateVector::Zero();
  bool have_xb = false;
  for (int iter = 0; iter < 200 && fb != 0.0 && std::abs(b - a) > tol_; ++iter) {
    double c = (a * fb - b * fa) / (fb - fa);
    if (!(c > std::min(a, b) && c < std::max(a, b))) {
      c = 0.5 * (a + b);
    }
    StateVector xc = stepper_.partial(c);
    const double fc = altitude_m(step.t0 + c, xc) - level;
    if ((fc > 0.0) == (fb > 0.0)) {
      fa *= 0.5;  // Illinois: the retained end is halved
    } else {
      a = b;
      fa = fb;
    }
    b = c;
    fb = fc;
    xb = xc;
    have_xb = true;
    if (fc == 0.0) {
      break;
    }
  }
  *x_at = have_xb ? xb : stepper_.partial(b);
  return b;
}

std::vector<double> speed_report_levels(double drop_altitude_m, double stop_level_m,
                                        double interval_m) {
  std::vector<double> levels;
  for (double z = std::ceil(drop_altitude_m / interval_m - 1.0) * interval_m; z > stop_level_m;
       z -= interval_m) {
    if (z < drop_altitude_m) {
      levels.push_back(z);
    }
  }
  return levels;
}

}  // namespace sitfly::simulation
