// Variance shares of the Monte Carlo outputs: first-order and total Sobol indices of
// each drawn input (jumper_inputs.hpp), from the design of Saltelli et al. (2010).
//
// Design (Saltelli, Annoni, Azzini, Campolongo, Ratto & Tarantola, "Variance based
// sensitivity analysis of model output. Design and estimator for the total sensitivity
// index", Comput. Phys. Commun. 181 (2010) 259-270, sec. 2): two independent samples A
// and B of M jumpers each, and for every drawn input i the sample A_B^(i), the rows of A
// with input i taken from the same row of B. An input is a group (the fit's parameter
// vector, the 19 joint angles of the pose): Sobol indices of groups are defined the same
// way (Saltelli 2010, sec. 2). With f(.) an output (speed at an altitude, fall time,
// drift) and V its variance over A and B together:
//
//   first order  S_i  = (<y y'> - m^2) / (<(y^2 + y'^2)/2> - m^2),  y = f(B)_j,
//                y' = f(A_B^(i))_j (the pair shares input i), m = <(y + y')/2>, <.> the
//                mean over the M rows            (Janon, Klein, Lagnoux, Nodet & Prieur,
//                "Asymptotic normality and efficiency of two Sobol index estimators",
//                ESAIM: PS 18 (2014) 342-364, T_N; asymptotically efficient)
//   total        ST_i = (1/(2M)) sum_j (f(A)_j - f(A_B^(i))_j)^2 / V     (Jansen 1999,
//                                                               Saltelli 2010 Table 2 (f))
//
// For ST, f is centred on the mean of A and B first. S_i is the share of V that input i
// explains alone, ST_i the share it takes part in (with interactions); sum S_i <= 1, and
// 1 - sum S_i is the part due to interactions. first_order_se is S_i's standard error by
// the delta method (Janon et al. 2014, Prop. 2.2: sd of psi_j = y y' - S (y^2 + y'^2)/2
// over sqrt(M), divided by the pairs' variance): it goes to 0 as a share nears 1
// (psi_j -> 0), where Saltelli 2010's (b), (1/M) sum f(B) (f(A_B^(i)) - f(A)) / V, keeps a
// standard error of order 1/sqrt(M) (0.11 on a dominant share of 0.87 at M = 200); near
// 0 both are of order 1/sqrt(M). total_se is
// ST_i's from the spread of its M terms (sd / sqrt(M) / V; the error of V left out).
// Cost: M (k + 2) flights for k inputs.
//
// Runs. A Monte Carlo with N interval draws and Sobol base M <= N flies the runs
//   [0, N)                  A rows 0..N-1: the interval draws (draw k = A row k)
//   [N, N + M)              B rows 0..M-1
//   [N + M (1 + p), ...+M)  A_B^(i) rows, i the p-th drawn input
// so the interval draws are the same with or without Sobol, and the A of the design is
// the first M interval draws. A row k's seed is draw_seed(seed, k); B row k's is
// draw_seed(draw_seed(seed, -1), k) (an index no A row has).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "uncertainty/jumper_inputs.hpp"
#include "uncertainty/metrics.hpp"

namespace sitfly::uncertainty {

struct SobolDesign {
  long draws = 0;  ///< N, interval draws (A rows)
  long base = 0;   ///< M <= N; 0: no Sobol runs
  std::vector<Input> inputs;

  long total_runs() const;
  enum class Matrix { kA, kB, kAB };
  struct Run {
    Matrix matrix = Matrix::kA;
    long row = 0;
    int input_position = -1;  ///< p for kAB
  };
  Run run(long index) const;
  /// Per-input seeds of run `index` under master seed `seed`.
  InputSeeds seeds(std::uint64_t seed, long index) const;
  /// Throws sitfly::Error unless 0 <= base <= draws.
  void check() const;
};

struct VarianceShare {
  Input input = Input::kFit;
  double first_order = 0.0;
  double first_order_se = 0.0;
  double total = 0.0;
  double total_se = 0.0;
};

struct MetricShares {
  std::string name;
  std::string column;
  long rows = 0;                      ///< design rows where every run flew
  double variance = 0.0;              ///< V over A and B
  std::vector<VarianceShare> shares;  ///< one per drawn input, in the design's order
};

/// Indices of each metric (montecarlo.hpp's metric list) from a complete set of runs
/// (indices 0..total_runs-1, in order).
std::vector<MetricShares> variance_shares(const SobolDesign& design,
                                          const std::vector<DrawResult>& runs,
                                          const std::vector<double>& altitudes_m);

}  // namespace sitfly::uncertainty
