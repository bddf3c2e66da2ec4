// One weighted least-squares fit of one coefficient structure, with Ceres Solver.
//
// Given points (alpha_i, y_i, u_i) the fit minimises (Klein & Morelli, Aircraft System
// Identification, 2006, eq. 5.4 with weights 1/u^2):
//
//   J(p) = 1/2 sum_i rho( r_i^2 ),    r_i = (y_i - f(alpha_i; p)) / u_i
//
// where f is aero::evaluate_structure() (differentiated by ceres::DynamicAutoDiff-
// CostFunction, so the fitted basis is the flown basis) and rho is the identity or a
// robust loss (Huber or Cauchy) whose scale is in units of the point's stated standard
// uncertainty u_i. The fit counts only when Ceres reports CONVERGENCE.
//
// Covariance (Klein & Morelli eq. 5.23): Cov(p) = s^2 (J^T W J)^-1 computed by
// ceres::Covariance with DENSE_SVD. s^2 = 1 when the stated u explain the residuals
// (chi2/dof <= 1); when chi2/dof > 1 the stated u are too small and the covariance is
// scaled by s^2 = chi2/dof (Birge ratio), and `covariance_scaled` says so. A weighted
// Jacobian with sigma_min/sigma_max < 1e-7 (rank deficient) refuses the fit: no
// pseudo-inverse is ever returned as a result.
//
// The zero structure (no parameter) is "fitted" without Ceres: f = 0, residuals = y,
// dof = N, an empty covariance.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "aero/model.hpp"

namespace sitfly::identification {

enum class Loss { kNone, kHuber, kCauchy };
std::string_view loss_name(Loss loss);  ///< "none", "huber", "cauchy"
/// The inverse of loss_name(); nullopt for any other text.
std::optional<Loss> loss_from_name(std::string_view name);

/// The data of one fit. alpha_rad, y, u have the same length; `cz` (the fitted lift
/// coefficient at each alpha) is used only by the polar form. `coefficient` is empty
/// for a single-coefficient fit (every point is of the fitted coefficient c); for a
/// stacked fit (the joint cross-flow fit of Cx and Cz) it names each point's
/// coefficient, and the residuals of both are minimised together with one parameter
/// vector.
struct FitData {
  Eigen::VectorXd alpha_rad;
  Eigen::VectorXd y;
  Eigen::VectorXd u;
  Eigen::VectorXd cz;
  std::vector<aero::Coefficient> coefficient;
  /// Coefficient of point i (`fallback` for a single-coefficient fit).
  aero::Coefficient at(Eigen::Index i, aero::Coefficient fallback) const {
    return coefficient.empty() ? fallback : coefficient[static_cast<std::size_t>(i)];
  }
};

/// Stack the data of two coefficients for a joint fit (points of `a` first).
FitData stack(aero::Coefficient ca, const FitData& a, aero::Coefficient cb, const FitData& b);

struct FitOptions {
  Loss loss = Loss::kNone;
  /// Robust-loss scale in units of u (Huber: quadratic inside, linear outside).
  double loss_scale = 2.0;
  int max_iterations = 100;
  /// Refuse a fit whose weighted Jacobian has sigma_min / sigma_max below this.
  double min_reciprocal_condition = 1e-7;
  bool compute_covariance = true;
};

struct FitResult {
  bool ok = false;
  std::string message;      ///< why the fit was refused, or a short success note
  std::string termination;  ///< Ceres termination type
  int iterations = 0;
  Eigen::VectorXd parameters;
  Eigen::MatrixXd covariance;           ///< as reported (scaled when covariance_scaled)
  Eigen::MatrixXd covariance_stated_u;  ///< (J^T W J)^-1 with the stated u
  bool covariance_scaled = false;
  double scale = 1.0;                  ///< s^2 applied to the covariance
  Eigen::VectorXd residuals;           ///< y - f, coefficient units
  Eigen::VectorXd weighted_residuals;  ///< (y - f) / u
  double chi2 = 0.0;                   ///< sum of weighted residuals squared (no loss)
  int n = 0;
  int dof = 0;            ///< n - effective parameters
  std::vector<int> held;  ///< parameters held at 0 (held_parameters())
  double reduced_chi2 = 0.0;
  double condition_number = 0.0;  ///< sigma_max / sigma_min of the weighted Jacobian
};

/// Parameters a single-coefficient fit cannot separate, held at 0 (indices into p).
/// The cross-flow form of Cx or Cz over |alpha| < 90 deg (cos a > 0) is one such case:
///   Cx: cos a = cos^3 a + sin^2 a cos a, so (CA0, CA1, CN1) -> (CA0 + t, CA1 - t,
///       CN1 - t/2) leaves Cx unchanged;
///   Cz: CN1 2 sin a cos^2 a - CA1 sin a cos^2 a, so (CA1, CN1) -> (CA1 + 2t, CN1 + t)
///       leaves Cz unchanged.
/// Holding CN1 = 0 keeps every curve of the family and makes the other three
/// identifiable (a SubsetManifold in Ceres); the held parameter has zero variance and
/// the fit log says so. Empty for every other case.
std::vector<int> held_parameters(const aero::Structure& structure, aero::Coefficient c,
                                 const Eigen::VectorXd& alpha_rad);
/// parameter_count(c) minus the held parameters.
int effective_parameter_count(const aero::Structure& structure, aero::Coefficient c,
                              const Eigen::VectorXd& alpha_rad);

/// Fit `structure` for coefficient `c`. `initial` (may be null) is a starting point; by
/// default a linear least-squares solution (exact for every basis but the polar, whose
/// start comes from a quadratic in cz). Never throws for bad data: a refusal is
/// `ok == false` with the reason.
FitResult fit_structure(const aero::Structure& structure, aero::Coefficient c, const FitData& data,
                        const FitOptions& options, const Eigen::VectorXd* initial = nullptr);

/// Prediction of the fitted structure at each alpha of `data`.
Eigen::VectorXd predict(const aero::Structure& structure, aero::Coefficient c,
                        const Eigen::VectorXd& parameters, const FitData& data);

/// Two-sided 95 % quantile of Student's t with `dof` degrees of freedom (the normal
/// 1.959964 for dof <= 0 meaning "known variance"): common/student_t.hpp's solve.
double t_quantile_975(int dof);

}  // namespace sitfly::identification
