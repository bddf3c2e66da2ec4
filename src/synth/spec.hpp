// The synth spec: everything the virtual tunnel needs to write a campaign.
//
// A spec (TOML, every key documented with units and defaults in docs/synth.md) names
// the facility (section, corrections, flow conditions, declared uncertainties), the
// model (reference quantities, mass and centre of gravity for the weight tare), the
// balance (axes, calibration form, the *true* calibration and the relative error of the
// declared one), the noise (unsteady wake, q fluctuation, electrical noise, zero drift),
// the acquisition (sample rate, samples per point), the configurations with their truth
// models, and the runs with their angle sweeps.
//
// Units: SI (m, m^2, m^3, kg, N, N*m, Pa, K, s); angles in degrees (`_deg`) as in the
// files; readings in mV/V. read_spec() validates everything and throws sitfly::Error
// "<file>: <key>: <rule>" on the first problem, including unknown keys (typos).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "synth/truth.hpp"

namespace sitfly::synth {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix6x21d = Eigen::Matrix<double, 6, 21>;

struct FacilitySpec {
  std::string name = "virtual tunnel";
  bool closed = true;             ///< test_section "closed" | "open"
  std::optional<double> width_m;  ///< rectangular section ...
  std::optional<double> height_m;
  std::optional<double> diameter_m;     ///< ... or circular
  double upflow_deg = 0.0;              ///< true flow angularity (also declared)
  double q_Pa = 980.0;                  ///< set dynamic pressure of wind runs
  double p_Pa = 101325.0;               ///< static pressure
  double T_K = 293.15;                  ///< static temperature
  double q_uncertainty_rel = 0.003;     ///< declared, standard, relative
  double alpha_uncertainty_deg = 0.05;  ///< declared, standard
  double tare_angle_tolerance_deg = 0.05;
  double min_q_Pa = 20.0;
  double solid_blockage_factor = 0.90;     ///< K (spec step 8)
  double maskell_theta = 2.5;              ///< theta (spec step 8)
  double lift_interference_delta = 0.125;  ///< delta (spec step 8)

  /// Test-section area C, m^2.
  double section_area_m2() const;
};

struct ModelSpec {
  std::string name = "sitfly jumper model";
  double reference_area_m2 = 0.25;
  double reference_length_m = 0.5;
  double volume_m3 = 0.0;
  Eigen::Vector3d mrc_from_bmc_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_RoMrc_B_m = Eigen::Vector3d::Zero();  ///< [model] mrc_in_body_m
  double full_scale_length_m = 1.7;
  double mass_kg = 0.0;                                     ///< for the gravity loads
  Eigen::Vector3d cg_from_bmc_m = Eigen::Vector3d::Zero();  ///< c.g. - BMC, body axes
  bool declare_mass = false;  ///< also write mass_kg / cg_from_bmc_m into campaign.toml
};

enum class BalanceAxes { kBody, kTunnel };
enum class CalibrationForm { kDirect, kIterative };

struct BalanceSpec {
  std::string name = "virtual six-component balance";
  BalanceAxes axes = BalanceAxes::kBody;
  CalibrationForm form = CalibrationForm::kDirect;
  std::array<std::string, 6> channels = {"N1", "N2", "AF", "S1", "S2", "RM"};
  Matrix6d linear = Matrix6d::Zero();  ///< TRUE calibration, in `form`'s sense
  Matrix6x21d quadratic = Matrix6x21d::Zero();
  Vector6d capacity = Vector6d::Constant(1e300);
  Vector6d load_uncertainty = Vector6d::Zero();
  /// Relative error of the declared calibration per load: the declared balance.toml
  /// turns the same readings into loads (1 + e_i) times the true ones.
  Vector6d calibration_error_rel = Vector6d::Zero();
  /// Support (strut) loads in balance axes per unit q: F = q (c0 + c1 alpha_rad).
  Vector6d support_loads_per_Pa = Vector6d::Zero();
  Vector6d support_loads_per_Pa_per_rad = Vector6d::Zero();
};

struct NoiseSpec {
  PerCoefficient<double> wake_std{};  ///< AR(1) std per coefficient
  /// Std of a coefficient offset drawn once per wind data point: what changes from one
  /// setting of a condition to the next (the repeatability the samples of a point do not
  /// see). Zero (the default) draws nothing.
  PerCoefficient<double> point_offset_std{};
  double wake_time_s = 0.05;       ///< AR(1) correlation time
  double q_fluctuation_rel = 0.0;  ///< std of q at the model about the measured q (AR(1))
  double q_fluctuation_time_s = 0.05;
  double q_wander_rel = 0.0;       ///< std of the facility q about its set value (AR(1)),
  double q_wander_time_s = 1.0;    ///< seen by both the model and the pitot
  double q_pitot_noise_rel = 0.0;  ///< white noise of the pitot reading, relative
  double q_bias_rel = 0.0;         ///< systematic: model sees q_measured (1 + bias)
  double wind_off_q_noise_Pa = 0.05;
  Vector6d electrical_mV_per_V = Vector6d::Zero();        ///< white, per channel
  Vector6d zero_offset_mV_per_V = Vector6d::Zero();       ///< at t = 0, per channel
  Vector6d zero_drift_mV_per_V_per_s = Vector6d::Zero();  ///< linear in time, per channel
};

struct AcquisitionSpec {
  double sample_rate_Hz = 200.0;
  int samples_per_point = 200;
  int zero_samples = 100;
  double point_gap_s = 3.0;  ///< settling time between points
  int reading_decimals = 6;  ///< readings written with this many decimals (mV/V)
};

struct ConfigurationSpec {
  std::string id;
  std::string description;
  std::string pose;
  std::optional<double> mass_kg;                 ///< overrides model.mass_kg
  std::optional<Eigen::Vector3d> cg_from_bmc_m;  ///< overrides model.cg_from_bmc_m
  TruthModel truth;
};

enum class RunKind { kWind, kTare, kSupport };

struct RunSpec {
  std::string id;
  std::string file;  ///< relative to the campaign directory
  std::string configuration;
  RunKind kind = RunKind::kWind;
  std::string tare;
  std::string support;
  std::vector<double> alpha_deg;  ///< set angles of the data points, in order
  double beta_deg = 0.0;
  std::optional<double> q_Pa;  ///< overrides facility.q_Pa (wind, support)
  std::optional<int> samples_per_point;
  bool pre_averaged = false;  ///< one averaged line per point
  bool end_zero = true;       ///< end with a zero point (drift correction)
};

struct TruthTableSpec {
  double alpha_min_deg = -90.0;
  double alpha_max_deg = 90.0;
  double alpha_step_deg = 0.25;
};

struct Spec {
  std::filesystem::path source;  ///< file the spec was read from (messages)
  std::string sha256;            ///< SHA-256 of the spec text (provenance)
  std::string name = "synthetic";
  std::string description;
  std::uint64_t seed = 1;
  FacilitySpec facility;
  ModelSpec model;
  BalanceSpec balance;
  NoiseSpec noise;
  AcquisitionSpec acquisition;
  std::vector<ConfigurationSpec> configurations;
  std::vector<RunSpec> runs;
  TruthTableSpec truth_table;

  const ConfigurationSpec* find_configuration(std::string_view id) const;
  /// The configuration; throws sitfly::Error when there is none with this id.
  const ConfigurationSpec& configuration(std::string_view id) const;
};

/// Parse and validate a spec from TOML text (`source` names it in messages).
Spec parse_spec(std::string_view toml_text, const std::filesystem::path& source);
/// Read, parse and validate a spec file.
Spec read_spec(const std::filesystem::path& path);

}  // namespace sitfly::synth
