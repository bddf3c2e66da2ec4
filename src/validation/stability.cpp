#include "validation/stability.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "common/units.hpp"

namespace sitfly::validation {
namespace {

using Vector9 = Eigen::Matrix<double, 9, 1>;
using simulation::StateVector;

// The perturbation's packing (header): body-axis rotation, velocity and rate offsets.
template <class V>
auto dtheta_B(V& x) {
  return x.template segment<3>(0);
}
template <class V>
auto dv_B(V& x) {
  return x.template segment<3>(3);
}
template <class V>
auto dw_B(V& x) {
  return x.template segment<3>(6);
}

struct Equilibrium {
  Eigen::Vector3d p_WRo_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d v_B = Eigen::Vector3d::Zero();
};

Eigen::Quaterniond rotation(const Eigen::Vector3d& theta_B) {
  const double angle = theta_B.norm();
  if (angle == 0.0) {
    return Eigen::Quaterniond::Identity();
  }
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, theta_B / angle));
}

/// Time derivative of the perturbation (header: dtheta, dv, dw) at a perturbed state.
Vector9 perturbation_rate(const simulation::Dynamics& dyn, const body::MassState& mass,
                          const Equilibrium& e, const Vector9& dx) {
  const Eigen::Quaterniond q = e.q_WB * rotation(dtheta_B(dx));
  simulation::Velocities vel;
  vel.v_WRo_B = e.v_B + dv_B(dx);
  vel.w_WB_B = dw_B(dx);
  const StateVector x = simulation::state_from_velocities(e.p_WRo_W, q, vel, mass).to_vector();
  const StateVector xd = dyn.derivative(0.0, x);
  const Eigen::Quaterniond qdot = simulation::packed::q_WB(xd);  // dq/dt, same packing
  // Momentum rates -> velocity rates through the (constant) mass matrix: velocities()
  // is linear in (P, H) when dS/dt = 0 and h_rel = 0.
  simulation::State rates;
  rates.q_WB = q;
  rates.P_B = simulation::packed::P_B(xd);
  rates.H_Ro_B = simulation::packed::H_Ro_B(xd);
  const simulation::Velocities vd = simulation::velocities(rates, mass);
  Vector9 out;
  dtheta_B(out) = 2.0 * (q.conjugate() * qdot).vec();
  dv_B(out) = vd.v_WRo_B;
  dw_B(out) = vd.w_WB_B;
  return out;
}

/// (dP_x, dP_z, dH_y)/dt at the longitudinal candidate (theta, u, w), w_WB = 0.
Eigen::Vector3d longitudinal_residual(const simulation::Dynamics& dyn, const body::MassState& mass,
                                      const Eigen::Vector3d& p_W, const Eigen::Vector3d& z) {
  simulation::Velocities vel;
  vel.v_WRo_B = Eigen::Vector3d(z(1), 0.0, z(2));
  const Eigen::Quaterniond q = simulation::quaternion_from_euler_zyx(0.0, z(0), 0.0);
  const StateVector xd =
      dyn.derivative(0.0, simulation::state_from_velocities(p_W, q, vel, mass).to_vector());
  return {simulation::packed::P_B(xd).x(), simulation::packed::P_B(xd).z(),
          simulation::packed::H_Ro_B(xd).y()};
}

