// The acceleration of a GNSS track from its velocities (smoother.cpp).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "jumplog/reader.hpp"

namespace sitfly::jumplog {

/// Local quadratic least squares (Savitzky & Golay 1964, for unevenly spaced times:
/// Press et al., Numerical Recipes 3rd ed., sec. 14.9): at each usable sample, v(t) =
/// c0 + c1 (t - t_i) + c2 (t - t_i)^2 fitted to the usable samples with |t - t_i| <=
/// half_window_s and no gap between, and dv/dt = c1. Exact for quadratics; for white
/// noise sigma on an even grid h with n points each side, sd(c1) = sigma / sqrt(h^2
/// n(n+1)(2n+1)/3). NaN where fewer than 5 points are in the window.
std::vector<Eigen::Vector3d> smoothed_acceleration(const std::vector<GnssSample>& samples,
                                                   double half_window_s);

/// The smoother at one sample as weights of the window's velocities: dv/dt = sum_j
/// weight[j] v(samples[index[j]]) (empty where smoothed_acceleration is NaN). The same
/// linear filter acts on the acceleration itself as dv/dt = int a(t) K(t) dt, K(t) = the
/// sum of the weights of the window's samples later than t on [t_first, t_last), 0
/// outside (piecewise constant, integral 1; for a symmetric even window the discrete form
/// of the parabola 3 (h^2 - tau^2) / (4 h^3)), so a sensor that measures the acceleration
/// (the IMU) can be given exactly the filter the GNSS acceleration has.
struct SmootherWindow {
  std::vector<std::size_t> index;  ///< track samples of the window, in time order
  std::vector<double> weight;
  /// int_a^b K(t) dt, exactly.
  double kernel_integral(const std::vector<GnssSample>& samples, double a_s, double b_s) const;
};
std::vector<SmootherWindow> acceleration_windows(const std::vector<GnssSample>& samples,
                                                 double half_window_s);

}  // namespace sitfly::jumplog
