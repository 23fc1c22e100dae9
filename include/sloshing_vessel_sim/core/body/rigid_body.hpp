// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// Rigid-body equations of motion of the section, written at the body origin o (docs/method.md §7).
///
/// With ρ_G = R(α) r_G the earth-frame offset of the centre of gravity from o, the CoG
/// acceleration is a_G = ö + α̈ J ρ_G − α̇² ρ_G (J the 90° rotation), and Newton–Euler gives,
/// for the generalised acceleration a = (ÿ_o, z̈_o, α̈) and the external load
/// f = (F_y, F_z, M_o) (earth axes, moment about o, weight NOT included):
///
///   M(α) a = f + w(α) + c(α, α̇),
///   M = [[m, 0, −m ρ_Gz], [0, m, m ρ_Gy], [−m ρ_Gz, m ρ_Gy, I_G + m |ρ_G|²]],
///   w = (0, −m g, −m g ρ_Gy)          (the weight acting at G),
///   c = m α̇² (ρ_Gy, ρ_Gz, 0)          (centripetal terms).
#pragma once

#include <Eigen/Core>
#include <string>

#include "sloshing_vessel_sim/core/common/config_error.hpp"

namespace svs {

struct RigidBodyConfig {
  double mass_kg_m = 1000.0;                        ///< dry mass per unit length m [kg/m], (0, 1e8]
  Eigen::Vector2d cog_B = Eigen::Vector2d::Zero();  ///< CoG in the body frame [m]
  double roll_inertia_kgm2_m = 100.0;               ///< I_G about the CoG [kg·m²/m], (0, 1e12]
  void validate(const std::string& prefix, ConfigErrors& errors) const;
};

class RigidBody {
 public:
  /// @throws ConfigError on invalid parameters.
  RigidBody(const RigidBodyConfig& config, double gravity_m_s2);
  const RigidBodyConfig& config() const { return config_; }
  /// Generalised mass matrix at roll angle α.
  Eigen::Matrix3d massMatrix(double alpha_rad) const;
  /// w(α) + c(α, α̇): weight and centripetal terms.
  Eigen::Vector3d inertialAndWeightLoad(double alpha_rad, double alpha_rate_rad_s) const;

 private:
  RigidBodyConfig config_;
  double g_;
};

}  // namespace svs
