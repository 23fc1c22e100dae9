// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// The interface through which a flow with memory (the outer flow, HullHydrodynamics) takes part
/// in the coupler's stages (docs/method.md §7).
#pragma once

#include <Eigen/Core>

#include "sloshing_vessel_sim/core/body/affine_load.hpp"
#include "sloshing_vessel_sim/core/body/planar_motion.hpp"

namespace svs {

/// A flow whose load on the body is affine in the body acceleration and which carries state
/// from one time step to the next: the outer (sea-side) flow with its memory integral. The
/// coupler treats it like a tank: at every stage ISITIMFB calls loadAt() (one φ_t solve at the
/// trial acceleration), mode decomposition calls affineLoad(). A step is bracketed by
/// beginStep() and endStep(); stages (and recovery sub-steps) fall in between, at times in
/// [t0, t0 + dt].
class AcceleratedLoad {
 public:
  virtual ~AcceleratedLoad() = default;
  /// @throws std::invalid_argument if dt does not suit the flow (e.g. not its model time step).
  virtual void beginStep(double t0_s, double dt_s) = 0;
  /// Load at stage time t for the pose, velocity and (trial) acceleration in m.
  virtual Eigen::Vector3d loadAt(double t_s, const PlanarMotion& m) = 0;
  /// The same load as f0 + df_da · a (m.a ignored).
  virtual AffineLoad affineLoad(double t_s, const PlanarMotion& m) = 0;
  /// Completes the step at t0 + dt with the state and acceleration found there.
  virtual void endStep(double t1_s, const PlanarMotion& m) = 0;
  /// Back to rest (no memory) at time t.
  virtual void reset(double t_s) = 0;
};

}  // namespace svs
