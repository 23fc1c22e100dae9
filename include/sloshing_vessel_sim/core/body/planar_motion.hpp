// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// Rigid planar motion of the body (sway, heave, roll) and prescribed harmonic motion.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sloshing_vessel_sim/core/common/config_error.hpp"

namespace svs {

/// Pose and its rates, earth frame E (docs/notation.md): q = (y_o [m], z_o [m], α [rad]).
struct PlanarMotion {
  Eigen::Vector3d q = Eigen::Vector3d::Zero();  ///< (y_o, z_o, α)
  Eigen::Vector3d v = Eigen::Vector3d::Zero();  ///< (ẏ_o, ż_o, α̇) [m/s, m/s, rad/s]
  Eigen::Vector3d a = Eigen::Vector3d::Zero();  ///< (ÿ_o, z̈_o, α̈) [m/s², m/s², rad/s²]
};

/// What an ideal strapdown IMU fixed to the body at p_B reads (docs/notation.md frames):
/// the specific force f = a_p − g in body axes, a_p the earth-frame acceleration of the point,
/// g = (0, −g) the gravity vector (at rest f_B = (0, +g)); the angular rate is α̇ about x.
struct ImuReading {
  Eigen::Vector2d specific_force_B = Eigen::Vector2d::Zero();  ///< (f_y, f_z) body axes [m/s²]
  double roll_rad = 0.0;                                        ///< α [rad]
  double roll_rate_rad_s = 0.0;                                 ///< α̇ [rad/s]
};
/// The reading at body point p_B [m] for the motion m (q, v, a) and gravity g [m/s²]:
/// a_p = a_o + α̈ J R p_B − α̇² R p_B, R = R_EB(α), J the +90° turn; f_B = Rᵀ (a_p − g).
ImuReading imuReading(const PlanarMotion& m, const Eigen::Vector2d& p_B, double gravity_m_s2);

/// One term x(t) = amplitude · cos(2π t / period + phase).
struct HarmonicTerm {
  double amplitude = 0.0;  ///< [m] (sway, heave) or [rad] (roll), finite
  double period_s = 1.0;   ///< (0, 1e4] [s]
  double phase_rad = 0.0;  ///< finite [rad]
};

/// Prescribed motion: each DOF a sum of harmonic terms (scenario `body.prescribed.*`).
struct PrescribedMotionConfig {
  std::vector<HarmonicTerm> sway, heave, roll;
  /// Half-cosine start-up: every DOF is multiplied by r(t) = ½(1 − cos(π t/T_r)) for
  /// t < T_r, so the body starts from rest at the origin with no jump in acceleration.
  /// 0 = no ramp [s], [0, 1e4].
  double ramp_time_s = 0.0;
  void validate(const std::string& prefix, ConfigErrors& errors) const;
};

class PrescribedMotion {
 public:
  PrescribedMotion() = default;
  /// @throws ConfigError on invalid terms.
  explicit PrescribedMotion(const PrescribedMotionConfig& config);
  /// Pose, velocity and acceleration at time t [s].
  PlanarMotion at(double t_s) const;

 private:
  PrescribedMotionConfig config_;
};

}  // namespace svs
