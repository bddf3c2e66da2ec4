#include "identification/identify.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "common/text.hpp"
#include "common/units.hpp"
#include "identification/trim.hpp"

namespace sitfly::identification {
namespace {

using aero::Coefficient;
using aero::Structure;

Json vector_json(const Eigen::VectorXd& v) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    out.push_back(number_or_null(v[i]));
  }
  return out;
}

Json matrix_json(const Eigen::MatrixXd& m) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    out.push_back(vector_json(m.row(i).transpose()));
  }
  return out;
}

std::string_view status_name(Candidate::Status s) {
  switch (s) {
    case Candidate::Status::kNotTried:
      return "not tried";
    case Candidate::Status::kRefused:
      return "refused";
    case Candidate::Status::kAccepted:
      return "accepted";
  }
  return "?";
}

Json residual_json(const ResidualTests& t) {
  Json j;
  j["durbin_watson"] = number_or_null(t.durbin_watson);
  j["runs"] = t.runs;
  j["runs_expected"] = number_or_null(t.runs_expected);
  j["runs_z"] = number_or_null(t.runs_z);
  j["n_positive"] = t.n_positive;
  j["n_negative"] = t.n_negative;
  j["inadequate"] = t.inadequate;
  return j;
}

Json selection_log(const SelectionResult& sel) {
  Json log = Json::array();
  for (std::size_t i = 0; i < sel.candidates.size(); ++i) {
    const auto& cand = sel.candidates[i];
    Json e;
    e["structure"] = cand.structure.label();
    e["parameters"] = cand.parameter_count;
    e["status"] = status_name(cand.status);
    e["chosen"] = static_cast<int>(i) == sel.chosen;
    e["reason"] = cand.reason;
    if (cand.structure.kind == aero::StructureKind::kCrossFlowJoint) {
      e["scores_of"] = "Cx+Cz";
    }
    if (cand.status == Candidate::Status::kAccepted) {
      e["chi2"] = number_or_null(cand.fit.chi2);
      e["reduced_chi2"] = number_or_null(cand.fit.reduced_chi2);
      if (cand.scores.cv_ok) {  // else the reason says which fold failed
        e["cv"] = number_or_null(cand.scores.cv);
        e["cv_se"] = number_or_null(cand.scores.cv_se);
      }
      e["aicc"] = number_or_null(cand.scores.aicc);
      e["bic"] = number_or_null(cand.scores.bic);
      e["pse"] = number_or_null(cand.scores.pse);
      e["condition_number"] = number_or_null(cand.fit.condition_number);
      e["durbin_watson"] = number_or_null(cand.residuals.durbin_watson);
      e["runs_z"] = number_or_null(cand.residuals.runs_z);
      e["residuals_inadequate"] = cand.residuals.inadequate;
    }
    log.push_back(std::move(e));
  }
  return log;
}

