#include "common/tunnel_axes.hpp"

#include <cmath>

namespace sitfly {

Eigen::Matrix3d body_from_tunnel(double alpha_rad, double beta_rad) {
  // Spec step 5 / Stevens & Lewis eq. 2.3-2 (header).
  const double ca = std::cos(alpha_rad);
  const double sa = std::sin(alpha_rad);
  const double cb = std::cos(beta_rad);
  const double sb = std::sin(beta_rad);
  Eigen::Matrix3d R;
  R << ca * cb, -ca * sb, -sa,  //
      sb, cb, 0.0,              //
      sa * cb, -sa * sb, ca;
  return R;
}

}  // namespace sitfly
