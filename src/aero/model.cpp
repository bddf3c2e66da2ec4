// Names, structures and evaluation of the identified coefficient model (model.hpp).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "aero/model.hpp"

namespace sitfly::aero {

std::string Structure::label() const {
  switch (kind) {
    case StructureKind::kFourier:
      return fmt::format("fourier-{}", order);
    case StructureKind::kPolynomial:
      return fmt::format("polynomial-{}", order);
    case StructureKind::kCrossFlow:
      return "crossflow";
    case StructureKind::kPolar:
      return "polar";
    case StructureKind::kZero:
      return "zero";
    case StructureKind::kCrossFlowJoint:
      return "crossflow-joint";
  }
  return "?";
}

bool Structure::applies_to(Coefficient c) const {
  switch (kind) {
    case StructureKind::kPolar:
      return c == Coefficient::Cx;
    case StructureKind::kCrossFlowJoint:
      return c == Coefficient::Cx || c == Coefficient::Cz;
    case StructureKind::kFourier:
    case StructureKind::kPolynomial:
      return order >= 0;
    case StructureKind::kCrossFlow:
    case StructureKind::kZero:
      return true;
  }
  return false;
}

int Structure::parameter_count(Coefficient c) const {
  if (!applies_to(c)) {
    return 0;
  }
  switch (kind) {
    case StructureKind::kFourier:
      return order >= 0 ? 1 + 2 * order : 0;
    case StructureKind::kPolynomial:
      return order >= 0 ? order + 1 : 0;
    case StructureKind::kCrossFlow:
      return (c == Coefficient::Cx || c == Coefficient::Cz) ? 4 : 3;
    case StructureKind::kPolar:
      return 3;
    case StructureKind::kZero:
      return 0;
    case StructureKind::kCrossFlowJoint:
      return 4;
  }
  return 0;
}

std::optional<Structure> parse_structure(std::string_view label) {
  if (label == "crossflow") {
    return Structure{StructureKind::kCrossFlow, 0};
  }
  if (label == "polar") {
    return Structure{StructureKind::kPolar, 0};
  }
  if (label == "zero") {
    return Structure{StructureKind::kZero, 0};
  }
  if (label == "crossflow-joint") {
    return Structure{StructureKind::kCrossFlowJoint, 0};
  }
  const auto parse_order = [](std::string_view digits) -> std::optional<int> {
    int v = 0;
    const auto* end = digits.data() + digits.size();
    const auto r = std::from_chars(digits.data(), end, v);
    if (digits.empty() || r.ec != std::errc{} || r.ptr != end || v < 0 || v > 64) {
      return std::nullopt;
    }
    return v;
  };
  for (const auto& [prefix, kind] :
       {std::pair<std::string_view, StructureKind>{"fourier-", StructureKind::kFourier},
        std::pair<std::string_view, StructureKind>{"polynomial-", StructureKind::kPolynomial}}) {
    if (label.substr(0, prefix.size()) == prefix) {
      if (auto order = parse_order(label.substr(prefix.size()))) {
        return Structure{kind, *order};
      }
      return std::nullopt;
    }
  }
  return std::nullopt;
}

std::vector<std::string> structure_parameter_names(const Structure& structure, Coefficient c) {
  std::vector<std::string> out;
  switch (structure.kind) {
    case StructureKind::kFourier:
      out.emplace_back("a0");
      for (int k = 1; k <= structure.order; ++k) {
        out.push_back(fmt::format("a{}", k));
        out.push_back(fmt::format("b{}", k));
      }
      break;
    case StructureKind::kPolynomial:
      for (int k = 0; k <= structure.order; ++k) {
        out.push_back(fmt::format("p{}", k));
      }
      break;
    case StructureKind::kCrossFlow:
      if (c == Coefficient::Cx || c == Coefficient::Cz) {
        out = {"CA0", "CA1", "CN1", "CN2"};
      } else {
        out = {"m0", "m1", "m2"};
      }
      break;
    case StructureKind::kCrossFlowJoint:
      if (c == Coefficient::Cx || c == Coefficient::Cz) {
        out = {"CA0", "CA1", "CN1", "CN2"};
      }
      break;
    case StructureKind::kZero:
      break;
    case StructureKind::kPolar:
      if (c == Coefficient::Cx) {
        out = {"Cx0", "k", "Cz0"};
      }
      break;
  }
  return out;
}

double structure_value_and_gradient(const Structure& structure, Coefficient c,
                                    const Eigen::VectorXd& p, double alpha_rad, double cz,
                                    Eigen::VectorXd* gradient, double* dvalue_dcz) {
  const int n = structure.parameter_count(c);
  if (!structure.applies_to(c) || p.size() != n) {
    throw std::invalid_argument(fmt::format("structure {} does not fit {} with {} parameters",
                                            structure.label(), name(c), p.size()));
  }
  const double value = evaluate_structure<double>(structure, c, p.data(), alpha_rad, cz);
  double dcz = 0.0;
  if (gradient != nullptr) {
    gradient->resize(n);
    if (structure.kind == StructureKind::kPolar) {
      // d/dp of Cx0 + k (cz - Cz0)^2.
      const double d = cz - p[2];
      (*gradient) << 1.0, d * d, -2.0 * p[1] * d;
    } else {
      // Linear in p: the gradient is the basis, i.e. the value at unit vectors.
      Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
      for (int i = 0; i < n; ++i) {
        e[i] = 1.0;
        (*gradient)[i] = evaluate_structure<double>(structure, c, e.data(), alpha_rad, cz);
        e[i] = 0.0;
      }
    }
  }
  if (structure.kind == StructureKind::kPolar) {
    dcz = 2.0 * p[1] * (cz - p[2]);
  }
  if (dvalue_dcz != nullptr) {
    *dvalue_dcz = dcz;
  }
  return value;
}

namespace {

double clamp_to(const CoefficientModel& m, double alpha_rad) {
  return std::clamp(alpha_rad, m.alpha_min_rad, m.alpha_max_rad);
}

}  // namespace

double Model::value(Coefficient c, double alpha_rad) const {
  const auto it = coefficients.find(c);
  if (it == coefficients.end()) {
    return 0.0;
  }
  const CoefficientModel& m = it->second;
  const double a = clamp_to(m, alpha_rad);
  if (m.members.empty()) {
    const double cz = m.structure.kind == StructureKind::kPolar ? value(Coefficient::Cz, a) : 0.0;
    return evaluate_structure<double>(m.structure, c, m.parameters.data(), a, cz);
  }
  double sum = 0.0;
  for (const auto& mem : m.members) {
    const double cz = mem.structure.kind == StructureKind::kPolar ? value(Coefficient::Cz, a) : 0.0;
    sum += mem.weight *
           evaluate_structure<double>(mem.structure, c, m.parameters.data() + mem.offset, a, cz);
  }
  return sum;
}

CoefficientValues Model::evaluate(double alpha_rad) const {
  CoefficientValues out;
  for (const Coefficient c : kAllCoefficients) {
    out.C[c] = value(c, alpha_rad);
  }
  out.in_range = !coefficients.empty();
  for (const auto& [c, m] : coefficients) {
    if (alpha_rad < m.alpha_min_rad || alpha_rad > m.alpha_max_rad) {
      out.in_range = false;
    }
  }
  return out;
}

namespace {

/// Value and variance of one structure whose parameters start at p0 with covariance
/// block cov (first-order propagation; the polar adds Cz's band by the chain rule, the
/// two fits treated as independent).
std::pair<double, double> member_value_and_variance(const Model& model, Coefficient c,
                                                    const Structure& s, const Eigen::VectorXd& p,
                                                    const Eigen::MatrixXd& cov, double a) {
  const bool polar = s.kind == StructureKind::kPolar;
  const double cz = polar ? model.value(Coefficient::Cz, a) : 0.0;
  Eigen::VectorXd g;
  double dcz = 0.0;
  const double f = structure_value_and_gradient(s, c, p, a, cz, &g, &dcz);
  double var = 0.0;
  if (cov.rows() == g.size() && cov.cols() == g.size() && g.size() > 0) {
    var = g.dot(cov * g);
  }
  if (polar) {
    const double u_cz = model.standard_uncertainty(Coefficient::Cz, a);
    var += dcz * dcz * u_cz * u_cz;
  }
  return {f, std::max(var, 0.0)};
}

}  // namespace

Band Model::band(Coefficient c, double alpha_rad) const {
  Band b;
  const auto it = coefficients.find(c);
  if (it == coefficients.end()) {
    return b;
  }
  const CoefficientModel& m = it->second;
  const double a = clamp_to(m, alpha_rad);
  const auto joint_factor = [](const Structure& s) {
    return s.kind == StructureKind::kCrossFlowJoint ? 0.5 : 1.0;
  };
  if (m.members.empty()) {
    const auto [f, var] =
        member_value_and_variance(*this, c, m.structure, m.parameters, m.covariance, a);
    b.value = f;
    b.u = b.u_within = std::sqrt(var);
    b.effective_parameters = joint_factor(m.structure) * static_cast<double>(m.parameters.size());
    return b;
  }
  // Buckland et al. 1997 eq. (3); Burnham & Anderson 2002 eq. 4.9.
  std::vector<std::pair<double, double>> fv;
  for (const auto& mem : m.members) {
    fv.push_back(member_value_and_variance(
        *this, c, mem.structure, m.parameters.segment(mem.offset, mem.count),
        m.covariance.block(mem.offset, mem.offset, mem.count, mem.count), a));
    b.value += mem.weight * fv.back().first;
    b.effective_parameters += mem.weight * joint_factor(mem.structure) * mem.count;
  }
  for (std::size_t i = 0; i < fv.size(); ++i) {
    const double w = m.members[i].weight;
    const double d = fv[i].first - b.value;
    b.u += w * std::sqrt(fv[i].second + d * d);
    b.u_within += w * std::sqrt(fv[i].second);
    b.spread += w * std::abs(d);
  }
  return b;
}

double Model::standard_uncertainty(Coefficient c, double alpha_rad) const {
  return band(c, alpha_rad).u;
}

std::pair<double, double> Model::alpha_range_rad() const {
  if (coefficients.empty()) {
    return {0.0, 0.0};
  }
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  for (const auto& [c, m] : coefficients) {
    lo = std::max(lo, m.alpha_min_rad);
    hi = std::min(hi, m.alpha_max_rad);
  }
  return {lo, hi};
}

}  // namespace sitfly::aero