Json fit_json(Coefficient c, const Candidate& chosen, const SelectionResult& sel,
              const SelectionOptions& opt, bool fixed) {
  const FitResult& f = chosen.fit;
  const Eigen::VectorXd se = f.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  // Intervals: Student t with N - p dof when the scale was estimated, else normal.
  const double t = t_quantile_975(f.covariance_scaled ? f.dof : 0);
  Eigen::MatrixXd corr = f.covariance;
  for (Eigen::Index i = 0; i < corr.rows(); ++i) {
    for (Eigen::Index k = 0; k < corr.cols(); ++k) {
      const double d = se[i] * se[k];
      corr(i, k) = d > 0.0 ? f.covariance(i, k) / d : (i == k ? 1.0 : 0.0);
    }
  }
  Json j;
  j["n_points"] = sel.n_points;
  j["n_runs"] = sel.n_runs;
  j["n_distinct_alpha"] = sel.n_distinct_alpha;
  j["selection_criterion"] =
      fixed ? std::string("fixed by option") : std::string(criterion_name(opt.criterion));
  j["cv_scheme"] = sel.cv_scheme;
  j["loss"] = loss_name(opt.fit.loss);
  if (opt.fit.loss != Loss::kNone) {
    j["loss_scale_u"] = opt.fit.loss_scale;
  }
  j["ceres_termination"] = f.termination;
  j["ceres_iterations"] = f.iterations;
  j["chi2"] = number_or_null(f.chi2);
  j["dof"] = f.dof;
  j["reduced_chi2"] = number_or_null(f.reduced_chi2);
  j["rms_residual"] = number_or_null(std::sqrt(f.residuals.squaredNorm() / std::max(1, f.n)));
  j["covariance_scaled"] = f.covariance_scaled;
  j["covariance_scale"] = number_or_null(f.scale);
  j["covariance_note"] =
      f.covariance_scaled ? fmt::format(
                                "stated u too small for the residuals: covariance scaled by "
                                "chi2/dof = {:.4g}",
                                f.scale)
                          : fmt::format(
                                "stated u consistent with the residuals (chi2/dof = {:.4g} <= 1): "
                                "covariance from the stated u",
                                f.reduced_chi2);
  j["condition_number"] = number_or_null(f.condition_number);
  Json held = Json::array();
  const auto names = aero::structure_parameter_names(chosen.structure, c);
  for (const int k : f.held) {
    held.push_back(names[static_cast<std::size_t>(k)]);
  }
  j["held_at_zero"] = held;
  if (!f.held.empty()) {
    j["held_note"] =
        "not separable from the other parameters in a single-coefficient fit over "
        "|alpha| < 90 deg; held at 0 without loss of generality (zero variance)";
  }
  j["standard_errors"] = vector_json(se);
  j["ci95_t"] = number_or_null(t);
  j["ci95_low"] = vector_json(f.parameters - t * se);
  j["ci95_high"] = vector_json(f.parameters + t * se);
  j["correlation"] = matrix_json(corr);
  j["residual_tests"] = residual_json(chosen.residuals);
  j["structure_adequate"] = !chosen.residuals.inadequate;
  j["selection"] = selection_log(sel);
  return j;
}

std::string point_id(const Point& p) {
  return p.point.empty() ? p.run : fmt::format("{}/{}", p.run, p.point);
}

/// The usable points of one coefficient, sorted by alpha.
struct CoefficientData {
  FitData data;
  std::vector<int> run_of;
  double lo = 0.0;
  double hi = 0.0;
};

/// nullopt when the coefficient has no column. Bad points become diagnostics; no usable
/// point at all throws.
std::optional<CoefficientData> usable_points(const std::string& configuration, Coefficient c,
                                             const std::vector<const Point*>& mine,
                                             const std::vector<std::string>& runs,
                                             std::vector<Diagnostic>* diagnostics) {
  std::vector<const Point*> use;
  bool present = false;
  for (const Point* p : mine) {
    if (!p->has[c]) {
      continue;
    }
    present = true;
    if (!std::isfinite(p->value[c]) || !std::isfinite(p->alpha_rad)) {
      diagnostics->push_back({"", p->line, point_id(*p), "non_finite_value",
                              fmt::format("{}: value is not a finite number; point "
                                          "left out of the {} fit",
                                          aero::name(c), aero::name(c))});
      continue;
    }
    if (!(p->u[c] > 0.0) || !std::isfinite(p->u[c])) {
      diagnostics->push_back(
          {"", p->line, point_id(*p), "unusable_uncertainty",
           fmt::format("u_{} = {} is not a positive finite number (weight 1/u^2 unusable); "
                       "point left out of the {} fit",
                       aero::name(c), p->u[c], aero::name(c))});
      continue;
    }
    use.push_back(p);
  }
  if (!present) {
    return std::nullopt;
  }
  if (use.empty()) {
    throw Error(fmt::format(
        "configuration {}, {}: no point with a usable weight (every u_{} is zero, negative or "
        "not finite)",
        configuration, aero::name(c), aero::name(c)));
  }
  std::stable_sort(use.begin(), use.end(),
                   [](const Point* a, const Point* b) { return a->alpha_rad < b->alpha_rad; });
  const auto n = static_cast<Eigen::Index>(use.size());
  CoefficientData out;
  out.data.alpha_rad.resize(n);
  out.data.y.resize(n);
  out.data.u.resize(n);
  out.run_of.resize(use.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    const Point& p = *use[static_cast<std::size_t>(i)];
    out.data.alpha_rad[i] = p.alpha_rad;
    out.data.y[i] = p.value[c];
    out.data.u[i] = p.u[c];
    out.run_of[static_cast<std::size_t>(i)] =
        static_cast<int>(std::lower_bound(runs.begin(), runs.end(), p.run) - runs.begin());
  }
  out.lo = out.data.alpha_rad.minCoeff();
  out.hi = out.data.alpha_rad.maxCoeff();
  return out;
}