/// The longitudinal equilibrium (theta, u, w) nearest the quasi-steady trim: the trim
/// with either sense of the glide as the start, then damped Newton steps with the
/// Jacobian by central differences. Returns the residual's norm over the weight.
double find_equilibrium(const simulation::Dynamics& dyn, const body::MassState& mass,
                        const Eigen::Vector3d& p_W, const QuasiSteadyResult& qs, double v_t,
                        const StabilityOptions& o, Eigen::Vector3d* z_out) {
  Eigen::Vector3d& z = *z_out;
  // Scale of the residual: forces by the weight, moments by weight x stature-ish 1 m.
  const double weight = mass.properties.mass_kg * kStandardGravity_mps2;
  const auto scaled_norm = [&](const Eigen::Vector3d& f) { return f.norm() / weight; };

  // Start: the quasi-steady trim with either sense of the glide; keep the better.
  double best = std::numeric_limits<double>::infinity();
  for (const double sense : {1.0, -1.0}) {
    const Eigen::Vector3d cand(qs.trim_alpha_rad - 0.5 * kPi + sense * qs.glide_angle_rad,
                               v_t * std::cos(qs.trim_alpha_rad),
                               v_t * std::sin(qs.trim_alpha_rad));
    const double res = scaled_norm(longitudinal_residual(dyn, mass, p_W, cand));
    if (res < best) {
      best = res;
      z = cand;
    }
  }
  // Newton on (theta, u, w), Jacobian by central differences.
  for (int it = 0; it < o.newton_iterations && best > 1e-12; ++it) {
    const Eigen::Vector3d f = longitudinal_residual(dyn, mass, p_W, z);
    Eigen::Matrix3d J;
    const Eigen::Vector3d steps(1e-6, 1e-5, 1e-5);
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d zp = z;
      Eigen::Vector3d zm = z;
      zp(k) += steps(k);
      zm(k) -= steps(k);
      J.col(k) =
          (longitudinal_residual(dyn, mass, p_W, zp) - longitudinal_residual(dyn, mass, p_W, zm)) /
          (2.0 * steps(k));
    }
    const Eigen::Vector3d dz = J.fullPivLu().solve(-f);
    // Damped step: halve until the residual drops.
    double lambda = 1.0;
    for (int k = 0; k < 20; ++k, lambda *= 0.5) {
      const Eigen::Vector3d zn = z + lambda * dz;
      const double res = scaled_norm(longitudinal_residual(dyn, mass, p_W, zn));
      if (res < best) {
        best = res;
        z = zn;
        break;
      }
    }
  }
  return best;
}

/// The modes of the perturbation dynamics `A` (one per conjugate pair), each with its
/// plane (the larger share of its eigenvector, velocities scaled by `airspeed_mps`) and
/// kind; *unstable when one grows.
std::vector<EigenMode> eigen_modes(const Eigen::Matrix<double, 9, 9>& A, double airspeed_mps,
                                   double neutral_tolerance_per_s, bool* unstable) {
  std::vector<EigenMode> modes;
  const Eigen::EigenSolver<Eigen::Matrix<double, 9, 9>> solver(A);
  const auto& values = solver.eigenvalues();
  const auto vectors = solver.eigenvectors();
  for (int k = 0; k < 9; ++k) {
    const std::complex<double> lambda = values(k);
    if (lambda.imag() < 0.0) {
      continue;  // listed with its conjugate
    }
    EigenMode md;
    md.re_per_s = lambda.real();
    md.im_radps = lambda.imag();
    const bool neutral = std::abs(lambda) < neutral_tolerance_per_s;
    if (md.im_radps > 0.0) {
      md.period_s = 2.0 * kPi / md.im_radps;
    }
    if (!neutral && md.re_per_s < 0.0) {
      md.time_to_half_s = std::numbers::ln2 / -md.re_per_s;
    }
    if (!neutral && md.re_per_s > 0.0) {
      md.time_to_double_s = std::numbers::ln2 / md.re_per_s;
      *unstable = true;
    }
    // Longitudinal share of the eigenvector (velocities scaled by the airspeed).
    double lon = 0.0;
    double lat = 0.0;
    for (int i = 0; i < 9; ++i) {
      const double scale = (i >= 3 && i < 6) ? 1.0 / airspeed_mps : 1.0;
      const double w = std::norm(vectors(i, k)) * scale * scale;
      (i == 1 || i == 3 || i == 5 || i == 7 ? lon : lat) += w;
    }
    const std::string plane = lon >= lat ? "longitudinal" : "lateral";
    if (neutral) {
      md.kind = plane + " neutral";
    } else if (md.im_radps > 0.0) {
      md.kind = plane + (md.re_per_s < 0.0 ? " damped oscillation" : " growing oscillation");
    } else {
      md.kind = plane + (md.re_per_s < 0.0 ? " subsidence" : " divergence");
    }
    modes.push_back(md);
  }
  return modes;
}

}  // namespace

