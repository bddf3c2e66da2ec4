// Output-error identification of the point-mass model from GNSS velocities
// (fit.hpp, air_data.hpp). Klein & Morelli, "Aircraft System Identification" (AIAA 2006), ch. 6:
// the model is integrated from estimated initial conditions with the measured inputs
// (here altitude and density along the track) and the weighted squared differences of
// its outputs (the velocities) from the measured ones are minimised over the parameters;
// the parameter covariance is (J^T W J)^-1 at the optimum, W = diag(1/sigma^2).
//
// Parameters p: CdS/m, ClS/m (m^2/kg), v0 (NED, m/s, the velocity at the first sample of
// the window), and the horizontal wind at K knots equally spaced over the window's
// altitude range (at most wind_knot_spacing_m apart), linear between them; with the lift
// from the attitude, the heading offset (fit.hpp). Integration: RK4 from sample to
// sample (steps of at most 0.1 s), altitude, density and the lift reference linear in
// time between samples.
//
// Residual check: GNSS velocity errors are correlated in time and a real jumper is not
// a constant point mass, so the covariance is the sandwich estimator (Morelli & Klein
// 1997) with the noise modelled as AR(1), found from the residuals by the method of
// moments (colored_residuals.hpp); Geyer's integrated autocorrelation time of the
// weighted residuals is reported beside it.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

#include <ceres/ceres.h>
#include <fmt/format.h>
#include <Eigen/SVD>

#include "atmosphere/atmosphere.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"
#include "jumplog/altitude_grid.hpp"
#include "jumplog/colored_residuals.hpp"
#include "jumplog/fit.hpp"
#include "jumplog/point_mass.hpp"

namespace sitfly::jumplog {
namespace {

constexpr double kMaxStep_s = 0.1;

struct Window {
  std::vector<double> t, h, rho, g, sigma;
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3d> r;  ///< lift reference per sample (NED), when from the attitude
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

/// Parameter layout: ClS/m, v0 (3), wind (north, east) at K knots, CdS/m at 1 or K knots,
/// and with the lift from the attitude the heading offset (rad) last.
struct Layout {
  std::size_t knots = 0;
  std::size_t drag_knots = 1;
  bool heading = false;
  static constexpr std::size_t kLift = 0, kV0 = 1, kWind = 4;
  std::size_t drag() const { return kWind + 2 * knots; }
  std::size_t offset() const { return drag() + drag_knots; }
  std::size_t size() const { return offset() + (heading ? 1 : 0); }
};

struct OutputError {
  const Window* w;
  Layout layout;

