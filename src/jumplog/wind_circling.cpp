// The circling method's wind per altitude band over the climb and the canopy
// (wind_circling.hpp).
#include "jumplog/wind_circling.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "common/number_format.hpp"
#include "common/units.hpp"
#include "jumplog/altitude_grid.hpp"
#include "jumplog/colored_residuals.hpp"
#include "jumplog/median.hpp"

namespace sitfly::jumplog {
namespace {

constexpr int kMaxGaussNewton = 200;

/// Span of the directions of v_i - c: 360 deg less the largest gap between them.
double arc_deg(const std::vector<Eigen::Vector2d>& v, const Eigen::Vector2d& c) {
  std::vector<double> a;
  a.reserve(v.size());
  for (const auto& x : v) {
    a.push_back(std::atan2(x.y() - c.y(), x.x() - c.x()));
  }
  std::sort(a.begin(), a.end());
  double gap = a.front() + 2.0 * kPi - a.back();
  for (std::size_t i = 1; i < a.size(); ++i) {
    gap = std::max(gap, a[i] - a[i - 1]);
  }
  return rad_to_deg(2.0 * kPi - gap);
}

}  // namespace

std::string_view name(CirclingFlight flight) {
  return flight == CirclingFlight::kClimb ? "climb" : "canopy";
}

namespace {

/// One circle fit over every sample given; `residuals` receives e at the optimum when the
/// fit converged.
CirclingBand fit_band_once(const std::vector<Eigen::Vector2d>& v, const std::vector<double>& rho,
                           const std::vector<double>& h, CirclingFlight flight,
                           const CirclingOptions& o, Eigen::VectorXd* residuals) {
  CirclingBand b;
  const auto n = static_cast<Eigen::Index>(v.size());
  b.samples = static_cast<int>(n);
  if (b.samples < o.min_samples) {
    b.statement = fmt::format("{} samples, fewer than {}: not determined", n, o.min_samples);
    return b;
  }
  double rho_ref = 0.0, h_ref = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    rho_ref += rho[static_cast<std::size_t>(i)] / static_cast<double>(n);
    h_ref += h[static_cast<std::size_t>(i)] / static_cast<double>(n);
  }
  b.altitude_m = h_ref;
  // Kasa's algebraic fit: |v|^2 = 2 c.v + (R^2 - |c|^2), linear in (c, R^2 - |c|^2).
  Eigen::MatrixXd A(n, 3);
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& x = v[static_cast<std::size_t>(i)];
    A.row(i) << 2.0 * x.x(), 2.0 * x.y(), 1.0;
    y[i] = x.squaredNorm();
  }
  const Eigen::Vector3d k = A.colPivHouseholderQr().solve(y);
  // Parameters: the wind at the band's mean altitude c, its change per metre of altitude
  // g (the wind changes across the band; a circle through a sheared wind is a spiral),
  // and V_e. Gauss-Newton on e_i = |v_i - c - g (h_i - h_ref)| - V_e s_i, s_i =
  // sqrt(rho_ref / rho_i).
  Eigen::Matrix<double, 5, 1> p;
  p << k.x(), k.y(), 0.0, 0.0, std::sqrt(std::max(0.0, k.z() + k.x() * k.x() + k.y() * k.y()));
  Eigen::MatrixXd J(n, 5);
  Eigen::VectorXd e(n);
  const auto evaluate = [&](const Eigen::Matrix<double, 5, 1>& q) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      const double dh = h[ui] - h_ref;
      const Eigen::Vector2d d = v[ui] - q.head<2>() - dh * q.segment<2>(2);
      const double r = std::max(d.norm(), 1e-9);
      const double s = std::sqrt(rho_ref / rho[ui]);
      e[i] = r - q[4] * s;
      J.row(i) << -d.x() / r, -d.y() / r, -dh * d.x() / r, -dh * d.y() / r, -s;
    }
  };
  // Gauss-Newton with step halving (the sum of squares never rises; Dennis & Schnabel,
  // Numerical Methods for Unconstrained Optimization, 1983, sec. 6.3).
  bool converged = false;
  for (int it = 0; it < kMaxGaussNewton && !converged; ++it) {
    evaluate(p);
    const double sse = e.squaredNorm();
    Eigen::Matrix<double, 5, 1> step = J.colPivHouseholderQr().solve(-e);
    double trial = sse;
    for (int half = 0; half < 40; ++half) {
      evaluate(p + step);
      trial = e.squaredNorm();
      if (trial <= sse) {
        break;
      }
      step *= 0.5;
    }
    if (!(trial <= sse)) {  // no step lowers the sum of squares: at its minimum
      converged = true;
      break;
    }
    p += step;
    converged = sse - trial <= 1e-10 * (1.0 + sse) || step.norm() < 1e-9 * (1.0 + p.norm());
  }
  evaluate(p);
  b.wind_NE_mps = p.head<2>();
  b.airspeed_mps = p[4];
  b.arc_deg = arc_deg(v, b.wind_NE_mps);
  b.rms_residual_mps = std::sqrt(e.squaredNorm() / static_cast<double>(n));
  const Eigen::MatrixXd JtJ = J.transpose() * J;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(JtJ);
  if (!converged || !p.allFinite() || !lu.isInvertible()) {
    b.statement = "the circle fit did not converge: not determined";
    return b;
  }
  b.autocorrelation_time = detail::geyer_autocorrelation_time(e, 1);
  if (residuals != nullptr) {
    *residuals = e;
  }
  const Eigen::MatrixXd Minv = lu.inverse();
  const Eigen::MatrixXd C =
      detail::ar1_sandwich_covariance(J, 1, detail::ar1_noise_of_residuals(J, e, 1, Minv), Minv);
  b.cov_wind_NE_mps2 = C.topLeftCorner<2, 2>();
  b.u_airspeed_mps = std::sqrt(C(4, 4));
  if (b.arc_deg < o.min_arc_deg) {
    b.statement = fmt::format(
        "the heading turned through {} deg about the fitted centre, less than {}: the centre "
        "is not fixed (not determined)",
        format_double(b.arc_deg, 3), format_double(o.min_arc_deg, 3));
    return b;
  }
  const bool climb = flight == CirclingFlight::kClimb;
  const double v_lo = climb ? o.min_climb_airspeed_mps : o.min_canopy_airspeed_mps;
  const double v_hi = climb ? o.max_climb_airspeed_mps : o.max_canopy_airspeed_mps;
  if (b.airspeed_mps < v_lo || b.airspeed_mps > v_hi) {
    b.statement =
        fmt::format("the fitted airspeed {} m/s is outside a {}'s [{}, {}] m/s: not determined",
                    format_double(b.airspeed_mps, 3), climb ? "climbing aircraft" : "canopy",
                    format_double(v_lo, 3), format_double(v_hi, 3));
    return b;
  }
  if (b.rms_residual_mps > o.max_relative_rms * b.airspeed_mps) {
    b.statement = fmt::format(
        "the residuals' rms {} m/s is more than {} of the airspeed {} m/s (an unsteady "
        "airspeed): not determined",
        format_double(b.rms_residual_mps, 3), format_double(o.max_relative_rms, 3),
        format_double(b.airspeed_mps, 3));
    return b;
  }
  b.determined = true;
  b.statement = fmt::format(
      "{} samples, heading through {} deg, airspeed {} m/s, rms residual {} m/s, "
      "autocorrelation time {} samples",
      n, format_double(b.arc_deg, 3), format_double(b.airspeed_mps, 3),
      format_double(b.rms_residual_mps, 2), format_double(b.autocorrelation_time, 3));
  return b;
}

}  // namespace

