// Spec step 5: transfer.hpp.
#include "reduction/transfer.hpp"

#include "common/tunnel_axes.hpp"

namespace sitfly::reduction {

Eigen::Matrix3d rotation_body_from_tunnel(double alpha_rad, double beta_rad) {
  return body_from_tunnel(alpha_rad, beta_rad);  // common/tunnel_axes.hpp
}

}  // namespace sitfly::reduction
