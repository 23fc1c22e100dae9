// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/core/simulation/vessel_params.hpp"

#include <cmath>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include "sloshing_vessel_sim/core/common/constants.hpp"
#include "sloshing_vessel_sim/core/hull/hydrostatics.hpp"
#include "sloshing_vessel_sim/core/outer/hull_hydrodynamics.hpp"

namespace svs {
namespace {

// `key` as one of the named `choices` (the first is listed first in the error); `*value`
// keeps its default when the key is absent.
template <typename Enum>
void readChoice(ParamSource& p, const std::string& key,
                const std::vector<std::pair<std::string, Enum>>& choices, Enum* value,
                ConfigErrors& errors) {
  std::string current, names;
  for (const auto& [name, v] : choices) {
    if (v == *value) current = name;
    names += (names.empty() ? "" : " | ") + name;
  }
  const std::string text = p.getString(key, current);
  for (const auto& [name, v] : choices)
    if (text == name) {
      *value = v;
      return;
    }
  errors.add(key, "value '" + text + "' is not one of " + names);
}

std::vector<HarmonicTerm> loadTerms(ParamSource& p, const std::string& key) {
  std::vector<HarmonicTerm> out;
  const int n = p.listSize(key);
  for (int i = 0; i < n; ++i) {
    const std::string k = key + "." + std::to_string(i);
    HarmonicTerm h;
    h.amplitude = p.getDouble(k + ".amplitude", h.amplitude);
    h.period_s = p.getDouble(k + ".period", h.period_s);
    h.phase_rad = p.getDouble(k + ".phase", h.phase_rad);
    out.push_back(h);
  }
  return out;
}

Eigen::Vector2d loadPoint(ParamSource& p, const std::string& key, const Eigen::Vector2d& fallback,
                          ConfigErrors& errors) {
  if (!p.has(key)) return fallback;
  const std::vector<double> v = p.getList(key);
  if (v.size() != 2) {
    errors.add(key, "expected [y, z] (2 numbers, m), got " + std::to_string(v.size()) + " values");
    return fallback;
  }
  return Eigen::Vector2d(v[0], v[1]);
}

TankConfig loadTank(ParamSource& p, const std::string& k, int index, ConfigErrors& errors) {
  TankConfig t;
  t.name = p.getString(k + ".name", "tank" + std::to_string(index));
  t.position_B = loadPoint(p, k + ".position", t.position_B, errors);
  t.breadth_m = p.getDouble(k + ".breadth", t.breadth_m);
  t.height_m = p.getDouble(k + ".height", t.height_m);
  t.fill_depth_m = p.getDouble(k + ".fill_depth", t.fill_depth_m);
  t.liquid_density_kg_m3 = p.getDouble(k + ".liquid_density", t.liquid_density_kg_m3);
  t.lower_chamfer.width_m = p.getDouble(k + ".chamfers.lower.width", 0.0);
  t.lower_chamfer.height_m = p.getDouble(k + ".chamfers.lower.height", 0.0);
  t.upper_chamfer.width_m = p.getDouble(k + ".chamfers.upper.width", 0.0);
  t.upper_chamfer.height_m = p.getDouble(k + ".chamfers.upper.height", 0.0);
  const bool has_mu = p.has(k + ".dissipation.mu");
  const bool has_zeta = p.has(k + ".dissipation.damping_ratio");
  if (has_mu && has_zeta)
    errors.add(k + ".dissipation", "give either mu or damping_ratio, not both");
  if (has_mu) {
    t.dissipation = DissipationMode::kMu;
    t.mu_s_m = p.getDouble(k + ".dissipation.mu", 0.0);
  } else if (has_zeta) {
    t.dissipation = DissipationMode::kDampingRatio;
    t.damping_ratio = p.getDouble(k + ".dissipation.damping_ratio", 0.0);
  }
  if (p.has(k + ".probes_y")) t.probes_y_m = p.getList(k + ".probes_y");
  readChoice(p, k + ".fallback",
             {{"reduced", TankFallbackMode::kReduced}, {"stop", TankFallbackMode::kStop}},
             &t.fallback, errors);
  TankNumerics& n = t.numerics;
  n.free_surface_nodes =
      static_cast<int>(p.getInt(k + ".numerics.free_surface_nodes", n.free_surface_nodes));
  n.wall_spacing_factor = p.getDouble(k + ".numerics.wall_spacing_factor", n.wall_spacing_factor);
  n.regrid_interval =
      static_cast<int>(p.getInt(k + ".numerics.regrid_interval", n.regrid_interval));
  n.bspline_order = static_cast<int>(p.getInt(k + ".numerics.bspline_order", n.bspline_order));
  n.breaking_angle = p.getDouble(k + ".numerics.breaking_angle", n.breaking_angle);
  n.breaking_absorber = p.getDouble(k + ".numerics.breaking_absorber", n.breaking_absorber);
  n.volume_tolerance = p.getDouble(k + ".numerics.volume_tolerance", n.volume_tolerance);
  t.validate(k, errors);
  return t;
}

HullConfig loadHull(ParamSource& p, ConfigErrors& errors) {
  HullConfig h;
  const std::string type = p.getString("body.hull.type", hullTypeName(h.type));
  if (!parseHullType(type, &h.type))
    errors.add("body.hull.type", "value '" + type + "' is not one of box | offsets");
  if (h.type == HullType::kBox) {
    h.breadth_m = p.getDouble("body.hull.breadth", h.breadth_m);
    h.draught_m = p.getDouble("body.hull.draught", h.draught_m);
    h.depth_m = p.getDouble("body.hull.depth", h.depth_m);
    h.bilge_radius_m = p.getDouble("body.hull.bilge_radius", h.bilge_radius_m);
    h.bilge_segments =
        static_cast<int>(p.getInt("body.hull.bilge_segments", h.bilge_segments));
  } else {
    const std::vector<std::vector<double>> rows = p.getTable("body.hull.points");
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (rows[i].size() != 2) {
        errors.add("body.hull.points[" + std::to_string(i) + "]",
                   "expected [y, z] (2 numbers, m), got " + std::to_string(rows[i].size()) +
                       " values");
        continue;
      }
      h.offsets_B.emplace_back(rows[i][0], rows[i][1]);
    }
  }
  return h;
}

std::string tankNames(const std::vector<TankConfig>& tanks) {
  if (tanks.empty()) return "(no tanks are defined)";
  std::string out;
  for (std::size_t i = 0; i < tanks.size(); ++i) out += (i ? " | " : "") + tanks[i].name;
  return out;
}

// A tank name key of a pump entry: required, one of the tanks' names. Returns the index or −1.
int loadTankName(ParamSource& p, const std::string& key, const std::vector<TankConfig>& tanks,
                 std::string* name, ConfigErrors& errors) {
  if (!p.has(key)) {
    errors.add(key, "is required: the name of a tank, one of " + tankNames(tanks));
    return -1;
  }
  *name = p.getString(key, "");
  for (std::size_t i = 0; i < tanks.size(); ++i)
    if (tanks[i].name == *name) return static_cast<int>(i);
  errors.add(key, "value '" + *name + "' is not a tank name; valid names: " + tankNames(tanks));
  return -1;
}

// flow, start, stop, ramp of a pump entry; the flow's range is [flow_lo, flow_hi] m²/s.
PumpSchedule loadSchedule(ParamSource& p, const std::string& k, double flow_lo, double flow_hi,
                          ConfigErrors& errors) {
  PumpSchedule s;
  if (!p.has(k + ".flow"))
    errors.add(k + ".flow", "is required: the pump flow per unit length [m^2/s], range [" +
                                formatValue(flow_lo) + ", " + formatValue(flow_hi) + "]");
  s.flow_m2_s = p.getDouble(k + ".flow", 0.0);
  s.start_s = p.getDouble(k + ".start", s.start_s);
  if (!p.has(k + ".stop"))
    errors.add(k + ".stop", "is required: the time the pump switches off [s], range (start, 1e6]");
  s.stop_s = p.getDouble(k + ".stop", s.start_s + 1.0);
  s.ramp_s = p.getDouble(k + ".ramp", s.ramp_s);
  errors.requireInRange(k + ".flow", s.flow_m2_s, flow_lo, flow_hi,
                        "m^2/s (0.1 breadth sqrt(g height) of the tank)");
  errors.requireInRange(k + ".start", s.start_s, 0.0, 1e6, "s");
  if (p.has(k + ".stop"))
    errors.requireAboveAtMost(k + ".stop", s.stop_s, std::isfinite(s.start_s) ? s.start_s : 0.0,
                              1e6, "s (after start)");
  errors.requireAboveAtMost(k + ".ramp", s.ramp_s, 0.0, 1e4, "s");
  return s;
}

void loadPumps(ParamSource& p, double g, VesselScenario* s, ConfigErrors& errors) {
  // Each pump's range is its tank's (TankConfig::maxPumpFlow), a transfer's the smaller of
  // its two tanks'; 1e3 if a tank name is bad (reported on its own).
  const auto range = [&](int tank) {
    return tank >= 0 ? s->tanks[static_cast<std::size_t>(tank)].maxPumpFlow(g) : 1e3;
  };
  const int nb = p.listSize("control.ballast");
  for (int i = 0; i < nb; ++i) {
    const std::string k = "control.ballast." + std::to_string(i);
    BallastPump b;
    b.tank_index = loadTankName(p, k + ".tank", s->tanks, &b.tank, errors);
    const double hi = range(b.tank_index);
    b.schedule = loadSchedule(p, k, -hi, hi, errors);
    s->ballast.push_back(b);
  }
  const int nt = p.listSize("control.transfer");
  for (int i = 0; i < nt; ++i) {
    const std::string k = "control.transfer." + std::to_string(i);
    BallastTransfer t;
    t.from_index = loadTankName(p, k + ".from", s->tanks, &t.from, errors);
    t.to_index = loadTankName(p, k + ".to", s->tanks, &t.to, errors);
    if (t.from_index >= 0 && t.from_index == t.to_index)
      errors.add(k + ".to", "value '" + t.to + "' is the same tank as " + k +
                                ".from; a transfer needs two different tanks");
    t.schedule = loadSchedule(p, k, 0.0, std::min(range(t.from_index), range(t.to_index)), errors);
    s->transfers.push_back(t);
  }
}

// `body.*` but the hull (read with the outer flow).
BodyScenario loadBody(ParamSource& p, ConfigErrors& errors) {
  BodyScenario b;
  const std::string motion = p.getString("body.motion", "prescribed");
  if (motion == "free")
    b.motion = BodyMotionMode::kFree;
  else if (motion == "prescribed")
    b.motion = BodyMotionMode::kPrescribed;
  else
    errors.add("body.motion", "value '" + motion + "' is not one of free | prescribed");
  b.prescribed.sway = loadTerms(p, "body.prescribed.sway");
  b.prescribed.heave = loadTerms(p, "body.prescribed.heave");
  b.prescribed.roll = loadTerms(p, "body.prescribed.roll");
  b.prescribed.ramp_time_s = p.getDouble("body.prescribed.ramp_time", 0.0);
  b.prescribed.validate("body.prescribed", errors);
  b.initial =
      Eigen::Vector3d(p.getDouble("body.initial.sway", 0.0), p.getDouble("body.initial.heave", 0.0),
                      p.getDouble("body.initial.roll", 0.0));
  for (int i = 0; i < 3; ++i)
    errors.requireInRange(std::string("body.initial.") + (i == 0   ? "sway"
                                                          : i == 1 ? "heave"
                                                                   : "roll"),
                          b.initial[i], i == 2 ? -1.5 : -1e3, i == 2 ? 1.5 : 1e3,
                          i == 2 ? "rad" : "m");
  b.rigid.mass_kg_m = p.getDouble("body.mass", b.rigid.mass_kg_m);
  b.rigid.cog_B = loadPoint(p, "body.cog", b.rigid.cog_B, errors);
  b.rigid.roll_inertia_kgm2_m = p.getDouble("body.roll_inertia", b.rigid.roll_inertia_kgm2_m);
  b.rigid.validate("body", errors);
  b.roll_linear_damping = p.getDouble("body.damping.roll_linear", 0.0);
  b.roll_quadratic_damping = p.getDouble("body.damping.roll_quadratic", 0.0);
  errors.requireInRange("body.damping.roll_linear", b.roll_linear_damping, 0.0, 1e12, "N m s/m");
  errors.requireInRange("body.damping.roll_quadratic", b.roll_quadratic_damping, 0.0, 1e12,
                        "N m s^2/m");
  return b;
}

// `mooring.*` and `control.constant_wrench`.
void loadMooringAndWrench(ParamSource& p, VesselScenario* vs, ConfigErrors& errors) {
  VesselScenario& s = *vs;
  MooringConfig& m = s.mooring;
  const std::pair<const char*, double*> springs[] = {
      {"sway_stiffness", &m.sway_stiffness},   {"sway_damping", &m.sway_damping},
      {"heave_stiffness", &m.heave_stiffness}, {"heave_damping", &m.heave_damping},
      {"roll_stiffness", &m.roll_stiffness},   {"roll_damping", &m.roll_damping}};
  for (const auto& sp : springs) {
    const std::string key = std::string("mooring.") + sp.first;
    *sp.second = p.getDouble(key, 0.0);
    errors.requireInRange(key, *sp.second, 0.0, 1e12, "");
  }
  s.constant_wrench = Eigen::Vector3d(p.getDouble("control.constant_wrench.fy", 0.0),
                                      p.getDouble("control.constant_wrench.fz", 0.0),
                                      p.getDouble("control.constant_wrench.mx", 0.0));
  for (int i = 0; i < 3; ++i)
    errors.requireInRange(std::string("control.constant_wrench.") + (i == 0   ? "fy"
                                                                     : i == 1 ? "fz"
                                                                              : "mx"),
                          s.constant_wrench[i], -1e12, 1e12, i == 2 ? "N m/m" : "N/m");
}

// `coupling.*`.
CouplingConfig loadCoupling(ParamSource& p, ConfigErrors& errors) {
  CouplingConfig c;
  const std::string method = p.getString("coupling.method", "mode_decomposition");
  if (!parseCouplingMethod(method, &c.method))
    errors.add("coupling.method",
               "value '" + method + "' is not one of mode_decomposition | isitimfb");
  c.tolerance = p.getDouble("coupling.tolerance", c.tolerance);
  c.max_iterations = static_cast<int>(p.getInt("coupling.max_iterations", c.max_iterations));
  c.cross_check = p.getBool("coupling.cross_check", c.cross_check);
  c.threads = static_cast<int>(p.getInt("coupling.threads", c.threads));
  c.validate("coupling", errors);
  return c;
}

// `outer_flow.*` and `body.hull`, with the defaults that follow the hull. Returns whether the
// scenario has a hull.
bool loadSea(ParamSource& p, double g, double time_step_s, VesselScenario* vs,
             ConfigErrors& errors) {
  VesselScenario& s = *vs;
  s.outer_flow_enabled = p.getBool("outer_flow.enabled", false);
  readChoice(p, "outer_flow.memory",
             {{"mean_position", OuterMemoryMode::kMeanPosition},
              {"exact", OuterMemoryMode::kExact}},
             &s.sea.memory_mode, errors);
  s.outer_stability_check = p.getBool("outer_flow.stability_check", s.outer_stability_check);
  OuterFlowConfig& of = s.sea.outer;
  of.memory_length_s = p.getDouble("outer_flow.memory_length", of.memory_length_s);
  of.max_panel_length_m = p.getDouble("outer_flow.max_panel_length", of.max_panel_length_m);
  of.panel_clustering = p.getDouble("outer_flow.panel_clustering", of.panel_clustering);
  of.max_panel_turn_rad = p.getDouble("outer_flow.max_panel_turn", kDefaultMaxPanelTurnRad);
  of.uniform_tail = p.getBool("outer_flow.uniform_tail", of.uniform_tail);
  of.fine_kernel_time_s = p.getDouble("outer_flow.fine_kernel_time", of.fine_kernel_time_s);
  readChoice(p, "outer_flow.memory_window",
             {{"bohman", MemoryWindow::kBohman}, {"none", MemoryWindow::kNone}},
             &of.memory_window, errors);
  readChoice(p, "outer_flow.irregular_frequency_removal",
             {{"extended_lid", IrregularFrequencyRemoval::kExtendedLid},
              {"none", IrregularFrequencyRemoval::kNone}},
             &of.irregular_frequency_removal, errors);
  of.lid_fraction = p.getDouble("outer_flow.lid_fraction", of.lid_fraction);
  readChoice(p, "outer_flow.hull_elements",
             {{"constant", HullElements::kConstant},
              {"quadratic_bspline", HullElements::kQuadraticBspline}},
             &of.hull_elements, errors);
  readChoice(p, "outer_flow.instantaneous_surface",
             {{"mean", InstantaneousSurface::kMean},
              {"body_exact", InstantaneousSurface::kBodyExact}},
             &s.sea.instantaneous_surface, errors);
  readChoice(p, "outer_flow.memory_precision",
             {{"double", MemoryPrecision::kDouble}, {"single", MemoryPrecision::kSingle}},
             &of.memory_precision, errors);
  of.density_kg_m3 = p.getDouble("outer_flow.density", of.density_kg_m3);
  of.gravity_m_s2 = g;
  of.time_step_s = time_step_s;  // the outer flow steps with the coupler
  if (p.has("outer_flow.slow_position_period"))
    s.sea.slow_position_period_s = p.getDouble("outer_flow.slow_position_period", 0.0);
  s.sea.second_order_loads = p.getBool("outer_flow.second_order_loads", false);
  const bool has_hull = p.has("body.hull.type");
  if (has_hull) s.sea.hull = loadHull(p, errors);
  // Unset, the elements follow the second-order loads, the clustering the elements
  // (defaultHullElements, defaultPanelClustering; docs/outer_flow.md §10). A quadratic_bspline
  // given with the second-order loads is refused by validateSecondOrderLoads.
  if (!p.has("outer_flow.hull_elements"))
    of.hull_elements = defaultHullElements(s.sea.second_order_loads);
  if (!p.has("outer_flow.panel_clustering"))
    of.panel_clustering = defaultPanelClustering(of.hull_elements);
  // Without a panel length, the hull's own scale: its upright wetted contour over 40 panels;
  // likewise the memory: 70 √(B_wp/g) (kDefaultMemoryLengthScale). A hull that cannot be built,
  // or does not cut the waterline twice upright, keeps the fixed defaults; its own error is
  // reported below.
  const bool panel_default = !p.has("outer_flow.max_panel_length");
  const bool memory_default = !p.has("outer_flow.memory_length");
  if (has_hull && (panel_default || memory_default)) {
    try {
      const HullSection hull(s.sea.hull);
      if (panel_default) of.max_panel_length_m = uprightWettedLength(hull) / kDefaultHullPanels;
      if (memory_default)
        of.memory_length_s = kDefaultMemoryLengthScale * uprightHydrostatics(hull).froudeTime(g);
    } catch (const std::exception&) {
    }
  }
  return has_hull;
}

}  // namespace

