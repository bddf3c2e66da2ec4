// The tunnel campaign: what a wind tunnel's data acquisition hands over after a test
// campaign (spec: /work/shared/spec/tunnel-campaign-format.md, "tunnel-campaign/1").
//
// A campaign is a directory holding `campaign.toml` (facility, model, balance,
// configurations, runs), a balance calibration file (`balance-calibration/1`) and one
// CSV file per run. This header holds the plain value types of the manifest and the
// calibration (also used by the virtual tunnel to *write* campaigns) and read_campaign(),
// which parses and validates everything that can be checked up front:
//
//   - format strings, required keys and their types, allowed enum values;
//   - shapes of the calibration matrices (linear 6x6, quadratic 6x21) and of the
//     capacity / load_uncertainty vectors (6, capacity > 0, uncertainty >= 0);
//   - identifiers (configuration ids: letters, digits, '-', '_'), unique run ids;
//   - references: a run's configuration, tare (kind "tare", same configuration) and
//     support (kind "support") runs must exist; a wind run needs a tare run or
//     model.mass_kg + model.cg_from_bmc_m (analytic tare);
//   - every run file exists, and its header (when it has one) names every balance
//     channel and every standard column.
//
// Any violation throws sitfly::Error with one line "<file>: <key>: <rule>" (TOML syntax
// errors: "<file>:<line>:<column>: <description>"). Samples are *not* read here: the
// streaming reader is campaign/run_reader.hpp.
//
// Units: SI (m, m^2, m^3, kg, N, N*m, Pa, K, s); angles in degrees as in the files
// (the `_deg` fields) and converted to radians only in the reduction.
//
// Usage:
//   const campaign::Campaign c = campaign::read_campaign("tunnel_data/sitfly-2010");
//   for (const auto& run : c.runs) { ... c.run_path(run) ... }
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "campaign/layout.hpp"

namespace sitfly::campaign {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix6x21d = Eigen::Matrix<double, 6, 21>;

inline constexpr std::string_view kCampaignFormat = "tunnel-campaign/1";
inline constexpr std::string_view kBalanceFormat = "balance-calibration/1";

/// The standard run-file columns (spec "Run files"), in the spec's order.
inline constexpr std::array<std::string_view, 8> kStandardColumns = {
    "time_s", "point", "phase", "alpha_deg", "beta_deg", "q_Pa", "p_Pa", "T_K"};

enum class TestSection { kClosed, kOpen };

/// [facility.corrections]: wall-correction constants (spec step 8). Defaults as in the spec.
struct Corrections {
  double solid_blockage_factor = 0.90;     ///< K in eps_sb = K volume / C^1.5, dimensionless
  double maskell_theta = 2.5;              ///< Maskell bluff-body wake factor theta
  double lift_interference_delta = 0.125;  ///< boundary factor delta (negative for open jets)
};

/// [facility]: the test section and its flow quality.
struct Facility {
  std::string name;
  TestSection test_section = TestSection::kClosed;
  std::optional<double> width_m;  ///< rectangular section (with height_m) ...
  std::optional<double> height_m;
  std::optional<double> diameter_m;        ///< ... or circular
  double upflow_deg = 0.0;                 ///< flow angularity, added to the set alpha
  double q_uncertainty_rel = 0.0;          ///< standard uncertainty of q, relative
  double alpha_uncertainty_deg = 0.0;      ///< standard uncertainty of the set angles
  double tare_angle_tolerance_deg = 0.05;  ///< allowed distance outside a tare sweep
  double min_q_Pa = 20.0;                  ///< data points with mean q below this: wind off
  Corrections corrections;