StabilityResult analyse_stability(const simulation::Dynamics& dyn, const QuasiSteadyResult& qs,
                                  const StabilityOptions& o) {
  StabilityResult r;
  r.altitude_m = o.altitude_m;
  if (!qs.ok) {
    r.message = "no quasi-steady trim to linearise about: " + qs.message;
    r.statement = r.message;
    return r;
  }
  const body::MassState mass = dyn.mass_state(0.0);
  const double m = mass.properties.mass_kg;
  const Eigen::Vector3d p_W(0.0, 0.0, -o.altitude_m);
  const double rho = (dyn.environment().atmosphere ? dyn.environment().atmosphere->at(o.altitude_m)
                                                   : atmosphere::Us1976().at(o.altitude_m))
                         .density_kgm3;
  const double v_t =
      std::sqrt(2.0 * m * atmosphere::gravity_mps2(o.altitude_m) / (rho * qs.area_m2 * qs.C_R));
  Eigen::Vector3d z = Eigen::Vector3d::Zero();
  const double best = find_equilibrium(dyn, mass, p_W, qs, v_t, o, &z);
  r.equilibrium_residual = longitudinal_residual(dyn, mass, p_W, z).norm();
  Equilibrium e;
  e.p_WRo_W = p_W;
  e.q_WB = simulation::quaternion_from_euler_zyx(0.0, z(0), 0.0);
  e.v_B = Eigen::Vector3d(z(1), 0.0, z(2));
  r.theta_rad = z(0);
  r.airspeed_mps = e.v_B.norm();
  r.alpha_rad = std::atan2(z(2), z(1));
  if (best > 1e-6) {
    r.message = fmt::format(
        "no 6-DOF equilibrium found near the quasi-steady trim (residual {:.3g} "
        "of the weight)",
        best);
    r.statement = r.message;
    return r;
  }

  // Jacobian of the perturbation dynamics.
  Vector9 steps;
  steps << Eigen::Vector3d::Constant(o.perturbation_rad),
      Eigen::Vector3d::Constant(o.perturbation_mps),
      Eigen::Vector3d::Constant(o.perturbation_radps);
  for (int k = 0; k < 9; ++k) {
    Vector9 dp = Vector9::Zero();
    dp(k) = steps(k);
    r.A.col(k) = (perturbation_rate(dyn, mass, e, dp) - perturbation_rate(dyn, mass, e, -dp)) /
                 (2.0 * steps(k));
  }
  bool unstable = false;
  r.modes = eigen_modes(r.A, r.airspeed_mps, o.neutral_tolerance_per_s, &unstable);
  std::sort(r.modes.begin(), r.modes.end(), [](const EigenMode& a, const EigenMode& b) {
    return a.re_per_s != b.re_per_s ? a.re_per_s > b.re_per_s : a.im_radps > b.im_radps;
  });
  r.static_stable = qs.dCm_dalpha_per_rad < 0.0;
  r.dynamic_stable = !unstable;
  r.ok = true;
  r.message = "linearised";
  r.statement = fmt::format(
      "At {:.0f} m (airspeed {:.3g} m/s, alpha {:.3g} deg, theta {:.3g} deg) the fall is "
      "statically {} in pitch (dCm/dalpha = {:.3g} /rad about the CoM) and dynamically {}.",
      o.altitude_m, r.airspeed_mps, rad_to_deg(r.alpha_rad), rad_to_deg(r.theta_rad),
      r.static_stable ? "stable" : "unstable", qs.dCm_dalpha_per_rad,
      r.dynamic_stable ? "stable (no eigenvalue with a positive real part)"
                       : "unstable (an eigenvalue has a positive real part)");
  return r;
}

}  // namespace sitfly::validation
