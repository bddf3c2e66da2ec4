#include "reduction/steps.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include "common/tunnel_axes.hpp"
#include "common/units.hpp"

namespace sitfly::reduction {

// ---- Step 2 ---------------------------------------------------------------------------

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

// ---- Steps 3/4 ------------------------------------------------------------------------

namespace {
constexpr double kSameAngle_deg = 1e-6;
}

TareTable::TareTable(std::vector<TarePoint> points, double tolerance_deg)
    : tolerance_deg_(tolerance_deg) {
  std::stable_sort(points.begin(), points.end(), [](const TarePoint& a, const TarePoint& b) {
    return a.beta_deg < b.beta_deg || (a.beta_deg == b.beta_deg && a.alpha_deg < b.alpha_deg);
  });
  // Group into beta levels, then merge equal alphas (averaging) within each level.
  std::size_t i = 0;
  while (i < points.size()) {
    std::size_t j = i;
    double beta_sum = 0.0;
    while (j < points.size() && points[j].beta_deg - points[i].beta_deg <= kSameAngle_deg) {
      beta_sum += points[j].beta_deg;
      ++j;
    }
    std::vector<TarePoint> level(points.begin() + static_cast<std::ptrdiff_t>(i),
                                 points.begin() + static_cast<std::ptrdiff_t>(j));
    std::stable_sort(level.begin(), level.end(), [](const TarePoint& a, const TarePoint& b) {
      return a.alpha_deg < b.alpha_deg;
    });
    Level out;
    out.beta_deg = beta_sum / static_cast<double>(j - i);
    std::size_t a = 0;
    while (a < level.size()) {
      std::size_t b = a;
      Vector6d sum = Vector6d::Zero();
      double alpha_sum = 0.0;
      while (b < level.size() && level[b].alpha_deg - level[a].alpha_deg <= kSameAngle_deg) {
        sum += level[b].loads;
        alpha_sum += level[b].alpha_deg;
        ++b;
      }
      const auto n = static_cast<double>(b - a);
      out.alpha_deg.push_back(alpha_sum / n);
      out.loads.emplace_back(sum / n);
      a = b;
    }
    levels_.push_back(std::move(out));
    i = j;
  }
}

std::optional<Vector6d> TareTable::along_alpha(const Level& level, double alpha_deg,
                                               std::string& why) const {
  const auto& x = level.alpha_deg;
  if (alpha_deg < x.front() - tolerance_deg_ || alpha_deg > x.back() + tolerance_deg_) {
    why = fmt::format("alpha {} deg is outside the tare sweep [{}, {}] deg (tolerance {} deg)",
                      alpha_deg, x.front(), x.back(), tolerance_deg_);
    return std::nullopt;
  }
  if (alpha_deg <= x.front()) {
    return level.loads.front();
  }
  if (alpha_deg >= x.back()) {
    return level.loads.back();
  }
  const auto it = std::upper_bound(x.begin(), x.end(), alpha_deg);
  const auto k = static_cast<std::size_t>(it - x.begin());
  const double w = (alpha_deg - x[k - 1]) / (x[k] - x[k - 1]);
  return Vector6d(level.loads[k - 1] + w * (level.loads[k] - level.loads[k - 1]));
}

std::optional<Vector6d> TareTable::at(double alpha_deg, double beta_deg, std::string& why) const {
  if (levels_.empty()) {
    why = "the tare table is empty";
    return std::nullopt;
  }
  if (levels_.size() == 1) {
    return along_alpha(levels_.front(), alpha_deg, why);
  }
  const double lo = levels_.front().beta_deg;
  const double hi = levels_.back().beta_deg;
  if (beta_deg < lo - tolerance_deg_ || beta_deg > hi + tolerance_deg_) {
    why = fmt::format("beta {} deg is outside the tare sweep [{}, {}] deg (tolerance {} deg)",
                      beta_deg, lo, hi, tolerance_deg_);
    return std::nullopt;
  }
  if (beta_deg <= lo) {
    return along_alpha(levels_.front(), alpha_deg, why);
  }
  if (beta_deg >= hi) {
    return along_alpha(levels_.back(), alpha_deg, why);
  }
  std::size_t k = 1;
  while (levels_[k].beta_deg < beta_deg) {
    ++k;
  }
  const auto a = along_alpha(levels_[k - 1], alpha_deg, why);
  const auto b = along_alpha(levels_[k], alpha_deg, why);
  if (!a || !b) {
    return std::nullopt;
  }
  const double w =
      (beta_deg - levels_[k - 1].beta_deg) / (levels_[k].beta_deg - levels_[k - 1].beta_deg);
  return Vector6d(*a + w * (*b - *a));
}

Vector6d analytic_weight_tare(double mass_kg, const Eigen::Vector3d& cg_from_bmc_m,
                              double alpha_rad, double beta_rad, campaign::BalanceAxes axes) {
  const Eigen::Vector3d weight_T(0.0, 0.0, mass_kg * kStandardGravity_mps2);
  auto loads = [&](double a, double b) {
    const Eigen::Matrix3d R_BT = rotation_body_from_tunnel(a, b);
    Vector6d w;
    if (axes == campaign::BalanceAxes::kBody) {
      const Eigen::Vector3d F_B = R_BT * weight_T;
      w << F_B, cg_from_bmc_m.cross(F_B);
    } else {
      const Eigen::Vector3d c_T = R_BT.transpose() * cg_from_bmc_m;
      w << weight_T, c_T.cross(weight_T);
    }
    return w;
  };
  return loads(alpha_rad, beta_rad) - loads(0.0, 0.0);
}

// ---- Step 5 ---------------------------------------------------------------------------

Eigen::Matrix3d rotation_body_from_tunnel(double alpha_rad, double beta_rad) {
  return body_from_tunnel(alpha_rad, beta_rad);  // common/tunnel_axes.hpp
}

// ---- Steps 6-8 ------------------------------------------------------------------------

Eigen::Vector3d wind_axis_forces(const Vector6d& F, double a, double b) {
  const double ca = std::cos(a);
  const double sa = std::sin(a);
  const double cb = std::cos(b);
  const double sb = std::sin(b);
  const double drag = -(F[0] * ca * cb + F[1] * sb + F[2] * sa * cb);
  const double side = -F[0] * ca * sb + F[1] * cb - F[2] * sa * sb;
  const double lift = F[0] * sa - F[2] * ca;
  return {drag, side, lift};
}

Vector6d coefficients(const Vector6d& loads_B_mrc, double alpha_rad, double beta_rad, double q_Pa,
                      double S_m2, double h_m) {
  const Eigen::Vector3d w = wind_axis_forces(loads_B_mrc, alpha_rad, beta_rad);
  const double qS = q_Pa * S_m2;
  Vector6d C;
  C << w / qS, loads_B_mrc.tail<3>() / (qS * h_m);
  return C;
}

WallCorrector::WallCorrector(const WallGeometry& g)
    : closed_(g.section == campaign::TestSection::kClosed),
      eps_sb_(closed_ ? g.corrections.solid_blockage_factor * g.volume_m3 /
                            (g.section_area_m2 * std::sqrt(g.section_area_m2))
                      : 0.0),
      wake_factor_(closed_
                       ? 0.5 * g.corrections.maskell_theta * g.reference_area_m2 / g.section_area_m2
                       : 0.0),
      k_(g.corrections.lift_interference_delta * g.reference_area_m2 / g.section_area_m2) {}

WallCorrected correct_for_walls(const Vector6d& Cu, double q_Pa, const WallGeometry& g) {
  return WallCorrector(g).apply(Cu, q_Pa);
}

// ---- Step 10 --------------------------------------------------------------------------

double air_density_kgm3(double p_Pa, double T_K) {
  return p_Pa / (kAirGasConstant_JpkgK * T_K);
}

double sutherland_viscosity_Pas(double T_K) {
  return 1.458e-6 * std::pow(T_K, 1.5) / (T_K + 110.4);
}

}  // namespace sitfly::reduction