CirclingBand fit_circle_band(const std::vector<Eigen::Vector2d>& v, const std::vector<double>& rho,
                             const std::vector<double>& h, CirclingFlight flight,
                             const CirclingOptions& o) {
  // Samples the circle cannot hold (the aircraft levelling off into the jump run, a
  // receiver's glitch) are left out: |e_i| beyond outlier_sigmas robust sigmas, sigma =
  // 1.4826 median |e| (the normal-consistent median absolute deviation; Hampel 1974,
  // JASA 69, 383-393) and beyond min_outlier_mps, then the circle is fitted again, until
  // none is left out. One such sample 25 m/s off the circle moves a partial arc's
  // centre by metres per second.
  std::vector<Eigen::Vector2d> kv = v;
  std::vector<double> kr = rho, kh = h;
  Eigen::VectorXd e;
  CirclingBand b = fit_band_once(kv, kr, kh, flight, o, &e);
  int left_out = 0;
  while (e.size() > 0 && static_cast<std::size_t>(e.size()) == kv.size()) {
    std::vector<double> a(e.data(), e.data() + e.size());
    for (double& x : a) {
      x = std::abs(x);
    }
    const double limit = std::max(o.outlier_sigmas * 1.4826 * detail::median(a), o.min_outlier_mps);
    std::vector<Eigen::Vector2d> nv;
    std::vector<double> nr, nh;
    for (std::size_t i = 0; i < kv.size(); ++i) {
      if (std::abs(e[static_cast<Eigen::Index>(i)]) <= limit) {
        nv.push_back(kv[i]);
        nr.push_back(kr[i]);
        nh.push_back(kh[i]);
      }
    }
    if (nv.size() == kv.size()) {
      break;
    }
    left_out += static_cast<int>(kv.size() - nv.size());
    kv = std::move(nv);
    kr = std::move(nr);
    kh = std::move(nh);
    e.resize(0);
    b = fit_band_once(kv, kr, kh, flight, o, &e);
  }
  b.outliers = left_out;
  if (left_out > 0) {
    b.statement += fmt::format(
        "; {} of the band's {} samples left out, more than {} robust sigma (and {} m/s) off "
        "the circle",
        left_out, v.size(), format_double(o.outlier_sigmas, 3),
        format_double(o.min_outlier_mps, 3));
  }
  return b;
}

