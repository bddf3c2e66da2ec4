#include "identification/selection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>

#include <fmt/format.h>

namespace sitfly::identification {
namespace {

using aero::Coefficient;
using aero::Structure;
using aero::StructureKind;

constexpr double kInf = std::numeric_limits<double>::infinity();

FitData subset(const FitData& d, const std::vector<Eigen::Index>& idx) {
  FitData s;
  const auto n = static_cast<Eigen::Index>(idx.size());
  s.alpha_rad.resize(n);
  s.y.resize(n);
  s.u.resize(n);
  const bool has_cz = d.cz.size() == d.y.size();
  if (has_cz) {
    s.cz.resize(n);
  }
  const bool stacked = !d.coefficient.empty();
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Index i = idx[static_cast<std::size_t>(k)];
    s.alpha_rad[k] = d.alpha_rad[i];
    s.y[k] = d.y[i];
    s.u[k] = d.u[i];
    if (has_cz) {
      s.cz[k] = d.cz[i];
    }
    if (stacked) {
      s.coefficient.push_back(d.coefficient[static_cast<std::size_t>(i)]);
    }
  }
  return s;
}

int count_distinct(const Eigen::VectorXd& alpha) {
  std::vector<double> a(alpha.data(), alpha.data() + alpha.size());
  std::sort(a.begin(), a.end());
  int n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (i == 0 || a[i] - a[i - 1] > 1e-9) {
      ++n;
    }
  }
  return n;
}

/// Fold of each point: leave-one-run-out with enough runs, else k-fold over alpha
/// ranks. Returns the number of folds; `scheme` describes it.
int make_folds(const FitData& data, const std::vector<int>& run_of_point,
               const SelectionOptions& options, int n_runs, std::vector<int>* fold,
               std::string* scheme) {
  const auto n = static_cast<int>(data.y.size());
  fold->assign(static_cast<std::size_t>(n), 0);
  if (n_runs >= options.min_runs_for_loro) {
    const std::set<int> runs(run_of_point.begin(), run_of_point.end());
    std::vector<int> ids(runs.begin(), runs.end());
    for (int i = 0; i < n; ++i) {
      (*fold)[static_cast<std::size_t>(i)] = static_cast<int>(
          std::lower_bound(ids.begin(), ids.end(), run_of_point[static_cast<std::size_t>(i)]) -
          ids.begin());
    }
    *scheme = fmt::format("leave-one-run-out ({} runs)", n_runs);
    return n_runs;
  }
  const int n_folds = std::max(2, std::min(options.cv_folds, n));
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return data.alpha_rad[a] < data.alpha_rad[b]; });
  for (int r = 0; r < n; ++r) {
    (*fold)[static_cast<std::size_t>(order[static_cast<std::size_t>(r)])] = r % n_folds;
  }
  *scheme = fmt::format("{}-fold over alpha ranks ({} runs)", n_folds, n_runs);
  return n_folds;
}

/// Weighted spread of y about its weighted mean, sum w (y - ybar_w)^2 / N (PSE bound).
double sigma2_max_of(const FitData& data) {
  const auto n = static_cast<double>(data.y.size());
  if (n == 0) {
    return 0.0;
  }
  const Eigen::VectorXd w = data.u.cwiseInverse().cwiseAbs2();
  const double ybar = w.dot(data.y) / w.sum();
  return w.dot((data.y.array() - ybar).matrix().cwiseAbs2()) / n;
}

}  // namespace

std::string_view criterion_name(Criterion c) {
  switch (c) {
    case Criterion::kCrossValidation:
      return "cv";
    case Criterion::kAICc:
      return "aicc";
    case Criterion::kBIC:
      return "bic";
    case Criterion::kPSE:
      return "pse";
  }
  return "?";
}

std::optional<Criterion> criterion_from_name(std::string_view name) {
  for (const auto c :
       {Criterion::kCrossValidation, Criterion::kAICc, Criterion::kBIC, Criterion::kPSE}) {
    if (criterion_name(c) == name) {
      return c;
    }
  }
  return std::nullopt;
}

std::optional<aero::StructureKind> family_from_name(std::string_view name) {
  using aero::StructureKind;
  if (name == "fourier") {
    return StructureKind::kFourier;
  }
  if (name == "polynomial") {
    return StructureKind::kPolynomial;
  }
  if (name == "crossflow") {
    return StructureKind::kCrossFlow;
  }
  if (name == "polar") {
    return StructureKind::kPolar;
  }
  return std::nullopt;
}

