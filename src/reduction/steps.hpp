// The steps of the tunnel-data reduction (spec "Reduction, in order", steps 1-8 and 10),
// one function each, composed by reduce_campaign() (reduction/reduce.hpp).
//
// Conventions (spec "Axes and signs", docs/NOTATION.md):
//   - tunnel axes T: x upstream, y starboard, z down; body axes B coincide with T at
//     alpha = beta = 0;
//   - the model's velocity through the air in B is V (cos a cos b, sin b, sin a cos b);
//   - loads F = (X, Y, Z, L, M, N) in N and N*m, exerted on the model;
//   - coefficients C = (Cx, Cy, Cz, Cl, Cm, Cn) = (D, Side, Lift)/(qS), (L, M, N)/(qSh).
//
// Attitude. R_BT(a, b) (tunnel components -> body components) is the flight-mechanics
// wind-to-body matrix (Etkin & Reid, "Dynamics of Flight", eq. 4.4,1 / Stevens & Lewis
// eq. 2.3-2), with the tunnel axes in the role of wind axes:
//
//            | cos a cos b   -cos a sin b   -sin a |
//   R_BT  =  |      sin b          cos b       0   |
//            | sin a cos b   -sin a sin b    cos a |
//
// Its first column is (cos a cos b, sin b, sin a cos b): the upstream direction seen
// from the body, as the spec requires. Physically: the model is yawed by -beta about
// the (vertical) tunnel z axis and then pitched by alpha about its own y axis, so the
// body y axis stays horizontal and gravity stays in the body x-z plane. The spec's
// wind-axis formulas are exactly D = -(R_BT^T F)_x, Side = (R_BT^T F)_y,
// Lift = -(R_BT^T F)_z.
#pragma once

#include <cmath>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "campaign/campaign.hpp"

namespace sitfly::reduction {

using campaign::Matrix6d;
using campaign::Vector6d;

// ---- Step 1: zeros and zero drift --------------------------------------------------

/// One zero point of a run: mean reading of each channel and mean time.
struct ZeroPoint {
  long long point = 0;
  long first_line = 0;
  std::size_t samples = 0;
  double time_s = 0.0;
  Vector6d reading = Vector6d::Zero();  ///< mV/V, channel order of the calibration
};

/// Zero reading at time t (spec step 1): linear in time between consecutive zero points
/// (start and end zero; intermediate zeros, if any, make it piecewise linear), held
/// constant before the first and after the last. `zeros` sorted by time, not empty.
Vector6d zero_at(std::span<const ZeroPoint> zeros, double time_s);

// ---- Step 2: calibration -----------------------------------------------------------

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

// ---- Step 3/4: weight and support tares -----------------------------------------------

/// A tare point: loads (balance axes) at set angles. For support tares the loads are
/// divided by the point's q (N/Pa), so that the tare scales with q (spec step 4).
struct TarePoint {
  double alpha_deg = 0.0;
  double beta_deg = 0.0;
  Vector6d loads = Vector6d::Zero();
};

/// Linear interpolation of tare points in alpha, and in beta when the sweep has more
/// than one beta (then bilinear: in alpha along each beta level, then in beta). Points
/// at equal angles (within 1e-6 deg) are averaged. An angle more than `tolerance_deg`
/// outside the sweep is an error, not an extrapolation; within it the end value holds
/// (spec step 3). A sweep at a single beta is used for every beta.
class TareTable {
 public:
  TareTable() = default;
  TareTable(std::vector<TarePoint> points, double tolerance_deg);
  bool empty() const { return levels_.empty(); }
  /// Interpolated loads, or nullopt with `why` set (angle outside the sweep).
  std::optional<Vector6d> at(double alpha_deg, double beta_deg, std::string& why) const;