CirclingProfile circling_wind(const Track& track, const std::vector<double>& rho, const Events& e,
                              CirclingFlight flight, const CirclingOptions& o) {
  CirclingProfile prof;
  prof.flight = flight;
  const auto& s = track.samples;
  std::vector<std::size_t> idx;
  if (!e.jump) {
    prof.statement = "no jump in the log";
    return prof;
  }
  if (flight == CirclingFlight::kClimb) {
    // From the first sample moving as an aircraft to the exit.
    bool moving = false;
    for (std::size_t i = 0; i < s.size() && s[i].t_s < e.exit.t_s; ++i) {
      if (!s[i].usable() || !std::isfinite(rho[i])) {
        continue;
      }
      const double gs = std::hypot(s[i].v_W_mps.x(), s[i].v_W_mps.y());
      moving = moving || gs > o.min_aircraft_ground_speed_mps;
      if (moving && -s[i].v_W_mps.z() > o.min_climb_rate_mps) {
        idx.push_back(i);
      }
    }
  } else {
    const double t0 = e.deployment.t_s + o.canopy_settle_s;
    const double t1 =
        e.landing ? e.landing->t_s - o.before_landing_s : std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s[i].usable() && std::isfinite(rho[i]) && s[i].t_s >= t0 && s[i].t_s <= t1 &&
          s[i].v_W_mps.z() > o.min_descent_mps) {
        idx.push_back(i);
      }
    }
  }
  prof.samples = static_cast<int>(idx.size());
  if (idx.size() < static_cast<std::size_t>(o.min_samples)) {
    prof.statement = fmt::format("{} {} samples in the log, fewer than {}: no {} wind", idx.size(),
                                 name(flight), o.min_samples, name(flight));
    return prof;
  }
  prof.available = true;
  prof.t_start_s = s[idx.front()].t_s;
  prof.t_end_s = s[idx.back()].t_s;
  double h_lo = s[idx.front()].hmsl_m, h_hi = h_lo;
  for (const std::size_t i : idx) {
    h_lo = std::min(h_lo, s[i].hmsl_m);
    h_hi = std::max(h_hi, s[i].hmsl_m);
  }
  const int bands = detail::interval_count(h_lo, h_hi, o.band_m);
  int determined = 0;
  for (int k = 0; k < bands; ++k) {
    const double lo = h_lo + k * o.band_m;
    const double hi = k + 1 == bands ? h_hi : lo + o.band_m;
    std::vector<Eigen::Vector2d> v;
    std::vector<double> r, hs;
    for (const std::size_t i : idx) {
      if (s[i].hmsl_m >= lo && (s[i].hmsl_m < hi || (k + 1 == bands && s[i].hmsl_m <= hi))) {
        v.emplace_back(s[i].v_W_mps.x(), s[i].v_W_mps.y());
        r.push_back(rho[i]);
        hs.push_back(s[i].hmsl_m);
      }
    }
    CirclingBand b = fit_circle_band(v, r, hs, flight, o);
    b.altitude_lo_m = lo;
    b.altitude_hi_m = hi;
    b.altitude_m = v.empty() ? 0.5 * (lo + hi) : b.altitude_m;
    determined += b.determined ? 1 : 0;
    prof.bands.push_back(b);
  }
  prof.statement = fmt::format(
      "{} samples over [{}, {}] m in {} bands of {} m: the wind determined in {} (heading "
      "turned through at least {} deg)",
      idx.size(), format_double(h_lo, 5), format_double(h_hi, 5), bands, format_double(o.band_m, 4),
      determined, format_double(o.min_arc_deg, 3));
  return prof;
}

