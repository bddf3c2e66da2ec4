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

}  // namespace sitfly::jumplog