double score(const Scores& s, Criterion c) {
  switch (c) {
    case Criterion::kCrossValidation:
      return s.cv_ok ? s.cv : kInf;
    case Criterion::kAICc:
      return s.aicc;
    case Criterion::kBIC:
      return s.bic;
    case Criterion::kPSE:
      return s.pse;
  }
  return kInf;
}

ResidualTests residual_tests(const Eigen::VectorXd& alpha_rad, const Eigen::VectorXd& e) {
  ResidualTests t;
  std::vector<Eigen::Index> order(static_cast<std::size_t>(e.size()));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](Eigen::Index a, Eigen::Index b) { return alpha_rad[a] < alpha_rad[b]; });
  // Durbin-Watson on the weighted residuals in alpha order.
  double num = 0.0;
  double den = 0.0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const double ek = e[order[k]];
    den += ek * ek;
    if (k > 0) {
      const double d = ek - e[order[k - 1]];
      num += d * d;
    }
  }
  t.durbin_watson = den > 0.0 ? num / den : 2.0;
  // Wald-Wolfowitz runs test on the signs (zero residuals carry no sign and are skipped).
  int last = 0;
  for (const auto i : order) {
    const int sign = e[i] > 0.0 ? 1 : (e[i] < 0.0 ? -1 : 0);
    if (sign == 0) {
      continue;
    }
    (sign > 0 ? t.n_positive : t.n_negative) += 1;
    if (sign != last) {
      ++t.runs;
      last = sign;
    }
  }
  const double n1 = t.n_positive;
  const double n2 = t.n_negative;
  const double n = n1 + n2;
  if (n1 > 0 && n2 > 0 && n > 1) {
    t.runs_expected = 2.0 * n1 * n2 / n + 1.0;
    const double var = 2.0 * n1 * n2 * (2.0 * n1 * n2 - n) / (n * n * (n - 1.0));
    t.runs_z = var > 0.0 ? (t.runs - t.runs_expected) / std::sqrt(var) : 0.0;
    t.inadequate = t.runs_z < -1.645;
  } else {
    // All residuals of one sign: systematic when there are enough of them.
    t.runs_expected = 1.0;
    t.runs_z = 0.0;
    t.inadequate = n >= 6;
  }
  return t;
}

std::vector<Structure> candidate_structures(Coefficient c, const SelectionOptions& options,
                                            bool has_cz) {
  std::vector<Structure> out;
  if (options.include_zero) {
    out.push_back({StructureKind::kZero, 0});
  }
  for (const auto kind : options.families) {
    switch (kind) {
      case StructureKind::kFourier:
        for (int k = 0; k <= options.max_fourier_order; ++k) {
          out.push_back({StructureKind::kFourier, k});
        }
        break;
      case StructureKind::kPolynomial: {
        const bool has_constant = std::find(options.families.begin(), options.families.end(),
                                            StructureKind::kFourier) != options.families.end();
        for (int k = has_constant ? 1 : 0; k <= options.max_polynomial_order; ++k) {
          out.push_back({StructureKind::kPolynomial, k});
        }
        break;
      }
      case StructureKind::kCrossFlow:
        out.push_back({StructureKind::kCrossFlow, 0});
        break;
      case StructureKind::kPolar:
        if (c == Coefficient::Cx && has_cz) {
          out.push_back({StructureKind::kPolar, 0});
        }
        break;
      case StructureKind::kZero:            // offered through include_zero
      case StructureKind::kCrossFlowJoint:  // a candidate of the Cx+Cz pair (identify.hpp)
        break;
    }
  }
  return out;
}

