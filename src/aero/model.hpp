// An identified aerodynamic model of one body configuration of the jumper.
//
// The tunnel sweeps the approach angle alpha at beta = 0, so every coefficient is a
// smooth function of alpha alone, identified by `sitfly identify` and read back by the
// simulator, the validator and the exporters. Coefficients follow the tunnel spec
// (../shared/spec/tunnel-campaign-format.md, "Axes and signs"):
//
//   Cx = D/(q S), Cy = Side/(q S), Cz = Lift/(q S)          wind-axis forces
//   Cl = L/(q S h), Cm = M/(q S h), Cn = N/(q S h)          body-axis moments about the
//                                                          moment reference centre (MRC)
//
// with S = reference.area_m2 and h = reference.length_m (model scale; dimensionless
// coefficients carry to full scale unchanged, see docs/NOTATION.md).
//
// Each coefficient has a Structure (which basis, which order) and its parameters with
// their covariance. evaluate() is the single definition of every basis: the identifier
// fits through it and the simulator flies through it, so the two cannot disagree.
//
// Model averaging (Buckland, Burnham & Augustin, Biometrics 53 (1997) 603; Burnham &
// Anderson, Model Selection and Multimodel Inference, 2002, sec. 4.3.2). A coefficient
// may be the weighted mean of several fitted structures ("members", weights w_i from
// BIC or AICc, sum 1):
//
//   f(alpha) = sum_i w_i f_i(alpha; p_i)
//   u(alpha) = sum_i w_i sqrt( var_i(alpha) + (f_i(alpha) - f(alpha))^2 )
//
// with var_i = g_i^T Cov_i g_i the band of member i (first-order propagation). u is the
// unconditional standard error: the members' own bands plus the between-structure
// spread (structure uncertainty). `structure` still names the selected structure; the
// members' parameter vectors are concatenated in `parameters` (member i at
// [offset, offset + count)) and `covariance` is block-diagonal. value(),
// standard_uncertainty() and band() use the members when there are any, so what is
// flown is what the band describes.
//
// Joint cross-flow fit ("crossflow-joint"): Cx and Cz share ONE parameter vector
// (CA0, CA1, CN1, CN2) fitted to both; each coefficient carries the same parameters and
// covariance. draw_parameters() draws that block once for both coefficients.
//
// The file form is `<configuration>.json`, written by write_model_json() and read by
// read_model_json(); docs/formats.md documents every key.
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "common/coefficients.hpp"
#include "common/json.hpp"

namespace sitfly::aero {

// The six coefficients, their names and PerCoefficient<T>: common/coefficients.hpp.
using sitfly::Coefficient;
using sitfly::coefficient_from_name;
using sitfly::kAllCoefficients;
using sitfly::name;
using sitfly::PerCoefficient;

/// The family of a coefficient's model. The exact basis of each is documented at
/// evaluate_structure() and in docs/formats.md.
enum class StructureKind {
  kFourier,         ///< a0 + sum_k (a_k cos k alpha + b_k sin k alpha), k = 1..order
  kPolynomial,      ///< sum_k p_k alpha^k, k = 0..order (alpha in radians)
  kCrossFlow,       ///< body-axis normal/axial cross-flow form rotated to wind axes
  kPolar,           ///< Cx only: Cx0 + k (Cz(alpha) - Cz0)^2, Cz from the same model
  kZero,            ///< the null structure: C = 0, no parameter (bottom of every hierarchy)
  kCrossFlowJoint,  ///< Cx and Cz only: the cross-flow form fitted to both together
};

struct Structure {
  StructureKind kind = StructureKind::kPolynomial;
  int order = 0;  ///< harmonic order (Fourier) or degree (polynomial); 0 otherwise

