// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// Configuration of one tank: shape, liquid, dissipation, numerics (scenario `tanks[]`).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "sloshing_vessel_sim/core/common/config_error.hpp"

namespace svs {

/// A symmetric 45°-or-other chamfer at both lower (or upper) corners: the corner is cut by a
/// straight edge `width_m` along the horizontal wall and `height_m` up the side wall. 0 = none.
struct ChamferConfig {
  double width_m = 0.0;   ///< [m], [0, breadth/2)
  double height_m = 0.0;  ///< [m], [0, height)
  bool present() const { return width_m > 0.0 && height_m > 0.0; }
};

enum class DissipationMode {
  kNone,          ///< inviscid walls
  kMu,            ///< porous-wall coefficient μ given [s/m] (docs/method.md §5)
  /// Target first-mode damping ratio ζ₁: μ from the rectangular-tank formula (docs/method.md §5),
  /// or, for a chamfered tank, calibrated by a short free-decay run at construction.
  kDampingRatio,
};

/// What a driver does with a tank whose BEM still fails after its recoveries
/// (docs/tank_flow.md §Reduced model).
enum class TankFallbackMode {
  kReduced,  ///< the tank continues on its reduced model and returns when the flow allows
  kStop,     ///< the step fails (the run stops with its data and the reason)
};

/// Numerical resolution of a tank's BEM.
struct TankNumerics {
  int free_surface_nodes = 33;       ///< markers on the free surface, [9, 401]
  double wall_spacing_factor = 1.0;  ///< wall node spacing / free-surface spacing, [0.25, 4]
  int min_wall_nodes = 5;            ///< nodes on each side wall at least, [3, 200]
  int regrid_interval = 4;           ///< steps between arc-length redistributions, [1, 10000]
  int bspline_order = 4;             ///< panel order (4 = cubic), [2, 8]
  /// Breaking absorber (docs/tank_flow.md §Breaking absorber): a marker whose surface turns by
  /// more than this angle between its two segments is an under-resolved breaking crest or wall
  /// jet [rad], (0, 1.5]; the absorber reaches full strength at twice the angle.
  double breaking_angle = 0.35;
  /// Absorber strength c_b [-], [0, 100] (0: off, the default: docs/tank_flow.md says where it
  /// helps and where not yet): a surface pressure ρ ν φ_n with ν = c_b √(g Δs/π) on the
  /// flagged markers and their neighbours, which damps a wave of the marker scale (k = π/Δs)
  /// at a damping ratio of about c_b/2.
  double breaking_absorber = 0.0;
  /// Largest |volume / (initial + pumped) − 1| a BEM stage may have [-], (0, 0.5]: beyond it
  /// the stage fails like a BEM failure (recovery, then the fallback), so a surface that lost
  /// or gained liquid never loads the hull (docs/tank_flow.md §Physical-state checks).
  double volume_tolerance = 0.01;
};

/// A tank name the outputs can carry as it is: a letter, then letters, digits or '_', at most 64
/// characters (CSV column names, summary.json fields, ROS topic names tank/<name>/…).
bool validTankName(const std::string& name);

struct TankConfig {
  std::string name = "tank";  ///< validTankName()
  /// Body-frame position of the tank's bottom centre (the tank frame origin) [m].
  Eigen::Vector2d position_B = Eigen::Vector2d(0.0, -0.3);
  double breadth_m = 1.73;         ///< inner breadth l [m], (0, 200]
  double height_m = 1.0;           ///< inner height (bottom to roof) [m], (0, 200]
  double fill_depth_m = 0.6;       ///< calm liquid depth h [m], inside the vertical side walls
  double liquid_density_kg_m3 = 1000.0;  ///< ρ_l [kg/m³], [1, 20000]
  ChamferConfig lower_chamfer, upper_chamfer;
  DissipationMode dissipation = DissipationMode::kNone;
  double mu_s_m = 0.0;             ///< porous-wall μ [s/m] (kMu), [0, 1]
  double damping_ratio = 0.0;      ///< target ζ₁ [-] (kDampingRatio), [0, 0.2]
  std::vector<double> probes_y_m;  ///< wave gauges, tank-frame y [m], inside the tank
  TankNumerics numerics;
  TankFallbackMode fallback = TankFallbackMode::kReduced;

  /// Appends one message per bad field (keys `prefix`.name).
  void validate(const std::string& prefix, ConfigErrors& errors) const;
  /// Height where the vertical side walls end below and above [m].
  /// Calm liquid area (per unit length) [m²]: breadth × fill less the lower chamfers (the calm
  /// surface meets the vertical side walls, so the upper chamfers are dry).
  double calmLiquidArea() const {
    return breadth_m * fill_depth_m - lower_chamfer.width_m * lower_chamfer.height_m;
  }
  /// The pump-flow range of this tank, |Q| ≤ 0.1 · l · √(g H) [m²/s per m] rounded down to 3
  /// significant digits: the liquid rises at most at a tenth of the long-wave speed over the
  /// tank height (inflow Froude number 0.1), so the pumped inflow stays a slow perturbation of
  /// the sloshing flow; the default tank (1.73 m × 1 m, 0.541 m²/s) fills from empty in 3.2 s.
  double maxPumpFlow(double gravity_m_s2) const {
    return roundDownToSignificantDigits(0.1 * breadth_m * std::sqrt(gravity_m_s2 * height_m), 3);
  }
  double sideWallBottom() const { return lower_chamfer.present() ? lower_chamfer.height_m : 0.0; }
  double sideWallTop() const {
    return upper_chamfer.present() ? height_m - upper_chamfer.height_m : height_m;
  }
};

}  // namespace svs
