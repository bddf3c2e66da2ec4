// `sitfly reduce`: a tunnel campaign (campaign/campaign.hpp) reduced to aerodynamic
// coefficients per data point, exactly as the spec's "Reduction, in order" defines it
// (/work/shared/spec/tunnel-campaign-format.md; user documentation: docs/reduction.md).
//
// Per run (runs are streamed twice: zero points first, then the data):
//   1. zeros, linear in time between the start and end zero (zeros.hpp zero_at);
//   2. loads from the calibration, direct or Newton-iterative, then the capacity check;
//   3. weight tare: tare-run table interpolated in alpha (and beta), or the analytic
//      tare from model.mass_kg and model.cg_from_bmc_m;
//   4. support tare scaled by q / q_support;
//   5. tunnel-axis balances rotated into body axes; moment transfer to the MRC;
//   6-8. flow angle (upflow), coefficients, wall corrections (blockage, Maskell wake
//      blockage, lift interference), per sample;
//   9. per point: means, Type A with autocorrelation (statistics.hpp), replaced by the
//      pooled repeatability where the campaign repeats the condition (repeatability.hpp);
//      Type B by
//      first-order (GUM) propagation of the load, q and angle uncertainties through the
//      same per-sample function (central differences with steps of one standard
//      uncertainty), combined u = sqrt(uA^2 + uB^2);
//  10. density, V and Reynolds number from the point's mean p, T and corrected q.
//
// Tare and support runs are reduced first (to tables), then wind runs, each in manifest
// order. Fatal problems were already thrown by read_campaign(); everything else becomes
// a Diagnostic in the Result: a rejection (a sample (line), point (run/point) or run
// dropped) or a notice (nothing dropped, the message states the consequence:
// is_notice_rule).
//
// Usage:
//   const auto campaign = campaign::read_campaign(dir);
//   const reduction::Result result = reduction::reduce_campaign(campaign);
//   reduction::write_outputs(campaign, result, {}, out_dir);   // reduction/writer.hpp
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "campaign/campaign.hpp"
#include "common/coefficients.hpp"
#include "common/error.hpp"
#include "reduction/calibration.hpp"
#include "reduction/zeros.hpp"

namespace sitfly::reduction {

struct Options {
  NewtonOptions newton;  ///< iterative calibration solve
};

/// One reduced data point of a wind run (a row of coefficients.csv).
struct ReducedPoint {
  std::string configuration;
  std::string run;
  long long point = 0;
  long first_line = 0;  ///< first and last sample lines in the run file
  long last_line = 0;
  std::size_t n = 0;           ///< samples averaged
  double alpha_set_deg = 0.0;  ///< mean set angle
  double alpha_deg = 0.0;      ///< corrected flow angle: set + upflow + lift interference
  double beta_deg = 0.0;
  double q_Pa = 0.0;       ///< mean measured dynamic pressure
  double q_corr_Pa = 0.0;  ///< mean blockage-corrected dynamic pressure
  double p_Pa = 0.0;
  double T_K = 0.0;
  double rho_kgm3 = 0.0;
  double V_mps = 0.0;         ///< sqrt(2 q_corr / rho)
  double Re = 0.0;            ///< rho V h / mu on the reference length
  PerCoefficient<double> C;   ///< corrected, means
  PerCoefficient<double> u;   ///< combined standard uncertainties
  PerCoefficient<double> uA;  ///< Type A (autocorrelation-aware); see has_type_a
  PerCoefficient<double> uB;  ///< Type B
  /// Integrated autocorrelation time and Type A degrees of freedom (statistics.hpp).
  PerCoefficient<double> tau = PerCoefficient<double>::filled(1.0);
  PerCoefficient<double> nu_A = PerCoefficient<double>::filled(1.0);
  bool has_type_a = true;  ///< false for single-sample (pre-averaged) points not repeated
  /// Points of its repeat group (repeatability.hpp), 0 when the condition is not repeated;
  /// then uA is the pooled repeatability of the configuration's repeated conditions.
  std::size_t repeats = 0;
  double eps_sb = 0.0;
  double eps_wb = 0.0;
  double dalpha_deg = 0.0;
  double dCx_lift = 0.0;
  std::vector<std::string> flags;  ///< e.g. "single_sample", "samples_rejected"
};

enum class RunStatus { kReduced, kRejected };

/// What happened to one run, and its zero drift.
struct RunReport {
  std::string id;
  std::string file;
  std::string configuration;
  campaign::RunKind kind = campaign::RunKind::kWind;
  RunStatus status = RunStatus::kReduced;
  std::string reason;            ///< why the run was rejected
  std::size_t samples_read = 0;  ///< sample lines (zero and data, valid or not)
  std::size_t samples_rejected = 0;
  std::size_t points_reduced = 0;
  std::size_t points_rejected = 0;
  std::vector<ZeroPoint> zeros;  ///< zero points in time order (start, [end])
  /// SHA-256 of the run file as the data pass read it, to its end (provenance); empty when
  /// the run was rejected before its file was read whole.
  std::string file_sha256;
};

struct Counts {
  std::size_t runs = 0;
  std::size_t runs_reduced = 0;
  std::size_t runs_rejected = 0;
  std::size_t samples_read = 0;
  std::size_t samples_rejected = 0;
  std::size_t points_reduced = 0;   ///< wind-run points in coefficients.csv
  std::size_t points_rejected = 0;  ///< points of any run
};

struct Result {
  bool ok = true;       ///< false when no point at all could be reduced
  std::string message;  ///< one-line summary
  std::vector<ReducedPoint> points;
  std::vector<RunReport> runs;  ///< manifest order
  std::vector<Diagnostic> diagnostics;
  Counts counts;
};

/// True for the rules of notices, diagnostics that drop nothing: `no_end_zero` (the run
/// is reduced, the zero drift after its last zero is not corrected) and
/// `zero_lines_unused` (a run that takes its zero from another run leaves its own zero
/// lines unused). Every other rule is a rejection: a sample, point or run dropped.
bool is_notice_rule(std::string_view rule);

/// Reduce every run of a campaign (see the header comment).
Result reduce_campaign(const campaign::Campaign& campaign, const Options& options = {});

}  // namespace sitfly::reduction
