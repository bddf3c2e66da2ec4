#include "identification/identify.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "common/units.hpp"
#include "identification/trim.hpp"

namespace sitfly::identification {
namespace {

using aero::Coefficient;
using aero::Structure;

std::size_t index_of(Coefficient c) {
  return static_cast<std::size_t>(c);
}

/// A finite number, or null (no NaN or inf ever reaches an output).
Json num(double x) {
  return std::isfinite(x) ? Json(x) : Json(nullptr);
}

Json vector_json(const Eigen::VectorXd& v) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    out.push_back(num(v[i]));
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
  j["durbin_watson"] = num(t.durbin_watson);
  j["runs"] = t.runs;
  j["runs_expected"] = num(t.runs_expected);
  j["runs_z"] = num(t.runs_z);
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
    if (cand.status == Candidate::Status::kAccepted) {
      e["chi2"] = num(cand.fit.chi2);
      e["reduced_chi2"] = num(cand.fit.reduced_chi2);
      if (cand.scores.cv_ok) {  // else the reason says which fold failed
        e["cv"] = num(cand.scores.cv);
        e["cv_se"] = num(cand.scores.cv_se);
      }
      e["aicc"] = num(cand.scores.aicc);
      e["bic"] = num(cand.scores.bic);
      e["pse"] = num(cand.scores.pse);
      e["condition_number"] = num(cand.fit.condition_number);
      e["durbin_watson"] = num(cand.residuals.durbin_watson);
      e["runs_z"] = num(cand.residuals.runs_z);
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
  j["chi2"] = num(f.chi2);
  j["dof"] = f.dof;
  j["reduced_chi2"] = num(f.reduced_chi2);
  j["rms_residual"] = num(std::sqrt(f.residuals.squaredNorm() / std::max(1, f.n)));
  j["covariance_scaled"] = f.covariance_scaled;
  j["covariance_scale"] = num(f.scale);
  j["covariance_note"] =
      f.covariance_scaled ? fmt::format(
                                "stated u too small for the residuals: covariance scaled by "
                                "chi2/dof = {:.4g}",
                                f.scale)
                          : fmt::format(
                                "stated u consistent with the residuals (chi2/dof = {:.4g} <= 1): "
                                "covariance from the stated u",
                                f.reduced_chi2);
  j["condition_number"] = num(f.condition_number);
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
  j["ci95_t"] = num(t);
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
  Json fixed = Json::object();
  for (const auto& [c, st] : options.fixed) {
    fixed[std::string(aero::name(c))] = st.label();
  }
  j["fixed"] = fixed;
  return j;
}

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