Eigen::Vector3d MooringConfig::load(const Eigen::Vector3d& q, const Eigen::Vector3d& v) const {
  return Eigen::Vector3d(-sway_stiffness * q[0] - sway_damping * v[0],
                         -heave_stiffness * q[1] - heave_damping * v[1],
                         -roll_stiffness * q[2] - roll_damping * v[2]);
}

VesselScenario loadVesselScenario(ParamSource& p, double g, double time_step_s,
                                  ConfigErrors& errors) {
  VesselScenario s;
  s.body = loadBody(p, errors);
  const BodyScenario& b = s.body;
  loadMooringAndWrench(p, &s, errors);
  s.coupling = loadCoupling(p, errors);
  const bool has_hull = loadSea(p, g, time_step_s, &s, errors);
  s.sea.outer.setup_threads = s.coupling.threads;  // the kernels on the stages' threads
  const OuterFlowConfig& of = s.sea.outer;
  if (s.outer_flow_enabled) {
    if (!has_hull) errors.add("body.hull", "is required when outer_flow.enabled is true");
    if (b.motion == BodyMotionMode::kPrescribed)
      errors.add("outer_flow.enabled",
                 "true needs body.motion: free (prescribed-motion runs are tank-only in this "
                 "version)");
    // Every outer_flow key's range (the step and gravity are the scenario's own keys).
    if (has_hull) s.sea.validateSettings("outer_flow", errors);
  }
  if (b.motion == BodyMotionMode::kFree && !s.outer_flow_enabled && s.mooring.heave_stiffness <= 0)
    errors.add("body.motion",
               "'free' without the outer flow needs mooring.heave_stiffness > 0 (nothing else "
               "holds the body up); or set outer_flow.enabled: true with a body.hull");

  const int n = p.listSize("tanks");
  for (int i = 0; i < n; ++i)
    s.tanks.push_back(loadTank(p, "tanks." + std::to_string(i), i, errors));
  for (std::size_t i = 0; i < s.tanks.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (s.tanks[i].name == s.tanks[j].name)
        errors.add("tanks." + std::to_string(i) + ".name",
                   "value '" + s.tanks[i].name + "' is used by tanks." + std::to_string(j) +
                       " already; names must be unique");
  loadPumps(p, g, &s, errors);
  if (s.outer_flow_enabled && has_hull && b.motion == BodyMotionMode::kFree && errors.empty()) {
    // A floating section must be in equilibrium at its draught: dry mass + liquid = ρ∇.
    UprightHydrostatics up;
    try {
      up = uprightHydrostatics(HullSection(s.sea.hull));
    } catch (const std::exception& ex) {
      errors.add("body.hull", ex.what());
      return s;
    }
    double total = b.rigid.mass_kg_m;
    for (const TankConfig& t : s.tanks) total += t.liquid_density_kg_m3 * t.calmLiquidArea();
    const double displaced = of.density_kg_m3 * up.displaced_area_m2;
    const auto kg = [](double v) { return formatValue(std::round(v * 10.0) / 10.0); };
    if (std::abs(total - displaced) > 0.005 * displaced)
      errors.add("body.mass",
                 "value " + kg(b.rigid.mass_kg_m) + " kg/m plus the tank liquid (" +
                     kg(total - b.rigid.mass_kg_m) + " kg/m) is not the displaced mass " +
                     kg(displaced) + " kg/m of body.hull at its draught (allowed mismatch "
                     "0.5 %); set body.mass to " +
                     kg(displaced - (total - b.rigid.mass_kg_m)) + " kg/m");
  }
  return s;
}

}  // namespace svs