  /// Test-section cross-section area C, m^2 (width*height or pi d^2/4).
  double section_area_m2() const;
};

/// [model]: the tunnel model and its reference quantities.
struct ModelInfo {
  std::string name;
  double reference_area_m2 = 0.0;                            ///< S
  double reference_length_m = 0.0;                           ///< h
  double volume_m3 = 0.0;                                    ///< for solid blockage
  Eigen::Vector3d mrc_from_bmc_m = Eigen::Vector3d::Zero();  ///< MRC - BMC, body axes
  Eigen::Vector3d p_RoMrc_B_m =
      Eigen::Vector3d::Zero();                   ///< MRC - mid-hip, body axes (mrc_in_body_m)
  double full_scale_length_m = 1.7;              ///< default jumper height for simulation
  std::optional<double> mass_kg;                 ///< for the analytic weight tare
  std::optional<Eigen::Vector3d> cg_from_bmc_m;  ///< centre of gravity - BMC, body axes
};

struct Configuration {
  std::string id;  ///< letters, digits, '-' and '_'
  std::string description;
  std::string pose;  ///< body pose name (data/poses/<pose>.toml), may be empty
};

enum class RunKind { kWind, kTare, kSupport };

/// One [[run]] entry of the manifest.
struct RunSpec {
  std::string id;
  std::string file;           ///< path relative to the campaign directory
  std::string configuration;  ///< required for wind and tare runs
  RunKind kind = RunKind::kWind;
  std::string tare;     ///< id of the tare run, empty when absent
  std::string support;  ///< id of the support run, empty when absent
  std::string layout;   ///< id of the [[layout]] its file is in; empty: a run file
  /// `zero = { run, alpha_deg }`: this run's start and end zero are the mean readings of
  /// that run's point at alpha_deg (beta 0, within tare_angle_tolerance_deg), or, without
  /// alpha_deg, of that whole run's data lines.
  struct ZeroFrom {
    std::string run;
    std::optional<double> alpha_deg;
  };
  std::optional<ZeroFrom> zero;
  /// `set`: constants of the quantities the file does not hold, in campaign units, in
  /// kSetQuantities order (alpha_deg, beta_deg, q_Pa, p_Pa, T_K).
  std::array<std::optional<double>, 5> set;
  std::string key;  ///< its manifest key, "run[2]", for messages
};

enum class BalanceAxes { kBody, kTunnel };
enum class CalibrationForm { kDirect, kIterative };

/// balance.toml: the calibration of the six-component balance.
///
/// direct:    F = linear r + quadratic H(r)
/// iterative: r = linear F + quadratic H(F), solved for F (Newton).
/// H(v) = the 21 products v_j v_k, j <= k, in the order (1,1) (1,2) ... (1,6) (2,2) ... (6,6).
/// Load order: X, Y, Z (N), L, M, N (N*m) about the balance moment centre.
struct BalanceCalibration {
  std::string name;
  BalanceAxes axes = BalanceAxes::kBody;
  CalibrationForm form = CalibrationForm::kDirect;
  std::array<std::string, 6> channels;  ///< run-file columns, readings in mV/V
  Matrix6d linear = Matrix6d::Identity();
  Matrix6x21d quadratic = Matrix6x21d::Zero();
  Vector6d capacity = Vector6d::Constant(1e300);  ///< |load| limits, N and N*m
  Vector6d load_uncertainty = Vector6d::Zero();   ///< standard uncertainty per load
};

/// A whole campaign manifest with its calibration.
struct Campaign {
  std::filesystem::path directory;  ///< where campaign.toml lives
  std::string name;
  std::string description;
  Facility facility;
  ModelInfo model;
  std::string balance_file;  ///< [balance] calibration, relative to directory
  BalanceCalibration balance;
  /// [balance] mount_rotation: balance-axis components -> campaign-axis components,
  /// applied to forces and moments right after the calibration (spec, layouts section).
  Eigen::Matrix3d mount_rotation = Eigen::Matrix3d::Identity();
  bool has_mount_rotation = false;
  std::vector<Layout> layouts;
  std::vector<Configuration> configurations;
  std::vector<RunSpec> runs;

  /// The run with this id, or nullptr.
  const RunSpec* find_run(std::string_view id) const;
  /// The configuration with this id, or nullptr.
  const Configuration* find_configuration(std::string_view id) const;
  /// The layout with this id, or nullptr.
  const Layout* find_layout(std::string_view id) const;
  /// The layout of a run, nullptr for a run file.
  const Layout* layout_of(const RunSpec& run) const { return find_layout(run.layout); }
  /// Absolute-or-relative path of a run's file (directory / run.file).
  std::filesystem::path run_path(const RunSpec& run) const { return directory / run.file; }
};

std::string_view to_string(TestSection s);
std::string_view to_string(RunKind k);
std::string_view to_string(BalanceAxes a);
std::string_view to_string(CalibrationForm f);

/// Parse a balance calibration file. Throws sitfly::Error "<file>: <key>: <rule>".
BalanceCalibration read_balance_calibration(const std::filesystem::path& path);

/// Parse and validate `<dir>/campaign.toml`, its calibration and the headers of the run
/// files (see the header comment for the list of checks). Throws sitfly::Error.
Campaign read_campaign(const std::filesystem::path& dir);

}  // namespace sitfly::campaign