SelectionResult select_structure(Coefficient c, const FitData& data,
                                 const std::vector<int>& run_of_point,
                                 const SelectionOptions& options,
                                 const std::vector<Structure>& structures) {
  SelectionResult res;
  const auto n = static_cast<int>(data.y.size());
  res.n_points = n;
  res.n_distinct_alpha = count_distinct(data.alpha_rad);
  const std::set<int> runs(run_of_point.begin(), run_of_point.end());
  res.n_runs = static_cast<int>(runs.size());
  const std::vector<Structure> list =
      structures.empty()
          ? candidate_structures(c, options, data.cz.size() == data.y.size() && n > 0)
          : structures;

  // Folds: leave-one-run-out, or k-fold over alpha ranks.
  std::vector<int> fold;
  const int n_folds = make_folds(data, run_of_point, options, res.n_runs, &fold, &res.cv_scheme);
  std::vector<std::vector<Eigen::Index>> train(static_cast<std::size_t>(n_folds));
  std::vector<std::vector<Eigen::Index>> test(static_cast<std::size_t>(n_folds));
  for (int i = 0; i < n; ++i) {
    for (int f = 0; f < n_folds; ++f) {
      (fold[static_cast<std::size_t>(i)] == f ? test : train)[static_cast<std::size_t>(f)]
          .push_back(i);
    }
  }
  std::vector<FitData> train_data;
  std::vector<FitData> test_data;
  for (int f = 0; f < n_folds; ++f) {
    train_data.push_back(subset(data, train[static_cast<std::size_t>(f)]));
    test_data.push_back(subset(data, test[static_cast<std::size_t>(f)]));
  }

  // Weighted spread of the data about its weighted mean (PSE bound, WSSR floor).
  const Eigen::VectorXd w = data.u.cwiseInverse().cwiseAbs2();
  const double sigma2_max = sigma2_max_of(data);
  const double wss_y = n > 0 ? w.dot(data.y.cwiseAbs2()) : 0.0;
  const double wssr_floor = std::max(1e-20 * wss_y, 1e-300);

  FitOptions cv_options = options.fit;
  cv_options.compute_covariance = false;
  for (const auto& s : list) {
    Candidate cand;
    cand.structure = s;
    cand.parameter_count = effective_parameter_count(s, c, data.alpha_rad);
    const int p = cand.parameter_count;
    if (!s.applies_to(c)) {
      cand.reason = fmt::format("{} is not defined for {}", s.label(), aero::name(c));
      res.candidates.push_back(std::move(cand));
      continue;
    }
    if (p + 3 > n || p > res.n_distinct_alpha - 2) {
      cand.reason = fmt::format(
          "not tried: {} parameters need at least {} points and {} distinct alpha values "
          "(have {} and {})",
          p, p + 3, p + 2, n, res.n_distinct_alpha);
      res.candidates.push_back(std::move(cand));
      continue;
    }
    cand.fit = fit_structure(s, c, data, options.fit);
    if (!cand.fit.ok) {
      cand.status = Candidate::Status::kRefused;
      cand.reason = cand.fit.message;
      res.candidates.push_back(std::move(cand));
      continue;
    }
    cand.status = Candidate::Status::kAccepted;
    cand.residuals = residual_tests(data.alpha_rad, cand.fit.weighted_residuals);
    const double wssr = std::max(cand.fit.chi2, wssr_floor);
    const double k = p + 1.0;
    const double ll = n * std::log(wssr / n);
    cand.scores.aicc = ll + 2.0 * k + 2.0 * k * (k + 1.0) / (n - k - 1.0);
    cand.scores.bic = ll + k * std::log(static_cast<double>(n));
    cand.scores.pse = wssr / n + sigma2_max * p / n;
    // Cross-validation: refit without each fold, warm-started at the full fit.
    double press = 0.0;
    double press2 = 0.0;  // sum of squared per-point errors squared (for cv_se)
    cand.scores.cv_ok = true;
    for (int f = 0; f < n_folds && cand.scores.cv_ok; ++f) {
      const auto& tr = train_data[static_cast<std::size_t>(f)];
      const auto& te = test_data[static_cast<std::size_t>(f)];
      if (te.y.size() == 0) {
        continue;
      }
      const FitResult ff = fit_structure(s, c, tr, cv_options, &cand.fit.parameters);
      if (!ff.ok) {
        cand.scores.cv_ok = false;
        cand.reason = fmt::format("cross-validation fold {} refused: {}", f + 1, ff.message);
        break;
      }
      const Eigen::VectorXd e = (te.y - predict(s, c, ff.parameters, te)).cwiseQuotient(te.u);
      press += e.squaredNorm();
      press2 += e.array().square().square().sum();
    }
    cand.scores.cv = cand.scores.cv_ok ? press / n : 0.0;
    if (cand.scores.cv_ok && n > 1) {
      const double var =
          std::max(0.0, (press2 / n - cand.scores.cv * cand.scores.cv)) * n / (n - 1);
      cand.scores.cv_se = std::sqrt(var / n);
    }
    if (cand.reason.empty()) {
      cand.reason =
          cand.fit.covariance_scaled
              ? fmt::format("accepted; covariance scaled by chi2/dof = {:.4g}", cand.fit.scale)
              : std::string("accepted; covariance from the stated u");
    }
    res.candidates.push_back(std::move(cand));
  }

  res.chosen = choose(res, options.criterion, options.parsimony);
  if (res.chosen < 0) {
    res.message = "no candidate structure could be fitted";
    for (const auto& cand : res.candidates) {
      res.message += fmt::format("; {}: {}", cand.structure.label(), cand.reason);
    }
    return res;
  }
  res.ok = true;
  res.message = fmt::format("{} chosen by {}",
                            res.candidates[static_cast<std::size_t>(res.chosen)].structure.label(),
                            criterion_name(options.criterion));
  return res;
}