double averaging_score(const Candidate& cand, Averaging a) {
  return a == Averaging::kAICc ? cand.scores.aicc : cand.scores.bic;
}

bool averageable(const Candidate& cand) {
  return cand.status == Candidate::Status::kAccepted &&
         cand.structure.kind != aero::StructureKind::kZero &&
         cand.structure.kind != aero::StructureKind::kCrossFlowJoint;
}

/// Members of one coefficient's average (or the selected structure alone).
std::vector<WeightedFit> per_coefficient_members(const SelectionResult& sel, Averaging a,
                                                 double min_weight) {
  const auto chosen = static_cast<std::size_t>(sel.chosen);
  const Candidate& best = sel.candidates[chosen];
  if (a == Averaging::kNone || !averageable(best)) {
    return {{best.structure, &best.fit, 1.0, true}};
  }
  std::vector<std::size_t> idx;
  std::vector<double> scores;
  for (std::size_t i = 0; i < sel.candidates.size(); ++i) {
    if (averageable(sel.candidates[i])) {
      idx.push_back(i);
      scores.push_back(averaging_score(sel.candidates[i], a));
    }
  }
  const auto w = criterion_weights(scores);
  std::vector<WeightedFit> out;
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const Candidate& cand = sel.candidates[idx[k]];
    out.push_back({cand.structure, &cand.fit, w[k], idx[k] == chosen});
  }
  return prune(out, min_weight);
}

