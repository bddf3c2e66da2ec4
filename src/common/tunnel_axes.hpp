// The attitude of the model in the tunnel, and of the body in the wind: the one
// rotation used by the reduction (spec "Reduction, in order", step 5), the virtual
// tunnel (synth) and the simulator's wind-to-body loads.
//
// R_BT(a, b) (tunnel components -> body components; in flight, wind -> body) is the
// flight-mechanics wind-to-body matrix (Etkin & Reid, "Dynamics of Flight", eq. 4.4,1 /
// Stevens & Lewis, "Aircraft Control and Simulation", eq. 2.3-2), with the tunnel axes
// in the role of wind axes (spec "Axes and signs", docs/NOTATION.md):
//
//            | cos a cos b   -cos a sin b   -sin a |
//   R_BT  =  |      sin b          cos b       0   |
//            | sin a cos b   -sin a sin b    cos a |
//
// Its columns are the tunnel (wind) axes in body components; the first,
// (cos a cos b, sin b, sin a cos b), is the upstream direction (the velocity of the
// body through the air) seen from the body. The spec's wind-axis forces are
// D = -(R_BT^T F)_x, Side = (R_BT^T F)_y, Lift = -(R_BT^T F)_z.
#pragma once

#include <Eigen/Core>

namespace sitfly {

/// R_BT at angle of attack alpha and sideslip beta (radians), header's matrix.
Eigen::Matrix3d body_from_tunnel(double alpha_rad, double beta_rad);

}  // namespace sitfly