std::optional<WindEstimate> CirclingProfile::at(double h) const {
  // The determined band holding h, and its neighbour toward h's side of its centre.
  for (std::size_t k = 0; k < bands.size(); ++k) {
    const CirclingBand& b = bands[k];
    if (!b.determined || h < b.altitude_lo_m || h > b.altitude_hi_m) {
      continue;
    }
    const std::size_t j = h >= b.altitude_m ? k + 1 : k - 1;  // k - 1 wraps for k = 0
    if (j >= bands.size() || !bands[j].determined) {
      return WindEstimate{b.wind_NE_mps, b.cov_wind_NE_mps2};
    }
    const CirclingBand& c = bands[j];
    const double f = (h - b.altitude_m) / (c.altitude_m - b.altitude_m);
    return WindEstimate{(1.0 - f) * b.wind_NE_mps + f * c.wind_NE_mps,
                        (1.0 - f) * (1.0 - f) * b.cov_wind_NE_mps2 + f * f * c.cov_wind_NE_mps2};
  }
  return std::nullopt;
}

std::optional<WindEstimate> combined_wind(const std::vector<CirclingProfile>& profiles, double h) {
  Eigen::Matrix2d info = Eigen::Matrix2d::Zero();
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  bool any = false;
  for (const auto& p : profiles) {
    const auto w = p.at(h);
    if (!w) {
      continue;
    }
    const Eigen::Matrix2d inv = w->cov_NE_mps2.inverse();
    info += inv;
    sum += inv * w->wind_NE_mps;
    any = true;
  }
  if (!any) {
    return std::nullopt;
  }
  const Eigen::Matrix2d cov = info.inverse();
  return WindEstimate{cov * sum, cov};
}

WindKnots circling_knots(const std::vector<CirclingProfile>& profiles, double h_lo, double h_hi) {
  WindKnots k;
  for (const double h : detail::even_knots(h_lo, h_hi, 100.0)) {
    if (const auto w = combined_wind(profiles, h)) {
      k.altitude_m.push_back(h);
      k.wind_NE_mps.push_back(w->wind_NE_mps);
    }
  }
  return k;
}

Json circling_json(const CirclingProfile& p) {
  Json bands = Json::array();
  for (const auto& b : p.bands) {
    const Eigen::Vector2d u = b.u_wind_NE_mps();
    bands.push_back(Json{{"altitude_lo_m", b.altitude_lo_m},
                         {"altitude_hi_m", b.altitude_hi_m},
                         {"altitude_m", b.altitude_m},
                         {"samples", b.samples},
                         {"outliers", b.outliers},
                         {"arc_deg", b.arc_deg},
                         {"determined", b.determined},
                         {"statement", b.statement},
                         {"north_mps", b.wind_NE_mps.x()},
                         {"east_mps", b.wind_NE_mps.y()},
                         {"u_north_mps", u.x()},
                         {"u_east_mps", u.y()},
                         {"cov_north_east_mps2", b.cov_wind_NE_mps2(0, 1)},
                         {"airspeed_mps", b.airspeed_mps},
                         {"u_airspeed_mps", b.u_airspeed_mps},
                         {"rms_residual_mps", b.rms_residual_mps},
                         {"autocorrelation_time", b.autocorrelation_time}});
  }
  return Json{{"flight", std::string(name(p.flight))},
              {"available", p.available},
              {"statement", p.statement},
              {"t_start_s", p.available ? Json(p.t_start_s) : Json(nullptr)},
              {"t_end_s", p.available ? Json(p.t_end_s) : Json(nullptr)},
              {"samples", p.samples},
              {"bands", bands}};
}

}  // namespace sitfly::jumplog
