// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// Kinematics of a tank frame T fixed in the body (docs/tank_flow.md, eqs. T1, T2).
/// Vectors are in T (= B) components; `r` is a tank-frame point [m].
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "sloshing_vessel_sim/core/body/planar_motion.hpp"

namespace svs {

/// J(a, b) = (−b, a): the 2-D cross product ω × r for a rotation rate about x.
inline Eigen::Vector2d perp(const Eigen::Vector2d& r) { return {-r.y(), r.x()}; }

class TankFrame {
 public:
  /// @param motion body pose, velocity and acceleration (earth frame)
  /// @param c_B    tank-frame origin (tank bottom centre) in body coordinates [m]
  TankFrame(const PlanarMotion& motion, const Eigen::Vector2d& c_B)
      : c_B_(c_B), body_acc_(motion.a) {
    const double a = motion.q[2];
    ca_ = std::cos(a);
    sa_ = std::sin(a);
    z_o_ = motion.q[1];
    rate_ = motion.v[2];
    accel_ = motion.a[2];
    const Eigen::Vector2d v_o(motion.v[0], motion.v[1]), a_o(motion.a[0], motion.a[1]);
    U_ = toBody(v_o);
    A_vel_ = -rate_ * perp(U_);
    A_acc_ = toBody(a_o);
  }

  /// Earth vector -> body/tank components: R(α)ᵀ v.
  Eigen::Vector2d toBody(const Eigen::Vector2d& v_E) const {
    return {ca_ * v_E.x() + sa_ * v_E.y(), -sa_ * v_E.x() + ca_ * v_E.y()};
  }
  /// Body/tank components -> earth: R(α) v.
  Eigen::Vector2d toEarth(const Eigen::Vector2d& v_B) const {
    return {ca_ * v_B.x() - sa_ * v_B.y(), sa_ * v_B.x() + ca_ * v_B.y()};
  }
  /// Body-frame position of the tank point r.
  Eigen::Vector2d bodyPoint(const Eigen::Vector2d& r) const { return c_B_ + r; }
  /// V_e(r) = U + α̇ J r_B (T1) [m/s].
  Eigen::Vector2d velocity(const Eigen::Vector2d& r) const {
    return U_ + rate_ * perp(bodyPoint(r));
  }
  /// dV_e/dt at fixed r = R ᵀö − α̇ J U + α̈ J r_B (T2) [m/s²].
  Eigen::Vector2d acceleration(const Eigen::Vector2d& r) const {
    return A_acc_ + A_vel_ + accel_ * perp(bodyPoint(r));
  }
  /// The part of dV_e/dt that does not depend on the body accelerations: −α̇ J U.
  Eigen::Vector2d accelerationAtZeroBodyAcceleration() const { return A_vel_; }
  /// ∂(dV_e/dt)/∂a_k for the body accelerations a = (ÿ_o, z̈_o, α̈) (mode decomposition).
  Eigen::Vector2d accelerationMode(int k, const Eigen::Vector2d& r) const {
    if (k == 0) return {ca_, -sa_};
    if (k == 1) return {sa_, ca_};
    return perp(bodyPoint(r));
  }
  /// Earth height Z of the tank point r [m].
  double earthHeight(const Eigen::Vector2d& r) const {
    const Eigen::Vector2d rb = bodyPoint(r);
    return z_o_ + sa_ * rb.x() + ca_ * rb.y();
  }
  /// The body accelerations a = (ÿ_o, z̈_o, α̈) this frame was built with.
  const Eigen::Vector3d& bodyAccelerations() const { return body_acc_; }
  /// Unit earth-vertical direction in tank components: R ᵀ e_z.
  Eigen::Vector2d up() const { return {sa_, ca_}; }
  /// Bitwise the same tank position, pose and velocity (what a stage's Φ problem depends on;
  /// the accelerations are not compared).
  bool samePoseAndVelocity(const TankFrame& o) const {
    return c_B_ == o.c_B_ && ca_ == o.ca_ && sa_ == o.sa_ && z_o_ == o.z_o_ && rate_ == o.rate_ &&
           U_ == o.U_;
  }

 private:
  Eigen::Vector2d c_B_;
  double ca_ = 1, sa_ = 0, z_o_ = 0, rate_ = 0, accel_ = 0;
  Eigen::Vector3d body_acc_;
  Eigen::Vector2d U_, A_vel_, A_acc_;
};

}  // namespace svs
