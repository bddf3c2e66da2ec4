// ZYX (3-2-1, yaw-pitch-roll) Euler angles and the rotation they make: the one place
// where angles (phi, theta, psi) become a rotation and back. R = Rz(psi) Ry(theta)
// Rx(phi) takes body components to those of the reference frame (W or the local NED),
// v_N = R_NB v_B (Stevens & Lewis, "Aircraft Control and Simulation", 2nd ed., eq. 1.3-20).
// The equations of motion never use Euler angles (dynamics.hpp): they are inputs
// (initial attitude) and outputs.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sitfly::simulation {

/// ZYX Euler angles (phi, theta, psi) of q_WB, radians, by atan2 so that theta passes
/// +-90 deg without blow-up (at exactly +-90 deg phi and psi share one angle: phi = 0).
Eigen::Vector3d euler_zyx_rad(const Eigen::Quaterniond& q_WB);
/// q_WB = Rz(psi) Ry(theta) Rx(phi).
Eigen::Quaterniond quaternion_from_euler_zyx(double phi_rad, double theta_rad, double psi_rad);
/// R_WB = Rz(psi) Ry(theta) Rx(phi) of euler_rad = (phi, theta, psi), the matrix of
/// quaternion_from_euler_zyx.
Eigen::Matrix3d rotation_from_euler_zyx(const Eigen::Vector3d& euler_rad);

}  // namespace sitfly::simulation