double parsimony_margin(const Scores& best, Criterion c) {
  switch (c) {
    case Criterion::kCrossValidation:
      return best.cv_se;
    case Criterion::kAICc:
    case Criterion::kBIC:
      return 2.0;
    case Criterion::kPSE:
      return 0.0;
  }
  return 0.0;
}

int choose(const SelectionResult& result, Criterion criterion, double parsimony) {
  double best = kInf;
  const Candidate* best_cand = nullptr;
  for (const auto& cand : result.candidates) {
    if (cand.status == Candidate::Status::kAccepted && score(cand.scores, criterion) < best) {
      best = score(cand.scores, criterion);
      best_cand = &cand;
    }
  }
  if (best_cand == nullptr || !std::isfinite(best)) {
    return -1;
  }
  const double tol =
      parsimony * parsimony_margin(best_cand->scores, criterion) + 1e-9 * std::abs(best) + 1e-300;
  int chosen = -1;
  for (std::size_t i = 0; i < result.candidates.size(); ++i) {
    const auto& cand = result.candidates[i];
    if (cand.status != Candidate::Status::kAccepted) {
      continue;
    }
    const double sc = score(cand.scores, criterion);
    if (sc > best + tol) {
      continue;
    }
    const auto& prev = result.candidates[static_cast<std::size_t>(std::max(chosen, 0))];
    if (chosen < 0 || cand.parameter_count < prev.parameter_count ||
        (cand.parameter_count == prev.parameter_count && sc < score(prev.scores, criterion))) {
      chosen = static_cast<int>(i);
    }
  }
  return chosen;
}

}  // namespace sitfly::identification