  const std::vector<Coefficient> order = {Coefficient::Cz, Coefficient::Cx, Coefficient::Cy,
                                          Coefficient::Cl, Coefficient::Cm, Coefficient::Cn};
  for (const auto c : order) {
    if (std::find(options.coefficients.begin(), options.coefficients.end(), c) ==
        options.coefficients.end()) {
      continue;
    }
    const std::size_t ci = index_of(c);
    const std::string where = fmt::format("configuration {}, {}", configuration, aero::name(c));
    std::vector<const Point*> use;
    bool present = false;
    for (const Point* p : mine) {
      if (!p->has[ci]) {
        continue;
      }
      present = true;
      if (!std::isfinite(p->value[ci]) || !std::isfinite(p->alpha_rad)) {
        result.diagnostics.push_back({"", p->line, point_id(*p), "non_finite_value",
                                      fmt::format("{}: value is not a finite number; point "
                                                  "left out of the {} fit",
                                                  aero::name(c), aero::name(c))});
        continue;
      }
      if (!(p->u[ci] > 0.0) || !std::isfinite(p->u[ci])) {
        result.diagnostics.push_back(
            {"", p->line, point_id(*p), "unusable_uncertainty",
             fmt::format("u_{} = {} is not a positive finite number (weight 1/u^2 unusable); "
                         "point left out of the {} fit",
                         aero::name(c), p->u[ci], aero::name(c))});
        continue;
      }
      use.push_back(p);
    }
    if (!present) {
      continue;  // no column for this coefficient: not identified
    }
    if (use.empty()) {
      throw Error(fmt::format(
          "{}: no point with a usable weight (every u_{} is zero, negative or not finite)", where,
          aero::name(c)));
    }
    std::stable_sort(use.begin(), use.end(),
                     [](const Point* a, const Point* b) { return a->alpha_rad < b->alpha_rad; });
    const auto n = static_cast<Eigen::Index>(use.size());
    FitData data;
    data.alpha_rad.resize(n);
    data.y.resize(n);
    data.u.resize(n);
    std::vector<int> run_of(use.size());
    for (Eigen::Index i = 0; i < n; ++i) {
      const Point& p = *use[static_cast<std::size_t>(i)];
      data.alpha_rad[i] = p.alpha_rad;
      data.y[i] = p.value[ci];
      data.u[i] = p.u[ci];
      run_of[static_cast<std::size_t>(i)] =
          static_cast<int>(std::lower_bound(runs.begin(), runs.end(), p.run) - runs.begin());
    }
    if (c == Coefficient::Cx && model.has(Coefficient::Cz)) {
      data.cz.resize(n);
      for (Eigen::Index i = 0; i < n; ++i) {
        data.cz[i] = model.value(Coefficient::Cz, data.alpha_rad[i]);
      }
    }
    const double lo = data.alpha_rad.minCoeff();
    const double hi = data.alpha_rad.maxCoeff();
    std::vector<Structure> structures;
    const auto fixed = options.fixed.find(c);
    if (fixed != options.fixed.end()) {
      structures.push_back(fixed->second);
      if (fixed->second.parameter_count(c) == 0) {
        throw Error(fmt::format("{}: structure {} is not defined for {}", where,
                                fixed->second.label(), aero::name(c)));
      }
      if (fixed->second.kind == aero::StructureKind::kPolar && data.cz.size() != n) {
        throw Error(fmt::format("{}: the polar form needs Cz identified first", where));
      }
    }
    SelectionResult sel = select_structure(c, data, run_of, options.selection, structures);
    if (sel.n_distinct_alpha < 3) {
      throw Error(fmt::format(
          "{}: the {} usable points lie at {} distinct alpha value(s) ({:.3f} to {:.3f} deg); "
          "an alpha sweep needs at least 3",
          where, n, sel.n_distinct_alpha, rad_to_deg(lo), rad_to_deg(hi)));
    }
    if (!sel.ok) {
      throw Error(fmt::format("{}: {}", where, sel.message));
    }
    const Candidate& chosen = sel.candidates[static_cast<std::size_t>(sel.chosen)];
    aero::CoefficientModel cm;
    cm.structure = chosen.structure;
    cm.parameter_names = aero::structure_parameter_names(chosen.structure, c);
    cm.parameters = chosen.fit.parameters;
    cm.covariance = chosen.fit.covariance;
    cm.alpha_min_rad = lo;
    cm.alpha_max_rad = hi;
    cm.fit = fit_json(c, chosen, sel, options.selection, fixed != options.fixed.end());
    if (chosen.residuals.inadequate) {
      result.diagnostics.push_back(
          {"", 0, configuration, "structure_inadequate",
           fmt::format("{}: residuals of {} show a pattern in alpha (runs z = {:.2f}, "
                       "Durbin-Watson {:.2f}); the structure may be inadequate",
                       where, chosen.structure.label(), chosen.residuals.runs_z,
                       chosen.residuals.durbin_watson)});
    }
    model.coefficients[c] = std::move(cm);
    result.selection[c] = std::move(sel);
  }
  if (model.coefficients.empty()) {
    throw Error(fmt::format("configuration {}: no coefficient to identify", configuration));
  }
  model.trim = find_trim(model);
  return result;
}

}  // namespace sitfly::identification
