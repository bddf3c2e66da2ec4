// Structure selection for one coefficient of one configuration: every candidate is
// fitted (fit.hpp), scored by four criteria and checked for residual patterns; the
// configured criterion picks the winner.
//
// Candidates (hierarchical: every order includes all lower terms of its family):
//   zero (f = 0, no parameter: the bottom of every hierarchy, its criteria computed with
//   p = 0), fourier-0 .. fourier-K, polynomial-1 .. polynomial-K (polynomial-0 equals
//   fourier-0 and is not repeated), crossflow, polar (Cx only, needs Cz). The joint
//   cross-flow fit of Cx and Cz together is a candidate of the PAIR, scored by
//   joint_crossflow_candidate() so that it compares with the sum of the two
//   coefficients' per-coefficient scores (identify.hpp decides between them).
// An order is tried only when the data can carry it: p + 3 <= N points and
// p <= (distinct alpha values) - 2; the others are logged as "not tried".
//
// Criteria (all computed and logged; lower is better), with N points, p parameters,
// WSSR = sum ((y - f)/u)^2 of the fit, K = p + 1 (the residual scale is estimated):
//   cv    mean weighted squared prediction error of held-out points: leave-one-run-out
//         with >= min_runs_for_loro runs, else k-fold over alpha ranks (fold = rank mod k)
//   aicc  N ln(WSSR/N) + 2K + 2K(K+1)/(N-K-1)      (Hurvich & Tsai 1989; Burnham &
//                                                  Anderson 2002 eq. 2.14 for LS)
//   bic   N ln(WSSR/N) + K ln N                   (Schwarz 1978)
//   pse   WSSR/N + sigma2_max p / N, sigma2_max = sum w (y - ybar_w)^2 / N
//         (Morelli's predicted square error, Klein & Morelli eq. 5.98; with the variance
//         of the data as its bound it over-penalises, so underfits short sweeps)
// WSSR is floored at 1e-20 of the weighted sum of squares of y so noise-free data do
// not give ln 0. Parsimony: among the candidates scoring within parsimony_margin() of
// the best, the one with the fewest parameters is chosen (with 10-15 candidates, the
// plain minimum picks a spurious higher-order model on pure noise far too often).
//
// The default criterion is BIC: on synthetic sweeps of known structure it picks the
// true structure most often (tests/identification/selection_test.cpp,
// CriteriaComparison, logs the counts).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "identification/fit.hpp"