/// The joint cross-flow candidate against the separate selections of Cx and Cz
/// (identify.hpp): logs it in both selections, decides, and rebuilds both models.
void identify_pair(const std::string& configuration,
                   const std::map<Coefficient, CoefficientData>& data,
                   const IdentifyOptions& options, bool forced, ConfigurationResult* result) {
  const CoefficientData& dx = data.at(Coefficient::Cx);
  const CoefficientData& dz = data.at(Coefficient::Cz);
  ResidualTests rx;
  ResidualTests rz;
  const Candidate joint = joint_crossflow_candidate(dx.data, dx.run_of, dz.data, dz.run_of,
                                                    options.selection, &rx, &rz);
  const bool accepted = joint.status == Candidate::Status::kAccepted;
  if (forced && !accepted) {
    throw Error(fmt::format("configuration {}, Cx+Cz: crossflow-joint could not be fitted: {}",
                            configuration, joint.reason));
  }
  SelectionResult& sx = result->selection.at(Coefficient::Cx);
  SelectionResult& sz = result->selection.at(Coefficient::Cz);
  sx.candidates.push_back(joint);
  sx.candidates.back().residuals = rx;
  sz.candidates.push_back(joint);
  sz.candidates.back().residuals = rz;
  const int jx = static_cast<int>(sx.candidates.size()) - 1;
  const int jz = static_cast<int>(sz.candidates.size()) - 1;
  const Criterion crit = options.selection.criterion;
  bool joint_selected = forced;
  bool separate_zero = false;
  if (!forced && accepted) {
    const Candidate& cx = sx.candidates[static_cast<std::size_t>(sx.chosen)];
    const Candidate& cz = sz.candidates[static_cast<std::size_t>(sz.chosen)];
    separate_zero = !averageable(cx) || !averageable(cz);
    const double s_sep = score(cx.scores, crit) + score(cz.scores, crit);
    const int p_sep = cx.parameter_count + cz.parameter_count;
    const double s_joint = score(joint.scores, crit);
    const double best = std::min(s_sep, s_joint);
    const double tol =
        options.selection.parsimony * parsimony_margin(joint.scores, crit) + 1e-9 * std::abs(best);
    const bool sep_in = s_sep <= best + tol;
    const bool joint_in = s_joint <= best + tol;
    if (joint_in && sep_in) {
      joint_selected =
          joint.parameter_count < p_sep || (joint.parameter_count == p_sep && s_joint < s_sep);
    } else {
      joint_selected = joint_in;
    }
  }
  if (joint_selected) {
    sx.chosen = jx;
    sz.chosen = jz;
    for (auto* sel : {&sx, &sz}) {
      sel->message =
          fmt::format("crossflow-joint chosen by {} on the sum of Cx and Cz", criterion_name(crit));
    }
  }
  if (!accepted) {
    return;
  }
  // Weights (identify.hpp): W_J against every separate combination.
  const Averaging a = options.averaging;
  const bool average = !forced && a != Averaging::kNone && !separate_zero;
  for (const auto c : {Coefficient::Cx, Coefficient::Cz}) {
    SelectionResult& sel = result->selection.at(c);
    const Candidate& jc = sel.candidates.back();
    std::vector<WeightedFit> members;
    if (!average) {
      const Candidate& best = sel.candidates[static_cast<std::size_t>(sel.chosen)];
      members = {{best.structure, &best.fit, 1.0, true}};
    } else {
      std::vector<double> lx;
      std::vector<double> lz;
      for (const auto& cand : sx.candidates) {
        if (averageable(cand)) {
          lx.push_back(-0.5 * averaging_score(cand, a));
        }
      }
      for (const auto& cand : sz.candidates) {
        if (averageable(cand)) {
          lz.push_back(-0.5 * averaging_score(cand, a));
        }
      }
      const double l_sep = log_sum_exp(lx) + log_sum_exp(lz);
      const double l_joint = -0.5 * averaging_score(joint, a);
      const double wj = std::exp(l_joint - log_sum_exp({l_joint, l_sep}));
      const bool keep_joint = joint_selected || wj >= options.min_weight;
      const double mass = keep_joint ? 1.0 - wj : 1.0;
      const double l_c = c == Coefficient::Cx ? log_sum_exp(lx) : log_sum_exp(lz);
      std::vector<WeightedFit> sep;
      for (std::size_t i = 0; i < sel.candidates.size(); ++i) {
        const Candidate& cand = sel.candidates[i];
        if (averageable(cand)) {
          const double w = std::exp(-0.5 * averaging_score(cand, a) - l_c);
          sep.push_back(
              {cand.structure, &cand.fit, w, !joint_selected && static_cast<int>(i) == sel.chosen});
        }
      }
      // Prune on the final weight, then scale the kept separate members to `mass` so the
      // joint weight is exactly W_J in both Cx and Cz (draw_parameters() relies on it).
      sep = prune(sep, mass > 0.0 ? options.min_weight / mass : 2.0);
      for (auto& m : sep) {
        m.weight *= mass;
        if (m.weight > 0.0) {
          members.push_back(m);
        }
      }
      if (keep_joint) {
        members.push_back({jc.structure, &jc.fit, wj, joint_selected});
      }
    }
    aero::CoefficientModel cm = combine(c, members);
    cm.alpha_min_rad = data.at(c).lo;
    cm.alpha_max_rad = data.at(c).hi;
    result->model.coefficients[c] = std::move(cm);
  }
}

Json average_json(const aero::CoefficientModel& cm, const IdentifyOptions& options, bool fixed) {
  Json j;
  const bool zero = cm.structure.kind == aero::StructureKind::kZero;
  j["weights"] =
      fixed || zero ? std::string("none") : std::string(averaging_name(options.averaging));
  j["min_weight"] = options.min_weight;
  Json members = Json::array();
  if (cm.members.empty()) {
    members.push_back(Json{{"structure", cm.structure.label()}, {"weight", 1.0}});
  }
  for (const auto& m : cm.members) {
    members.push_back(Json{{"structure", m.structure.label()}, {"weight", m.weight}});
  }
  j["members"] = members;
  j["note"] = zero ? "selected zero: the coefficient is 0 with u = 0 (no averaging)"
                   : (cm.members.empty()
                          ? "the selected structure alone (one member)"
                          : "flown curve and band are the weighted mean over the members and the "
                            "unconditional band sum w_i sqrt(var_i + (f_i - f)^2) (Buckland et al. "
                            "1997); the structure key names the selected member");
  return j;
}

}  // namespace

