// The balance calibration: loads from zero-referenced readings, direct or by Newton's
// method, and the capacity check (spec ../shared/spec/tunnel-campaign-format.md,
// "balance.toml" and "Reduction, in order", step 2).
#pragma once

#include <cmath>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "campaign/campaign.hpp"

namespace sitfly::reduction {

using campaign::Matrix6d;
using campaign::Vector6d;

/// H(v): the 21 products v_j v_k, j <= k, ordered (1,1) (1,2) .. (1,6) (2,2) .. (6,6).
Eigen::Matrix<double, 21, 1> quadratic_terms(const Vector6d& v);
/// J = L + Q dH/dv at v: the Jacobian of L v + Q H(v), built column by column (two axpys
/// per quadratic term, as dH_k/dv has two entries), not by the dense 6x21 by 21x6 product.
Matrix6d calibration_jacobian(const Matrix6d& linear, const Eigen::Matrix<double, 6, 21>& quadratic,
                              const Vector6d& v);

/// LU factors of a 6x6 matrix by Gaussian elimination with partial pivoting (Golub &
/// Van Loan, "Matrix Computations", 4th ed., Alg. 3.4.1), one reciprocal per pivot: the
/// Newton step's solver, small and allocation-free, kept to be applied again.
class Lu6 {
 public:
  /// Factor A. False when det A (the product of the pivots, signed by the row swaps) is
  /// zero or not finite; the factors are then unusable.
  bool factor(const Matrix6d& A);
  /// x with A x = b, for the A of the last successful factor().
  Vector6d solve(const Vector6d& b) const;
  /// A^-1, column by column from the factors.
  Matrix6d inverse() const;
  double determinant() const { return determinant_; }

 private:
  Matrix6d lu_;
  int row_[6] = {0, 1, 2, 3, 4, 5};  // row_[i]: the row of A in position i
  double determinant_ = 0.0;
};

/// Newton-solve settings of the iterative calibration.
struct NewtonOptions {
  int max_iterations = 50;            ///< a solve still moving after this many steps fails
  double relative_tolerance = 1e-10;  ///< converged when |dF|_inf <= tol * max(|F|_inf, 1e-300)
};

/// Loads from zero-referenced readings, and whether that worked.
struct CalibrationResult {
  bool ok = true;
  Vector6d loads = Vector6d::Zero();  ///< X, Y, Z (N), L, M, N (N*m), balance axes, BMC
  int iterations = 0;                 ///< Newton steps (0 for direct)
  double relative_change = 0.0;       ///< last |dF|_inf / |F|_inf
  std::string message;                ///< why it failed
};

/// What an iterative solve can reuse from one sample to the next of a stream: the
/// inverted Jacobian of the last Newton solve. One per stream of samples (the Calibrator
/// stays immutable); the loads do not depend on it beyond the solve's tolerance.
struct NewtonWarmStart {
  bool valid = false;
  /// J^-1 of the last Newton solve: a chord step is then one product. (An explicit
  /// inverse is less accurate than the factors, but a chord step's matrix sets only the
  /// rate of convergence; the root is that of G, evaluated exactly as in Newton.)
  Matrix6d inverse_jacobian = Matrix6d::Identity();
  /// F - L^-1 r of the last sample solved: the quadratic terms' share, which changes
  /// slowly along a stream, so F0 + correction starts the next solve close to its root.
  Vector6d correction = Vector6d::Zero();
};

/// The balance calibration, ready to apply (spec "balance.toml"):
/// direct F = L r + Q H(r); iterative r = L F + Q H(F) solved by Newton from
/// F0 = L^-1 r with Jacobian J = L + Q dH/dF (AIAA R-091-2003 practice). Along a stream
/// of samples the Jacobian of one solve serves the next as a chord (Ortega & Rheinboldt,
/// "Iterative Solution of Nonlinear Equations in Several Variables", 7.1).
class Calibrator {
 public:
  explicit Calibrator(const campaign::BalanceCalibration& calibration, NewtonOptions options = {});
  /// Loads from readings. Iterative form with `warm`: first simplified-Newton (chord)
  /// steps with the stored Jacobian from F0 + the stored correction, accepted by the same
  /// step test or when the error they leave, estimated from their contraction rate
  /// theta as theta / (1 - theta) |dF|, is within the tolerance (Hairer & Wanner, ODE II,
  /// IV.8), and abandoned as soon as a step fails to halve the last; then (or without
  /// `warm`) Newton's method from F0 = L^-1 r, whose final Jacobian and correction are
  /// stored in `warm`.
  CalibrationResult loads(const Vector6d& readings, NewtonWarmStart* warm = nullptr) const;
  /// Direct form only, no checks (hot path).
  Vector6d direct(const Vector6d& readings) const;

 private:
  campaign::BalanceCalibration cal_;
  NewtonOptions options_;
  bool has_quadratic_ = false;
  Matrix6d linear_inverse_ = Matrix6d::Identity();
};

/// Index of the first load whose magnitude exceeds its capacity, or nullopt.
std::optional<int> over_capacity(const Vector6d& loads, const Vector6d& capacity);

/// Load names in order: "X", "Y", "Z", "L", "M", "N".
const char* load_name(int index);

// ---- Per-sample steps, defined here so that the reduction's sample loop inlines them ----

inline Vector6d Calibrator::direct(const Vector6d& r) const {
  // F = L r + Q H(r), with H's terms taken in the order of quadratic_terms() and never
  // stored: six-wide axpys into two local sums (linear and quadratic parts apart, so the
  // additions overlap), which stay in registers (the per-sample hot path).
  Vector6d lin = cal_.linear.col(0) * r[0];
  for (int j = 1; j < 6; ++j) {
    lin += cal_.linear.col(j) * r[j];
  }
  if (!has_quadratic_) {
    return lin;
  }
  Vector6d quad = Vector6d::Zero();
  int k = 0;
  for (int j = 0; j < 6; ++j) {
    for (int m = j; m < 6; ++m, ++k) {
      quad += cal_.quadratic.col(k) * (r[j] * r[m]);
    }
  }
  return lin + quad;
}

inline std::optional<int> over_capacity(const Vector6d& loads, const Vector6d& capacity) {
  for (int i = 0; i < 6; ++i) {
    if (std::abs(loads[i]) > capacity[i]) {
      return i;
    }
  }
  return std::nullopt;
}

}  // namespace sitfly::reduction
