// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// A load on the body that is affine in its acceleration: the form in which the tanks and the
/// outer flow hand their loads to the coupler (docs/method.md §7).
#pragma once

#include <Eigen/Core>

namespace svs {

/// f(a) = f0 + df_da · a for the body acceleration a = (ÿ_o, z̈_o, α̈), with f = (F_y [N/m],
/// F_z [N/m], M_x [N·m/m]) in earth axes and the moment about the body origin. A tank's load
/// includes the liquid's weight and inertia; the outer flow's is its scattered + radiated part.
struct AffineLoad {
  Eigen::Vector3d f0 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d df_da = Eigen::Matrix3d::Zero();
  Eigen::Vector3d at(const Eigen::Vector3d& a) const { return f0 + df_da * a; }
};

}  // namespace svs