namespace sitfly::identification {

enum class Criterion { kCrossValidation, kAICc, kBIC, kPSE };
std::string_view criterion_name(Criterion c);  ///< "cv", "aicc", "bic", "pse"
std::optional<Criterion> criterion_from_name(std::string_view name);
/// A family of candidates by name: "fourier", "polynomial", "crossflow", "polar";
/// nullopt for any other text.
std::optional<aero::StructureKind> family_from_name(std::string_view name);

/// Residual patterns in alpha order (the structure looks inadequate when the residual
/// signs form too few runs).
struct ResidualTests {
  double durbin_watson = 2.0;  ///< sum (e_t - e_{t-1})^2 / sum e_t^2 (Durbin & Watson 1950)
  int runs = 0;                ///< sign runs of the residuals (Wald & Wolfowitz 1940)
  int n_positive = 0;
  int n_negative = 0;
  double runs_expected = 0.0;  ///< 2 n+ n- / n + 1
  double runs_z = 0.0;         ///< normal approximation of the runs count
  bool inadequate = false;     ///< runs_z < -1.645 (too few runs, one-sided 5 %)
};
ResidualTests residual_tests(const Eigen::VectorXd& alpha_rad,
                             const Eigen::VectorXd& weighted_residuals);

struct Scores {
  double cv = 0.0;
  double cv_se = 0.0;  ///< standard error of cv (spread of the per-point errors / sqrt N)
  bool cv_ok = false;  ///< every fold refit converged
  double aicc = 0.0;
  double bic = 0.0;
  double pse = 0.0;
};
double score(const Scores& s, Criterion c);
/// How much worse than the best a simpler candidate may score and still be preferred
/// (parsimony): 2 for aicc and bic (Burnham & Anderson 2002 sec. 2.6: Delta < 2 is no
/// real evidence against the simpler model; Kass & Raftery 1995 for BIC), one standard
/// error of the best candidate's cv (the one-standard-error rule, Hastie, Tibshirani &
/// Friedman, Elements of Statistical Learning, sec. 7.10), 0 for pse.
double parsimony_margin(const Scores& best, Criterion c);

struct SelectionOptions {
  /// Families tried (default all four).
  std::vector<aero::StructureKind> families = {
      aero::StructureKind::kFourier, aero::StructureKind::kPolynomial,
      aero::StructureKind::kCrossFlow, aero::StructureKind::kPolar};
  int max_fourier_order = 4;     ///< highest harmonic tried
  int max_polynomial_order = 5;  ///< highest degree tried
  Criterion criterion = Criterion::kBIC;
  /// Multiplier of parsimony_margin() (0: plain minimum of the criterion).
  double parsimony = 1.0;
  /// Offer the zero structure (f = 0) at the bottom of every hierarchy.
  bool include_zero = true;
  int cv_folds = 5;           ///< k of the k-fold scheme
  int min_runs_for_loro = 3;  ///< leave-one-run-out needs at least this many runs
  FitOptions fit;
};

struct Candidate {
  aero::Structure structure;
  int parameter_count = 0;
  enum class Status { kNotTried, kRefused, kAccepted } status = Status::kNotTried;
  std::string reason;
  FitResult fit;
  Scores scores;
  ResidualTests residuals;
};

struct SelectionResult {
  bool ok = false;
  std::string message;
  std::vector<Candidate> candidates;
  int chosen = -1;  ///< index into candidates
  std::string cv_scheme;
  int n_points = 0;
  int n_runs = 0;
  int n_distinct_alpha = 0;
};

/// The candidates for coefficient `c` under `options` (polar only when `has_cz`).
std::vector<aero::Structure> candidate_structures(aero::Coefficient c,
                                                  const SelectionOptions& options, bool has_cz);

/// Fit and score `structures` (or every candidate_structures() when empty) on `data`;
/// `run_of_point[i]` is the run index of point i (for leave-one-run-out).
SelectionResult select_structure(aero::Coefficient c, const FitData& data,
                                 const std::vector<int>& run_of_point,
                                 const SelectionOptions& options,
                                 const std::vector<aero::Structure>& structures = {});

/// The joint cross-flow candidate of the Cx+Cz pair: one parameter vector
/// (CA0, CA1, CN1, CN2) fitted to the stacked weighted residuals of Cx and Cz. Its scores
/// are built per coefficient so that they compare with score_x + score_z of two
/// per-coefficient candidates (each with its own residual scale, K = p + 1):
///   aicc = sum_c n_c ln(WSSR_c/n_c) + 2K + 2K(K+1)/(N-K-1),  K = 4 + 2, N = n_x + n_z
///   bic  = sum_c n_c ln(WSSR_c/n_c) + 4 ln(N/2) + ln n_x + ln n_z
///          (= (4 + 2) ln n when n_x = n_z = n, like two per-coefficient BICs)
///   pse  = sum_c (WSSR_c/n_c + sigma2_max,c (4/2)/n_c)
///   cv   = PRESS_x/n_x + PRESS_z/n_z (folds as select_structure(), refits of the pair),
///          cv_se = sqrt(cv_se,x^2 + cv_se,z^2)
/// `residuals_x`/`residuals_z` get the residual tests of each coefficient's part.
Candidate joint_crossflow_candidate(const FitData& x, const std::vector<int>& run_x,
                                    const FitData& z, const std::vector<int>& run_z,
                                    const SelectionOptions& options, ResidualTests* residuals_x,
                                    ResidualTests* residuals_z);

/// Index of the candidate `criterion` picks among the accepted ones of `result`
/// (fewest parameters within parsimony_margin() of the lowest score), or -1 when none
/// is accepted.
int choose(const SelectionResult& result, Criterion criterion, double parsimony = 1.0);

}  // namespace sitfly::identification
