// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// Nonlinear hydrostatic and Froude–Krylov loads: pressure integrated over the body-exact
/// wetted surface at the instantaneous pose (docs/method.md §4), and the upright section's
/// hydrostatic particulars (docs/hydrostatics.md §3–4).
///
/// A load is a generalised force in the order of q = (y_o, z_o, α):
///   (F_y [N/m], F_z [N/m], M_x [N·m/m]),
/// forces in the EARTH frame E, the moment about the body origin o (earth position (y_o, z_o)),
/// positive turning +y towards +z:
///   F = ∫ p n ds,   M_x = ∫ p (r − r_o) × n ds,   a × b = a_y b_z − a_z b_y,
/// with n the normal out of the fluid (into the hull), so a positive pressure pushes the hull.
/// Gauge pressure; the hull's weight is not included (the body model adds m g at G).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "sloshing_vessel_sim/core/common/config_error.hpp"
#include "sloshing_vessel_sim/core/common/constants.hpp"
#include "sloshing_vessel_sim/core/hull/hull_section.hpp"
#include "sloshing_vessel_sim/core/hull/wetted_surface.hpp"
#include "sloshing_vessel_sim/core/waves/incident_wave_field.hpp"

namespace svs {

/// Sea-water properties and the quadrature of the Froude–Krylov pressure.
struct PressureIntegrationOptions {
  double density_kg_m3 = 1025.0;  ///< ρ [kg/m³], [1, 20000]
  double gravity_m_s2 = kStandardGravity;  ///< g [m/s²], [1, 30]
  /// Gauss–Legendre points per sub-panel for the Froude–Krylov pressure [-], [1, 16].
  int gauss_points = 6;
  /// Longest sub-panel for the Froude–Krylov quadrature [m], [0, 1e4]; 0 = automatic, 1/32 of
  /// the wetted contour length. Keep k_max · length ≲ 1 (k_max the largest wavenumber): the
  /// 6-point rule is then exact to ~1e-12.
  double max_subpanel_length_m = 0.0;
  void validate(const std::string& prefix, ConfigErrors& errors) const;
};

/// Hydrostatic load of p = −ρ g z_E on the wetted pieces (gauge, p = 0 on z = 0). Exact on
/// straight panels (p linear along a panel, the moment integrand quadratic). Zero if dry.
Eigen::Vector3d hydrostaticLoad(const WettedSurface& wetted, double density_kg_m3,
                                double gravity_m_s2);

/// Froude–Krylov loads from the incident potential: linear p = −ρ φ_I,t and, reported
/// separately, the quadratic p = −½ ρ |∇φ_I|².
struct FroudeKrylovLoad {
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();     ///< from −ρ φ_I,t
  Eigen::Vector3d quadratic = Eigen::Vector3d::Zero();  ///< from −½ ρ |∇φ_I|²
  int num_points = 0;                                   ///< quadrature points used [-]
};
FroudeKrylovLoad froudeKrylovLoad(const WettedSurface& wetted, const IncidentWaveField& waves,
                                  double t_s, const PressureIntegrationOptions& options);

/// All pressure loads on the hull at one pose and time (the wetted surface is computed once).
struct HullPressureLoads {
  WettedSurface wetted;
  Eigen::Vector3d hydrostatic = Eigen::Vector3d::Zero();
  FroudeKrylovLoad froude_krylov;
  /// hydrostatic + froude_krylov.linear + froude_krylov.quadratic
  Eigen::Vector3d total() const {
    return hydrostatic + froude_krylov.linear + froude_krylov.quadratic;
  }
};
/// `waves` may be null (calm: hydrostatics only).
HullPressureLoads hullPressureLoads(const HullSection& hull, const Eigen::Vector3d& q,
                                    const IncidentWaveField* waves, double t_s,
                                    const PressureIntegrationOptions& options);

/// Hydrostatic particulars of the upright section at rest (q = 0), body frame B.
struct UprightHydrostatics {
  double displaced_area_m2 = 0.0;                                  ///< ∇ [m²] (per unit length)
  Eigen::Vector2d centre_of_buoyancy_B = Eigen::Vector2d::Zero();  ///< (y_B, z_B) [m]
  double keel_z_B = 0.0;                                           ///< lowest outline point z_K [m]
  double waterplane_breadth_m = 0.0;   ///< B_wp: distance between the waterline points [m]
  double waterplane_centre_y_B = 0.0;  ///< centre of flotation y_F [m]
  double waterplane_inertia_m3 = 0.0;  ///< I_wp = B_wp³/12 about y_F [m⁴/m = m³]
  double kb_m = 0.0;                   ///< KB = z_B − z_K [m]
  double bm_m = 0.0;                   ///< BM = I_wp / ∇ [m]
  double km_m = 0.0;                   ///< KM = KB + BM [m]
  /// Metacentric height GM = KM − KG for a centre of gravity at height z_G in B [m].
  double gm(double z_G_B) const { return km_m - (z_G_B - keel_z_B); }
  /// Linear restoring coefficients for a body of weight ρ g ∇ with G at z_G (B):
  /// C33 = ρ g B_wp [N/m²], C44 = ρ g ∇ GM [N·m/m per rad].
  double c33(double rho, double g) const { return rho * g * waterplane_breadth_m; }
  double c44(double rho, double g, double z_G_B) const {
    return rho * g * displaced_area_m2 * gm(z_G_B);
  }
  /// √(B_wp/g) [s]: the hull's Froude time unit, in which the outer flow's defaults and limits
  /// (memory length, time step, slow-position period) are given.
  double froudeTime(double g) const { return std::sqrt(waterplane_breadth_m / g); }
};
/// @throws std::invalid_argument if the upright section does not cross z = 0 exactly twice.
UprightHydrostatics uprightHydrostatics(const HullSection& hull);

}  // namespace svs