  template <typename T>
  Eigen::Matrix<T, 3, 1> acceleration(const T* p, const Eigen::Matrix<T, 3, 1>& v, double h,
                                      double rho, double g, const Eigen::Vector3d& r) const {
    const std::size_t K = layout.knots;
    const T wn = at_knots(p + Layout::kWind, 2, w->knots, K, h);
    const T we = at_knots(p + Layout::kWind + 1, 2, w->knots, K, h);
    const T kd = at_knots(p + layout.drag(), 1, w->knots, layout.drag_knots, h);
    if (!layout.heading) {
      return detail::point_mass_acceleration(kd, p[Layout::kLift], v, wn, we, rho, g);
    }
    // The reference turned about the local vertical by the heading offset (magnetic to
    // true north and the unit's mounting): R_z(delta) r.
    using std::cos;
    using std::sin;
    const T& delta = p[layout.offset()];
    const Eigen::Matrix<T, 3, 1> rt(cos(delta) * r.x() - sin(delta) * r.y(),
                                    sin(delta) * r.x() + cos(delta) * r.y(), T(r.z()));
    return detail::point_mass_acceleration_toward(kd, p[Layout::kLift], v, wn, we, rt, rho, g);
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
          const Eigen::Vector3d r =
              layout.heading ? Eigen::Vector3d(w->r[j - 1] + (w->r[j] - w->r[j - 1]) * (tau / span))
                             : Eigen::Vector3d::Zero();
          return acceleration(p, x, lerp(w->h, tau), lerp(w->rho, tau), lerp(w->g, tau), r);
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

/// One Ceres solve of the output-error problem from `start` with the parameters `held`
/// fixed, and its covariance (J^T J)^-1 of the weighted residuals at the optimum, by
/// SVD of the Jacobian of the free parameters (held ones get zero variance); refused
/// when the smallest singular value is below 1e-8 of the largest.
struct Attempt {
  bool ok = false;
  bool iteration_limit = false;
  std::string failure;  ///< why not ok
  std::vector<double> p;
  Eigen::MatrixXd cov;  ///< (J^T J)^-1 of the free parameters, zero for the held ones
  std::vector<int> held;
  double cost = 0.0;
  int iterations = 0;
};

/// A Ceres sparse Jacobian as a dense matrix.
Eigen::MatrixXd dense(const ceres::CRSMatrix& crs) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int row = 0; row < crs.num_rows; ++row) {
    for (int k = crs.rows[static_cast<std::size_t>(row)];
         k < crs.rows[static_cast<std::size_t>(row) + 1]; ++k) {
      J(row, crs.cols[static_cast<std::size_t>(k)]) = crs.values[static_cast<std::size_t>(k)];
    }
  }
  return J;
}

Attempt solve(const OutputError& model, std::size_t n, const std::vector<double>& start,
              const std::vector<int>& held, const FitOptions& options, const std::string& what) {
  Attempt a;
  a.p = start;
  a.held = held;
  const auto np = static_cast<int>(start.size());
  ceres::Problem problem;
  auto* cost = new ceres::DynamicAutoDiffCostFunction<OutputError, 8>(new OutputError(model));
  cost->AddParameterBlock(np);
  cost->SetNumResiduals(static_cast<int>(3 * n));
  problem.AddResidualBlock(cost, nullptr, a.p.data());
  if (!held.empty()) {
    problem.SetManifold(a.p.data(), new ceres::SubsetManifold(np, held));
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
  a.iterations = static_cast<int>(summary.iterations.size());
  a.cost = summary.final_cost;
  if (summary.termination_type == ceres::NO_CONVERGENCE) {
    a.iteration_limit = true;
    a.failure = fmt::format(
        "iteration_limit: Ceres stopped at the iteration limit ({} iterations, "
        "FitOptions::max_iterations) with {}",
        options.max_iterations, what);
    return a;
  }
  if (summary.termination_type != ceres::CONVERGENCE ||
      !std::all_of(a.p.begin(), a.p.end(), [](double x) { return std::isfinite(x); })) {
    a.failure =
        fmt::format("not_converged: Ceres did not converge with {}: {}", what, summary.message);
    return a;
  }
  ceres::CRSMatrix crs;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), nullptr, nullptr, nullptr, &crs);
  // Ceres gives the Jacobian in the tangent space: without the held columns.
  const Eigen::MatrixXd J = dense(crs);
  std::vector<Eigen::Index> free_cols;
  for (int c = 0; c < np; ++c) {
    if (std::find(held.begin(), held.end(), c) == held.end()) {
      free_cols.push_back(c);
    }
  }
  if (static_cast<int>(free_cols.size()) != crs.num_cols) {
    a.failure = "internal: the Jacobian's columns do not match the free parameters";
    return a;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinV);
  const Eigen::VectorXd& sv = svd.singularValues();
  if (!(sv.size() > 0 && sv.minCoeff() > 1e-8 * sv.maxCoeff())) {
    a.failure = fmt::format(
        "rank_deficient: the Jacobian with {} is rank deficient (singular values {} .. {}): the "
        "parameters are not separable on this stretch",
        what, format_double(sv.maxCoeff(), 3), format_double(sv.minCoeff(), 3));
    return a;
  }
  const Eigen::MatrixXd Vs = svd.matrixV() * sv.cwiseInverse().asDiagonal();
  const Eigen::MatrixXd cf = Vs * Vs.transpose();
  a.cov = Eigen::MatrixXd::Zero(np, np);
  for (std::size_t i = 0; i < free_cols.size(); ++i) {
    for (std::size_t k = 0; k < free_cols.size(); ++k) {
      a.cov(free_cols[i], free_cols[k]) =
          cf(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k));
    }
  }
  a.ok = true;
  return a;
}

/// The Jacobian of the weighted residuals with respect to every parameter at p.
Eigen::MatrixXd full_jacobian(const OutputError& model, std::size_t n, std::vector<double> p) {
  ceres::Problem problem;
  auto* cost = new ceres::DynamicAutoDiffCostFunction<OutputError, 8>(new OutputError(model));
  cost->AddParameterBlock(static_cast<int>(p.size()));
  cost->SetNumResiduals(static_cast<int>(3 * n));
  problem.AddResidualBlock(cost, nullptr, p.data());
  ceres::CRSMatrix crs;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), nullptr, nullptr, nullptr, &crs);
  return dense(crs);
}

