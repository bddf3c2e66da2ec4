// Air data per sample: density, airspeed, dynamic pressure, sea-level-equivalent
// vertical speed and the drag and lift areas per kg (formulas in air_data.hpp).
#include <algorithm>
#include <cmath>

#include "atmosphere/atmosphere.hpp"
#include "common/units.hpp"
#include "jumplog/air_data.hpp"
#include "jumplog/median.hpp"
#include "jumplog/smoother.hpp"

namespace sitfly::jumplog {
namespace {

/// Below this airspeed the areas are not defined (V^2 in the denominator).
constexpr double kMinAirspeed_mps = 5.0;

std::optional<atmosphere::AirState> standard_air(const atmosphere::Us1976& air, double h_m) {
  if (!(h_m >= atmosphere::Us1976::kMinAltitude_m && h_m <= atmosphere::Us1976::kMaxAltitude_m)) {
    return std::nullopt;
  }
  return air.at(h_m);
}

}  // namespace

Eigen::Vector2d WindKnots::at(double h_m) const {
  if (altitude_m.empty()) {
    return Eigen::Vector2d::Zero();
  }
  if (h_m <= altitude_m.front()) {
    return wind_NE_mps.front();
  }
  if (h_m >= altitude_m.back()) {
    return wind_NE_mps.back();
  }
  const auto it = std::upper_bound(altitude_m.begin(), altitude_m.end(), h_m);
  const auto k = static_cast<std::size_t>(it - altitude_m.begin());
  const double f = (h_m - altitude_m[k - 1]) / (altitude_m[k] - altitude_m[k - 1]);
  return (1.0 - f) * wind_NE_mps[k - 1] + f * wind_NE_mps[k];
}

std::optional<double> barometric_pressure_ratio(const Track& track) {
  constexpr double kSlow_mps = 15.0;
  constexpr std::size_t kMinSamples = 10;
  const atmosphere::Us1976 air;
  const auto& baro = track.baro;
  std::vector<double> ratios;
  std::size_t b = 0;
  for (const GnssSample& s : track.samples) {
    if (baro.size() < 2 || !s.usable() || !(s.v_W_mps.norm() < kSlow_mps) ||
        s.t_s < baro.front().t_s || s.t_s > baro.back().t_s) {
      continue;
    }
    const auto std_air = standard_air(air, s.hmsl_m);
    if (!std_air) {
      continue;
    }
    while (b + 2 < baro.size() && baro[b + 1].t_s < s.t_s) {
      ++b;
    }
    while (b > 0 && baro[b].t_s > s.t_s) {
      --b;
    }
    const double dt = baro[b + 1].t_s - baro[b].t_s;
    const double f = dt > 0 ? std::clamp((s.t_s - baro[b].t_s) / dt, 0.0, 1.0) : 0.0;
    const double p_Pa = (1.0 - f) * baro[b].pressure_Pa + f * baro[b + 1].pressure_Pa;
    ratios.push_back(p_Pa / std_air->pressure_Pa);
  }
  if (ratios.size() < kMinSamples) {
    return std::nullopt;
  }
  return detail::median(ratios);
}

std::vector<double> densities(const Track& track, DensitySource source, double* pressure_ratio) {
  const atmosphere::Us1976 air;
  double r = 1.0;
  if (source == DensitySource::kBaro) {
    r = barometric_pressure_ratio(track).value_or(1.0);
  }
  if (pressure_ratio != nullptr) {
    *pressure_ratio = r;
  }
  std::vector<double> rho(track.samples.size(), kNaN);
  for (std::size_t i = 0; i < track.samples.size(); ++i) {
    const auto std_air = standard_air(air, track.samples[i].hmsl_m);
    if (std_air) {
      // Perfect gas at the day's pressure, rho = r p_1976 / (R T_1976) (air_data.hpp).
      rho[i] = r * std_air->density_kgm3;
    }
  }
  return rho;
}

std::vector<AirSample> air_data(const Track& track, const std::vector<double>& rho_kgm3,
                                const WindKnots& wind, double smoothing_half_window_s) {
  const auto a = smoothed_acceleration(track.samples, smoothing_half_window_s);
  std::vector<AirSample> out(track.samples.size());
  for (std::size_t i = 0; i < track.samples.size(); ++i) {
    const GnssSample& s = track.samples[i];
    AirSample& o = out[i];
    o.rho_kgm3 = rho_kgm3[i];
    const Eigen::Vector2d w = wind.at(s.hmsl_m);
    o.airspeed_W_mps = s.v_W_mps - Eigen::Vector3d(w.x(), w.y(), 0.0);
    const double V = o.airspeed_W_mps.norm();
    o.q_Pa = 0.5 * o.rho_kgm3 * V * V;
    o.sea_level_vertical_speed_mps =
        s.v_W_mps.z() * std::sqrt(o.rho_kgm3 / atmosphere::kSeaLevelDensity_kgm3);
    o.a_W_mps2 = a[i];
    o.drag_area_per_kg_m2pkg = kNaN;
    o.lift_area_per_kg_m2pkg = kNaN;
    if (!s.usable() || !a[i].allFinite() || !(V >= kMinAirspeed_mps) ||
        !std::isfinite(o.rho_kgm3)) {
      continue;
    }
    // a_aero = a - g e_D; drag along -v_a, lift the rest (air_data.hpp).
    const Eigen::Vector3d a_aero =
        a[i] - Eigen::Vector3d(0.0, 0.0, atmosphere::gravity_mps2(s.hmsl_m));
    const Eigen::Vector3d e_v = o.airspeed_W_mps / V;
    const double a_D = -a_aero.dot(e_v);
    const Eigen::Vector3d a_perp = a_aero + a_D * e_v;
    const double k = 2.0 / (o.rho_kgm3 * V * V);
    o.drag_area_per_kg_m2pkg = k * a_D;
    o.lift_area_per_kg_m2pkg = k * a_perp.norm();
  }
  return out;
}

}  // namespace sitfly::jumplog
