// Spec step 2: calibration.hpp.
#include "reduction/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <Eigen/LU>

namespace sitfly::reduction {

Eigen::Matrix<double, 21, 1> quadratic_terms(const Vector6d& v) {
  Eigen::Matrix<double, 21, 1> h;
  int k = 0;
  for (int j = 0; j < 6; ++j) {
    for (int i = j; i < 6; ++i) {
      h[k++] = v[j] * v[i];
    }
  }
  return h;
}

namespace {
// Index k of the term v_j v_i (any order of j, i) in H(v) (quadratic_terms() order).
constexpr int quadratic_index(int j, int i) {
  if (j > i) {
    const int t = j;
    j = i;
    i = t;
  }
  return j * 6 - j * (j - 1) / 2 + (i - j);
}
}  // namespace

Matrix6d calibration_jacobian(const Matrix6d& linear, const Eigen::Matrix<double, 6, 21>& quadratic,
                              const Vector6d& v) {
  // Column c: L e_c + sum_m Q e_k(c,m) d(v_c v_m)/dv_c, with d(v_c v_m)/dv_c = v_m for
  // m != c and 2 v_c for m == c. Each column is summed in a local, then stored.
  Matrix6d J;
  for (int c = 0; c < 6; ++c) {
    Vector6d col = linear.col(c);
    for (int m = 0; m < 6; ++m) {
      col += quadratic.col(quadratic_index(c, m)) * (m == c ? 2.0 * v[c] : v[m]);
    }
    J.col(c) = col;
  }
  return J;
}

bool Lu6::factor(const Matrix6d& A) {
  lu_ = A;
  determinant_ = 1.0;
  for (int i = 0; i < 6; ++i) {
    row_[i] = i;
  }
  for (int c = 0; c < 6; ++c) {
    int p = c;
    double largest = std::abs(lu_(c, c));
    for (int r = c + 1; r < 6; ++r) {
      if (std::abs(lu_(r, c)) > largest) {
        largest = std::abs(lu_(r, c));
        p = r;
      }
    }
    if (p != c) {
      lu_.row(p).swap(lu_.row(c));
      std::swap(row_[p], row_[c]);
      determinant_ = -determinant_;
    }
    const double pivot = lu_(c, c);
    determinant_ *= pivot;
    if (pivot == 0.0) {
      return false;
    }
    const double inverse_pivot = 1.0 / pivot;
    for (int r = c + 1; r < 6; ++r) {
      const double f = lu_(r, c) * inverse_pivot;
      lu_(r, c) = f;  // the multiplier, below the diagonal
      for (int k = c + 1; k < 6; ++k) {
        lu_(r, k) -= f * lu_(c, k);
      }
    }
  }
  return std::isfinite(determinant_);
}

Vector6d Lu6::solve(const Vector6d& b) const {
  Vector6d x;
  for (int i = 0; i < 6; ++i) {
    x[i] = b[row_[i]];  // P b
  }
  // L y = P b, then U x = y (Eigen's fixed-size triangular solves, unrolled).
  lu_.triangularView<Eigen::UnitLower>().solveInPlace(x);
  lu_.triangularView<Eigen::Upper>().solveInPlace(x);
  return x;
}

Matrix6d Lu6::inverse() const {
  Matrix6d inv;
  for (int c = 0; c < 6; ++c) {
    inv.col(c) = solve(Vector6d::Unit(c));
  }
  return inv;
}

Calibrator::Calibrator(const campaign::BalanceCalibration& calibration, NewtonOptions options)
    : cal_(calibration), options_(options), has_quadratic_(!calibration.quadratic.isZero(0.0)) {
  if (cal_.form == campaign::CalibrationForm::kIterative) {
    linear_inverse_ = cal_.linear.fullPivLu().inverse();
  }
}

CalibrationResult Calibrator::loads(const Vector6d& r, NewtonWarmStart* warm) const {
  CalibrationResult out;
  if (cal_.form == campaign::CalibrationForm::kDirect) {
    out.loads = direct(r);
    return out;
  }
  // Iterative form: solve G(F) = L F + Q H(F) - r = 0.
  const Vector6d F0 = linear_inverse_ * r;
  if (!has_quadratic_) {
    out.loads = F0;
    return out;
  }
  auto converged = [&](const Vector6d& F, const Vector6d& dF) {
    const double scale = std::max(F.cwiseAbs().maxCoeff(), 1e-300);
    out.relative_change = dF.cwiseAbs().maxCoeff() / scale;
    return out.relative_change <= options_.relative_tolerance || dF.isZero(0.0);
  };
  int steps = 0;
  if (warm != nullptr && warm->valid) {
    // Chord steps with the previous solve's Jacobian while they contract.
    Vector6d F = F0 + warm->correction;
    double previous = std::numeric_limits<double>::infinity();
    while (steps < options_.max_iterations) {
      ++steps;
      const Vector6d dF = warm->inverse_jacobian * (r - direct(F));
      F += dF;
      if (!F.allFinite()) {
        break;
      }
      const bool step_small = converged(F, dF);
      // Contraction rate theta of the last two steps; the error left in F is then about
      // theta / (1 - theta) |dF| (Hairer & Wanner, "Solving Ordinary Differential
      // Equations II", 2nd ed., IV.8, eq. 8.10), so F is accepted once that is within
      // the tolerance, or once the step itself is.
      const double theta = out.relative_change / previous;  // 0 after the first step
      const bool error_small =
          std::isfinite(previous) && theta < 1.0 &&
          theta / (1.0 - theta) * out.relative_change <= options_.relative_tolerance;
      if (step_small || error_small) {
        out.loads = F;
        out.iterations = steps;
        warm->correction = F - F0;
        return out;
      }
      if (!(theta <= 0.5)) {
        break;  // not contracting: Newton's method from F0
      }
      previous = out.relative_change;
    }
  }
  Vector6d F = F0;
  Lu6 lu;
  int newton_steps = 0;
  for (int it = 1; it <= options_.max_iterations; ++it) {
    newton_steps = it;
    const Vector6d G = direct(F) - r;  // L F + Q H(F) - r
    if (!lu.factor(calibration_jacobian(cal_.linear, cal_.quadratic, F))) {
      out.ok = false;
      out.iterations = steps + it;
      out.message = fmt::format("calibration Newton solve hit a singular Jacobian at step {}", it);
      return out;
    }
    const Vector6d dF = lu.solve(-G);
    F += dF;
    out.iterations = steps + it;
    if (!F.allFinite()) {
      break;
    }
    if (converged(F, dF)) {
      out.loads = F;
      if (warm != nullptr) {
        warm->inverse_jacobian = lu.inverse();
        warm->correction = F - F0;
        warm->valid = true;
      }
      return out;
    }
  }
  out.ok = false;
  out.message = fmt::format(
      "calibration Newton solve did not converge in {} steps (last relative change {:.3g}, "
      "tolerance {:.3g})",
      newton_steps, out.relative_change, options_.relative_tolerance);
  return out;
}

const char* load_name(int index) {
  static constexpr const char* kNames[6] = {"X", "Y", "Z", "L", "M", "N"};
  return kNames[index];
}

}  // namespace sitfly::reduction
