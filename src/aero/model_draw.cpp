// draw_parameters(): one Monte Carlo draw of an identified model (model.hpp).
#include <cmath>

#include <Eigen/Eigenvalues>

#include "aero/model.hpp"

namespace sitfly::aero {
namespace {

/// p + V sqrt(D) z for covariance `cov` (symmetric eigen-decomposition, so a
/// semi-definite covariance is fine; negative round-off eigenvalues are clipped).
Eigen::VectorXd draw_block(const Eigen::VectorXd& p, const Eigen::MatrixXd& cov,
                           const std::function<double()>& normal) {
  if (p.size() == 0 || cov.rows() != p.size() || cov.cols() != p.size()) {
    return p;
  }
  const Eigen::MatrixXd sym = 0.5 * (cov + cov.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(sym);
  const Eigen::VectorXd sd = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  Eigen::VectorXd z(p.size());
  for (Eigen::Index i = 0; i < z.size(); ++i) {
    z[i] = normal();
  }
  return p + eig.eigenvectors() * sd.cwiseProduct(z);
}

/// A uniform in (0, 1) from a standard normal deviate: Phi(z).
double uniform_from(const std::function<double()>& normal) {
  return 0.5 * std::erfc(-normal() / std::sqrt(2.0));
}

/// Index of the member picked by uniform u among `members` (cumulative weights);
/// `exclude_joint` leaves the crossflow-joint member out (weights renormalised).
std::size_t pick(const std::vector<AverageMember>& members, double u, bool exclude_joint) {
  double total = 0.0;
  for (const auto& m : members) {
    if (!(exclude_joint && m.structure.kind == StructureKind::kCrossFlowJoint)) {
      total += m.weight;
    }
  }
  double acc = 0.0;
  std::size_t last = 0;
  for (std::size_t i = 0; i < members.size(); ++i) {
    if (exclude_joint && members[i].structure.kind == StructureKind::kCrossFlowJoint) {
      continue;
    }
    last = i;
    acc += members[i].weight / total;
    if (u < acc) {
      return i;
    }
  }
  return last;
}

/// The coefficient reduced to member i alone.
CoefficientModel only_member(const CoefficientModel& cm, std::size_t i) {
  CoefficientModel out = cm;
  const AverageMember& m = cm.members[i];
  out.structure = m.structure;
  out.parameters = cm.parameters.segment(m.offset, m.count);
  out.covariance = cm.covariance.block(m.offset, m.offset, m.count, m.count);
  out.parameter_names.assign(cm.parameter_names.begin() + m.offset,
                             cm.parameter_names.begin() + m.offset + m.count);
  out.members.clear();
  return out;
}

double joint_weight(const CoefficientModel& cm) {
  for (const auto& m : cm.members) {
    if (m.structure.kind == StructureKind::kCrossFlowJoint) {
      return m.weight;
    }
  }
  return cm.structure.kind == StructureKind::kCrossFlowJoint ? 1.0 : 0.0;
}

}  // namespace

Model draw_parameters(const Model& model, const std::function<double()>& standard_normal) {
  Model out = model;
  // Structure pick: the Cx+Cz pair picks the joint member together (same weight in both).
  const bool pair = out.has(Coefficient::Cx) && out.has(Coefficient::Cz);
  bool joint_picked = false;
  if (pair) {
    const double wj = joint_weight(out.coefficients.at(Coefficient::Cx));
    if (wj > 0.0 && wj < 1.0) {
      joint_picked = uniform_from(standard_normal) < wj;
    } else {
      joint_picked = wj >= 1.0;
    }
  }
  for (auto& [c, cm] : out.coefficients) {
    if (cm.members.empty()) {
      continue;
    }
    const bool in_pair = pair && (c == Coefficient::Cx || c == Coefficient::Cz);
    std::size_t k = 0;
    if (in_pair && joint_picked) {
      for (std::size_t i = 0; i < cm.members.size(); ++i) {
        if (cm.members[i].structure.kind == StructureKind::kCrossFlowJoint) {
          k = i;
        }
      }
    } else {
      k = pick(cm.members, uniform_from(standard_normal), in_pair);
    }
    cm = only_member(cm, k);
  }
  // Parameters: the joint block once for both coefficients, the others independently.
  bool joint_drawn = false;
  Eigen::VectorXd joint;
  for (auto& [c, cm] : out.coefficients) {
    if (cm.structure.kind == StructureKind::kCrossFlowJoint) {
      if (!joint_drawn) {
        joint = draw_block(cm.parameters, cm.covariance, standard_normal);
        joint_drawn = true;
      }
      cm.parameters = joint;
    } else {
      cm.parameters = draw_block(cm.parameters, cm.covariance, standard_normal);
    }
  }
  return out;
}

}  // namespace sitfly::aero
