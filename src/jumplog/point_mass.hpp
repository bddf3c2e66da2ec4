// The point-mass acceleration of air_data.hpp, shared by the output-error fit (with
// Ceres jets) and the point-mass flight of the round trip (with doubles). Private to
// the jumplog stage.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace sitfly::jumplog::detail {

/// Regularisation of |v_a horizontal| in the lift direction, m/s (lift is zero for a
/// vertical airspeed; the eps keeps the direction differentiable there).
inline constexpr double kLiftEps_mps = 0.1;

/// dv/dt (NED) of a point mass: gravity g e_D, drag -1/2 rho V k_D v_a, lift
/// 1/2 rho V^2 k_L e_L with e_L = (v_D e_h - |v_h| e_D) / V (air_data.hpp), k = area/mass.
template <typename T>
Eigen::Matrix<T, 3, 1> point_mass_acceleration(const T& k_drag, const T& k_lift,
                                               const Eigen::Matrix<T, 3, 1>& v, const T& wind_n,
                                               const T& wind_e, double rho_kgm3, double g_mps2) {
  using std::sqrt;
  const T an = v[0] - wind_n;
  const T ae = v[1] - wind_e;
  const T& ad = v[2];
  const T hv = sqrt(an * an + ae * ae + kLiftEps_mps * kLiftEps_mps);
  const T V = sqrt(an * an + ae * ae + ad * ad);
  const T half_rho_V = 0.5 * rho_kgm3 * V;
  Eigen::Matrix<T, 3, 1> acc;
  acc[0] = -half_rho_V * k_drag * an + half_rho_V * k_lift * ad * an / hv;
  acc[1] = -half_rho_V * k_drag * ae + half_rho_V * k_lift * ad * ae / hv;
  acc[2] = g_mps2 - half_rho_V * k_drag * ad - half_rho_V * k_lift * hv;
  return acc;
}

/// The same with the lift toward a reference direction r (NED, any length): e_L is the
/// unit component of r perpendicular to v_a, e_L = (r - (r.u) u) / |r - (r.u) u|, u =
/// v_a / V (fit.hpp, "Lift from the attitude"); r is the unit's body-fixed
/// reference direction turned into NED by the attitude and by the heading offset.
template <typename T>
Eigen::Matrix<T, 3, 1> point_mass_acceleration_toward(const T& k_drag, const T& k_lift,
                                                      const Eigen::Matrix<T, 3, 1>& v,
                                                      const T& wind_n, const T& wind_e,
                                                      const Eigen::Matrix<T, 3, 1>& r,
                                                      double rho_kgm3, double g_mps2) {
  using std::sqrt;
  const Eigen::Matrix<T, 3, 1> va(v[0] - wind_n, v[1] - wind_e, v[2]);
  const T V = sqrt(va.squaredNorm());
  const Eigen::Matrix<T, 3, 1> u = va / V;
  const Eigen::Matrix<T, 3, 1> n = r - r.dot(u) * u;
  const T half_rho_V = 0.5 * rho_kgm3 * V;
  Eigen::Matrix<T, 3, 1> acc =
      -half_rho_V * k_drag * va + (half_rho_V * V * k_lift) * n / sqrt(n.squaredNorm());
  acc[2] += g_mps2;
  return acc;
}

}  // namespace sitfly::jumplog::detail
