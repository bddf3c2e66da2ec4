// Output-error identification of the point-mass model from GNSS velocities
// (jumplog.hpp). Klein & Morelli, "Aircraft System Identification" (AIAA 2006), ch. 6:
// the model is integrated from estimated initial conditions with the measured inputs
// (here altitude and density along the track) and the weighted squared differences of
// its outputs (the velocities) from the measured ones are minimised over the parameters;
// the parameter covariance is (J^T W J)^-1 at the optimum, W = diag(1/sigma^2).
//
// Parameters p: CdS/m, ClS/m (m^2/kg), v0 (NED, m/s, the velocity at the first sample of
// the window), and the horizontal wind at K knots equally spaced over the window's
// altitude range (at most wind_knot_spacing_m apart), linear between them. Integration:
// RK4 from sample to sample (steps of at most 0.1 s), altitude and density linear in
// time between samples.
//
// Residual check: GNSS velocity errors are correlated in time and a real jumper is not
// a constant point mass, so the covariance is scaled by s = max(1, chi2/dof) (1 + r1) /
// (1 - r1) for a lag-1 autocorrelation r1 > 0 of the weighted residuals (the effective
// sample size of an AR(1) series, N (1 - r1) / (1 + r1); as for the tunnel's Type A
// uncertainties, docs/reduction.md).
#include <algorithm>
#include <cmath>

#include <ceres/ceres.h>
#include <fmt/format.h>
#include <Eigen/SVD>

#include "atmosphere/atmosphere.hpp"
#include "common/number_format.hpp"
#include "jumplog/jumplog.hpp"
#include "jumplog/point_mass.hpp"

namespace sitfly::jumplog {
namespace {

constexpr double kMaxStep_s = 0.1;

struct Window {
  std::vector<double> t, h, rho, g, sigma;
  std::vector<Eigen::Vector3d> v;
  std::vector<double> knots;
};

/// A value given at the knots (values[stride k]) at altitude h: linear between the knots,
/// the end values held (as WindKnots::at); a single knot is a constant.
template <typename T>
T at_knots(const T* values, std::size_t stride, const std::vector<double>& kn, std::size_t count,
           double h) {
  if (count == 1 || h <= kn.front()) {
    return values[0];
  }
  if (h >= kn.back()) {
    return values[stride * (count - 1)];
  }
  std::size_t k = 1;
  while (kn[k] < h) {
    ++k;
  }
  const double f = (h - kn[k - 1]) / (kn[k] - kn[k - 1]);
  return (1.0 - f) * values[stride * (k - 1)] + f * values[stride * k];
}

/// Parameter layout: ClS/m, v0 (3), wind (north, east) at K knots, CdS/m at 1 or K knots.
struct Layout {
  std::size_t knots = 0;
  std::size_t drag_knots = 1;
  static constexpr std::size_t kLift = 0, kV0 = 1, kWind = 4;
  std::size_t drag() const { return kWind + 2 * knots; }
  std::size_t size() const { return drag() + drag_knots; }
};

struct OutputError {
  const Window* w;
  Layout layout;

  template <typename T>
  Eigen::Matrix<T, 3, 1> acceleration(const T* p, const Eigen::Matrix<T, 3, 1>& v, double h,
                                      double rho, double g) const {
    const std::size_t K = layout.knots;
    const T wn = at_knots(p + Layout::kWind, 2, w->knots, K, h);
    const T we = at_knots(p + Layout::kWind + 1, 2, w->knots, K, h);
    const T kd = at_knots(p + layout.drag(), 1, w->knots, layout.drag_knots, h);
    return detail::point_mass_acceleration(kd, p[Layout::kLift], v, wn, we, rho, g);
  }

