// Multi-model inference for one coefficient: the curve and its band averaged over the
// candidate structures (Buckland, Burnham & Augustin, Biometrics 53 (1997) 603; Burnham
// & Anderson, Model Selection and Multimodel Inference, 2nd ed. 2002, sec. 4.3.2).
//
// Weights from an information criterion S (BIC or AICc, dimensionless), over the
// accepted candidates i:
//
//   w_i = exp(-(S_i - S_min)/2) / sum_k exp(-(S_k - S_min)/2)    (B&A eq. 4.2 / 6.4)
//
// BIC weights approximate posterior model probabilities with equal priors (Kass &
// Raftery 1995); AICc weights are Akaike weights. The averaged curve is
// f = sum_i w_i f_i and its unconditional band u = sum_i w_i sqrt(var_i + (f_i - f)^2)
// (aero/model.hpp evaluates both). Members whose weight is below `min_weight` are left
// out and the others renormalised (an Occam's window, Madigan & Raftery 1994, with a
// much smaller cut than their 1/20 so the average is nearly the full one); the
// selected structure is always kept.
//
// The zero structure is never a member: whether a coefficient exists at all is decided
// by selection (identify.hpp); when the selected structure is zero the coefficient is
// zero (f = 0, u = 0), otherwise its shape is averaged over the non-null structures.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "aero/model.hpp"
#include "identification/fit.hpp"

namespace sitfly::identification {

enum class Averaging { kNone, kBIC, kAICc };
std::string_view averaging_name(Averaging a);  ///< "none", "bic", "aicc"
/// The inverse of averaging_name(); nullopt for any other text.
std::optional<Averaging> averaging_from_name(std::string_view name);

/// One weighted member: its structure, its fit (parameters, covariance), its weight.
struct WeightedFit {
  aero::Structure structure;
  const FitResult* fit = nullptr;
  double weight = 0.0;
  bool selected = false;
};

/// ln sum_i exp(x_i), stable; -inf for an empty list.
double log_sum_exp(const std::vector<double>& x);

/// w_i from criterion scores S_i (lower is better); non-finite scores get weight 0.
std::vector<double> criterion_weights(const std::vector<double>& scores);

/// Drop members below min_weight (never the selected one) and renormalise to sum 1.
std::vector<WeightedFit> prune(const std::vector<WeightedFit>& members, double min_weight);

/// The coefficient model of the members (weights summing to 1): the selected structure
/// alone when it is the only member, else the averaged form with concatenated
/// parameters and a block-diagonal covariance (model.hpp). Range and fit JSON are left
/// to the caller.
aero::CoefficientModel combine(aero::Coefficient c, const std::vector<WeightedFit>& members);

}  // namespace sitfly::identification