 private:
  struct Level {
    double beta_deg = 0.0;
    std::vector<double> alpha_deg;
    std::vector<Vector6d> loads;
  };
  std::optional<Vector6d> along_alpha(const Level& level, double alpha_deg, std::string& why) const;
  std::vector<Level> levels_;  // sorted by beta
  double tolerance_deg_ = 0.05;
};

/// Weight loads minus those at the zero attitude (spec step 3, no tare run): gravity
/// m g along tunnel +z acting at the centre of gravity c (body axes, from the BMC).
///   body-axis balance:   F_B = m g R_BT e_z = m g (-sin a, 0, cos a);  M_B = c x F_B
///   tunnel-axis balance: F_T = m g e_z (unchanged);  M_T = (R_BT^T c) x F_T
/// and the tare is W(a, b) - W(0, 0), because the zero reading (taken at a = b = 0)
/// already holds the weight at the zero attitude.
Vector6d analytic_weight_tare(double mass_kg, const Eigen::Vector3d& cg_from_bmc_m,
                              double alpha_rad, double beta_rad, campaign::BalanceAxes axes);

// ---- Step 5: axes and moment transfer -------------------------------------------------

/// R_BT(alpha, beta), see the header comment.
Eigen::Matrix3d rotation_body_from_tunnel(double alpha_rad, double beta_rad);
/// Rotate forces and moments (about the same point) with R.
Vector6d rotate_loads(const Eigen::Matrix3d& R, const Vector6d& loads);
/// M_mrc = M_bmc - d x F, d = MRC - BMC in the loads' axes (spec step 5).
Vector6d transfer_moments(const Vector6d& loads, const Eigen::Vector3d& d_m);

// ---- Steps 6-8: coefficients and wall corrections -------------------------------------

/// Drag, side force and lift from body-axis forces (spec "Axes and signs").
Eigen::Vector3d wind_axis_forces(const Vector6d& loads_B, double alpha_rad, double beta_rad);
/// (Cx, Cy, Cz, Cl, Cm, Cn) from body-axis loads about the MRC (spec "Axes and signs").
Vector6d coefficients(const Vector6d& loads_B_mrc, double alpha_rad, double beta_rad, double q_Pa,
                      double S_m2, double h_m);

/// What the wall corrections need to know about the section and the model.
struct WallGeometry {
  campaign::TestSection section = campaign::TestSection::kClosed;
  double section_area_m2 = 1.0;  ///< C
  double volume_m3 = 0.0;
  double reference_area_m2 = 1.0;  ///< S
  campaign::Corrections corrections;
};

/// Coefficients after the wall corrections, with each correction kept (spec step 8).
struct WallCorrected {
  Vector6d C = Vector6d::Zero();
  double q_corr_Pa = 0.0;
  double eps_sb = 0.0;      ///< solid blockage
  double eps_wb = 0.0;      ///< Maskell wake blockage
  double dalpha_rad = 0.0;  ///< lift-interference upwash, added to the flow angle
  double dCx_lift = 0.0;    ///< lift-interference drag increment
};

/// Spec step 8. Closed: eps_sb = K V / C^1.5, eps_wb = (theta/2) Cx_u S / C (Maskell
/// 1963, ARC R&M 3400), q_c = q (1 + eps)^2, C = C_u q / q_c; then with k = delta S / C:
/// dalpha = k Cz, dCx = k Cz^2 (Glauert; Barlow, Rae & Pope, "Low-Speed Wind Tunnel
/// Testing", 3rd ed., sec. 10.5). Open: no blockage, lift interference only.
WallCorrected correct_for_walls(const Vector6d& C_uncorrected, double q_Pa, const WallGeometry& g);

/// correct_for_walls() with the per-geometry factors (eps_sb, the Maskell factor, k)
/// worked out once: the per-sample form. correct_for_walls(C, q, g) is
/// WallCorrector(g).apply(C, q).
class WallCorrector {
 public:
  explicit WallCorrector(const WallGeometry& g);
  WallCorrected apply(const Vector6d& C_uncorrected, double q_Pa) const;

 private:
  bool closed_;
  double eps_sb_;       ///< K V / C^1.5 (closed), 0 (open)
  double wake_factor_;  ///< (theta / 2) S / C: eps_wb = wake_factor Cx_u
  double k_;            ///< delta S / C
};

// ---- Step 10: air state ---------------------------------------------------------------

/// rho = p / (R T), R = 287.05 J/(kg K) (spec step 10).
double air_density_kgm3(double p_Pa, double T_K);
/// Sutherland's law, mu = 1.458e-6 T^1.5 / (T + 110.4) Pa s (US Std Atm 1976, eq. 51).
double sutherland_viscosity_Pas(double T_K);

// ---- Per-sample steps, defined here so that the reduction's sample loop inlines them ----

inline Vector6d zero_at(std::span<const ZeroPoint> zeros, double time_s) {
  if (zeros.size() == 1 || time_s <= zeros.front().time_s) {
    return zeros.front().reading;
  }
  if (time_s >= zeros.back().time_s) {
    return zeros.back().reading;
  }
  std::size_t k = 1;
  while (zeros[k].time_s < time_s) {
    ++k;
  }
  const ZeroPoint& a = zeros[k - 1];
  const ZeroPoint& b = zeros[k];
  const double span = b.time_s - a.time_s;
  if (!(span > 0.0)) {
    return b.reading;
  }
  const double w = (time_s - a.time_s) / span;
  return a.reading + w * (b.reading - a.reading);
}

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

inline Vector6d rotate_loads(const Eigen::Matrix3d& R, const Vector6d& loads) {
  Vector6d out;
  out << R * loads.head<3>(), R * loads.tail<3>();
  return out;
}

inline Vector6d transfer_moments(const Vector6d& loads, const Eigen::Vector3d& d_m) {
  // M - d x F, written out in scalars (no packet reloads of just-stored lanes).
  Vector6d out;
  out[0] = loads[0];
  out[1] = loads[1];
  out[2] = loads[2];
  out[3] = loads[3] - (d_m[1] * loads[2] - d_m[2] * loads[1]);
  out[4] = loads[4] - (d_m[2] * loads[0] - d_m[0] * loads[2]);
  out[5] = loads[5] - (d_m[0] * loads[1] - d_m[1] * loads[0]);
  return out;
}

inline WallCorrected WallCorrector::apply(const Vector6d& Cu, double q_Pa) const {
  WallCorrected out;
  if (closed_) {
    out.eps_sb = eps_sb_;
    out.eps_wb = wake_factor_ * Cu[0];
  }
  const double f = 1.0 + out.eps_sb + out.eps_wb;
  const double q_ratio = f * f;  // q_c / q
  const double per_ratio = 1.0 / q_ratio;
  out.q_corr_Pa = q_Pa * q_ratio;
  const double Cz = Cu[2] * per_ratio;
  out.dalpha_rad = k_ * Cz;
  out.dCx_lift = k_ * Cz * Cz;
  out.C[0] = Cu[0] * per_ratio + out.dCx_lift;
  out.C[1] = Cu[1] * per_ratio;
  out.C[2] = Cz;
  out.C[3] = Cu[3] * per_ratio;
  out.C[4] = Cu[4] * per_ratio;
  out.C[5] = Cu[5] * per_ratio;
  return out;
}

}  // namespace sitfly::reduction
