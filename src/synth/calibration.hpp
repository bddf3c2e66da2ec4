// Balance calibration of the virtual tunnel: the true relation between loads and
// readings, and the declared calibration written to balance.toml.
//
// Spec ("balance.toml"), with H(v) the 21 products v_j v_k, j <= k, in the order
// (1,1) (1,2) ... (1,6) (2,2) ... (6,6):
//   direct:     F = linear r + quadratic H(r)
//   iterative:  r = linear F + quadratic H(F)
// Loads F (N, N*m; X, Y, Z, L, M, N about the balance moment centre), readings r in mV/V.
//
// readings_from_loads() is what the balance does (direct form: Newton solve of
// F = L r + Q H(r); iterative form: evaluated directly). loads_from_readings() is what a
// reduction does with a calibration (direct: evaluated; iterative: Newton).
//
// The declared calibration differs from the true one by a documented systematic error:
// with D = diag(1 + e_i) (e = balance.calibration_error_rel), the declared calibration
// returns F' = D F for the readings of the true load F, exactly, in both forms:
//   direct:     L' = D L,  Q' = D Q
//   iterative:  L' = L D^-1,  Q'_{i,(jk)} = Q_{i,(jk)} / (d_j d_k)
// and every declared number rounded to 7 significant digits (as a certificate prints it;
// the rounding adds a relative error below 5e-7, far below any calibration error).
#pragma once

#include <optional>

#include <Eigen/Core>

#include "synth/spec.hpp"

namespace sitfly::synth {

using Vector21d = Eigen::Matrix<double, 21, 1>;

/// H(v): the 21 products v_j v_k, j <= k, in the spec's order.
Vector21d quadratic_terms(const Vector6d& v);

/// A calibration in one form (true or declared).
struct Calibration {
  CalibrationForm form = CalibrationForm::kDirect;
  Matrix6d linear = Matrix6d::Identity();
  Matrix6x21d quadratic = Matrix6x21d::Zero();
};

/// The true calibration of a balance spec.
Calibration true_calibration(const BalanceSpec& balance);
/// The declared calibration (true one with the calibration error, see above).
Calibration declared_calibration(const BalanceSpec& balance);

/// Readings (mV/V) for loads F; nullopt when the Newton solve (direct form) does not
/// converge to a relative change below 1e-13.
std::optional<Vector6d> readings_from_loads(const Calibration& calibration, const Vector6d& F);
/// Loads for readings r; nullopt when the Newton solve (iterative form) does not converge.
std::optional<Vector6d> loads_from_readings(const Calibration& calibration, const Vector6d& r);

}  // namespace sitfly::synth
