#include "validation/quasi_steady.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "aero/full_scale.hpp"
#include "common/bisection.hpp"
#include "common/units.hpp"

namespace sitfly::validation {
namespace {

using aero::Coefficient;

/// Point-mass state in the vertical plane of the glide: x horizontal, h up.
struct PointMass {
  double x_m = 0.0, h_m = 0.0, vx_mps = 0.0, vh_mps = 0.0;
};

struct PointMassRates {
  double dx = 0.0, dh = 0.0, dvx = 0.0, dvh = 0.0;
};

}  // namespace

double pitching_moment_about_com(const aero::Model& model, const Eigen::Vector3d& p_BcmP_B_m,
                                 double stature_m, double alpha_rad) {
  const aero::CoefficientValues c = model.evaluate(alpha_rad);
  const double ca = std::cos(alpha_rad);
  const double sa = std::sin(alpha_rad);
  // Body-axis force coefficients from drag and lift (spec "Axes and signs", beta = 0).
  const double CX = -c.C[Coefficient::Cx] * ca + c.C[Coefficient::Cz] * sa;
  const double CZ = -c.C[Coefficient::Cx] * sa - c.C[Coefficient::Cz] * ca;
  // M_G = M_P + r x F, y component r_z F_x - r_x F_z (Etkin & Reid sec. 2.3).
  return c.C[Coefficient::Cm] + (p_BcmP_B_m.z() * CX - p_BcmP_B_m.x() * CZ) / stature_m;
}

double terminal_velocity_mps(double mass_kg, double area_m2, double C_R,
                             const atmosphere::Atmosphere& air, double altitude_m) {
  const double rho = air.at(altitude_m).density_kgm3;
  return std::sqrt(2.0 * mass_kg * atmosphere::gravity_mps2(altitude_m) / (rho * area_m2 * C_R));
}

namespace {

/// Every stable trim of cm_g (a sign change from + to -) in [lo, hi], scanned in steps of
/// `step` and each refined by bisection.
template <class F>
std::vector<double> stable_trims(const F& cm_g, double lo, double hi, double step) {
  std::vector<double> trims;
  double a0 = lo;
  double f0 = cm_g(a0);
  while (a0 < hi) {
    const double a1 = std::min(a0 + step, hi);
    const double f1 = cm_g(a1);
    if (f0 > 0.0 && f1 <= 0.0) {
      trims.push_back(bisect_sign_change(cm_g, a0, a1));
    }
    a0 = a1;
    f0 = f1;
  }
  return trims;
}

/// Step 4b of the header: the point mass of `flight` falling from rest at r's trim
/// coefficients through `air` (RK4), its speed at r's table altitudes, fall time and
/// drift into *r.
void point_mass_fall(const FlightCase& flight, const atmosphere::Atmosphere& air,
                     const QuasiSteadyOptions& options, QuasiSteadyResult* result) {
  QuasiSteadyResult& r = *result;
  const double m = flight.mass_kg;
  const double S = r.area_m2;
  const auto rates = [&](const PointMass& s) {
    const double V = std::hypot(s.vx_mps, s.vh_mps);
    PointMassRates d{s.vx_mps, s.vh_mps, 0.0, -atmosphere::gravity_mps2(s.h_m)};
    if (V > 1e-12) {
      const double qS = 0.5 * air.at(s.h_m).density_kgm3 * V * V * S;
      const double ux = s.vx_mps / V;
      const double uh = s.vh_mps / V;
      // Drag against the velocity, lift normal to it, (-uh, ux) (positive x when falling).
      d.dvx += qS * (-r.Cx * ux - r.Cz * uh) / m;
      d.dvh += qS * (-r.Cx * uh + r.Cz * ux) / m;
    }
    return d;
  };
  const auto add = [](const PointMass& s, const PointMassRates& d, double k) {
    return PointMass{s.x_m + k * d.dx, s.h_m + k * d.dh, s.vx_mps + k * d.dvx,
                     s.vh_mps + k * d.dvh};
  };
  const double dt = options.integration_step_s;
  PointMass s{0.0, flight.drop_altitude_m, 0.0, 0.0};
  double t = 0.0;
  const double t_max = 100.0 * r.fall_time_s + 1000.0;
  while (t < t_max) {
    const PointMassRates k1 = rates(s);
    const PointMassRates k2 = rates(add(s, k1, 0.5 * dt));
    const PointMassRates k3 = rates(add(s, k2, 0.5 * dt));
    const PointMassRates k4 = rates(add(s, k3, dt));
    PointMass next = s;
    next.x_m += dt / 6 * (k1.dx + 2 * k2.dx + 2 * k3.dx + k4.dx);
    next.h_m += dt / 6 * (k1.dh + 2 * k2.dh + 2 * k3.dh + k4.dh);
    next.vx_mps += dt / 6 * (k1.dvx + 2 * k2.dvx + 2 * k3.dvx + k4.dvx);
    next.vh_mps += dt / 6 * (k1.dvh + 2 * k2.dvh + 2 * k3.dvh + k4.dvh);
    for (auto& row : r.table) {
      if (s.h_m > row.altitude_m && next.h_m <= row.altitude_m) {
        const double f = (s.h_m - row.altitude_m) / (s.h_m - next.h_m);
        row.point_mass_speed_mps = std::hypot(s.vx_mps + f * (next.vx_mps - s.vx_mps),
                                              s.vh_mps + f * (next.vh_mps - s.vh_mps));
      }
    }
    if (next.h_m <= flight.ground_altitude_m) {
      const double f = (s.h_m - flight.ground_altitude_m) / (s.h_m - next.h_m);
      r.point_mass_fall_time_s = t + f * dt;
      r.point_mass_drift_m = std::abs(s.x_m + f * (next.x_m - s.x_m));
      break;
    }
    s = next;
    t += dt;
  }
}

}  // namespace

QuasiSteadyResult predict_quasi_steady(const aero::Model& model, const FlightCase& flight,
                                       const atmosphere::Atmosphere& air,
                                       const QuasiSteadyOptions& options) {
  QuasiSteadyResult r;
  if (!model.has(Coefficient::Cx) || !model.has(Coefficient::Cz) || !model.has(Coefficient::Cm)) {
    r.message = "the model lacks Cx, Cz or Cm: no quasi-steady prediction";
    return r;
  }
  const double L = flight.stature_m;
  const aero::FullScale full = aero::full_scale(model.reference, L);
  r.area_m2 = full.area_m2;
  r.p_RoMrc_B_m = full.p_RoMrc_B_m;
  const Eigen::Vector3d r_GP = r.p_RoMrc_B_m - flight.p_RoBcm_B_m;
  const auto cm_g = [&](double a) { return pitching_moment_about_com(model, r_GP, L, a); };

  // Step 2: every stable trim (Cm_G from + to -) in the identified range.
  const auto [lo, hi] = model.alpha_range_rad();
  const std::vector<double> trims =
      stable_trims(cm_g, lo, hi, deg_to_rad(options.trim_scan_step_deg));
  if (trims.empty()) {
    r.message = fmt::format("no stable trim about the centre of mass in [{:.4g}, {:.4g}] deg",
                            rad_to_deg(lo), rad_to_deg(hi));
    return r;
  }
  // The trim nearest the identification's (MRC) trim when there is one, else the first.
  const double target = model.trim.found ? model.trim.alpha_rad : trims.front();
  const auto best = std::min_element(trims.begin(), trims.end(), [&](double a, double b) {
    return std::abs(a - target) < std::abs(b - target);
  });
  r.trim_alpha_rad = *best;
  for (const double t : trims) {
    if (t != r.trim_alpha_rad) {
      r.other_trims_rad.push_back(t);
    }
  }
  const double da = 1e-4;
  r.dCm_dalpha_per_rad = (cm_g(r.trim_alpha_rad + da) - cm_g(r.trim_alpha_rad - da)) / (2 * da);

  // Step 3: resultant, glide angle, terminal velocity table.
  const aero::CoefficientValues c = model.evaluate(r.trim_alpha_rad);
  r.Cx = c.C[Coefficient::Cx];
  r.Cy = c.C[Coefficient::Cy];
  r.Cz = c.C[Coefficient::Cz];
  r.C_R = std::sqrt(r.Cx * r.Cx + r.Cy * r.Cy + r.Cz * r.Cz);
  if (!(r.Cx > 0.0)) {
    r.message = fmt::format("drag coefficient {:.4g} at trim is not positive", r.Cx);
    return r;
  }
  r.lift_to_drag = r.Cz / r.Cx;
  r.glide_angle_rad = std::atan2(r.Cz, r.Cx);
  const double cos_g = std::cos(r.glide_angle_rad);
  const double sin_g = std::sin(r.glide_angle_rad);
  const auto vt = [&](double h) {
    return terminal_velocity_mps(flight.mass_kg, r.area_m2, r.C_R, air, h);
  };
  for (const double h : options.table_altitudes_m) {
    if (h > flight.drop_altitude_m || h < flight.ground_altitude_m) {
      continue;
    }
    const double v = vt(h);
    r.table.push_back({h, air.at(h).density_kgm3, v, v * cos_g, v * sin_g, 0.0});
  }

  // Step 4a: pure quasi-steady fall, midpoint rule in altitude.
  const double height = flight.drop_altitude_m - flight.ground_altitude_m;
  const int n = std::max(1, static_cast<int>(std::ceil(height / options.quadrature_step_m)));
  const double dh = height / n;
  for (int i = 0; i < n; ++i) {
    const double h = flight.ground_altitude_m + (i + 0.5) * dh;
    r.fall_time_s += dh / (vt(h) * cos_g);
  }
  r.drift_m = height * std::tan(r.glide_angle_rad);

  // Step 4b: point-mass fall from rest at the trim coefficients, RK4.
  point_mass_fall(flight, air, options, &r);
  r.ok = true;
  r.message = fmt::format("trim {:.4g} deg about the CoM, C_R {:.4g}, L/D {:.4g}",
                          rad_to_deg(r.trim_alpha_rad), r.C_R, r.lift_to_drag);
  return r;
}

}  // namespace sitfly::validation
