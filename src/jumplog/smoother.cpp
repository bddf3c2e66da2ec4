// The acceleration smoother: local quadratic least squares over a time window
// (smoother.hpp; Savitzky & Golay, Anal. Chem. 36:1627, 1964; Press et al., Numerical
// Recipes 3rd ed., sec. 14.9, for the unevenly spaced form used here), as the weights of
// the velocities, and the same filter as a kernel on the acceleration (for the IMU).
#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "common/units.hpp"
#include "jumplog/smoother.hpp"

namespace sitfly::jumplog {

std::vector<SmootherWindow> acceleration_windows(const std::vector<GnssSample>& samples,
                                                 double half_window_s) {
  constexpr std::size_t kMinPoints = 5;
  std::vector<SmootherWindow> out(samples.size());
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
    // Normal equations of v = c0 + c1 tau + c2 tau^2, tau = t - t_i: c = A^-1 Phi^T v,
    // so c1 = sum_j w_j v_j with w_j = phi_j . (A^-1 e_1) (A symmetric).
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    for (std::size_t j = lo; j < hi; ++j) {
      const double tau = samples[idx[j]].t_s - ti;
      const Eigen::Vector3d phi(1.0, tau, tau * tau);
      A += phi * phi.transpose();
    }
    const Eigen::Vector3d row = A.ldlt().solve(Eigen::Vector3d::UnitY());
    SmootherWindow& w = out[idx[k]];
    for (std::size_t j = lo; j < hi; ++j) {
      const double tau = samples[idx[j]].t_s - ti;
      w.index.push_back(idx[j]);
      w.weight.push_back(row.dot(Eigen::Vector3d(1.0, tau, tau * tau)));
    }
  }
  return out;
}

std::vector<Eigen::Vector3d> smoothed_acceleration(const std::vector<GnssSample>& samples,
                                                   double half_window_s) {
  const std::vector<SmootherWindow> windows = acceleration_windows(samples, half_window_s);
  std::vector<Eigen::Vector3d> out(samples.size(), Eigen::Vector3d::Constant(kNaN));
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const SmootherWindow& w = windows[i];
    if (w.index.empty()) {
      continue;
    }
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    for (std::size_t j = 0; j < w.index.size(); ++j) {
      a += w.weight[j] * samples[w.index[j]].v_W_mps;
    }
    out[i] = a;
  }
  return out;
}

double SmootherWindow::kernel_integral(const std::vector<GnssSample>& samples, double a_s,
                                       double b_s) const {
  // v_j = v(t_first) + int_{t_first}^{t_j} a dt and sum_j w_j = 0, so c1 = int a(t) K(t)
  // dt with K(t) = sum_{j: t_j > t} w_j on [t_first, t_last): its integral over [a, b] is
  // sum_j w_j |[max(a, t_first), min(b, t_j)]|.
  if (index.empty()) {
    return 0.0;
  }
  const double lo = std::max(a_s, samples[index.front()].t_s);
  double k = 0.0;
  for (std::size_t j = 0; j < index.size(); ++j) {
    k += weight[j] * std::max(0.0, std::min(b_s, samples[index[j]].t_s) - lo);
  }
  return k;
}

}  // namespace sitfly::jumplog
