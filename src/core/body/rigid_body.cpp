// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/core/body/rigid_body.hpp"

#include <cmath>

namespace svs {

void RigidBodyConfig::validate(const std::string& p, ConfigErrors& e) const {
  e.requireAboveAtMost(p + ".mass", mass_kg_m, 0.0, 1e8, "kg/m");
  e.requireInRange(p + ".cog[0]", cog_B.x(), -1e3, 1e3, "m");
  e.requireInRange(p + ".cog[1]", cog_B.y(), -1e3, 1e3, "m");
  e.requireAboveAtMost(p + ".roll_inertia", roll_inertia_kgm2_m, 0.0, 1e12, "kg m^2/m");
}

RigidBody::RigidBody(const RigidBodyConfig& config, double g) : config_(config), g_(g) {
  ConfigErrors e;
  config.validate("body", e);
  e.requireInRange("gravity", g, 1.0, 30.0, "m/s^2");
  e.throwIfAny();
}

Eigen::Matrix3d RigidBody::massMatrix(double alpha) const {
  const double m = config_.mass_kg_m, c = std::cos(alpha), s = std::sin(alpha);
  const double gy = c * config_.cog_B.x() - s * config_.cog_B.y();  // ρ_G = R r_G
  const double gz = s * config_.cog_B.x() + c * config_.cog_B.y();
  Eigen::Matrix3d M;
  M << m, 0.0, -m * gz,  //
      0.0, m, m * gy,    //
      -m * gz, m * gy, config_.roll_inertia_kgm2_m + m * (gy * gy + gz * gz);
  return M;
}

Eigen::Vector3d RigidBody::inertialAndWeightLoad(double alpha, double rate) const {
  const double m = config_.mass_kg_m, c = std::cos(alpha), s = std::sin(alpha);
  const double gy = c * config_.cog_B.x() - s * config_.cog_B.y();
  const double gz = s * config_.cog_B.x() + c * config_.cog_B.y();
  return Eigen::Vector3d(m * rate * rate * gy, -m * g_ + m * rate * rate * gz, -m * g_ * gy);
}

}  // namespace svs
