#include "identification/fit.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include <ceres/ceres.h>
#include <fmt/format.h>
#include <Eigen/QR>
#include <Eigen/SVD>

#include "common/student_t.hpp"

namespace sitfly::identification {
namespace {

using aero::Coefficient;
using aero::Structure;
using aero::StructureKind;

/// One weighted residual r_i = (y_i - f(alpha_i; p)) / u_i.
struct PointResidual {
  const Structure* structure;
  Coefficient c;
  double alpha_rad;
  double y;
  double inv_u;
  double cz;

  template <typename T>
  bool operator()(T const* const* parameters, T* residual) const {
    residual[0] =
        (T(y) - aero::evaluate_structure<T>(*structure, c, parameters[0], T(alpha_rad), T(cz))) *
        T(inv_u);  // c is this point's coefficient (stacked fits mix Cx and Cz)
    return true;
  }
};

/// Weighted Jacobian of f at p (N x n), rows divided by u_i.
Eigen::MatrixXd weighted_jacobian(const Structure& s, Coefficient c, const Eigen::VectorXd& p,
                                  const FitData& d);

/// The columns of `m` not listed in `held`.
Eigen::MatrixXd drop_columns(const Eigen::MatrixXd& m, const std::vector<int>& held) {
  Eigen::MatrixXd out(m.rows(), m.cols() - static_cast<Eigen::Index>(held.size()));
  Eigen::Index k = 0;
  for (Eigen::Index j = 0; j < m.cols(); ++j) {
    if (std::find(held.begin(), held.end(), static_cast<int>(j)) == held.end()) {
      out.col(k++) = m.col(j);
    }
  }
  return out;
}

Eigen::MatrixXd weighted_jacobian(const Structure& s, Coefficient c, const Eigen::VectorXd& p,
                                  const FitData& d) {
  const Eigen::Index n = p.size();
  Eigen::MatrixXd jac(d.y.size(), n);
  Eigen::VectorXd g;
  for (Eigen::Index i = 0; i < d.y.size(); ++i) {
    const double cz = d.cz.size() == d.y.size() ? d.cz[i] : 0.0;
    aero::structure_value_and_gradient(s, d.at(i, c), p, d.alpha_rad[i], cz, &g, nullptr);
    jac.row(i) = g.transpose() / d.u[i];
  }
  return jac;
}

/// Linear least-squares start. Exact for the linear bases; for the polar, the
/// quadratic Cx = c0 + c1 cz + c2 cz^2 gives k = c2, Cz0 = -c1 / (2 c2).
Eigen::VectorXd initial_guess(const Structure& s, Coefficient c, int n, const FitData& d) {
  const Eigen::VectorXd w = d.u.cwiseInverse();
  if (s.kind == StructureKind::kPolar) {
    Eigen::MatrixXd a(d.y.size(), 3);
    for (Eigen::Index i = 0; i < d.y.size(); ++i) {
      a(i, 0) = w[i];
      a(i, 1) = w[i] * d.cz[i];
      a(i, 2) = w[i] * d.cz[i] * d.cz[i];
    }
    const Eigen::VectorXd q = a.colPivHouseholderQr().solve(d.y.cwiseProduct(w));
    Eigen::VectorXd p(3);
    if (std::isfinite(q[2]) && std::abs(q[2]) > 1e-12) {
      p << q[0] - q[1] * q[1] / (4.0 * q[2]), q[2], -q[1] / (2.0 * q[2]);
    } else {
      p << d.y.mean(), 0.0, d.cz.mean();
    }
    return p;
  }
  const std::vector<int> held = held_parameters(s, c, d.alpha_rad);
  const Eigen::MatrixXd a =
      drop_columns(weighted_jacobian(s, c, Eigen::VectorXd::Zero(n), d), held);
  const Eigen::VectorXd q = a.colPivHouseholderQr().solve(d.y.cwiseProduct(w));
  Eigen::VectorXd p = Eigen::VectorXd::Zero(n);
  Eigen::Index k = 0;
  for (int j = 0; j < n; ++j) {
    if (std::find(held.begin(), held.end(), j) == held.end()) {
      p[j] = q[k++];
    }
  }
  return p;
}

/// 1e-10 sqrt(N) max|J_w| max(1, rms r_w) at the start p.
double gradient_tolerance(const Structure& s, Coefficient c, const Eigen::VectorXd& p,
                          const FitData& d) {
  const Eigen::MatrixXd jac = weighted_jacobian(s, c, p, d);
  Eigen::VectorXd f(d.y.size());
  for (Eigen::Index i = 0; i < f.size(); ++i) {
    const double cz = d.cz.size() == d.y.size() ? d.cz[i] : 0.0;
    f[i] = aero::evaluate_structure<double>(s, d.at(i, c), p.data(), d.alpha_rad[i], cz);
  }
  const double n = static_cast<double>(d.y.size());
  const double rms = std::sqrt((d.y - f).cwiseQuotient(d.u).squaredNorm() / n);
  const double tol = 1e-10 * std::sqrt(n) * jac.cwiseAbs().maxCoeff() * std::max(1.0, rms);
  return std::isfinite(tol) && tol > 0.0 ? tol : 1e-10;
}

}  // namespace

FitData stack(Coefficient ca, const FitData& a, Coefficient cb, const FitData& b) {
  FitData s;
  const Eigen::Index na = a.y.size();
  const Eigen::Index nb = b.y.size();
  s.alpha_rad.resize(na + nb);
  s.y.resize(na + nb);
  s.u.resize(na + nb);
  s.alpha_rad << a.alpha_rad, b.alpha_rad;
  s.y << a.y, b.y;
  s.u << a.u, b.u;
  s.coefficient.assign(static_cast<std::size_t>(na), ca);
  s.coefficient.insert(s.coefficient.end(), static_cast<std::size_t>(nb), cb);
  return s;
}

std::vector<int> held_parameters(const Structure& structure, Coefficient c,
                                 const Eigen::VectorXd& alpha_rad) {
  if (structure.kind != StructureKind::kCrossFlow ||
      (c != Coefficient::Cx && c != Coefficient::Cz) || alpha_rad.size() == 0) {
    return {};
  }
  if (alpha_rad.cwiseAbs().maxCoeff() < 0.5 * 3.14159265358979323846) {
    return {2};  // CN1
  }
  return {};
}

int effective_parameter_count(const Structure& structure, Coefficient c,
                              const Eigen::VectorXd& alpha_rad) {
  return structure.parameter_count(c) -
         static_cast<int>(held_parameters(structure, c, alpha_rad).size());
}

std::string_view loss_name(Loss loss) {
  switch (loss) {
    case Loss::kNone:
      return "none";
    case Loss::kHuber:
      return "huber";
    case Loss::kCauchy:
      return "cauchy";
  }
  return "?";
}

std::optional<Loss> loss_from_name(std::string_view name) {
  for (const auto l : {Loss::kNone, Loss::kHuber, Loss::kCauchy}) {
    if (loss_name(l) == name) {
      return l;
    }
  }
  return std::nullopt;
}

double t_quantile_975(int dof) {
  // dof <= 0: known variance, the normal quantile (common/student_t.hpp solves both).
  return student_t_coverage_factor(dof > 0 ? static_cast<double>(dof) : kInfiniteDegreesOfFreedom,
                                   0.95);
}

Eigen::VectorXd predict(const Structure& structure, Coefficient c,
                        const Eigen::VectorXd& parameters, const FitData& data) {
  Eigen::VectorXd f(data.alpha_rad.size());
  for (Eigen::Index i = 0; i < f.size(); ++i) {
    const double cz = data.cz.size() == data.alpha_rad.size() ? data.cz[i] : 0.0;
    f[i] = aero::evaluate_structure<double>(structure, data.at(i, c), parameters.data(),
                                            data.alpha_rad[i], cz);
  }
  return f;
}

namespace {

/// The null structure's result: nothing to fit, the data are the residuals.
void zero_structure_fit(const FitData& data, FitResult& r) {
  r.dof = r.n;
  r.parameters.resize(0);
  r.covariance.resize(0, 0);
  r.covariance_stated_u.resize(0, 0);
  r.residuals = data.y;
  r.weighted_residuals = data.y.cwiseQuotient(data.u);
  r.chi2 = r.weighted_residuals.squaredNorm();
  r.reduced_chi2 = r.n > 0 ? r.chi2 / r.n : 0.0;
  r.termination = "none (no parameter)";
  r.ok = r.n > 0;
  r.message = r.ok ? "zero structure (no parameter)" : "no points";
}

/// One weighted residual per point (with the options' robust loss) on the parameter
/// block p of size n, the held parameters fixed by a subset manifold.
void add_point_residuals(const Structure& structure, Coefficient c, const FitData& data,
                         const FitOptions& options, int n, const std::vector<int>& held,
                         Eigen::VectorXd& p, ceres::Problem& problem) {
  for (Eigen::Index i = 0; i < data.y.size(); ++i) {
    auto* cost = new ceres::DynamicAutoDiffCostFunction<PointResidual, 8>(
        new PointResidual{&structure, data.at(i, c), data.alpha_rad[i], data.y[i], 1.0 / data.u[i],
                          data.cz.size() == data.y.size() ? data.cz[i] : 0.0});
    cost->AddParameterBlock(n);
    cost->SetNumResiduals(1);
    ceres::LossFunction* loss = nullptr;
    if (options.loss == Loss::kHuber) {
      loss = new ceres::HuberLoss(options.loss_scale);
    } else if (options.loss == Loss::kCauchy) {
      loss = new ceres::CauchyLoss(options.loss_scale);
    }
    problem.AddResidualBlock(cost, loss, p.data());
  }
  if (!held.empty()) {
    problem.SetManifold(p.data(), new ceres::SubsetManifold(n, held));
  }
}

/// Levenberg-Marquardt with dense QR, silent, one thread.
ceres::Solver::Options solver_options(const Structure& structure, Coefficient c,
                                      const Eigen::VectorXd& p, const FitData& data,
                                      const FitOptions& options) {
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.max_num_iterations = options.max_iterations;
  // Tolerances. Ceres's gradient test is absolute (max |J^T r|); roundoff in J^T r at
  // the optimum grows with the size of J and of r, so the tolerance is set 1e-10 above
  // that scale: a start already at the least-squares solution then converges at
  // iteration 0 instead of failing on steps whose model decrease is pure roundoff.
  so.function_tolerance = 1e-12;
  so.gradient_tolerance = gradient_tolerance(structure, c, p, data);
  so.parameter_tolerance = 1e-12;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  return so;
}

/// The parameters' covariance at the solution into r (stated-u and scaled); false with
/// r.message when it cannot be computed or is not finite.
bool parameter_covariance(const FitOptions& options, const ceres::Solver::Summary& summary,
                          Eigen::VectorXd& p, ceres::Problem& problem, FitResult& r) {
  const auto n = p.size();
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.min_reciprocal_condition_number =
      options.min_reciprocal_condition * options.min_reciprocal_condition;
  co.null_space_rank = 0;
  co.num_threads = 1;
  ceres::Covariance covariance(co);
  std::vector<std::pair<const double*, const double*>> blocks = {{p.data(), p.data()}};
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> cov(n, n);
  if (!covariance.Compute(blocks, &problem) ||
      !covariance.GetCovarianceBlock(p.data(), p.data(), cov.data())) {
    r.message = "ceres::Covariance (DENSE_SVD) failed: Jacobian rank deficient at the solution";
    return false;
  }
  r.covariance_stated_u = cov;
  // Scale by s^2 when the residuals say the stated u are too small (Birge ratio). With
  // a robust loss, s^2 uses the robustified cost so an outlier does not inflate it.
  const double s2 = options.loss == Loss::kNone ? r.reduced_chi2 : 2.0 * summary.final_cost / r.dof;
  r.scale = s2 > 1.0 ? s2 : 1.0;
  r.covariance_scaled = s2 > 1.0;
  r.covariance = r.covariance_stated_u * r.scale;
  if (!r.covariance.allFinite()) {
    r.message = "covariance is not finite";
    return false;
  }
  return true;
}

}  // namespace

FitResult fit_structure(const Structure& structure, Coefficient c, const FitData& data,
                        const FitOptions& options, const Eigen::VectorXd* initial) {
  FitResult r;
  const int n = structure.parameter_count(c);
  r.n = static_cast<int>(data.y.size());
  if (!structure.applies_to(c)) {
    r.message = fmt::format("structure {} does not apply to {}", structure.label(), aero::name(c));
    return r;
  }
  if (structure.kind == StructureKind::kZero) {
    zero_structure_fit(data, r);
    return r;
  }
  r.held = held_parameters(structure, c, data.alpha_rad);
  const int n_eff = n - static_cast<int>(r.held.size());
  if (r.n <= n_eff) {
    r.message = fmt::format("too few points: {} points for {} parameters", r.n, n_eff);
    return r;
  }
  if (structure.kind == StructureKind::kPolar && data.cz.size() != data.y.size()) {
    r.message = "the polar form needs the fitted Cz at every point";
    return r;
  }
  r.dof = r.n - n_eff;
  const auto check_rank = [&](const Eigen::VectorXd& p) {
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(
        drop_columns(weighted_jacobian(structure, c, p, data), r.held));
    const auto& sv = svd.singularValues();
    const double smax = sv[0];
    const double smin = sv[sv.size() - 1];
    r.condition_number = smin > 0.0 ? smax / smin : std::numeric_limits<double>::infinity();
    if (!(smax > 0.0) || !(smin / smax >= options.min_reciprocal_condition)) {
      r.message = fmt::format(
          "rank deficient: weighted Jacobian sigma_min/sigma_max = {:.3g} < {:.3g} "
          "(parameters not identifiable from these points)",
          smax > 0.0 ? smin / smax : 0.0, options.min_reciprocal_condition);
      return false;
    }
    return true;
  };
  Eigen::VectorXd p =
      initial != nullptr && initial->size() == n ? *initial : initial_guess(structure, c, n, data);
  if (structure.kind != StructureKind::kPolar && !check_rank(p)) {
    return r;
  }
  if (!p.allFinite()) {
    p.setZero();
  }
  for (const int j : r.held) {
    p[j] = 0.0;
  }

  ceres::Problem::Options problem_options;
  problem_options.enable_fast_removal = false;
  ceres::Problem problem(problem_options);
  add_point_residuals(structure, c, data, options, n, r.held, p, problem);
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options(structure, c, p, data, options), &problem, &summary);
  r.termination = ceres::TerminationTypeToString(summary.termination_type);
  r.iterations = static_cast<int>(summary.iterations.size());
  if (summary.termination_type != ceres::CONVERGENCE) {
    r.message = fmt::format("Ceres did not converge ({}): {}", r.termination, summary.message);
    return r;
  }
  if (!p.allFinite()) {
    r.message = "Ceres converged to non-finite parameters";
    return r;
  }
  if (structure.kind == StructureKind::kPolar && !check_rank(p)) {
    return r;
  }
  r.parameters = p;
  const Eigen::VectorXd f = predict(structure, c, p, data);
  r.residuals = data.y - f;
  r.weighted_residuals = r.residuals.cwiseQuotient(data.u);
  r.chi2 = r.weighted_residuals.squaredNorm();
  r.reduced_chi2 = r.chi2 / r.dof;
  if (options.compute_covariance && !parameter_covariance(options, summary, p, problem, r)) {
    return r;
  }
  r.ok = true;
  r.message = "converged";
  return r;
}

}  // namespace sitfly::identification