Json options_to_json(const IdentifyOptions& options) {
  const auto& s = options.selection;
  Json j;
  Json fam = Json::array();
  for (const auto k : s.families) {
    fam.push_back(Structure{k, 0}.label().substr(0, Structure{k, 0}.label().find('-')));
  }
  j["families"] = fam;
  j["max_fourier_order"] = s.max_fourier_order;
  j["max_polynomial_order"] = s.max_polynomial_order;
  j["criterion"] = criterion_name(s.criterion);
  j["cv_folds"] = s.cv_folds;
  j["min_runs_for_loro"] = s.min_runs_for_loro;
  j["loss"] = loss_name(s.fit.loss);
  j["loss_scale_u"] = s.fit.loss_scale;
  j["min_reciprocal_condition"] = s.fit.min_reciprocal_condition;
  j["include_zero"] = s.include_zero;
  j["joint_crossflow"] = options.joint_crossflow;
  j["averaging"] = averaging_name(options.averaging);
  j["min_weight"] = options.min_weight;
  Json fixed = Json::object();
  for (const auto& [c, st] : options.fixed) {
    fixed[std::string(aero::name(c))] = st.label();
  }
  j["fixed"] = fixed;
  return j;
}

namespace {

/// Whether the Cx+Cz pair is fitted jointly (the cross-flow pair) beside the separate
/// selections: forced when either is fixed to crossflow-joint (both must then be, and
/// both identified), else offered when the selection's families include cross-flow and
/// neither is fixed. *joint_forced says which.
bool joint_fit_wanted(const std::string& configuration,
                      const std::map<Coefficient, CoefficientData>& data,
                      const IdentifyOptions& options, bool* joint_forced) {
  const auto fixed_kind = [&](Coefficient c) -> std::optional<aero::StructureKind> {
    const auto it = options.fixed.find(c);
    return it == options.fixed.end() ? std::nullopt : std::optional(it->second.kind);
  };
  const bool forced = fixed_kind(Coefficient::Cx) == aero::StructureKind::kCrossFlowJoint ||
                      fixed_kind(Coefficient::Cz) == aero::StructureKind::kCrossFlowJoint;
  const bool crossflow_offered =
      std::find(options.selection.families.begin(), options.selection.families.end(),
                aero::StructureKind::kCrossFlow) != options.selection.families.end();
  const bool have_pair = data.count(Coefficient::Cx) != 0 && data.count(Coefficient::Cz) != 0;
  if (forced && !have_pair) {
    throw Error(
        fmt::format("configuration {}: crossflow-joint needs both Cx and Cz", configuration));
  }
  if (forced && (fixed_kind(Coefficient::Cx).value_or(aero::StructureKind::kCrossFlowJoint) !=
                     aero::StructureKind::kCrossFlowJoint ||
                 fixed_kind(Coefficient::Cz).value_or(aero::StructureKind::kCrossFlowJoint) !=
                     aero::StructureKind::kCrossFlowJoint)) {
    throw Error(fmt::format(
        "configuration {}: crossflow-joint fixed for one of Cx, Cz needs the other to be "
        "crossflow-joint too",
        configuration));
  }
  *joint_forced = forced;
  return have_pair && (forced || (options.joint_crossflow && crossflow_offered &&
                                  !fixed_kind(Coefficient::Cx) && !fixed_kind(Coefficient::Cz)));
}

}  // namespace

