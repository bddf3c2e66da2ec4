// Air data of a log (air_data.cpp): the density per sample and, given a wind, the airspeed,
// the dynamic pressure and the drag and lift areas per kg of each sample.
//
// Physics (also the fit's, fit.hpp): a point mass m falling through air of density rho
// moving with wind w(h), velocity v (NED) relative to the ground, airspeed
// v_a = v - w(h), V = |v_a|:
//
//   m dv/dt = m g e_D - 1/2 rho V CdS v_a + 1/2 rho V^2 ClS e_L
//
// e_L the unit vector perpendicular to v_a in the vertical plane that holds v_a, on the
// upper side (lift of a glider; zero when v_a is vertical). Per sample, from the
// smoothed acceleration a (smoother.cpp), a_aero = a - g e_D and
//
//   CdS = 2 m a_D / (rho V^2),  a_D = -a_aero . v_a / V      (drag area)
//   ClS = 2 m a_L / (rho V^2),  a_L = |a_aero + a_D v_a / V| (lift area)
// and the sea-level-equivalent vertical speed v_D sqrt(rho / rho0), rho0 = 1.225 kg/m^3
// (US 1976 at 0 m): at terminal speed v_D^2 rho is constant, so this is the speed the
// same jumper would fall at in sea-level air. Without a mass only CdS/m and ClS/m are
// known (the mass-free quantities).
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "jumplog/reader.hpp"
#include "jumplog/wind.hpp"

namespace sitfly::jumplog {

enum class DensitySource { kUs1976, kBaro };

struct AirSample {
  double rho_kgm3 = 0.0;
  Eigen::Vector3d airspeed_W_mps = Eigen::Vector3d::Zero();
  double q_Pa = 0.0;
  double sea_level_vertical_speed_mps = 0.0;
  Eigen::Vector3d a_W_mps2 = Eigen::Vector3d::Constant(0.0);  ///< smoothed, NaN if none
  double drag_area_per_kg_m2pkg = 0.0;                        ///< CdS/m, NaN where not defined
  double lift_area_per_kg_m2pkg = 0.0;
};

/// Density per sample: US 1976 at hMSL; or, from FlySight 2's barometer, US 1976 scaled by
/// the day's pressure ratio r = median of p_BARO / p_1976(hMSL) over the usable samples
/// slower than 15 m/s (on the ground and under canopy): rho = r rho_1976(hMSL), i.e.
/// rho = p / (R T) with p = r p_1976 and T of US 1976. The barometer is not used sample
/// by sample: in freefall it reads the airflow around the unit (on the FlySight 2 log, at
/// 130 m/s, a pressure altitude 1.3 km below hMSL), and its own temperature sensor reads
/// the inside of the unit, warmed by the jumper and the electronics. `pressure_ratio`
/// receives r (1 without a usable barometer). Samples outside US 1976's range: NaN.
std::vector<double> densities(const Track& track, DensitySource source,
                              double* pressure_ratio = nullptr);
/// The pressure ratio r above; nullopt without 10 slow samples covered by the barometer.
std::optional<double> barometric_pressure_ratio(const Track& track);

/// Per sample air data given the wind and the densities (air_data.cpp, formulas above).
std::vector<AirSample> air_data(const Track& track, const std::vector<double>& rho_kgm3,
                                const WindKnots& wind, double smoothing_half_window_s);

}  // namespace sitfly::jumplog
