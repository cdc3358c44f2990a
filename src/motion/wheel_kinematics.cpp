#include "playmaker/motion/wheel_kinematics.h"

#include <Eigen/Dense>
#include <cmath>

namespace playmaker::motion {

void wheel_speeds(const RobotModel& m, const Vec2& v, double w, std::vector<double>& out) {
  out.resize(m.wheel_angles_deg.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double phi = m.wheel_angles_deg[i] * kPi / 180.0;
    out[i] = (-std::sin(phi) * v.x() + std::cos(phi) * v.y() + m.wheel_distance_m * w) /
             m.wheel_radius_m;
  }
}

std::vector<double> wheel_speeds(const RobotModel& m, const Vec2& v, double w) {
  std::vector<double> out;
  wheel_speeds(m, v, w, out);
  return out;
}

BodyVelocity body_velocity(const RobotModel& m, const std::vector<double>& ws) {
  const std::size_t n = m.wheel_angles_deg.size();
  if (n < 3 || ws.size() != n) return {};
  const auto rows = static_cast<Eigen::Index>(n);  // a handful of wheels
  Eigen::MatrixXd j(rows, 3);
  Eigen::VectorXd s(rows);
  for (Eigen::Index i = 0; i < rows; ++i) {
    const auto w = static_cast<std::size_t>(i);
    const double phi = m.wheel_angles_deg[w] * kPi / 180.0;
    j.row(i) << -std::sin(phi), std::cos(phi), m.wheel_distance_m;
    s(i) = ws[w] * m.wheel_radius_m;
  }
  const Eigen::Vector3d b = (j.transpose() * j).ldlt().solve(j.transpose() * s);
  return {{b(0), b(1)}, b(2)};
}

}  // namespace playmaker::motion
