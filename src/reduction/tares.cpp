// Spec steps 3 and 4: tares.hpp.
#include "reduction/tares.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <Eigen/Geometry>

#include "common/units.hpp"
#include "reduction/transfer.hpp"

namespace sitfly::reduction {

namespace {
constexpr double kSameAngle_deg = 1e-6;
}

TareTable::TareTable(std::vector<TarePoint> points, double tolerance_deg)
    : tolerance_deg_(tolerance_deg) {
  std::stable_sort(points.begin(), points.end(), [](const TarePoint& a, const TarePoint& b) {
    return a.beta_deg < b.beta_deg || (a.beta_deg == b.beta_deg && a.alpha_deg < b.alpha_deg);
  });
  // Group into beta levels, then merge equal alphas (averaging) within each level.
  std::size_t i = 0;
  while (i < points.size()) {
    std::size_t j = i;
    double beta_sum = 0.0;
    while (j < points.size() && points[j].beta_deg - points[i].beta_deg <= kSameAngle_deg) {
      beta_sum += points[j].beta_deg;
      ++j;
    }
    std::vector<TarePoint> level(points.begin() + static_cast<std::ptrdiff_t>(i),
                                 points.begin() + static_cast<std::ptrdiff_t>(j));
    std::stable_sort(level.begin(), level.end(), [](const TarePoint& a, const TarePoint& b) {
      return a.alpha_deg < b.alpha_deg;
    });
    Level out;
    out.beta_deg = beta_sum / static_cast<double>(j - i);
    std::size_t a = 0;
    while (a < level.size()) {
      std::size_t b = a;
      Vector6d sum = Vector6d::Zero();
      double alpha_sum = 0.0;
      while (b < level.size() && level[b].alpha_deg - level[a].alpha_deg <= kSameAngle_deg) {
        sum += level[b].loads;
        alpha_sum += level[b].alpha_deg;
        ++b;
      }
      const auto n = static_cast<double>(b - a);
      out.alpha_deg.push_back(alpha_sum / n);
      out.loads.emplace_back(sum / n);
      a = b;
    }
    levels_.push_back(std::move(out));
    i = j;
  }
}

std::optional<Vector6d> TareTable::along_alpha(const Level& level, double alpha_deg,
                                               std::string& why) const {
  const auto& x = level.alpha_deg;
  if (alpha_deg < x.front() - tolerance_deg_ || alpha_deg > x.back() + tolerance_deg_) {
    why = fmt::format("alpha {} deg is outside the tare sweep [{}, {}] deg (tolerance {} deg)",
                      alpha_deg, x.front(), x.back(), tolerance_deg_);
    return std::nullopt;
  }
  if (alpha_deg <= x.front()) {
    return level.loads.front();
  }
  if (alpha_deg >= x.back()) {
    return level.loads.back();
  }
  const auto it = std::upper_bound(x.begin(), x.end(), alpha_deg);
  const auto k = static_cast<std::size_t>(it - x.begin());
  const double w = (alpha_deg - x[k - 1]) / (x[k] - x[k - 1]);
  return Vector6d(level.loads[k - 1] + w * (level.loads[k] - level.loads[k - 1]));
}

std::optional<Vector6d> TareTable::at(double alpha_deg, double beta_deg, std::string& why) const {
  if (levels_.empty()) {
    why = "the tare table is empty";
    return std::nullopt;
  }
  if (levels_.size() == 1) {
    return along_alpha(levels_.front(), alpha_deg, why);
  }
  const double lo = levels_.front().beta_deg;
  const double hi = levels_.back().beta_deg;
  if (beta_deg < lo - tolerance_deg_ || beta_deg > hi + tolerance_deg_) {
    why = fmt::format("beta {} deg is outside the tare sweep [{}, {}] deg (tolerance {} deg)",
                      beta_deg, lo, hi, tolerance_deg_);
    return std::nullopt;
  }
  if (beta_deg <= lo) {
    return along_alpha(levels_.front(), alpha_deg, why);
  }
  if (beta_deg >= hi) {
    return along_alpha(levels_.back(), alpha_deg, why);
  }
  std::size_t k = 1;
  while (levels_[k].beta_deg < beta_deg) {
    ++k;
  }
  const auto a = along_alpha(levels_[k - 1], alpha_deg, why);
  const auto b = along_alpha(levels_[k], alpha_deg, why);
  if (!a || !b) {
    return std::nullopt;
  }
  const double w =
      (beta_deg - levels_[k - 1].beta_deg) / (levels_[k].beta_deg - levels_[k - 1].beta_deg);
  return Vector6d(*a + w * (*b - *a));
}

Vector6d analytic_weight_tare(double mass_kg, const Eigen::Vector3d& cg_from_bmc_m,
                              double alpha_rad, double beta_rad, campaign::BalanceAxes axes) {
  const Eigen::Vector3d weight_T(0.0, 0.0, mass_kg * kStandardGravity_mps2);
  auto loads = [&](double a, double b) {
    const Eigen::Matrix3d R_BT = body_from_tunnel(a, b);
    Vector6d w;
    if (axes == campaign::BalanceAxes::kBody) {
      const Eigen::Vector3d F_B = R_BT * weight_T;
      w << F_B, cg_from_bmc_m.cross(F_B);
    } else {
      const Eigen::Vector3d c_T = R_BT.transpose() * cg_from_bmc_m;
      w << weight_T, c_T.cross(weight_T);
    }
    return w;
  };
  return loads(alpha_rad, beta_rad) - loads(0.0, 0.0);
}

}  // namespace sitfly::reduction