  template <typename T>
  bool operator()(T const* const* params, T* residuals) const {
    const T* p = params[0];
    Eigen::Matrix<T, 3, 1> v(p[Layout::kV0], p[Layout::kV0 + 1], p[Layout::kV0 + 2]);
    const std::size_t n = w->t.size();
    for (std::size_t j = 0; j < n; ++j) {
      if (j > 0) {
        const double T0 = w->t[j - 1];
        const double span = w->t[j] - T0;
        const int steps = std::max(1, static_cast<int>(std::ceil(span / kMaxStep_s - 1e-9)));
        const double dt = span / steps;
        const auto lerp = [&](const std::vector<double>& x, double tau) {
          return x[j - 1] + (x[j] - x[j - 1]) * (tau / span);
        };
        const auto f = [&](const Eigen::Matrix<T, 3, 1>& x, double tau) {
          return acceleration(p, x, lerp(w->h, tau), lerp(w->rho, tau), lerp(w->g, tau));
        };
        for (int s = 0; s < steps; ++s) {
          // Classical RK4 (Hairer, Norsett & Wanner, Solving ODEs I, II.1).
          const double a = s * dt, m = (s + 0.5) * dt, b = (s + 1) * dt;
          const Eigen::Matrix<T, 3, 1> k1 = f(v, a);
          const Eigen::Matrix<T, 3, 1> k2 = f(v + (0.5 * dt) * k1, m);
          const Eigen::Matrix<T, 3, 1> k3 = f(v + (0.5 * dt) * k2, m);
          const Eigen::Matrix<T, 3, 1> k4 = f(v + dt * k3, b);
          v += (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        }
      }
      for (int c = 0; c < 3; ++c) {
        residuals[3 * j + static_cast<std::size_t>(c)] = (v[c] - w->v[j][c]) / w->sigma[j];
      }
    }
    return true;
  }
};

}  // namespace

FitResult fit_flight(const Track& track, const std::vector<double>& rho_kgm3, double t_start_s,
                     double t_end_s, const FitOptions& options) {
  FitResult r;
  r.t_start_s = t_start_s;
  r.t_end_s = t_end_s;
  Window w;
  for (std::size_t i = 0; i < track.samples.size(); ++i) {
    const GnssSample& s = track.samples[i];
    if (!s.usable() || s.t_s < t_start_s || s.t_s > t_end_s || !std::isfinite(rho_kgm3[i])) {
      continue;
    }
    w.t.push_back(s.t_s);
    w.h.push_back(s.hmsl_m);
    w.rho.push_back(rho_kgm3[i]);
    w.g.push_back(atmosphere::gravity_mps2(s.hmsl_m));
    w.v.push_back(s.v_W_mps);
    const double sigma = std::isfinite(s.sacc_mps) ? s.sacc_mps : 0.5;
    w.sigma.push_back(std::max(sigma, options.min_speed_sigma_mps));
  }
  const std::size_t n = w.t.size();
  r.samples = static_cast<int>(n);
  const double h_lo = n > 0 ? *std::min_element(w.h.begin(), w.h.end()) : 0.0;
  const double h_hi = n > 0 ? *std::max_element(w.h.begin(), w.h.end()) : 0.0;
  const int intervals =
      std::max(1, static_cast<int>(std::ceil((h_hi - h_lo) / options.wind_knot_spacing_m)));
  for (int k = 0; k <= intervals; ++k) {
    w.knots.push_back(h_lo + (h_hi - h_lo) * k / intervals);
  }
  Layout layout;
  layout.knots = w.knots.size();
  layout.drag_knots = options.drag_per_band ? layout.knots : 1;
  const auto np = static_cast<int>(layout.size());
  if (n < layout.size() || !(h_hi > h_lo)) {
    r.message = fmt::format("{} usable samples in [{}, {}] s: too few for the {} parameters", n,
                            format_double(t_start_s, 4), format_double(t_end_s, 4), np);
    return r;
  }
  // Start: terminal-speed drag (g = 1/2 rho v_D^2 CdS/m at the fastest sample), no lift,
  // no wind, v0 measured.
  std::size_t fast = 0;
  for (std::size_t j = 1; j < n; ++j) {
    fast = w.v[j].z() > w.v[fast].z() ? j : fast;
  }
  std::vector<double> start(layout.size(), 0.0);
  const double vd = std::max(w.v[fast].z(), 10.0);
  for (std::size_t k = 0; k < layout.drag_knots; ++k) {
    start[layout.drag() + k] = 2.0 * w.g[fast] / (w.rho[fast] * vd * vd);
  }
  for (int c = 0; c < 3; ++c) {
    start[Layout::kV0 + static_cast<std::size_t>(c)] = w.v[0][c];
  }
  const OutputError model{&w, layout};
  // First with the lift area free; when lift is not identifiable (an airspeed close to
  // vertical leaves e_L, and so ClS, without effect) or the fit does not settle (Ceres
  // stopped at the iteration limit or failed), again with ClS/m held at 0. Both are
  // reported: lift_held_reason, and iteration_limit_reached when an attempt stopped at
  // max_iterations (a fit that had not finished, not a lift shown to be absent).
  std::vector<double> p;
  Eigen::MatrixXd cov(np, np);
  std::string failure;
  for (const bool lift_free : {true, false}) {
    if (!lift_free) {
      r.lift_held_reason = failure;
    }
    p = start;
    ceres::Problem problem;
    auto* cost = new ceres::DynamicAutoDiffCostFunction<OutputError, 8>(new OutputError(model));
    cost->AddParameterBlock(np);
    cost->SetNumResiduals(static_cast<int>(3 * n));
    problem.AddResidualBlock(cost, nullptr, p.data());
    if (!lift_free) {
      problem.SetManifold(p.data(),
                          new ceres::SubsetManifold(np, {static_cast<int>(Layout::kLift)}));
    }
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::DENSE_QR;
    so.max_num_iterations = options.max_iterations;
    so.function_tolerance = 1e-10;
    so.parameter_tolerance = 1e-10;
    so.num_threads = 1;
    so.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    r.iterations += static_cast<int>(summary.iterations.size());
    if (summary.termination_type == ceres::NO_CONVERGENCE) {
      r.iteration_limit_reached = true;
      failure = fmt::format(
          "iteration_limit: Ceres stopped at the iteration limit ({} iterations, "
          "FitOptions::max_iterations) with the lift area {}: {}",
          options.max_iterations, lift_free ? "free" : "held at 0", summary.message);
      continue;
    }
    if (summary.termination_type != ceres::CONVERGENCE ||
        !std::all_of(p.begin(), p.end(), [](double x) { return std::isfinite(x); })) {
      failure = fmt::format("not_converged: Ceres did not converge with the lift area {}: {}",
                            lift_free ? "free" : "held at 0", summary.message);
      continue;
    }
    // Covariance (J^T J)^-1 of the weighted residuals at the optimum, by SVD of the
    // Jacobian (of the free parameters; a held ClS/m gets zero variance);
    // refused when the smallest singular value is below 1e-8 of the largest.
    ceres::CRSMatrix crs;
    problem.Evaluate(ceres::Problem::EvaluateOptions(), nullptr, nullptr, nullptr, &crs);
    // Ceres gives the Jacobian in the tangent space: without the held column.
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
    for (int row = 0; row < crs.num_rows; ++row) {
      for (int k = crs.rows[static_cast<std::size_t>(row)];
           k < crs.rows[static_cast<std::size_t>(row) + 1]; ++k) {
        J(row, crs.cols[static_cast<std::size_t>(k)]) = crs.values[static_cast<std::size_t>(k)];
      }
    }
    std::vector<Eigen::Index> free_cols;
    for (Eigen::Index c = 0; c < np; ++c) {
      if (lift_free || c != static_cast<Eigen::Index>(Layout::kLift)) {
        free_cols.push_back(c);
      }
    }
    if (static_cast<int>(free_cols.size()) != crs.num_cols) {
      failure = "internal: the Jacobian's columns do not match the free parameters";
      continue;
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinV);
    const Eigen::VectorXd& sv = svd.singularValues();
    if (!(sv.size() > 0 && sv.minCoeff() > 1e-8 * sv.maxCoeff())) {
      failure = fmt::format(
          "rank_deficient: the Jacobian with the lift area {} is rank deficient (singular "
          "values {} .. {}): the parameters are not separable on this stretch",
          lift_free ? "free" : "held at 0", format_double(sv.maxCoeff(), 3),
          format_double(sv.minCoeff(), 3));
      continue;
    }
    const Eigen::MatrixXd Vs = svd.matrixV() * sv.cwiseInverse().asDiagonal();
    const Eigen::MatrixXd cf = Vs * Vs.transpose();
    cov.setZero();
    for (std::size_t a = 0; a < free_cols.size(); ++a) {
      for (std::size_t b = 0; b < free_cols.size(); ++b) {
        cov(free_cols[a], free_cols[b]) =
            cf(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b));
      }
    }
    r.lift_identified = lift_free;
    failure.clear();
    break;
  }
  if (!failure.empty()) {
    r.message = r.lift_held_reason == failure
                    ? failure
                    : fmt::format("{}; then {}", r.lift_held_reason, failure);
    return r;
  }
  // Residual check at the optimum: chi2 and the lag-1 autocorrelation.
  std::vector<double> res(3 * n);
  const double* pp = p.data();
  model(&pp, res.data());
  double chi2 = 0.0;
  for (const double x : res) {
    chi2 += x * x;
  }
  const double dof = static_cast<double>(3 * n) - np + (r.lift_identified ? 0 : 1);
  r.chi2_per_dof = chi2 / dof;
  double num = 0.0, den = 0.0;
  for (std::size_t c = 0; c < 3; ++c) {
    for (std::size_t j = 0; j < n; ++j) {
      den += res[3 * j + c] * res[3 * j + c];
      if (j > 0) {
        num += res[3 * j + c] * res[3 * (j - 1) + c];
      }
    }
  }
  r.lag1_autocorrelation = den > 0 ? num / den : 0.0;
  const double r1 = std::clamp(r.lag1_autocorrelation, 0.0, 0.95);
  r.covariance_scale = std::max(1.0, r.chi2_per_dof) * (1.0 + r1) / (1.0 - r1);
  r.residual_statement = fmt::format(
      "chi2/dof = {}, lag-1 autocorrelation of the residuals {}: covariance scaled by {}{}{}",
      format_double(r.chi2_per_dof, 4), format_double(r.lag1_autocorrelation, 3),
      format_double(r.covariance_scale, 4),
      r.chi2_per_dof > 4.0 ? "; the point-mass model does not explain the velocities to their "
                             "stated accuracy (a jumper changing position?)"
                           : "",
      r.lift_identified ? ""
                        : "; lift area held at 0 (" + r.lift_held_reason +
                              "): the drag area and its u are conditional on no lift");
  cov *= r.covariance_scale;
  const auto var = [&](std::size_t i) {
    return cov(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i));
  };
  r.lift_area_per_kg_m2pkg = p[Layout::kLift];
  r.u_lift_area_per_kg_m2pkg = std::sqrt(std::max(0.0, var(Layout::kLift)));
  r.v0_W_mps = Eigen::Vector3d(p[Layout::kV0], p[Layout::kV0 + 1], p[Layout::kV0 + 2]);
  r.wind.altitude_m = w.knots;
  for (std::size_t k = 0; k < layout.knots; ++k) {
    const std::size_t i = Layout::kWind + 2 * k;
    r.wind.wind_NE_mps.emplace_back(p[i], p[i + 1]);
    r.u_wind_NE_mps.emplace_back(std::sqrt(var(i)), std::sqrt(var(i + 1)));
  }
  // Drag: per band (knots) and its mean over the window's samples, u from g^T C g.
  Eigen::VectorXd g = Eigen::VectorXd::Zero(np);
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t k = 0; k < layout.drag_knots; ++k) {
      std::vector<double> unit(layout.drag_knots, 0.0);
      unit[k] = 1.0;
      g[static_cast<Eigen::Index>(layout.drag() + k)] +=
          at_knots(unit.data(), 1, w.knots, layout.drag_knots, w.h[j]) / static_cast<double>(n);
    }
  }
  const Eigen::Map<const Eigen::VectorXd> pv(p.data(), np);
  r.drag_area_per_kg_m2pkg = g.dot(pv);
  r.u_drag_area_per_kg_m2pkg = std::sqrt(g.dot(cov * g));
  for (std::size_t k = 0; k < layout.drag_knots; ++k) {
    r.drag_band_per_kg_m2pkg.push_back(p[layout.drag() + k]);
    r.u_drag_band_per_kg_m2pkg.push_back(std::sqrt(var(layout.drag() + k)));
  }
  r.ok = true;
  r.message = "converged";
  return r;
}

}  // namespace sitfly::jumplog
