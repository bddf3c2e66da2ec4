#include "identification/averaging.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sitfly::identification {

std::string_view averaging_name(Averaging a) {
  switch (a) {
    case Averaging::kNone:
      return "none";
    case Averaging::kBIC:
      return "bic";
    case Averaging::kAICc:
      return "aicc";
  }
  return "?";
}

std::optional<Averaging> averaging_from_name(std::string_view name) {
  for (const auto a : {Averaging::kNone, Averaging::kBIC, Averaging::kAICc}) {
    if (averaging_name(a) == name) {
      return a;
    }
  }
  return std::nullopt;
}

double log_sum_exp(const std::vector<double>& x) {
  double m = -std::numeric_limits<double>::infinity();
  for (const double v : x) {
    m = std::max(m, v);
  }
  if (!std::isfinite(m)) {
    return m;
  }
  double s = 0.0;
  for (const double v : x) {
    s += std::exp(v - m);
  }
  return m + std::log(s);
}

std::vector<double> criterion_weights(const std::vector<double>& scores) {
  std::vector<double> l;
  l.reserve(scores.size());
  for (const double s : scores) {
    l.push_back(std::isfinite(s) ? -0.5 * s : -std::numeric_limits<double>::infinity());
  }
  const double z = log_sum_exp(l);
  std::vector<double> w;
  w.reserve(l.size());
  for (const double v : l) {
    w.push_back(std::isfinite(z) ? std::exp(v - z) : 0.0);
  }
  return w;
}

std::vector<WeightedFit> prune(const std::vector<WeightedFit>& members, double min_weight) {
  std::vector<WeightedFit> kept;
  double total = 0.0;
  for (const auto& m : members) {
    if (m.selected || m.weight >= min_weight) {
      total += m.weight;
      kept.push_back(m);
    }
  }
  for (auto& m : kept) {
    m.weight = total > 0.0 ? m.weight / total : 1.0 / static_cast<double>(kept.size());
  }
  return kept;
}

aero::CoefficientModel combine(aero::Coefficient c, const std::vector<WeightedFit>& members) {
  aero::CoefficientModel cm;
  const WeightedFit* selected = nullptr;
  for (const auto& m : members) {
    if (m.selected) {
      selected = &m;
    }
  }
  if (selected == nullptr) {
    selected = &members.front();
  }
  cm.structure = selected->structure;
  if (members.size() == 1) {
    cm.parameter_names = aero::structure_parameter_names(cm.structure, c);
    cm.parameters = selected->fit->parameters;
    cm.covariance = selected->fit->covariance;
    return cm;
  }
  Eigen::Index total = 0;
  for (const auto& m : members) {
    total += m.fit->parameters.size();
  }
  cm.parameters = Eigen::VectorXd::Zero(total);
  cm.covariance = Eigen::MatrixXd::Zero(total, total);
  Eigen::Index offset = 0;
  for (const auto& m : members) {
    const Eigen::Index k = m.fit->parameters.size();
    cm.parameters.segment(offset, k) = m.fit->parameters;
    if (m.fit->covariance.rows() == k && m.fit->covariance.cols() == k) {
      cm.covariance.block(offset, offset, k, k) = m.fit->covariance;
    }
    const std::string label = m.structure.label();
    for (const auto& nm : aero::structure_parameter_names(m.structure, c)) {
      std::string full = label;
      full += ":";
      full += nm;
      cm.parameter_names.push_back(std::move(full));
    }
    cm.members.push_back({m.structure, m.weight, offset, k});
    offset += k;
  }
  return cm;
}

}  // namespace sitfly::identification