namespace sitfly::identification {

Candidate joint_crossflow_candidate(const FitData& x, const std::vector<int>& run_x,
                                    const FitData& z, const std::vector<int>& run_z,
                                    const SelectionOptions& options, ResidualTests* residuals_x,
                                    ResidualTests* residuals_z) {
  const Structure s{StructureKind::kCrossFlowJoint, 0};
  const Coefficient cx = Coefficient::Cx;
  Candidate cand;
  cand.structure = s;
  cand.parameter_count = s.parameter_count(cx);
  const int p = cand.parameter_count;
  const auto nx = static_cast<int>(x.y.size());
  const auto nz = static_cast<int>(z.y.size());
  const int n = nx + nz;
  const int distinct = std::min(count_distinct(x.alpha_rad), count_distinct(z.alpha_rad));
  if (nx < 3 || nz < 3 || p + 3 > n || distinct < 3) {
    cand.reason = fmt::format(
        "not tried: the joint fit needs at least 3 points at 3 distinct alpha values in each "
        "of Cx and Cz (have {} and {}, {} distinct)",
        nx, nz, distinct);
    return cand;
  }
  const FitData data = stack(cx, x, Coefficient::Cz, z);
  cand.fit = fit_structure(s, cx, data, options.fit);
  if (!cand.fit.ok) {
    cand.status = Candidate::Status::kRefused;
    cand.reason = cand.fit.message;
    return cand;
  }
  cand.status = Candidate::Status::kAccepted;
  const Eigen::VectorXd& e = cand.fit.weighted_residuals;
  const Eigen::VectorXd ex = e.head(nx);
  const Eigen::VectorXd ez = e.tail(nz);
  *residuals_x = residual_tests(x.alpha_rad, ex);
  *residuals_z = residual_tests(z.alpha_rad, ez);
  cand.residuals = residuals_x->runs_z < residuals_z->runs_z ? *residuals_x : *residuals_z;
  const auto floor_of = [](const FitData& d) {
    const Eigen::VectorXd w = d.u.cwiseInverse().cwiseAbs2();
    return std::max(1e-20 * w.dot(d.y.cwiseAbs2()), 1e-300);
  };
  const double wx = std::max(ex.squaredNorm(), floor_of(x));
  const double wz = std::max(ez.squaredNorm(), floor_of(z));
  const double ll = nx * std::log(wx / nx) + nz * std::log(wz / nz);
  const double k = p + 2.0;
  cand.scores.aicc = ll + 2.0 * k + 2.0 * k * (k + 1.0) / (n - k - 1.0);
  cand.scores.bic = ll + p * std::log(0.5 * n) + std::log(static_cast<double>(nx)) +
                    std::log(static_cast<double>(nz));
  cand.scores.pse =
      wx / nx + sigma2_max_of(x) * 0.5 * p / nx + wz / nz + sigma2_max_of(z) * 0.5 * p / nz;
  // Cross-validation of the pair: the folds of each coefficient, refits of the stack.
  const std::set<int> runs_x(run_x.begin(), run_x.end());
  const std::set<int> runs_z(run_z.begin(), run_z.end());
  std::vector<int> fx;
  std::vector<int> fz;
  std::string scheme;
  const int kx = make_folds(x, run_x, options, static_cast<int>(runs_x.size()), &fx, &scheme);
  const int kz = make_folds(z, run_z, options, static_cast<int>(runs_z.size()), &fz, &scheme);
  std::vector<int> fold = fx;
  fold.insert(fold.end(), fz.begin(), fz.end());
  FitOptions cv_options = options.fit;
  cv_options.compute_covariance = false;
  std::array<double, 2> press{};
  std::array<double, 2> press2{};
  cand.scores.cv_ok = true;
  for (int f = 0; f < std::max(kx, kz) && cand.scores.cv_ok; ++f) {
    std::vector<Eigen::Index> train;
    std::vector<Eigen::Index> test;
    for (int i = 0; i < n; ++i) {
      (fold[static_cast<std::size_t>(i)] == f ? test : train).push_back(i);
    }
    if (test.empty()) {
      continue;
    }
    const FitData tr = subset(data, train);
    const FitData te = subset(data, test);
    const FitResult ff = fit_structure(s, cx, tr, cv_options, &cand.fit.parameters);
    if (!ff.ok) {
      cand.scores.cv_ok = false;
      cand.reason = fmt::format("cross-validation fold {} refused: {}", f + 1, ff.message);
      break;
    }
    const Eigen::VectorXd r = (te.y - predict(s, cx, ff.parameters, te)).cwiseQuotient(te.u);
    for (Eigen::Index i = 0; i < r.size(); ++i) {
      const std::size_t which = te.coefficient[static_cast<std::size_t>(i)] == cx ? 0 : 1;
      press[which] += r[i] * r[i];
      press2[which] += r[i] * r[i] * r[i] * r[i];
    }
  }
  if (cand.scores.cv_ok) {
    double var_sum = 0.0;
    for (std::size_t w = 0; w < 2; ++w) {
      const double m = w == 0 ? nx : nz;
      const double cv = press[w] / m;
      cand.scores.cv += cv;
      var_sum += std::max(0.0, press2[w] / m - cv * cv) * m / (m - 1) / m;
    }
    cand.scores.cv_se = std::sqrt(var_sum);
  }
  if (cand.reason.empty()) {
    cand.reason = fmt::format(
        "accepted; one parameter vector for Cx and Cz ({} + {} points); scores are of the "
        "pair, compare with the sum of the per-coefficient scores{}",
        nx, nz,
        cand.fit.covariance_scaled
            ? fmt::format("; covariance scaled by chi2/dof = {:.4g}", cand.fit.scale)
            : std::string("; covariance from the stated u"));
  }
  return cand;
}

}  // namespace sitfly::identification
