#include "simulation/euler_angles.hpp"

#include <cmath>

namespace sitfly::simulation {

Eigen::Vector3d euler_zyx_rad(const Eigen::Quaterniond& q_WB) {
  const Eigen::Matrix3d R = q_WB.normalized().toRotationMatrix();
  // R = Rz(psi) Ry(theta) Rx(phi): R20 = -sin(theta), R21 = cos(theta) sin(phi),
  // R22 = cos(theta) cos(phi), R10 = sin(psi) cos(theta), R00 = cos(psi) cos(theta)
  // (Stevens & Lewis eq. 1.3-20). atan2 of the pairs stays finite through +-90 deg.
  const double theta = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  const double cross = std::hypot(R(2, 1), R(2, 2));
  if (cross < 1e-12) {
    // Gimbal lock: only psi - phi (theta = +90) or psi + phi (-90) is defined; phi = 0.
    return {0.0, theta, std::atan2(-R(0, 1), R(1, 1))};
  }
  return {std::atan2(R(2, 1), R(2, 2)), theta, std::atan2(R(1, 0), R(0, 0))};
}

Eigen::Quaterniond quaternion_from_euler_zyx(double phi_rad, double theta_rad, double psi_rad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(psi_rad, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(theta_rad, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(phi_rad, Eigen::Vector3d::UnitX()));
}

Eigen::Matrix3d rotation_from_euler_zyx(const Eigen::Vector3d& euler_rad) {
  return quaternion_from_euler_zyx(euler_rad.x(), euler_rad.y(), euler_rad.z()).toRotationMatrix();
}

}  // namespace sitfly::simulation