/// Azimuth (rad from north) of the horizontal part of a NED vector.
double azimuth_rad(const Eigen::Vector3d& x) {
  return std::atan2(x.y(), x.x());
}

/// Knot k's wind held at `wind_NE_mps`: its two parameters start there and are not fitted.
void hold_knot(std::size_t k, const Eigen::Vector2d& wind_NE_mps, std::vector<double>& start,
               std::vector<int>& wind_held) {
  start[Layout::kWind + 2 * k] = wind_NE_mps.x();
  start[Layout::kWind + 2 * k + 1] = wind_NE_mps.y();
  wind_held.push_back(static_cast<int>(Layout::kWind + 2 * k));
  wind_held.push_back(static_cast<int>(Layout::kWind + 2 * k + 1));
}

/// Where the climb or the canopy determines a knot's neighbour but not the knot, the
/// freefall alone does not determine its wind either (the glide ambiguity: it may be a
/// glide as large as itself), and a free knot next to held ones lets the fit trade that
/// knot's wind against its drag band for the point mass's misfit (in the 6-DOF round trip
/// a knot above the climb's top determined band went to a 94 m/s wind and a negative drag
/// band, the least-squares optimum). So it is held too, at the neighbour's wind (the
/// lower neighbour's when both are measured), its u the wind's change over one knot
/// spacing: the neighbour's covariance plus, on each component, the square of the change
/// measured across the next spacing beyond the neighbour (w_j - w_jj, and the covariance
/// of that difference: the wind changes by as much again), or, where no second measured
/// knot gives the change, the glide ambiguity's |w|^2 (the u a fitted glide-ambiguous
/// knot states; the knots are at most 500 m apart); propagated into the jumper's
/// parameters like the others. Knots farther from a measured one stay fitted. Returns
/// which knots were so held; `start` and `wind_held` gain them.
std::vector<bool> hold_next_to_circling(std::vector<std::optional<WindEstimate>>& known,
                                        const FitOptions& options, std::vector<double>& start,
                                        std::vector<int>& wind_held) {
  std::vector<bool> out(known.size(), false);
  const std::vector<std::optional<WindEstimate>> measured = known;
  if (!options.glide_ambiguity ||
      std::none_of(measured.begin(), measured.end(), [](const auto& k) { return k.has_value(); })) {
    return out;
  }
  for (std::size_t k = 0; k < known.size(); ++k) {
    if (measured[k]) {
      continue;
    }
    const bool below = k > 0 && measured[k - 1].has_value();
    if (!below && !(k + 1 < measured.size() && measured[k + 1])) {
      continue;
    }
    const std::size_t j = below ? k - 1 : k + 1;
    const std::size_t jj = below ? j - 1 : j + 1;  // j - 1 wraps for j = 0
    Eigen::Matrix2d allowance =
        measured[j]->wind_NE_mps.squaredNorm() * Eigen::Matrix2d::Identity();
    if (jj < measured.size() && measured[jj]) {
      const Eigen::Vector2d change = measured[j]->wind_NE_mps - measured[jj]->wind_NE_mps;
      allowance = Eigen::Matrix2d(change.cwiseAbs2().asDiagonal()) + measured[j]->cov_NE_mps2 +
                  measured[jj]->cov_NE_mps2;
    }
    known[k] = WindEstimate{measured[j]->wind_NE_mps, measured[j]->cov_NE_mps2 + allowance};
    out[k] = true;
    hold_knot(k, known[k]->wind_NE_mps, start, wind_held);
  }
  std::sort(wind_held.begin(), wind_held.end());
  return out;
}