  /// e.g. "fourier-3", "polynomial-2", "crossflow", "polar", "zero", "crossflow-joint";
  /// parse_structure() inverts it.
  std::string label() const;
  /// Whether the structure is defined for coefficient `c` (polar: Cx only;
  /// crossflow-joint: Cx and Cz only; the others: every coefficient).
  bool applies_to(Coefficient c) const;
  /// Number of parameters of this structure for coefficient `c` (0 for zero, and for a
  /// structure that does not apply to c).
  int parameter_count(Coefficient c) const;
};
std::optional<Structure> parse_structure(std::string_view label);

/// One member of a model-averaged coefficient (see the top of this file).
struct AverageMember {
  Structure structure;
  double weight = 0.0;      ///< w_i, the weights of one coefficient sum to 1
  Eigen::Index offset = 0;  ///< first parameter of this member in CoefficientModel::parameters
  Eigen::Index count = 0;   ///< its number of parameters
};

/// Value and 1-sigma band of one coefficient at one alpha, with the parts of the band.
struct Band {
  double value = 0.0;
  double u = 0.0;         ///< the band (unconditional when averaged)
  double u_within = 0.0;  ///< sum_i w_i sqrt(var_i): the members' own bands
  double spread = 0.0;    ///< sum_i w_i |f_i - f|: between-structure spread (0 if single)
  double effective_parameters = 0.0;  ///< sum_i w_i p_i (joint members count p / 2)
};

/// One identified coefficient.
struct CoefficientModel {
  Structure structure;  ///< the selected structure
  std::vector<std::string> parameter_names;
  Eigen::VectorXd parameters;
  Eigen::MatrixXd covariance;  ///< of `parameters`, as used for the 1-sigma bands
  /// Empty: the coefficient is `structure` with `parameters`. Otherwise the weighted
  /// mean of these members (model averaging), whose parameters are concatenated.
  std::vector<AverageMember> members;
  double alpha_min_rad = 0.0;  ///< identified (valid) range
  double alpha_max_rad = 0.0;
  Json fit;  ///< fit statistics, selection log, diagnostics (opaque here)
};

/// What the simulator needs from the campaign, carried through reduce and identify.
struct Reference {
  double area_m2 = 0.0;   ///< S, model scale
  double length_m = 0.0;  ///< h, model scale
  /// MRC from Ro (mid-hip), body axes, model scale (file key mrc_in_body_m).
  Eigen::Vector3d p_RoMrc_B_m = Eigen::Vector3d::Zero();
  double full_scale_length_m = 1.7;  ///< default jumper stature
};

/// Trim of the configuration: Cm(alpha) = 0 with dCm/dalpha < 0 about the MRC.
struct Trim {
  bool found = false;
  double alpha_rad = 0.0;
  double u_alpha_rad = 0.0;  ///< standard uncertainty
  double dCm_dalpha_per_rad = 0.0;
  std::string statement;  ///< e.g. "no stable trim in [-30, 40] deg"
};

/// All six coefficients at one alpha, indexed by Coefficient (those not identified are 0),
/// and whether alpha lies inside the identified range of every coefficient.
struct CoefficientValues {
  PerCoefficient<double> C{};
  bool in_range = true;
};

/// An identified configuration.
struct Model {
  std::string campaign;
  std::string configuration;
  std::string pose;  ///< body pose of this configuration (may be empty)
  Reference reference;
  std::map<Coefficient, CoefficientModel> coefficients;
  Trim trim;
  Json provenance;  ///< input SHA-256, tool version, settings

  bool has(Coefficient c) const { return coefficients.count(c) != 0; }
  /// Value of one coefficient at alpha (radians). Outside the identified range the
  /// value is clamped to the nearest end of the range (documented fallback).
  double value(Coefficient c, double alpha_rad) const;
  /// All coefficients at alpha (radians), clamped as value().
  CoefficientValues evaluate(double alpha_rad) const;
  /// 1-sigma band of the fitted mean of one coefficient at alpha (radians), from the
  /// parameter covariance by first-order propagation.
  double standard_uncertainty(Coefficient c, double alpha_rad) const;
  /// Value, band and its parts (members' own bands, between-structure spread).
  Band band(Coefficient c, double alpha_rad) const;
  /// Intersection of the identified ranges of all coefficients, radians.
  std::pair<double, double> alpha_range_rad() const;
};

/// A draw of `model` from its identification uncertainty, for Monte Carlo: for each
/// coefficient one member is picked with probability w_i (joint Cx+Cz members are
/// picked together for both), its parameters are drawn as p + V sqrt(D) z from its
/// covariance block (eigen-decomposition, round-off negative eigenvalues clipped), and
/// the drawn coefficient is that member alone. A crossflow-joint block is drawn once and
/// used by both Cx and Cz. `standard_normal` supplies N(0, 1) deviates; a uniform for the
/// member pick is made from one of them as Phi(z). The draws average to the averaged
/// model and spread as its unconditional band.
Model draw_parameters(const Model& model, const std::function<double()>& standard_normal);

/// Value of `structure` for coefficient `c` with parameters `p` at alpha (radians).
/// `cz` is the lift coefficient at the same alpha, used only by the polar form.
/// Generic in T so Ceres can differentiate it automatically.
template <typename T>
T evaluate_structure(const Structure& structure, Coefficient c, const T* p, const T& alpha_rad,
                     const T& cz);

/// Names of the parameters of `structure` for coefficient `c`, in the order of p
/// (see structure_eval.hpp). Empty when the structure does not apply to `c`.
std::vector<std::string> structure_parameter_names(const Structure& structure, Coefficient c);

/// Value of the structure and its gradient with respect to the parameters (size
/// parameter_count(c)) and, for the polar form, with respect to `cz` (0 otherwise).
/// Analytic: every basis except the polar is linear in its parameters.
double structure_value_and_gradient(const Structure& structure, Coefficient c,
                                    const Eigen::VectorXd& p, double alpha_rad, double cz,
                                    Eigen::VectorXd* gradient, double* dvalue_dcz);

/// The "format" key of `<configuration>.json`.
inline constexpr std::string_view kModelFormat = "sitfly-aero-model/1";

/// The "reference" block of the model file and of the JSON export.
Json to_json(const Reference& reference);
Json to_json(const Model& model);
Model model_from_json(const Json& j, const std::string& source);
/// Write atomically. Throws sitfly::Error.
void write_model_json(const Model& model, const std::filesystem::path& path);
/// Read and validate; throws sitfly::Error naming the file and the key at fault.
/// A directory is refused naming the model files in it (model_files_in).
Model read_model_json(const std::filesystem::path& path);
/// The <configuration>.json files of an identify output directory, sorted: every .json
/// but identify's and reduce's logs and hidden files.
std::vector<std::filesystem::path> model_files_in(const std::filesystem::path& dir);

}  // namespace sitfly::aero

#include "aero/structure_eval.hpp"  // template definition of evaluate_structure
