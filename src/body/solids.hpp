// Uniform solids that give the paper's segments their own inertia (internal to body/).
//
// The paper's table gives mass fractions and CoM locations only. Each segment is given a
// uniform solid whose radii of gyration about its centroid (k = sqrt(I/m)) are computed
// here; they depend on the shape only, not on the density. All dimensions are fractions
// of stature, like Proportions, so the radii scale with the jumper.
#pragma once

#include <Eigen/Core>

namespace sitfly::body {

/// Cross-section dimensions of the paper's solids, fractions of stature H. Sources:
/// Drillis & Contini (1966) via Winter (2009) Fig. 4.1 for head, hand and foot widths;
/// limb and trunk girths from typical adult male circumferences (upper arm 30 cm,
/// forearm 27 cm, thigh 57 cm, calf 37 cm, chest breadth 34 cm and depth 24 cm at
/// H = 1.7 m), see docs/body.md.
struct PaperSolids {
  double head_half_width = 0.046;   ///< ellipsoid semi-axis along y (0.156 m breadth)
  double head_half_depth = 0.058;   ///< ellipsoid semi-axis along z (0.197 m depth)
  double trunk_half_width = 0.100;  ///< elliptic cylinder semi-axis along y
  double trunk_half_depth = 0.070;  ///< elliptic cylinder semi-axis along z
  double upper_arm_radius = 0.028;  ///< frustum radius at the shoulder
  double forearm_radius = 0.025;    ///< frustum radius at the elbow
  double thigh_radius = 0.053;      ///< frustum radius at the hip
  double shank_radius = 0.033;      ///< frustum radius at the knee
  double hand_width = 0.050;        ///< box edge along y (palm width)
  double hand_thickness = 0.016;    ///< box edge along z
  double foot_width = 0.055;        ///< box edge along y (Winter: 0.055 H)
  double foot_height = 0.039;       ///< box edge along x (= ankle height)
};
inline constexpr PaperSolids kPaperSolids{};

/// Distal/proximal radius ratio k of a frustum whose centroid lies at `com_fraction` of
/// its length from the proximal end: centroid = L (1 + 2k + 3k^2) / (4 (1 + k + k^2))
/// (integral of s A(s) over the volume, A ~ (1 + (k - 1) s/L)^2), solved for k in (0, 1].
/// Requires 0.25 < com_fraction <= 0.5 (a cone to a cylinder).
double frustum_taper_for_centroid(double com_fraction);

/// Radii of gyration about the centroid (about x = the long axis, y, z) of a uniform
/// elliptic frustum of length L along x, proximal semi-axes b1 (y) and c1 (z), tapered
/// linearly so its centroid is at `com_fraction` L. Thin-lamina sums:
/// I_x = int dm (b^2 + c^2)/4, I_y = int dm (c^2/4 + (s - s_c)^2), I_z likewise with b
/// (elliptic lamina, Goldstein 3rd ed. problem 5.x; exact by 3-point Gauss-Legendre since
/// the integrands are quartic in s).
Eigen::Vector3d frustum_radii_of_gyration(double length, double b1, double c1, double com_fraction);
/// Uniform solid ellipsoid with semi-axes a, b, c along x, y, z: k_x^2 = (b^2 + c^2)/5 ...
Eigen::Vector3d ellipsoid_radii_of_gyration(double a, double b, double c);
/// Uniform elliptic cylinder along x, length L, semi-axes b, c:
/// k_x^2 = (b^2 + c^2)/4, k_y^2 = L^2/12 + c^2/4, k_z^2 = L^2/12 + b^2/4.
Eigen::Vector3d elliptic_cylinder_radii_of_gyration(double length, double b, double c);
/// Uniform rectangular box with edges lx, ly, lz: k_x^2 = (ly^2 + lz^2)/12 ...
Eigen::Vector3d box_radii_of_gyration(double lx, double ly, double lz);

}  // namespace sitfly::body