/// The usable samples of [t_start_s, t_end_s] with a density, their weights and, when
/// given, their lift reference directions; `without_reference` counts the samples that
/// have none.
Window fit_window(const Track& track, const std::vector<double>& rho_kgm3, double t_start_s,
                  double t_end_s, const FitOptions& options,
                  const std::vector<Eigen::Vector3d>& lift_reference_W,
                  std::size_t& without_reference) {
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
    if (!lift_reference_W.empty()) {
      const Eigen::Vector3d ref =
          i < lift_reference_W.size() ? lift_reference_W[i] : Eigen::Vector3d::Zero();
      without_reference += ref.allFinite() && ref.norm() > 0.0 ? 0 : 1;
      w.r.push_back(ref);
    }
  }
  return w;
}

/// The parameters' start (layout order).
std::vector<double> starting_point(const Window& w, const Layout& layout) {
  const std::size_t n = w.t.size();
  std::vector<double> start(layout.size(), 0.0);
  // Start: terminal-speed drag (g = 1/2 rho v_D^2 CdS/m at the fastest sample), no lift,
  // no wind, v0 measured.
  std::size_t fast = 0;
  for (std::size_t j = 1; j < n; ++j) {
    fast = w.v[j].z() > w.v[fast].z() ? j : fast;
  }
  const double vd = std::max(w.v[fast].z(), 10.0);
  for (std::size_t k = 0; k < layout.drag_knots; ++k) {
    start[layout.drag() + k] = 2.0 * w.g[fast] / (w.rho[fast] * vd * vd);
  }
  for (int c = 0; c < 3; ++c) {
    start[Layout::kV0 + static_cast<std::size_t>(c)] = w.v[0][c];
  }
  return start;
}

/// The lift from the attitude (fit.hpp): the same problem with e_L toward the unit's
/// reference direction, turned by a fitted heading offset. The offset is started at
/// four quarter turns from the vertical-plane fit's lift; the converged, full-rank solve
/// of least cost with ClS/m >= 0 is kept (the parameters and the covariance both at that
/// optimum), and when none is, the vertical-plane fit stands, with the reason.
/// `best` and `used` become the attitude fit's when it is kept; `r` receives the lift's
/// direction, its statement and the iterations.
void fit_lift_from_attitude(const Window& w, const Layout& layout,
                            const std::vector<int>& wind_held, const FitOptions& options,
                            std::size_t without_reference, FitResult& r, Attempt& best,
                            Layout& used) {
  const std::size_t n = w.t.size();
  if (without_reference > 0) {
    r.lift_direction_statement = fmt::format(
        "no attitude at {} of the window's {} samples: lift in the vertical plane of the "
        "airspeed",
        without_reference, n);
  } else if (!r.lift_identified) {
    r.lift_direction_statement = "the lift is not identified in the vertical plane (" +
                                 r.lift_held_reason +
                                 "): its direction is not fitted from the attitude";
  } else {
    Layout hl = layout;
    hl.heading = true;
    const OutputError heading_model{&w, hl};
    // The offset that points the reference along the fitted glide at mid-window.
    const std::size_t mid = n / 2;
    Eigen::Vector3d v_a = w.v[mid];
    const Eigen::Vector2d wind_mid = [&] {
      WindKnots k;
      k.altitude_m = w.knots;
      for (std::size_t i = 0; i < layout.knots; ++i) {
        k.wind_NE_mps.emplace_back(best.p[Layout::kWind + 2 * i],
                                   best.p[Layout::kWind + 2 * i + 1]);
      }
      return k.at(w.h[mid]);
    }();
    v_a.x() -= wind_mid.x();
    v_a.y() -= wind_mid.y();
    const double delta0 = azimuth_rad(v_a) - azimuth_rad(w.r[mid]);
    Attempt chosen;
    std::string failures;
    int iterations = 0;
    for (int quarter = 0; quarter < 4; ++quarter) {
      std::vector<double> s = best.p;
      s.push_back(delta0 + quarter * kPi / 2.0);
      s[Layout::kLift] = std::abs(best.p[Layout::kLift]);
      Attempt a = solve(heading_model, n, s, wind_held, options, "the lift from the attitude");
      iterations += a.iterations;
      if (a.ok && a.p[Layout::kLift] < 0.0) {
        // A lift away from the reference: (-ClS, delta + pi) is a different lift unless
        // r is horizontal (R_z turns only its horizontal part), so the solve is started
        // again there and its own optimum taken; a lift that stays negative is refused.
        std::vector<double> flipped = a.p;
        flipped[Layout::kLift] = -a.p[Layout::kLift];
        flipped[hl.offset()] += kPi;
        a = solve(heading_model, n, flipped, wind_held, options, "the lift from the attitude");
        iterations += a.iterations;
        if (a.ok && a.p[Layout::kLift] < 0.0) {
          a.ok = false;
          a.failure = "negative_lift: the lift converged away from the unit's reference direction";
        }
      }
      if (a.ok && (!chosen.ok || a.cost < chosen.cost)) {
        chosen = a;
      } else if (!a.ok && failures.empty()) {
        failures = a.failure;
      }
    }
    r.iterations += iterations;
    if (chosen.ok) {
      best = chosen;
      used = hl;
      best.p[hl.offset()] = std::remainder(best.p[hl.offset()], 2.0 * kPi);
      r.lift_direction = "attitude";
      r.lift_direction_statement =
          "lift toward the unit's reference direction turned by its attitude, heading offset "
          "fitted";
    } else {
      r.lift_direction_statement =
          "the fit with the lift from the attitude failed from every start (" + failures +
          "): lift in the vertical plane of the airspeed";
    }
  }
}