ConfigurationResult identify_configuration(const std::string& configuration,
                                           const std::vector<Point>& points,
                                           const CampaignInfo& campaign,
                                           const IdentifyOptions& options) {
  ConfigurationResult result;
  aero::Model& model = result.model;
  model.campaign = campaign.name;
  model.configuration = configuration;
  if (const auto it = campaign.pose_of.find(configuration); it != campaign.pose_of.end()) {
    model.pose = it->second;
  }
  model.reference = campaign.reference;

  std::vector<const Point*> mine;
  std::set<std::string> run_names;
  for (const auto& p : points) {
    if (p.configuration == configuration) {
      mine.push_back(&p);
      run_names.insert(p.run);
    }
  }
  if (mine.empty()) {
    throw Error(fmt::format("configuration {}: no points", configuration));
  }
  const std::vector<std::string> runs(run_names.begin(), run_names.end());

  // 1. The usable points of every coefficient, and its per-coefficient selection.
  std::map<Coefficient, CoefficientData> data;
  const std::vector<Coefficient> order = {Coefficient::Cz, Coefficient::Cx, Coefficient::Cy,
                                          Coefficient::Cl, Coefficient::Cm, Coefficient::Cn};
  for (const auto c : order) {
    if (std::find(options.coefficients.begin(), options.coefficients.end(), c) ==
        options.coefficients.end()) {
      continue;
    }
    auto d = usable_points(configuration, c, mine, runs, &result.diagnostics);
    if (!d) {
      continue;  // no column for this coefficient: not identified
    }
    const std::string where = fmt::format("configuration {}, {}", configuration, aero::name(c));
    const auto n = d->data.y.size();
    if (c == Coefficient::Cx && model.has(Coefficient::Cz)) {
      d->data.cz.resize(n);
      for (Eigen::Index i = 0; i < n; ++i) {
        d->data.cz[i] = model.value(Coefficient::Cz, d->data.alpha_rad[i]);
      }
    }
    std::vector<Structure> structures;
    const auto fixed = options.fixed.find(c);
    const bool is_fixed = fixed != options.fixed.end();
    if (is_fixed) {
      if (!fixed->second.applies_to(c)) {
        throw Error(fmt::format("{}: structure {} is not defined for {}", where,
                                fixed->second.label(), aero::name(c)));
      }
      if (fixed->second.kind == aero::StructureKind::kPolar && d->data.cz.size() != n) {
        throw Error(fmt::format("{}: the polar form needs Cz identified first", where));
      }
      structures.push_back(fixed->second);
    }
    const bool fixed_joint = is_fixed && fixed->second.kind == aero::StructureKind::kCrossFlowJoint;
    SelectionResult sel;
    if (fixed_joint) {
      // Fitted with the pair below; the per-coefficient list stays empty.
      sel.n_points = static_cast<int>(n);
      sel.n_runs = static_cast<int>(std::set<int>(d->run_of.begin(), d->run_of.end()).size());
    } else {
      sel = select_structure(c, d->data, d->run_of, options.selection, structures);
      if (sel.n_distinct_alpha < 3) {
        throw Error(fmt::format(
            "{}: the {} usable {} {} at {} ({:.3f} to {:.3f} deg); an alpha sweep needs at least 3",
            where, n, n == 1 ? "point" : "points", n == 1 ? "lies" : "lie",
            counted(sel.n_distinct_alpha, "distinct alpha value"), rad_to_deg(d->lo),
            rad_to_deg(d->hi)));
      }
      if (!sel.ok) {
        throw Error(fmt::format("{}: {}", where, sel.message));
      }
    }
    data[c] = std::move(*d);
    result.selection[c] = std::move(sel);
    if (!fixed_joint) {
      model.coefficients[c] =
          combine(c, per_coefficient_members(result.selection[c],
                                             is_fixed ? Averaging::kNone : options.averaging,
                                             options.min_weight));
      model.coefficients[c].alpha_min_rad = data[c].lo;
      model.coefficients[c].alpha_max_rad = data[c].hi;
    }
  }

  // 2. The Cx+Cz pair: joint cross-flow fit against the two separate selections.
  bool joint_forced = false;
  const bool try_joint = joint_fit_wanted(configuration, data, options, &joint_forced);
  if (try_joint) {
    identify_pair(configuration, data, options, joint_forced, &result);
  }

  // 3. Fit blocks, diagnostics.
  for (auto& [c, cm] : model.coefficients) {
    const SelectionResult& sel = result.selection.at(c);
    const Candidate& chosen = sel.candidates[static_cast<std::size_t>(sel.chosen)];
    const bool is_fixed = options.fixed.count(c) != 0;
    cm.fit = fit_json(c, chosen, sel, options.selection, is_fixed);
    cm.fit["model_average"] = average_json(cm, options, is_fixed);
    if (chosen.residuals.inadequate) {
      result.diagnostics.push_back(
          {"", 0, configuration, "structure_inadequate",
           fmt::format("configuration {}, {}: residuals of {} show a pattern in alpha (runs z = "
                       "{:.2f}, Durbin-Watson {:.2f}); the structure may be inadequate",
                       configuration, aero::name(c), chosen.structure.label(),
                       chosen.residuals.runs_z, chosen.residuals.durbin_watson)});
    }
  }
  if (model.coefficients.empty()) {
    throw Error(fmt::format("configuration {}: no coefficient to identify", configuration));
  }
  model.trim = find_trim(model);
  return result;
}

}  // namespace sitfly::identification
