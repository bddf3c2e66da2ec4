#include "synth/calibration.hpp"

#include <Eigen/LU>

#include "common/number_format.hpp"

namespace sitfly::synth {

Vector21d quadratic_terms(const Vector6d& v) {
  Vector21d h;
  int n = 0;
  for (int j = 0; j < 6; ++j) {
    for (int k = j; k < 6; ++k) {
      h[n++] = v[j] * v[k];
    }
  }
  return h;
}

namespace {

/// d H / d v (21 x 6).
Eigen::Matrix<double, 21, 6> quadratic_jacobian(const Vector6d& v) {
  Eigen::Matrix<double, 21, 6> J = Eigen::Matrix<double, 21, 6>::Zero();
  int n = 0;
  for (int j = 0; j < 6; ++j) {
    for (int k = j; k < 6; ++k) {
      J(n, j) += v[k];
      J(n, k) += v[j];
      ++n;
    }
  }
  return J;
}

/// y = L x + Q H(x): x for a given y by Newton from x = L^-1 y.
std::optional<Vector6d> solve_quadratic_map(const Matrix6d& L, const Matrix6x21d& Q,
                                            const Vector6d& y) {
  const Eigen::PartialPivLU<Matrix6d> lu(L);
  Vector6d x = lu.solve(y);
  for (int iteration = 0; iteration < 100; ++iteration) {
    const Vector6d residual = L * x + Q * quadratic_terms(x) - y;
    const Matrix6d J = L + Q * quadratic_jacobian(x);
    const Vector6d step = J.partialPivLu().solve(residual);
    x -= step;
    if (!x.allFinite()) {
      return std::nullopt;
    }
    if (step.norm() <= 1e-13 * (1.0 + x.norm())) {
      return x;
    }
  }
  return std::nullopt;
}

}  // namespace

Calibration true_calibration(const BalanceSpec& balance) {
  return {balance.form, balance.linear, balance.quadratic};
}

Calibration declared_calibration(const BalanceSpec& balance) {
  const Vector6d d = Vector6d::Ones() + balance.calibration_error_rel;
  Calibration c = true_calibration(balance);
  if (balance.form == CalibrationForm::kDirect) {
    c.linear = d.asDiagonal() * balance.linear;
    c.quadratic = d.asDiagonal() * balance.quadratic;
  } else {
    c.linear = balance.linear * d.cwiseInverse().asDiagonal();
    int n = 0;
    for (int j = 0; j < 6; ++j) {
      for (int k = j; k < 6; ++k) {
        c.quadratic.col(n) = balance.quadratic.col(n) / (d[j] * d[k]);
        ++n;
      }
    }
  }
  // As a calibration certificate prints them: 7 significant digits.
  const auto round7 = [](double x) { return parse_double(format_double(x, 7)).value_or(x); };
  c.linear = c.linear.unaryExpr(round7);
  c.quadratic = c.quadratic.unaryExpr(round7);
  return c;
}

std::optional<Vector6d> readings_from_loads(const Calibration& calibration, const Vector6d& F) {
  if (calibration.form == CalibrationForm::kIterative) {
    return Vector6d(calibration.linear * F + calibration.quadratic * quadratic_terms(F));
  }
  return solve_quadratic_map(calibration.linear, calibration.quadratic, F);
}

std::optional<Vector6d> loads_from_readings(const Calibration& calibration, const Vector6d& r) {
  if (calibration.form == CalibrationForm::kDirect) {
    return Vector6d(calibration.linear * r + calibration.quadratic * quadratic_terms(r));
  }
  return solve_quadratic_map(calibration.linear, calibration.quadratic, r);
}

}  // namespace sitfly::synth