/// The covariance of the fitted parameters: the sandwich estimator over the free
/// parameters F (Morelli & Klein 1997; colored_residuals.hpp), the residuals' noise an
/// AR(1) found from them by the method of moments (ar1_noise_of_residuals), then the held wind
/// knots H: the estimate moves with them by S = -(J_F^T J_F)^-1 J_F^T J_H (the linearised
/// solution's sensitivity), so C_FF += S C_H S^T, C_FH = S C_H.
struct FitCovariance {
  Eigen::MatrixXd cov;          ///< of every parameter of the layout flown
  Eigen::MatrixXd CF;           ///< the sandwich over F alone
  Eigen::MatrixXd MinvF;        ///< (J_F^T J_F)^-1, the white-residual covariance of F
  std::vector<Eigen::Index> F;  ///< the free parameters
  detail::Ar1Noise noise;       ///< the residuals' noise the sandwich assumes
};

FitCovariance fit_covariance(const OutputError& final_model, std::size_t n,
                             const std::vector<double>& p, const Attempt& best,
                             const std::vector<int>& wind_held,
                             const std::vector<std::optional<WindEstimate>>& known,
                             const Eigen::Map<const Eigen::VectorXd>& rv) {
  FitCovariance out;
  const auto npu = static_cast<Eigen::Index>(final_model.layout.size());
  const Eigen::MatrixXd J = full_jacobian(final_model, n, p);
  std::vector<Eigen::Index>& F = out.F;
  std::vector<Eigen::Index> H;
  for (Eigen::Index c = 0; c < npu; ++c) {
    const bool held = std::find(best.held.begin(), best.held.end(), c) != best.held.end();
    const bool wind = std::find(wind_held.begin(), wind_held.end(), c) != wind_held.end();
    if (!held) {
      F.push_back(c);
    } else if (wind) {
      H.push_back(c);
    }
  }
  const auto fi = static_cast<Eigen::Index>(F.size());
  const auto hi = static_cast<Eigen::Index>(H.size());
  out.MinvF.resize(fi, fi);
  Eigen::MatrixXd& MinvF = out.MinvF;
  Eigen::MatrixXd JF(J.rows(), fi), JH(J.rows(), hi), CH = Eigen::MatrixXd::Zero(hi, hi);
  for (Eigen::Index a = 0; a < fi; ++a) {
    JF.col(a) = J.col(F[a]);
    for (Eigen::Index b = 0; b < fi; ++b) {
      MinvF(a, b) = best.cov(F[a], F[b]);
    }
  }
  for (Eigen::Index a = 0; a < hi; ++a) {
    JH.col(a) = J.col(H[a]);
  }
  for (Eigen::Index k = 0; k < hi / 2; ++k) {
    const std::size_t knot =
        static_cast<std::size_t>(H[2 * k] - static_cast<Eigen::Index>(Layout::kWind)) / 2;
    CH.block<2, 2>(2 * k, 2 * k) = known[knot]->cov_NE_mps2;
  }
  out.noise = detail::ar1_noise_of_residuals(JF, rv, 3, MinvF);
  out.CF = detail::ar1_sandwich_covariance(JF, 3, out.noise, MinvF);
  const Eigen::MatrixXd& CF = out.CF;
  const Eigen::MatrixXd S = -MinvF * JF.transpose() * JH;
  out.cov = Eigen::MatrixXd::Zero(npu, npu);
  Eigen::MatrixXd& cov = out.cov;
  {
    const Eigen::MatrixXd CFF = CF + S * CH * S.transpose();
    const Eigen::MatrixXd CFH = S * CH;
    for (Eigen::Index a = 0; a < fi; ++a) {
      for (Eigen::Index b = 0; b < fi; ++b) {
        cov(F[a], F[b]) = CFF(a, b);
      }
      for (Eigen::Index b = 0; b < hi; ++b) {
        cov(F[a], H[b]) = CFH(a, b);
        cov(H[b], F[a]) = CFH(a, b);
      }
    }
    for (Eigen::Index a = 0; a < hi; ++a) {
      for (Eigen::Index b = 0; b < hi; ++b) {
        cov(H[a], H[b]) = CH(a, b);
      }
    }
  }
  return out;
}

