// Identification of smooth coefficient models per configuration (`sitfly identify`).
//
// Reduced tunnel points (alpha, C, u_C) of one configuration become an aero::Model:
// for each coefficient the structure chosen by selection.hpp, its parameters with the
// covariance of fit.hpp, the identified alpha range (the points' range), the fit
// statistics and the whole selection log (opaque `fit` JSON, docs/formats.md); then the
// trim (trim.hpp). The system-identification method follows Klein & Morelli, Aircraft
// System Identification (AIAA 2006), ch. 5 (regression, model structure determination)
// as in NASA's SIDPAC, with Ceres Solver doing every fit.
//
// Order: Cz is identified first, so the polar candidate of Cx can use the fitted
// Cz(alpha) of the same model; then Cx, then the joint cross-flow fit of the pair, then
// Cy, Cl, Cm, Cn.
//
// Per coefficient: the candidates of selection.hpp (zero at the bottom) are fitted and
// scored; `criterion` with its parsimony margin selects the stated structure. When the
// selected structure is zero the coefficient is zero (f = 0, u = 0). Otherwise, with
// `averaging` (default BIC weights), the flown curve and its band are the average over
// the accepted non-null candidates (averaging.hpp), structure uncertainty included.
//
// The Cx+Cz pair: the joint cross-flow candidate (selection.hpp) competes with the two
// per-coefficient selections on the SUM of their criteria: the pair is "separate"
// (score S_x + S_z, p_x + p_z parameters) or "joint" (S_J, 4 parameters), the one with
// fewer parameters within the parsimony margin of the best. Averaging weights of the
// pair: with L_x = ln sum_i exp(-S_x,i/2), L_z likewise and L_J = -S_J/2, the joint
// weight is W_J = exp(L_J) / (exp(L_J) + exp(L_x + L_z)) (every separate combination
// (i, j) has weight exp(-(S_x,i + S_z,j)/2), which factorises), and the separate
// members of Cx get (1 - W_J) exp(-S_x,i/2 - L_x). The polar candidate of Cx is fitted
// against the per-coefficient Cz and flown with the final Cz.
//
// Per-point problems (a missing or non-numeric value, an uncertainty that is not a
// positive finite number) become Diagnostics and the point is left out of that
// coefficient's fit. A coefficient that cannot be identified at all (too few points,
// a single alpha, no usable weight, every candidate refused) throws sitfly::Error naming
// the configuration, the coefficient and the reason.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "aero/model.hpp"
#include "common/error.hpp"
#include "common/json.hpp"
#include "identification/averaging.hpp"
#include "identification/selection.hpp"

namespace sitfly::identification {

/// One reduced point (a row of coefficients.csv). `has[c]` says whether coefficient c
/// has a value and an uncertainty on this row.
struct Point {
  std::string configuration;
  std::string run;
  std::string point;  ///< point id within the run (may be empty)
  long line = 0;      ///< line in the source file (0 when synthetic)
  double alpha_rad = 0.0;
  PerCoefficient<double> value{};
  PerCoefficient<double> u{};
  PerCoefficient<bool> has{};
};

/// What identify passes on from reduction.json's "campaign" block (contract 2).
struct CampaignInfo {
  std::string name;
  std::string description;
  aero::Reference reference;
  std::map<std::string, std::string> pose_of;  ///< configuration id -> pose
  /// "reduction.json campaign block" or "defaulted: ..." (written to provenance).
  std::string reference_source = "defaulted: S = 0.25 m^2, h = 0.5 m (no reduction.json)";
};

struct IdentifyOptions {
  SelectionOptions selection;
  /// Weights of the model average (kNone: the selected structure alone is flown).
  Averaging averaging = Averaging::kBIC;
  /// Members below this weight are left out of the average (averaging.hpp).
  double min_weight = 1e-3;
  /// Try the joint cross-flow fit of Cx and Cz (needs the crossflow family).
  bool joint_crossflow = true;
  /// Fixed structures (no selection) per coefficient; the others are selected.
  std::map<aero::Coefficient, aero::Structure> fixed;
  /// Coefficients to identify (only those with data are identified).
  std::vector<aero::Coefficient> coefficients{aero::kAllCoefficients.begin(),
                                              aero::kAllCoefficients.end()};
};

struct ConfigurationResult {
  aero::Model model;
  std::vector<Diagnostic> diagnostics;
  /// Per-coefficient selection outcome (kept for tests and the log).
  std::map<aero::Coefficient, SelectionResult> selection;
};

/// Identify one configuration from its points. Throws sitfly::Error (see above).
ConfigurationResult identify_configuration(const std::string& configuration,
                                           const std::vector<Point>& points,
                                           const CampaignInfo& campaign,
                                           const IdentifyOptions& options);

/// JSON of the options (for provenance).
Json options_to_json(const IdentifyOptions& options);

}  // namespace sitfly::identification
