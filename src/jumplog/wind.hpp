// The horizontal wind of a log: a wind with its covariance at one altitude (the circling
// winds', wind_circling.hpp) and the piecewise-linear profile of knots in altitude that the
// fit identifies (fit.hpp), the air data are computed with (air_data.hpp) and the round
// trip flies through (round_trip.hpp).
#pragma once

#include <vector>

#include <Eigen/Core>

namespace sitfly::jumplog {

/// A horizontal wind with its covariance (north, east).
struct WindEstimate {
  Eigen::Vector2d wind_NE_mps = Eigen::Vector2d::Zero();
  Eigen::Matrix2d cov_NE_mps2 = Eigen::Matrix2d::Zero();
};

/// Piecewise-linear horizontal wind in altitude (knots ascending; ends hold).
struct WindKnots {
  std::vector<double> altitude_m;
  std::vector<Eigen::Vector2d> wind_NE_mps;
  Eigen::Vector2d at(double altitude_m) const;
};

}  // namespace sitfly::jumplog