/// The wind knots' values, u and source into r: "circling" where held at the climb's or
/// the canopy's wind; with `glide_ambiguity` (the lift in the vertical plane) a fitted
/// knot's u holds the glide it may be.
void wind_knots_of_fit(const std::vector<double>& knots, const std::vector<double>& p,
                       const std::vector<std::optional<WindEstimate>>& known,
                       const std::vector<bool>& nearest, bool glide_ambiguity,
                       const Eigen::MatrixXd& cov, FitResult& r) {
  const auto var = [&](std::size_t i) {
    return cov(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i));
  };
  r.wind.altitude_m = knots;
  for (std::size_t k = 0; k < knots.size(); ++k) {
    const std::size_t i = Layout::kWind + 2 * k;
    r.wind.wind_NE_mps.emplace_back(p[i], p[i + 1]);
    Eigen::Vector2d u(std::sqrt(var(i)), std::sqrt(var(i + 1)));
    if (nearest[k]) {
      r.wind_source.emplace_back("circling_neighbour");
    } else if (known[k]) {
      r.wind_source.emplace_back("circling");
    } else if (glide_ambiguity) {
      // The glide ambiguity: with the lift in the vertical plane a glide whose heading
      // turns and a wind are the same data (v_ground = glide(t) + w(h)), so the fitted
      // knot may be a glide of the jumper as large as itself: its u holds |w| on each
      // component (the wind is known only to lie within a circle of that radius).
      const double amb = std::hypot(p[i], p[i + 1]);
      u = (u.array().square() + amb * amb).sqrt();
      r.wind_source.emplace_back("freefall_glide_ambiguous");
    } else {
      r.wind_source.emplace_back("freefall");
    }
    r.u_wind_NE_mps.push_back(u);
  }
}

/// g with g . p the drag area's mean over the window's samples: per band (knots), so its
/// u is sqrt(g^T C g).
Eigen::VectorXd mean_drag_gradient(const Window& w, const Layout& layout, Eigen::Index npu) {
  const std::size_t n = w.t.size();
  Eigen::VectorXd g = Eigen::VectorXd::Zero(npu);
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t k = 0; k < layout.drag_knots; ++k) {
      std::vector<double> unit(layout.drag_knots, 0.0);
      unit[k] = 1.0;
      g[static_cast<Eigen::Index>(layout.drag() + k)] +=
          at_knots(unit.data(), 1, w.knots, layout.drag_knots, w.h[j]) / static_cast<double>(n);
    }
  }
  return g;
}

