// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/core/tank/tank_config.hpp"

#include <cctype>
#include <cmath>
#include <string>

namespace svs {

bool validTankName(const std::string& name) {
  if (name.empty() || name.size() > 64 || !std::isalpha(static_cast<unsigned char>(name[0])))
    return false;
  for (const char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

void TankConfig::validate(const std::string& p, ConfigErrors& e) const {
  const std::size_t before = e.messages().size();
  if (name.empty()) {
    e.add(p + ".name", "must not be empty");
  } else if (!validTankName(name)) {
    e.add(p + ".name", "value '" + name + "' is not a tank name: a letter, then letters, digits "
                       "or '_', at most 64 characters (it names CSV columns, summary.json fields "
                       "and the node's ROS topics)");
  }
  e.requireInRange(p + ".position[0]", position_B.x(), -1e3, 1e3, "m");
  e.requireInRange(p + ".position[1]", position_B.y(), -1e3, 1e3, "m");
  e.requireAboveAtMost(p + ".breadth", breadth_m, 0.0, 200.0, "m");
  e.requireAboveAtMost(p + ".height", height_m, 0.0, 200.0, "m");
  e.requireInRange(p + ".liquid_density", liquid_density_kg_m3, 1.0, 20000.0, "kg/m^3");
  if (e.messages().size() > before) return;  // the checks below need a sane box
  for (const auto* c : {&lower_chamfer, &upper_chamfer}) {
    const std::string k = p + (c == &lower_chamfer ? ".chamfers.lower" : ".chamfers.upper");
    e.requireInRange(k + ".width", c->width_m, 0.0, 0.45 * breadth_m, "m");
    e.requireInRange(k + ".height", c->height_m, 0.0, 0.45 * height_m, "m");
    if ((c->width_m > 0.0) != (c->height_m > 0.0))
      e.add(k, "width and height must both be > 0 (a chamfer) or both 0 (none)");
  }
  const double lo = sideWallBottom(), hi = sideWallTop();
  // The free surface must meet the vertical side walls (docs/tank_flow.md): keep a margin of
  // 2% of the wall so the contact points start on them.
  const double margin = 0.02 * (hi - lo);
  if (!(std::isfinite(fill_depth_m) && fill_depth_m > lo + margin && fill_depth_m < hi - margin))
    e.add(p + ".fill_depth", "value " + formatValue(fill_depth_m) +
                                 " is outside the allowed range (" + formatValue(lo + margin) +
                                 ", " + formatValue(hi - margin) +
                                 ") m: the calm free surface must meet the vertical side walls");
  switch (dissipation) {
    case DissipationMode::kNone:
      break;
    case DissipationMode::kMu:
      e.requireInRange(p + ".dissipation.mu", mu_s_m, 0.0, 1.0, "s/m");
      break;
    case DissipationMode::kDampingRatio:
      e.requireInRange(p + ".dissipation.damping_ratio", damping_ratio, 0.0, 0.2, "");
      break;
  }
  for (std::size_t i = 0; i < probes_y_m.size(); ++i)
    e.requireInRange(p + ".probes_y[" + std::to_string(i) + "]", probes_y_m[i], -0.5 * breadth_m,
                     0.5 * breadth_m, "m");
  const std::string n = p + ".numerics";
  e.requireIntInRange(n + ".free_surface_nodes", numerics.free_surface_nodes, 9, 401);
  e.requireInRange(n + ".wall_spacing_factor", numerics.wall_spacing_factor, 0.25, 4.0, "");
  e.requireIntInRange(n + ".min_wall_nodes", numerics.min_wall_nodes, 3, 200);
  e.requireIntInRange(n + ".regrid_interval", numerics.regrid_interval, 1, 10000);
  e.requireIntInRange(n + ".bspline_order", numerics.bspline_order, 2, 8);
  e.requireAboveAtMost(n + ".breaking_angle", numerics.breaking_angle, 0.0, 1.5, "rad");
  e.requireInRange(n + ".breaking_absorber", numerics.breaking_absorber, 0.0, 100.0, "");
  e.requireAboveAtMost(n + ".volume_tolerance", numerics.volume_tolerance, 0.0, 0.5, "");
}

}  // namespace svs
