// The acceleration smoother: local quadratic least squares over a time window
// (smoother.hpp; Savitzky & Golay, Anal. Chem. 36:1627, 1964; Press et al., Numerical
// Recipes 3rd ed., sec. 14.9, for the unevenly spaced form used here).
#include <cmath>

#include <Eigen/Dense>

#include "common/units.hpp"
#include "jumplog/smoother.hpp"

namespace sitfly::jumplog {

std::vector<Eigen::Vector3d> smoothed_acceleration(const std::vector<GnssSample>& samples,
                                                   double half_window_s) {
  constexpr std::size_t kMinPoints = 5;
  std::vector<Eigen::Vector3d> out(samples.size(), Eigen::Vector3d::Constant(kNaN));
  // Usable samples with the index of their gap-free segment.
  std::vector<std::size_t> idx;
  std::vector<int> segment;
  int seg = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (!samples[i].usable()) {
      continue;
    }
    if ((samples[i].flags & kAfterGap) != 0) {
      ++seg;
    }
    idx.push_back(i);
    segment.push_back(seg);
  }
  std::size_t lo = 0;
  std::size_t hi = 0;  // window [lo, hi) in idx
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const double ti = samples[idx[k]].t_s;
    while (lo < k && (ti - samples[idx[lo]].t_s > half_window_s || segment[lo] != segment[k])) {
      ++lo;
    }
    if (hi < k + 1) {
      hi = k + 1;
    }
    while (hi < idx.size() && samples[idx[hi]].t_s - ti <= half_window_s &&
           segment[hi] == segment[k]) {
      ++hi;
    }
    if (hi - lo < kMinPoints) {
      continue;
    }
    // Normal equations of v = c0 + c1 tau + c2 tau^2, tau = t - t_i.
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Matrix3d B = Eigen::Matrix3d::Zero();  // columns: N, E, D
    for (std::size_t j = lo; j < hi; ++j) {
      const GnssSample& s = samples[idx[j]];
      const double tau = s.t_s - ti;
      const Eigen::Vector3d phi(1.0, tau, tau * tau);
      A += phi * phi.transpose();
      B += phi * s.v_W_mps.transpose();
    }
    const Eigen::Matrix3d c = A.ldlt().solve(B);
    out[idx[k]] = c.row(1).transpose();
  }
  return out;
}

}  // namespace sitfly::jumplog