/// The residual check's one-line statement of the fit's covariance.
std::string residual_statement(const FitResult& r, double ar1, std::size_t held_knots,
                               std::size_t knots) {
  return fmt::format(
      "chi2/dof = {}, lag-1 autocorrelation of the residuals {}, integrated autocorrelation "
      "time {} samples: sandwich covariance (Morelli & Klein 1997) with the noise an AR(1) "
      "of lag-1 coefficient {} at every lag (by the method of moments), the drag area's "
      "variance {} times the white-residual value{}{}{}",
      format_double(r.chi2_per_dof, 4), format_double(r.lag1_autocorrelation, 3),
      format_double(r.autocorrelation_time, 3), format_double(ar1, 3),
      format_double(r.covariance_scale, 3),
      r.chi2_per_dof > 4.0 ? "; the point-mass model does not explain the velocities to their "
                             "stated accuracy (a jumper changing position?)"
                           : "",
      held_knots == 0 ? ""
                      : fmt::format("; {} of the {} wind knots held at the climb's or canopy's "
                                    "wind, their covariance propagated",
                                    held_knots, knots),
      r.lift_identified ? ""
                        : "; lift area held at 0: the drag area and its u are conditional on no "
                          "lift");
}

}  // namespace

FitResult fit_flight(const Track& track, const std::vector<double>& rho_kgm3, double t_start_s,
                     double t_end_s, const FitOptions& options,
                     const std::vector<Eigen::Vector3d>& lift_reference_W) {
  FitResult r;
  r.t_start_s = t_start_s;
  r.t_end_s = t_end_s;
  std::size_t without_reference = 0;
  Window w =
      fit_window(track, rho_kgm3, t_start_s, t_end_s, options, lift_reference_W, without_reference);
  const std::size_t n = w.t.size();
  r.samples = static_cast<int>(n);
  const double h_lo = n > 0 ? *std::min_element(w.h.begin(), w.h.end()) : 0.0;
  const double h_hi = n > 0 ? *std::max_element(w.h.begin(), w.h.end()) : 0.0;
  w.knots = detail::even_knots(h_lo, h_hi, options.wind_knot_spacing_m);
  Layout layout;
  layout.knots = w.knots.size();
  layout.drag_knots = options.drag_per_band ? layout.knots : 1;
  const auto np = static_cast<int>(layout.size());
  if (n < layout.size() || !(h_hi > h_lo)) {
    r.message = fmt::format("{} usable samples in [{}, {}] s: too few for the {} parameters", n,
                            format_double(t_start_s, 4), format_double(t_end_s, 4), np);
    return r;
  }
  std::vector<double> start = starting_point(w, layout);
  // Knots where the wind is known from the climb or the canopy: held at it, its covariance
  // propagated below (the freefall then identifies the jumper, not the wind).
  std::vector<int> wind_held;
  std::vector<std::optional<WindEstimate>> known(layout.knots);
  for (std::size_t k = 0; k < layout.knots; ++k) {
    known[k] = options.known_wind ? options.known_wind(w.knots[k]) : std::nullopt;
    if (known[k]) {
      hold_knot(k, known[k]->wind_NE_mps, start, wind_held);
    }
  }
  const std::vector<bool> nearest = hold_next_to_circling(known, options, start, wind_held);
  std::vector<int> lift_and_wind_held = wind_held;
  lift_and_wind_held.insert(lift_and_wind_held.begin(), static_cast<int>(Layout::kLift));
  const OutputError model{&w, layout};
  // First with the lift area free; when lift is not identifiable (an airspeed close to
  // vertical leaves e_L, and so ClS, without effect) or the fit does not settle (Ceres
  // stopped at the iteration limit or failed), again with ClS/m held at 0. Both are
  // reported: lift_held_reason, and iteration_limit_reached when an attempt stopped at
  // max_iterations (a fit that had not finished, not a lift shown to be absent).
  Attempt best = solve(model, n, start, wind_held, options, "the lift area free");
  r.iterations = best.iterations;
  r.iteration_limit_reached = best.iteration_limit;
  if (!best.ok) {
    r.lift_held_reason = best.failure;
    best = solve(model, n, start, lift_and_wind_held, options, "the lift area held at 0");
    r.iterations += best.iterations;
    r.iteration_limit_reached = r.iteration_limit_reached || best.iteration_limit;
    if (!best.ok) {
      r.message = r.lift_held_reason == best.failure
                      ? best.failure
                      : fmt::format("{}; then {}", r.lift_held_reason, best.failure);
      return r;
    }
  }
  r.lift_identified = r.lift_held_reason.empty();
  Layout used = layout;
  if (!lift_reference_W.empty()) {
    fit_lift_from_attitude(w, layout, wind_held, options, without_reference, r, best, used);
  }
  const std::vector<double>& p = best.p;
  const OutputError final_model{&w, used};
  // Residual check at the optimum: chi2 and the residuals' autocorrelation.
  std::vector<double> res(3 * n);
  const double* pp = p.data();
  final_model(&pp, res.data());
  const double chi2 = std::inner_product(res.begin(), res.end(), res.begin(), 0.0);
  const double dof =
      static_cast<double>(3 * n) - static_cast<double>(used.size()) + (r.lift_identified ? 0 : 1);
  r.chi2_per_dof = chi2 / dof;
  const Eigen::Map<const Eigen::VectorXd> rv(res.data(), static_cast<Eigen::Index>(res.size()));
  r.lag1_autocorrelation = detail::pooled_autocorrelation(rv, 3, 1);
  Eigen::Index lag = 0;
  r.autocorrelation_time = detail::geyer_autocorrelation_time(rv, 3, &lag);
  r.covariance_max_lag = static_cast<int>(lag);
  // Covariance: the sandwich estimator with the held knots' propagated (fit_covariance).
  const auto npu = static_cast<Eigen::Index>(used.size());
  const FitCovariance fc = fit_covariance(final_model, n, p, best, wind_held, known, rv);
  const Eigen::MatrixXd& cov = fc.cov;
  const auto var = [&](std::size_t i) {
    return cov(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i));
  };
  r.lift_area_per_kg_m2pkg = p[Layout::kLift];
  r.u_lift_area_per_kg_m2pkg = std::sqrt(std::max(0.0, var(Layout::kLift)));
  if (used.heading) {
    r.heading_offset_rad = p[used.offset()];
    r.u_heading_offset_rad = std::sqrt(std::max(0.0, var(used.offset())));
  }
  r.v0_W_mps = Eigen::Vector3d(p[Layout::kV0], p[Layout::kV0 + 1], p[Layout::kV0 + 2]);
  wind_knots_of_fit(w.knots, p, known, nearest, used.heading ? false : options.glide_ambiguity, cov,
                    r);
  // Drag: per band (knots) and its mean over the window's samples, u from g^T C g.
  const Eigen::VectorXd g = mean_drag_gradient(w, layout, npu);
  const Eigen::Map<const Eigen::VectorXd> pv(p.data(), npu);
  r.drag_area_per_kg_m2pkg = g.dot(pv);
  r.u_drag_area_per_kg_m2pkg = std::sqrt(g.dot(cov * g));
  {
    const auto fi = static_cast<Eigen::Index>(fc.F.size());
    Eigen::VectorXd gF(fi);
    for (Eigen::Index a = 0; a < fi; ++a) {
      gF[a] = g[fc.F[a]];
    }
    const double white = gF.dot(fc.MinvF * gF);
    r.covariance_scale = white > 0.0 ? gF.dot(fc.CF * gF) / white : 1.0;
  }
  r.residual_statement = residual_statement(r, fc.noise.a, wind_held.size() / 2, layout.knots);
  r.cov_drag_lift_per_kg2 = g.dot(cov.col(static_cast<Eigen::Index>(Layout::kLift)));
  for (std::size_t k = 0; k < layout.drag_knots; ++k) {
    r.drag_band_per_kg_m2pkg.push_back(p[layout.drag() + k]);
    r.u_drag_band_per_kg_m2pkg.push_back(std::sqrt(var(layout.drag() + k)));
  }
  r.ok = true;
  r.message = "converged";
  return r;
}

}  // namespace sitfly::jumplog
