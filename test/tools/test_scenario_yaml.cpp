// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// Scenario files: the shipped defaults load, bad files list every error, overrides apply,
// and the runner CLI rejects bad input without writing anything and reproduces its output.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "sloshing_vessel_sim/config/yaml_param_source.hpp"
#include "sloshing_vessel_sim/core/outer/hydrodynamic_coefficients.hpp"
#include "sloshing_vessel_sim/core/simulation/scenario_config.hpp"
#include "sloshing_vessel_sim/core/simulation/vessel_simulation.hpp"

namespace svs {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

using Json = nlohmann::ordered_json;

// A summary.json, parsed (a test fails on invalid JSON).
Json readJson(const std::string& path) {
  const std::string text = readFile(path);
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    ADD_FAILURE() << path << " is not valid JSON (" << e.what() << "):\n" << text;
    return Json::object();
  }
}

bool exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

std::string tempDir(const std::string& name) {
  const std::string dir = std::string(::testing::TempDir()) + "svs_" + name;
  std::system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str());
  return dir;
}

TEST(ScenarioYaml, ShippedDefaultLoads) {
  auto p = YamlParamSource::fromFile(SVS_SOURCE_DIR "/config/default.yaml");
  const ScenarioConfig c = loadScenarioConfig(p);
  EXPECT_EQ(c.waves.type, SeaStateType::kRegular);
  EXPECT_DOUBLE_EQ(c.waves.height_m, 0.04);
  EXPECT_EQ(c.wave_probes_y_m.size(), 2u);
  ASSERT_EQ(c.vessel.tanks.size(), 1u);
  EXPECT_EQ(c.vessel.tanks[0].name, "tank1");
  EXPECT_DOUBLE_EQ(c.vessel.tanks[0].fill_depth_m, 0.6);
  EXPECT_EQ(c.vessel.tanks[0].dissipation, DissipationMode::kDampingRatio);
  EXPECT_EQ(c.vessel.body.motion, BodyMotionMode::kFree);
  EXPECT_TRUE(c.vessel.outer_flow_enabled);
  EXPECT_EQ(c.vessel.sea.hull.type, HullType::kBox);
  EXPECT_DOUBLE_EQ(c.vessel.sea.hull.breadth_m, 3.0);
  EXPECT_DOUBLE_EQ(c.vessel.sea.outer.time_step_s, c.time_step_s);  // steps with the coupler
}

TEST(ScenarioYaml, EveryShippedScenarioIsValid) {
  for (const char* f : {"default", "prescribed_tank", "two_side_tanks", "lng_full_scale",
                        "validation_box", "validation_lng_hull", "drifting_box"}) {
    auto p = YamlParamSource::fromFile(std::string(SVS_SOURCE_DIR "/config/") + f + ".yaml");
    EXPECT_NO_THROW(loadScenarioConfig(p)) << f;
  }
}

TEST(ScenarioYaml, ThePanelLengthDefaultsToTheHullsScale) {
  // Without outer_flow.max_panel_length a box gets its upright wetted contour B + 2T over 40
  // panels (a fixed 0.1 m gave the 0.3 m box five panels); a given value is kept.
  const auto load = [](double b, double t, const std::string& extra) {
    auto p = YamlParamSource::fromString(
        "body: {motion: free, mass: " + std::to_string(1025.0 * b * t) +
        ", hull: {type: box, breadth: " + std::to_string(b) + ", draught: " + std::to_string(t) +
        ", depth: " + std::to_string(2 * t) + "}}\nouter_flow: {enabled: true" + extra + "}\n");
    return loadScenarioConfig(p).vessel.sea.outer.max_panel_length_m;
  };
  EXPECT_NEAR(load(0.3, 0.1, ""), (0.3 + 2 * 0.1) / 40, 1e-12);
  EXPECT_NEAR(load(3.0, 0.6, ""), (3.0 + 2 * 0.6) / 40, 1e-12);
  EXPECT_NEAR(load(60.0, 12.0, ""), (60.0 + 2 * 12.0) / 40, 1e-9);
  EXPECT_DOUBLE_EQ(load(0.3, 0.1, ", max_panel_length: 0.05"), 0.05);
}

// A free box hull (breadth b, draught t, bilge radius r) floating at its draught, time step dt,
// the outer flow on with `extra` appended to its keys.
std::string hullScenario(double b, double t, double r, double dt, const std::string& extra) {
  constexpr double kPi = 3.14159265358979323846;
  return "simulation: {duration: 1.0, time_step: " + std::to_string(dt) +
         "}\noutput: {interval: " + std::to_string(dt) + "}\nbody: {motion: free, mass: " +
         std::to_string(1025.0 * (b * t - 0.5 * (4 - kPi) * r * r)) + ", cog: [0.0, " +
         std::to_string(-0.3 * t) +
         "], roll_inertia: " + std::to_string(1025.0 * b * t * 0.1 * b * b) +
         ", hull: {type: box, breadth: " + std::to_string(b) + ", draught: " + std::to_string(t) +
         ", depth: " + std::to_string(2 * t) + ", bilge_radius: " + std::to_string(r) +
         "}}\nouter_flow: {enabled: true" + extra + "}\n";
}

TEST(ScenarioYaml, TheMemoryLengthDefaultsToTheHullsScaleAndPassesTheGrowthTest) {
  constexpr double kG = 9.80665;
  // Without outer_flow.memory_length a hull gets 70 sqrt(B_wp/g); a given value is kept. The
  // default passes the start-up growth test (docs/outer_flow.md §10) on the 0.3 m box, the 3 m
  // barge and the 46 m LNG section (bilge radius 2.5 m) at their Froude-scaled time steps
  // (0.0192, 0.05, 0.2 s). A fixed 20 s (9.2 sqrt(B_wp/g) there) refuses the LNG section cut off
  // (growth ×7.2e3 in heave over 400 s, measured) and passes with the Bohman window.
  const auto scenario = hullScenario;
  struct Hull {
    double b, t, r, dt;
  };
  for (const Hull& h : {Hull{0.3, 0.1, 0.0, 0.0192}, Hull{3.0, 0.6, 0.0, 0.05},
                        Hull{46.0, 11.0, 2.5, 0.2}}) {
    auto p = YamlParamSource::fromString(scenario(h.b, h.t, h.r, h.dt, ""));
    const ScenarioConfig c = loadScenarioConfig(p);
    EXPECT_NEAR(c.vessel.sea.outer.memory_length_s, 70.0 * std::sqrt(h.b / kG), 1e-9) << h.b;
    try {
      const VesselSimulation sim(c);
      std::printf("[ MEASURED ] B %.1f m, time step %.4f s: default memory %.2f s, growth ratio "
                  "%.3f over %.0f s\n",
                  h.b, h.dt, c.vessel.sea.outer.memory_length_s, sim.outerStability().ratio,
                  sim.outerStability().duration_s);
      EXPECT_LT(sim.outerStability().ratio, 1.0) << h.b;
    } catch (const ConfigError& e) {
      ADD_FAILURE() << "B " << h.b << ": " << e.what();
    }
  }
  auto fixed = YamlParamSource::fromString(
      scenario(46.0, 11.0, 2.5, 0.2, ", memory_length: 20, memory_window: none"));
  EXPECT_THROW(VesselSimulation(loadScenarioConfig(fixed)), ConfigError);
  auto windowed = YamlParamSource::fromString(scenario(46.0, 11.0, 2.5, 0.2, ", memory_length: 20"));
  EXPECT_LT(VesselSimulation(loadScenarioConfig(windowed)).outerStability().ratio, 1.0);
  // Within the schema's step (0.3 sqrt(B_wp/g)) every windowed memory measured decays; the growth
  // test still refuses numerics outside them, naming the time step and the measured range: the
  // LNG section's hull weights sampled beyond 1 s (fine_kernel_time, docs/outer_flow.md §5.5) at
  // 0.64 s (0.295 sqrt(B_wp/g)) with 100 sqrt(B_wp/g) of memory grow (measured ×84 in sway).
  try {
    auto sampled = YamlParamSource::fromString(
        scenario(46.0, 11.0, 2.5, 0.64, ", memory_length: 216.6, fine_kernel_time: 1.0"));
    const VesselSimulation sim(loadScenarioConfig(sampled));
    ADD_FAILURE() << "sampled lag weights at 0.64 s were accepted, ratio "
                  << sim.outerStability().ratio;
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    std::printf("[ MEASURED ] LNG section, 0.64 s, fine_kernel_time 1: %s\n", what.c_str());
    EXPECT_NE(what.find("simulation.time_step: value 0.64 s makes the outer flow unstable"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("decayed at every step up to the allowed 0.3 sqrt(B_wp/g)"),
              std::string::npos)
        << what;
  }
  auto kept = YamlParamSource::fromString(scenario(0.3, 0.1, 0.0, 0.0192, ", memory_length: 7"));
  EXPECT_DOUBLE_EQ(loadScenarioConfig(kept).vessel.sea.outer.memory_length_s, 7.0);
}

TEST(ScenarioYaml, TheHullElementsDefaultToBsplinesAndToConstantPanelsWithSecondOrderLoads) {
  // docs/outer_flow.md §10: quadratic B-splines on cosine-clustered spans, on sharp boxes and
  // on hulls with a bilge radius (whose arcs get a panel per 0.175 rad of turning); constant
  // panels (clustering 0.5) with the second-order loads, which use panel values of phi_S (an
  // explicit quadratic_bspline is then refused naming both keys). Given values are kept.
  const auto load = [](const std::string& bilge, const std::string& outer) {
    auto p = YamlParamSource::fromString(
        "simulation: {duration: 1.0, time_step: 0.05}\noutput: {interval: 0.05}\n"
        "body: {motion: free, mass: 1845.0, cog: [0.0, -0.18], roll_inertia: 1660.5, "
        "hull: {type: box, breadth: 3.0, draught: 0.6, depth: 1.2" + bilge + "}}\n"
        "outer_flow: {enabled: true" + outer + "}\n");
    return loadScenarioConfig(p).vessel.sea.outer;
  };
  EXPECT_EQ(load("", "").hull_elements, HullElements::kQuadraticBspline);
  EXPECT_DOUBLE_EQ(load("", "").panel_clustering, 1.0);
  EXPECT_EQ(load(", bilge_radius: 0.05", "").hull_elements, HullElements::kQuadraticBspline);
  EXPECT_DOUBLE_EQ(load(", bilge_radius: 0.05", "").panel_clustering, 1.0);
  EXPECT_DOUBLE_EQ(load(", bilge_radius: 0.05", "").max_panel_turn_rad, 0.175);
  EXPECT_DOUBLE_EQ(load(", bilge_radius: 0.05", ", max_panel_turn: 0").max_panel_turn_rad, 0.0);
  EXPECT_EQ(load("", ", second_order_loads: true").hull_elements, HullElements::kConstant);
  EXPECT_EQ(load("", ", hull_elements: constant").hull_elements, HullElements::kConstant);
  EXPECT_DOUBLE_EQ(load("", ", hull_elements: constant").panel_clustering, 0.5);
  EXPECT_DOUBLE_EQ(load("", ", panel_clustering: 0.3").panel_clustering, 0.3);
  EXPECT_EQ(load(", bilge_radius: 0.05", ", hull_elements: constant").hull_elements,
            HullElements::kConstant);
  EXPECT_EQ(load(", bilge_radius: 0.05", ", second_order_loads: true").hull_elements,
            HullElements::kConstant);
  try {
    load("", ", second_order_loads: true, hull_elements: quadratic_bspline");
    ADD_FAILURE() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("outer_flow.second_order_loads"), std::string::npos) << what;
    EXPECT_NE(what.find("hull_elements: constant"), std::string::npos) << what;
  }
}

TEST(ScenarioYaml, TheIssuesSmallBoxAtACoarseStepPassesTheGrowthTestWithTheLid) {
  // Issue 14: the 0.3 m box at Δt 0.05 s with the defaults (lid, 40 panels) was refused for every
  // memory length (×19 to ×2.7e7). The cause was the sampled lag weights aliasing the lid's
  // kernel (docs/outer_flow.md §10): with the lid's columns on the product rule it decays, also
  // when the hull's weights are sampled beyond 1 s (fine_kernel_time 1, the old default; with
  // the lid's columns sampled as well that case is refused, growth ×51 in roll, measured).
  for (const char* extra : {"", ", fine_kernel_time: 1.0"}) {
    auto p = YamlParamSource::fromString(
        std::string("simulation: {duration: 1.0, time_step: 0.05}\n"
                    "output: {interval: 0.05}\n"
                    "body: {motion: free, mass: 30.75, cog: [0.0, -0.03], roll_inertia: 0.3075,\n"
                    "       hull: {type: box, breadth: 0.3, draught: 0.1, depth: 0.2}}\n"
                    "outer_flow: {enabled: true, memory_length: 10.0") + extra + "}\n");
    try {
      const VesselSimulation sim(loadScenarioConfig(p));
      std::printf("[ MEASURED ] 0.3 m box, time step 0.05 s, lid%s: growth ratio %.3f over %.0f s\n",
                  extra, sim.outerStability().ratio, sim.outerStability().duration_s);
      EXPECT_LT(sim.outerStability().ratio, 1.0) << extra;
    } catch (const ConfigError& e) {
      ADD_FAILURE() << extra << ": " << e.what();
    }
  }
}

TEST(ScenarioYaml, TheWindowedMemoryDecaysAcrossStepsMemoriesAndTheLidWithinTheSchema) {
  // A slice of docs/stability_matrix.md (scripts/stability_matrix runs the whole): the 0.3 m box
  // at dt sqrt(g/B) 0.1 and 0.3 (the schema's longest) with 25 and 150 sqrt(B/g) of memory, with
  // and without the lid, and the 46 m LNG section at 0.3 with 100 and the lid. With the bare
  // quadrature (4 Gauss points per panel, 3 per half hat) the box at 0.3 with 150 grew ×45 in
  // sway and the LNG cell ×6e4; with the vessel quadrature (5, and 6 for the lid's columns) all
  // decay. Steps and memories beyond the schema's (0.3 and 200 sqrt(B_wp/g)) are refused.
  constexpr double kG = 9.80665;
  struct Cell {
    double b, t, r, step, memory;
    const char* lid;
  };
  std::vector<Cell> cells;
  for (double step : {0.1, 0.3})
    for (double memory : {25.0, 150.0})
      for (const char* lid : {"extended_lid", "none"})
        cells.push_back({0.3, 0.1, 0.0, step, memory, lid});
  cells.push_back({46.0, 11.0, 2.5, 0.3, 100.0, "extended_lid"});
  for (const Cell& c : cells) {
    const double s = std::sqrt(c.b / kG);
    auto p = YamlParamSource::fromString(
        hullScenario(c.b, c.t, c.r, 0.999 * c.step * s,
                     ", memory_length: " + std::to_string(c.memory * s) +
                         ", irregular_frequency_removal: " + c.lid));
    try {
      const VesselSimulation sim(loadScenarioConfig(p));
      std::printf(
          "[ MEASURED ] B %.1f m, dt %.2f sqrt(B/g), memory %.0f sqrt(B/g), %s: ratio %.3f\n", c.b,
          c.step, c.memory, c.lid, sim.outerStability().ratio);
      EXPECT_LT(sim.outerStability().ratio, 1.0) << c.b << " " << c.step << " " << c.memory;
    } catch (const ConfigError& e) {
      ADD_FAILURE() << "B " << c.b << ", step " << c.step << ", memory " << c.memory << ", "
                    << c.lid << ": " << e.what();
    }
  }
  const double s = std::sqrt(0.3 / kG);
  for (const std::string& extra :
       {std::string(""), ", memory_length: " + std::to_string(201.0 * s)}) {
    const double dt = extra.empty() ? 0.31 * s : 0.02;
    auto p = YamlParamSource::fromString(hullScenario(0.3, 0.1, 0.0, dt, extra));
    try {
      loadScenarioConfig(p);
      ADD_FAILURE() << "accepted: dt " << dt << extra;
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(extra.empty() ? "simulation.time_step: value"
                                        : "outer_flow.memory_length: value"),
                std::string::npos)
          << what;
      EXPECT_NE(what.find(extra.empty() ? "at most 0.3 sqrt(B_wp/g) for this hull"
                                        : "at most 200 sqrt(B_wp/g) for this hull"),
                std::string::npos)
          << what;
    }
  }
}

TEST(ScenarioYaml, OuterFlowErrorsNameTheScenarioKeys) {
  auto p = YamlParamSource::fromString(R"(
simulation: {time_step: 0.05}
body: {motion: free, mass: 900, hull: {type: box, breadth: 2.0, draught: 1.0, depth: 2.0}}
outer_flow: {enabled: true, memory: exact, memory_length: 0.01, density: 0, max_panel_length: -1,
             irregular_frequency_removal: chief, lid_fraction: 1.5, memory_precision: half,
             instantaneous_surface: exactly, hull_elements: cubic, slow_position_period: -2,
             second_order_loads: true, memory_window: hann, max_panel_turn: 0.5}
)");
  try {
    loadScenarioConfig(p);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string all = e.what();
    for (const char* msg :
         {"outer_flow.memory_length: value 0.01 is outside the allowed range [0.05, 100000]",
          "outer_flow.density: value 0 is outside the allowed range [1, 20000] kg/m^3",
          "outer_flow.max_panel_length: value -1 is outside the allowed range (0, 1000] m",
          "outer_flow.max_panel_turn: value 0.5 is outside the allowed range [0, 0.3] rad",
          "outer_flow.irregular_frequency_removal: value 'chief' is not one of extended_lid | none",
          "outer_flow.lid_fraction: value 1.5 is outside the allowed range (0, 1]",
          "outer_flow.memory_precision: value 'half' is not one of double | single",
          "outer_flow.memory_window: value 'hann' is not one of bohman | none",
          "outer_flow.instantaneous_surface: value 'exactly' is not one of mean | body_exact",
          "outer_flow.hull_elements: value 'cubic' is not one of constant | quadratic_bspline",
          "outer_flow.slow_position_period: value -2 is outside the allowed range [0, 100000] s",
          "outer_flow.second_order_loads: true needs memory: mean_position"})
      EXPECT_NE(all.find(msg), std::string::npos) << msg << "\n" << all;
  }
  // A section that would not float at its draught: the mass error gives the value to use.
  auto q = YamlParamSource::fromString(R"(
body: {motion: free, mass: 900, hull: {type: box, breadth: 2.0, draught: 1.0, depth: 2.0}}
outer_flow: {enabled: true}
)");
  try {
    loadScenarioConfig(q);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("body.mass: value 900 kg/m plus the tank liquid (0 kg/m) "
                                         "is not the displaced mass 2050 kg/m"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("set body.mass to 2050 kg/m"), std::string::npos);
  }
}

TEST(ScenarioYaml, EveryErrorIsListedWithKeyValueAndRange) {
  auto p = YamlParamSource::fromString(R"(
simulation: {duration: -5, time_step: abc}
waves:
  type: regular
  height: 0.0
  period: 1.3
  direcion: 1
  spectrum: jonswapp
)");
  try {
    loadScenarioConfig(p);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string all = e.what();
    EXPECT_NE(all.find("simulation.time_step: expected a number, got 'abc'"), std::string::npos)
        << all;
    EXPECT_NE(all.find("simulation.duration: value -5 is outside the allowed range (0, 1000000] s"),
              std::string::npos)
        << all;
    EXPECT_NE(all.find("waves.height: value 0 is outside the allowed range (0, 30] m"),
              std::string::npos)
        << all;
    EXPECT_NE(all.find("waves.spectrum: value 'jonswapp' is not one of"), std::string::npos) << all;
    EXPECT_NE(all.find("waves.direcion: unknown key"), std::string::npos) << all;
    EXPECT_EQ(e.errors().size(), 5u) << all;
  }
}

TEST(ScenarioYaml, OverridesApplyAndAreValidated) {
  auto p = YamlParamSource::fromFile(SVS_SOURCE_DIR "/config/default.yaml");
  p.applyOverride("waves.type=regular");
  p.applyOverride("waves.height=0.03");
  p.applyOverride("output.wave_probes_y=[1.0, 2.0, 3.0]");
  const ScenarioConfig c = loadScenarioConfig(p);
  EXPECT_EQ(c.waves.type, SeaStateType::kRegular);
  EXPECT_DOUBLE_EQ(c.waves.height_m, 0.03);
  EXPECT_EQ(c.wave_probes_y_m, (std::vector<double>{1.0, 2.0, 3.0}));

  auto q = YamlParamSource::fromFile(SVS_SOURCE_DIR "/config/default.yaml");
  q.applyOverride("waves.type=irregular");
  q.applyOverride("waves.gamma=0.5");
  q.applyOverride("nonsense");
  try {
    loadScenarioConfig(q);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.errors().size(), 2u) << e.what();
  }
}

TEST(ScenarioYaml, TankAndBodyErrorsAreListed) {
  auto p = YamlParamSource::fromString(R"(
body: {motion: floating, prescribed: {sway: [{amplitude: 0.01, period: -1}]}}
tanks:
  - {name: a, breadth: 1.0, height: 1.0, fill_depth: 1.2, breadht: 2}
  - {name: a, breadth: 1.0, height: 1.0, fill_depth: 0.4, dissipation: {mu: 0.1, damping_ratio: 0.01}}
)");
  try {
    loadScenarioConfig(p);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string all = e.what();
    for (const char* msg :
         {"body.motion: value 'floating' is not one of free | prescribed",
          "body.prescribed.sway[0].period: value -1 is outside the allowed range (0, 10000] s",
          "tanks.0.fill_depth: value 1.2 is outside the allowed range",
          "tanks.1.dissipation: give either mu or damping_ratio, not both",
          "tanks.1.name: value 'a' is used by tanks.0 already", "tanks.0.breadht: unknown key"})
      EXPECT_NE(all.find(msg), std::string::npos) << msg << "\n" << all;
  }
}

TEST(ScenarioYaml, ATankNameMustSuitColumnsFieldsAndTopics) {
  // A name with a quote, a comma or a space broke summary.json and the CSV header and made the
  // node's topic names invalid; it is refused, naming the value and the rule.
  for (const char* bad : {"a\\\"b,c", "port tank", "1st", "tank/1"}) {
    auto p = YamlParamSource::fromString(
        std::string("tanks:\n  - {name: \"") + bad + "\", breadth: 1.0, height: 1.0, fill_depth: 0.4}\n");
    try {
      loadScenarioConfig(p);
      ADD_FAILURE() << "accepted tank name " << bad;
    } catch (const ConfigError& e) {
      const std::string all = e.what();
      EXPECT_NE(all.find("tanks.0.name: value '"), std::string::npos) << all;
      EXPECT_NE(all.find("is not a tank name: a letter, then letters, digits or '_'"),
                std::string::npos)
          << all;
    }
  }
  for (const char* good : {"port", "tank_2", "T"}) {
    auto p = YamlParamSource::fromString(std::string("tanks:\n  - {name: ") + good +
                                         ", breadth: 1.0, height: 1.0, fill_depth: 0.4}\n");
    EXPECT_EQ(loadScenarioConfig(p).vessel.tanks.at(0).name, good);
  }
}

// A ParamSource that records every key the loader asks for (list indices as "[]").
class RecordingParamSource : public ParamSource {
 public:
  explicit RecordingParamSource(YamlParamSource inner) : inner_(std::move(inner)) {}
  bool has(const std::string& k) override { return note(k), inner_.has(k); }
  double getDouble(const std::string& k, double f) override {
    return note(k), inner_.getDouble(k, f);
  }
  long long getInt(const std::string& k, long long f) override {
    return note(k), inner_.getInt(k, f);
  }
  bool getBool(const std::string& k, bool f) override { return note(k), inner_.getBool(k, f); }
  std::string getString(const std::string& k, const std::string& f) override {
    return note(k), inner_.getString(k, f);
  }
  int listSize(const std::string& k) override { return note(k), inner_.listSize(k); }
  std::vector<double> getList(const std::string& k) override { return note(k), inner_.getList(k); }
  std::vector<std::vector<double>> getTable(const std::string& k) override {
    return note(k), inner_.getTable(k);
  }
  std::vector<std::string> unusedKeys() const override { return inner_.unusedKeys(); }
  const std::set<std::string>& keys() const { return keys_; }

 private:
  void note(const std::string& key) {
    std::string out, part;
    std::stringstream ss(key);
    while (std::getline(ss, part, '.')) {
      if (!part.empty() && part.find_first_not_of("0123456789") == std::string::npos)
        out += "[]";
      else
        out += (out.empty() ? "" : ".") + part;
    }
    keys_.insert(out);
  }
  YamlParamSource inner_;
  std::set<std::string> keys_;
};

TEST(ConfigurationDoc, ItsScenarioKeysAreExactlyTheKeysTheLoaderReads) {
  // The keys the loader reads: every shipped scenario, and one with the branches they leave
  // out (an offsets hull, prescribed terms, chamfers, pumps, a table spectrum).
  std::set<std::string> read;
  const auto load = [&read](YamlParamSource source) {
    RecordingParamSource p(std::move(source));
    try {
      loadScenarioConfig(p);
    } catch (const ConfigError&) {
    }
    read.insert(p.keys().begin(), p.keys().end());
  };
  for (const char* file : {"default", "drifting_box", "lng_full_scale", "prescribed_tank",
                           "two_side_tanks", "validation_box", "validation_lng_hull"})
    load(YamlParamSource::fromFile(std::string(SVS_SOURCE_DIR "/config/") + file + ".yaml"));
  load(YamlParamSource::fromString(R"(
body:
  hull: {type: offsets, points: [[0, 0], [1, -1], [-1, -1]]}
  prescribed: {sway: [{amplitude: 0.01, period: 1}], heave: [{amplitude: 0.01, period: 1}],
               roll: [{amplitude: 0.01, period: 1}]}
tanks:
  - {name: a, chamfers: {lower: {width: 0.1, height: 0.1}, upper: {width: 0.1, height: 0.1}}}
  - {name: b}
control:
  ballast: [{tank: a, flow: 0.001, start: 1, stop: 2}]
  transfer: [{from: a, to: b, flow: 0.001, start: 1, stop: 2}]
waves: {type: irregular, spectrum: table, table: [[1, 0], [2, 1], [3, 0]]}
)"));
  // The keys docs/configuration.md documents: the backticked keys in the first cell of each
  // row of its scenario tables (up to the node's section).
  std::set<std::string> documented;
  std::stringstream doc(readFile(SVS_SOURCE_DIR "/docs/configuration.md"));
  bool in_scenario = false;
  for (std::string line; std::getline(doc, line);) {
    if (line.rfind("## ", 0) == 0) in_scenario = line.find("Scenario") != std::string::npos;
    if (!in_scenario || line.rfind("| `", 0) != 0) continue;
    const std::string cell = line.substr(1, line.find('|', 1) - 1);
    for (std::size_t a = cell.find('`'); a != std::string::npos; a = cell.find('`', a)) {
      const std::size_t b = cell.find('`', a + 1);
      documented.insert(cell.substr(a + 1, b - a - 1));
      a = b + 1;
    }
  }
  std::string missing, stale;
  for (const auto& k : read)
    if (!documented.count(k)) missing += " " + k;
  for (const auto& k : documented)
    if (!read.count(k)) stale += " " + k;
  EXPECT_EQ(missing, "") << "read by the loader, not in docs/configuration.md";
  EXPECT_EQ(stale, "") << "in docs/configuration.md, not read by the loader";
  EXPECT_GT(read.size(), 100u);
}

TEST(RunnerCli, BadScenarioFailsWithExitTwoAndWritesNothing) {
  const std::string dir = tempDir("bad");
  std::ofstream(dir + "/bad.yaml") << "waves: {type: regular, height: -1, period: 0}\n";
  const std::string cmd = std::string(SVS_VESSEL_SIM) + " run " + dir + "/bad.yaml --out " + dir +
                          "/out 2>" + dir + "/err.txt";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  const std::string err = readFile(dir + "/err.txt");
  EXPECT_NE(err.find("waves.height: value -1"), std::string::npos) << err;
  EXPECT_NE(err.find("waves.period: value 0"), std::string::npos) << err;
  EXPECT_FALSE(exists(dir + "/out"));
}

TEST(RunnerCli, BadArgumentsExitTwoNamingTheArgument) {
  const std::string dir = tempDir("args");
  // Exit status and stderr of `vessel_sim ARGS`.
  const auto call = [&](const std::string& args) {
    const int rc = std::system(
        (std::string(SVS_VESSEL_SIM) + " " + args + " >/dev/null 2>" + dir + "/err.txt").c_str());
    EXPECT_TRUE(WIFEXITED(rc)) << args;
    return std::make_pair(WEXITSTATUS(rc), readFile(dir + "/err.txt"));
  };
  const std::string scenario = SVS_SOURCE_DIR "/config/default.yaml";
  for (const auto& [args, names] : std::vector<std::pair<std::string, std::string>>{
           {"frob " + scenario, "unknown command 'frob'"},
           {"run", "scenario is required"},
           {"sweep " + scenario + " --values 1,2", "--param is required"},
           {"sweep " + scenario + " --param waves.period --values 1 --range 1:2:3",
            "--values excludes --range"},
           {"hydro " + scenario + " --values 2 --jobs 0", "--jobs: Value 0 not in range 1 to 9999"},
           {"check " + scenario + " --out x", "not expected: x --out"},
           {"check " + scenario + " --set", "--set: 1 required KEY=VALUE missing"},
           {"run " + scenario + " --out ''", "--out: must not be empty"},
           // --set before the scenario takes one value; the key reaches the loader.
           {"check --set no.such_key=1 " + scenario, "no.such_key: unknown key"}}) {
    const auto [rc, err] = call(args);
    EXPECT_EQ(rc, 2) << args << "\n" << err;
    EXPECT_NE(err.find(names), std::string::npos) << args << "\n" << err;
  }
  EXPECT_EQ(call("--help").first, 0);
}

TEST(RunnerCli, AFailedRunKeepsItsRowsAndWritesASummaryWithTheReason) {
  // A failure that is not a tank's: ISITIMFB capped at one iteration cannot converge at the
  // first step (a non-recoverable step error). Exit 1, the time series up to the failure
  // under its real name, and a summary saying why.
  const std::string dir = tempDir("failed");
  const std::string cmd = std::string(SVS_VESSEL_SIM) + " run " SVS_SOURCE_DIR
                          "/config/default.yaml --duration 1 --set coupling.method=isitimfb "
                          "--set coupling.max_iterations=1 --out " + dir + "/out >/dev/null 2>" +
                          dir + "/err.txt";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 1);
  const std::string err = readFile(dir + "/err.txt");
  EXPECT_NE(err.find("ISITIMFB did not converge"), std::string::npos) << err;
  EXPECT_FALSE(exists(dir + "/out/timeseries.csv.tmp"));
  const std::string csv = readFile(dir + "/out/timeseries.csv");
  EXPECT_EQ(csv.rfind("t,sway,heave,roll", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2) << csv;  // header + the t = 0 row
  const Json json = readJson(dir + "/out/summary.json");
  EXPECT_EQ(json.value("status", ""), "failed") << json;
  EXPECT_EQ(json["failure"].value("time_s", -1.0), 0.0) << json;
  EXPECT_EQ(json["failure"].value("message", "").rfind("ISITIMFB did not converge", 0), 0u) << json;
  EXPECT_EQ(json.value("simulated_time_s", -1.0), 0.0) << json;
}

// The number under `key` in a summary.json, depth first in the file's order (so a tank field
// is the first tank's), NaN if absent.
double summaryNumber(const Json& json, const std::string& key) {
  if (json.is_object())
    for (const auto& [k, v] : json.items()) {
      if (k == key && v.is_number()) return v.get<double>();
      const double inner = summaryNumber(v, key);
      if (!std::isnan(inner)) return inner;
    }
  if (json.is_array())
    for (const auto& v : json) {
      const double inner = summaryNumber(v, key);
      if (!std::isnan(inner)) return inner;
    }
  return std::nan("");
}

TEST(RunnerCli, ATankWhoseBemCannotGoOnContinuesOnItsReducedModel) {
  // The default barge at its roll-sloshing peak, H 0.2 m, T 2.4 s: the tank's BEM cannot
  // continue at t = 35.1 s (27.5 s before the outer flow's surface followed the slow sway; a
  // contact point drains down the heeled wall, docs/tank_flow.md).
  // With `fallback: stop` that ends the run (exit 1, the reason in the summary); by default the
  // tank goes on on its reduced model, the switch logged with its time and reason, and the
  // vessel stays physical: before the liquid-load check, the state the BEM left at the switch
  // threw the barge to a sway of 7.6 m and a roll of 1.2 rad.
  const std::string dir = tempDir("fallback");
  const std::string base = std::string(SVS_VESSEL_SIM) + " run " SVS_SOURCE_DIR
                           "/config/default.yaml --duration 50 --set waves.height=0.2 "
                           "--set waves.period=2.4 ";
  const int rc_stop = std::system((base + "--set tanks.0.fallback=stop --out " + dir +
                                   "/stop >/dev/null 2>&1")
                                      .c_str());
  ASSERT_TRUE(WIFEXITED(rc_stop));
  EXPECT_EQ(WEXITSTATUS(rc_stop), 1);
  const Json stop = readJson(dir + "/stop/summary.json");
  EXPECT_EQ(stop.value("status", ""), "failed") << stop;
  const double failed_at = summaryNumber(stop, "simulated_time_s");
  EXPECT_GT(failed_at, 20.0);
  EXPECT_LT(failed_at, 45.0);

  ASSERT_EQ(std::system((base + "--out " + dir + "/reduced >/dev/null 2>&1").c_str()), 0);
  const Json json = readJson(dir + "/reduced/summary.json");
  EXPECT_EQ(json.value("status", ""), "completed") << json;
  EXPECT_GE(summaryNumber(json, "model_switches"), 1.0) << json;
  EXPECT_GT(summaryNumber(json, "reduced_model_time_s"), 0.0) << json;
  const Json& log = json["tanks"][0]["switch_log"];
  ASSERT_FALSE(log.empty()) << json;
  const double switched_at = log[0].value("time_s", -1.0);
  EXPECT_NEAR(switched_at, failed_at, 0.5) << json;
  EXPECT_EQ(log[0].value("to", ""), "reduced") << json;
  EXPECT_EQ(log[0].value("reason", "").rfind("vessel: step at t = ", 0), 0u) << json;
  std::printf("[ MEASURED ] fallback, default barge H 0.2 m T 2.4 s, 50 s: BEM stops at %.2f s; "
              "on the reduced model from %.2f s: sway half range %.3f m, roll %.3f rad\n",
              failed_at, switched_at, summaryNumber(json, "sway_amplitude"),
              summaryNumber(json, "roll_amplitude"));
  // The BEM's own run up to its end: sway 0.15 m, roll 0.33 rad (and at H 0.1 m, 0.22 rad).
  EXPECT_LT(summaryNumber(json, "sway_amplitude"), 0.5);
  EXPECT_LT(summaryNumber(json, "roll_amplitude"), 0.5);
  const std::string csv = readFile(dir + "/reduced/timeseries.csv");
  EXPECT_NE(csv.substr(0, csv.find('\n')).find(",tank.tank1.model"), std::string::npos);
  // The run's stages on two threads (coupling.threads, default one per core) through the
  // recoveries and the switch: the serial run writes the same file to the last digit.
  ASSERT_EQ(
      std::system(
          (base + "--set coupling.threads=1 --out " + dir + "/serial >/dev/null 2>&1").c_str()),
      0);
  EXPECT_TRUE(readFile(dir + "/serial/timeseries.csv") == csv)
      << "coupling.threads 1 and the default differ";
}

TEST(RunnerCli, HydroTableWritesTheCoefficientsAndRefusesBadInput) {
  const std::string dir = tempDir("hydro");
  // Bad periods and a scenario without the outer flow: exit 2, every error, nothing written.
  const std::string bad = std::string(SVS_VESSEL_SIM) + " hydro " SVS_SOURCE_DIR
                          "/config/prescribed_tank.yaml --values 2.0,-1,x --out " + dir +
                          "/bad 2>" + dir + "/err.txt";
  const int rc = std::system(bad.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  const std::string err = readFile(dir + "/err.txt");
  for (const char* msg : {"period: value '-1' is outside the allowed range (0, 10000] s",
                          "period: value 'x'", "outer_flow.enabled: value false"})
    EXPECT_NE(err.find(msg), std::string::npos) << msg << "\n" << err;
  EXPECT_FALSE(exists(dir + "/bad"));
  // The validation box at one period: the CSV row against the library call on the same
  // scenario (hydrodynamicCoefficients), i.e. the plumbing: keys, units, column order.
  const std::string cmd = std::string(SVS_VESSEL_SIM) + " hydro " SVS_SOURCE_DIR
                          "/config/validation_box.yaml --values 2.6 --jobs 1 --out " + dir +
                          "/ok >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string csv = readFile(dir + "/ok/hydro.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header.rfind("period,omega,a22,a23,a24,a32,a33,", 0), 0u) << header;
  std::istringstream row(csv.substr(csv.find('\n') + 1));
  std::vector<double> v;
  for (std::string cell; std::getline(row, cell, ',');) v.push_back(std::stod(cell));
  ASSERT_EQ(v.size(), 26u);
  auto p = YamlParamSource::fromFile(SVS_SOURCE_DIR "/config/validation_box.yaml");
  const ScenarioConfig sc = loadScenarioConfig(p);
  const double omega = 2 * 3.14159265358979323846 / 2.6;
  const HydrodynamicCoefficients c = hydrodynamicCoefficients(
      sc.vessel.sea, HullHydrodynamics(sc.vessel.sea, nullptr).sharedOuterModel(), omega);
  EXPECT_NEAR(v[0], 2.6, 1e-12);
  EXPECT_NEAR(v[1], omega, 1e-9);
  for (int j = 0; j < 3; ++j) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(v[2 + 3 * j + k], c.added_mass(j, k), 1e-8 * c.added_mass(1, 1)) << j << k;
      EXPECT_NEAR(v[11 + 3 * j + k], c.damping(j, k), 1e-8 * c.damping(1, 1)) << j << k;
    }
    EXPECT_NEAR(v[20 + 2 * j], std::abs(c.excitation[j]), 1e-8 * std::abs(c.excitation[1]));
    EXPECT_NEAR(v[21 + 2 * j], std::arg(c.excitation[j]), 1e-8);
  }
  EXPECT_GT(c.added_mass(1, 1), 0.5 * 1025.0 * 2.0);  // a33 of the B/T = 2 box ≈ 0.82 ρBT
}

// Reads the one data row of DIR/hydro.csv.
std::vector<double> hydroRow(const std::string& dir) {
  const std::string csv = readFile(dir + "/hydro.csv");
  std::istringstream row(csv.substr(csv.find('\n') + 1));
  std::vector<double> v;
  for (std::string cell; std::getline(row, cell, ',');) v.push_back(std::stod(cell));
  return v;
}

TEST(RunnerCli, HydroTableInTheExactMemoryMode) {
  const std::string dir = tempDir("hydro_exact");
  const std::string base = std::string(SVS_VESSEL_SIM) + " hydro " SVS_SOURCE_DIR
                           "/config/validation_box.yaml --values 2.5 --jobs 1 "
                           "--set outer_flow.memory_length=4 --set outer_flow.max_panel_length=0.3 "
                           "--set outer_flow.fine_kernel_time=1 "
                           "--set simulation.time_step=0.1 --set output.interval=0.1 ";
  auto run = [&](const std::string& args, const std::string& out) {
    const int rc = std::system((base + args + " --out " + dir + "/" + out + " >/dev/null 2>" +
                                dir + "/" + out + ".err").c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  };
  // Refusals: exact without amplitudes, amplitudes for the linear mode, bad amplitudes.
  EXPECT_EQ(run("--set outer_flow.memory=exact --set outer_flow.irregular_frequency_removal=none",
                "no_amp"),
            2);
  EXPECT_NE(readFile(dir + "/no_amp.err").find("--amplitudes: outer_flow.memory: exact needs"),
            std::string::npos);
  EXPECT_EQ(run("--amplitudes 0.01,0.01,0.01", "mean_amp"), 2);
  EXPECT_NE(readFile(dir + "/mean_amp.err").find("applies to outer_flow.memory: exact only"),
            std::string::npos);
  EXPECT_EQ(run("--set outer_flow.memory=exact --set outer_flow.irregular_frequency_removal=none "
                "--amplitudes 0.01,-1,2",
                "bad_amp"),
            2);
  const std::string bad = readFile(dir + "/bad_amp.err");
  EXPECT_NE(bad.find("--amplitudes: heave value '-1' is outside the allowed range (0, 100] m"),
            std::string::npos) << bad;
  EXPECT_NE(bad.find("--amplitudes: roll value '2' is outside the allowed range (0, 1] rad"),
            std::string::npos) << bad;
  EXPECT_FALSE(exists(dir + "/bad_amp"));
  // A coupled run in the exact mode (with the scenario's extended lid) goes through the same
  // keys (docs/outer_flow.md §8.5).
  const int run_rc = std::system((std::string(SVS_VESSEL_SIM) + " run " SVS_SOURCE_DIR
                                  "/config/validation_box.yaml --duration 0.3 --set "
                                  "outer_flow.memory=exact --out " +
                                  dir + "/coupled >/dev/null 2>&1").c_str());
  EXPECT_EQ(run_rc, 0);
  EXPECT_TRUE(exists(dir + "/coupled/summary.json"));
  // Small amplitudes: the exact table is the mean one within 1 % (a_jj, b_jj), and the
  // excitation (fixed body) is the same; with the scenario's lid.
  ASSERT_EQ(run("", "mean"), 0);
  ASSERT_EQ(run("--set outer_flow.memory=exact --amplitudes 0.01,0.01,0.01", "exact"), 0);
  const std::vector<double> m = hydroRow(dir + "/mean"), e = hydroRow(dir + "/exact");
  ASSERT_EQ(m.size(), 26u);
  ASSERT_EQ(e.size(), 26u);
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(e[2 + 4 * j], m[2 + 4 * j], 0.01 * std::abs(m[2 + 4 * j])) << "a" << j;
    EXPECT_NEAR(e[11 + 4 * j], m[11 + 4 * j], 0.01 * std::abs(m[11 + 4 * j])) << "b" << j;
    EXPECT_NEAR(e[20 + 2 * j], m[20 + 2 * j], 1e-9 * std::abs(m[21])) << "F" << j;
  }
}

TEST(RunnerCli, BodyExactInstantaneousSurfaceReportsItsFallbacks) {
  // outer_flow.instantaneous_surface: body_exact; a heel past deck-edge immersion (45° for this
  // box) cannot carry the wetted surface: those stages use the calm one and are counted.
  const std::string dir = tempDir("body_exact");
  auto fallbacks = [&](const char* roll, const std::string& out) {
    const std::string cmd = std::string(SVS_VESSEL_SIM) + " run " SVS_SOURCE_DIR
                            "/config/validation_box.yaml --duration 0.5 --set "
                            "outer_flow.instantaneous_surface=body_exact --set body.initial.roll=" +
                            roll + " --out " + dir + "/" + out + " >" + dir + "/" + out + ".txt 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << readFile(dir + "/" + out + ".txt");
    const Json json = readJson(dir + "/" + out + "/summary.json");
    return json["outer_flow"].value("body_exact_fallbacks", -1L);
  };
  EXPECT_EQ(fallbacks("0.1", "small"), 0);
  EXPECT_GT(fallbacks("0.9", "deck_edge"), 0);
  EXPECT_NE(readFile(dir + "/deck_edge.txt").find("stages used the calm wetted surface"),
            std::string::npos);
}

TEST(RunnerCli, SameScenarioAndSeedReproduceIdenticalCsv) {
  const std::string dir = tempDir("repro");
  for (const char* run : {"a", "b"}) {
    const std::string cmd = std::string(SVS_VESSEL_SIM) +
                            " run " SVS_SOURCE_DIR
                            "/config/default.yaml --duration 3 --set waves.type=irregular --out " +
                            dir + "/" + run + " >/dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
  }
  const std::string a = readFile(dir + "/a/timeseries.csv"),
                    b = readFile(dir + "/b/timeseries.csv");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b);
  const std::string header = a.substr(0, a.find('\n'));
  EXPECT_EQ(header.rfind("t,sway,heave,roll,wave.probe0.eta,wave.probe1.eta,", 0), 0u) << header;
  for (const char* col :
       {"force.hydrostatic.fz", "force.froude_krylov.fy", "force.radiation_diffraction.mx",
        "force.mooring.fy", "force.tank.tank1.fz", "force.weight.fz", "tank.tank1.eta_wall_neg",
        "tank.tank1.eta_wall_pos", "tank.tank1.probe0.eta", "tank.tank1.volume_error"})
    EXPECT_NE(header.find(col), std::string::npos) << col << " missing in " << header;
  // A different seed gives a different sea.
  const std::string cmd = std::string(SVS_VESSEL_SIM) +
                          " run " SVS_SOURCE_DIR
                          "/config/default.yaml --duration 3 --set waves.type=irregular "
                          "--set waves.seed=2 --out " +
                          dir + "/c >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_TRUE(readFile(dir + "/c/timeseries.csv") != a);
}

TEST(RunnerCli, SweepFitsTheSteadyHarmonicOfEveryColumn) {
  const std::string dir = tempDir("sweep");
  const std::string base =
      std::string(SVS_VESSEL_SIM) +
      " sweep " SVS_SOURCE_DIR
      "/config/prescribed_tank.yaml --param body.prescribed.sway.0.period --duration 12 ";
  ASSERT_EQ(std::system(
                (base + "--values 1.2,1.5 --jobs 2 --out " + dir + "/ok >/dev/null 2>&1").c_str()),
            0);
  const std::string rao = readFile(dir + "/ok/rao.csv");
  std::stringstream ss(rao);
  std::string header, row;
  std::getline(ss, header);
  EXPECT_EQ(header.rfind("body.prescribed.sway.0.period,omega,sway.amp,sway.phase,", 0), 0u)
      << header;
  int rows = 0;
  while (std::getline(ss, row)) {
    // The prescribed sway is −0.01 cos ωt after the ramp: the fit must return 0.01 and phase π.
    std::stringstream rs(row);
    std::string v;
    std::vector<double> x;
    while (std::getline(rs, v, ',')) x.push_back(std::stod(v));
    ASSERT_GE(x.size(), 4u);
    EXPECT_NEAR(x[2], 0.01, 1e-9) << row;
    EXPECT_NEAR(std::abs(x[3]), M_PI, 1e-6) << row;
    ++rows;
  }
  EXPECT_EQ(rows, 2);
  // A bad value stops the sweep before anything runs, naming the case.
  const int rc =
      std::system((base + "--values 1.2,-1 --out " + dir + "/bad 2>" + dir + "/err.txt").c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  EXPECT_NE(readFile(dir + "/err.txt")
                .find("body.prescribed.sway.0.period = -1: body.prescribed.sway[0].period"),
            std::string::npos)
      << readFile(dir + "/err.txt");
  EXPECT_FALSE(exists(dir + "/bad"));
}

TEST(RunnerCli, CheckValidatesAndRefusesAnUnstableMemory) {
  // `check` builds the simulation (no step), so it also runs the outer flow's growth test; an
  // unstable memory length is a configuration error (exit 2) for `check` and `run` alike. A 5 s
  // memory grows cut off (memory_window: none) and decays with the default Bohman window.
  const std::string dir = tempDir("check");
  const std::string base = std::string(SVS_VESSEL_SIM) + " check " SVS_SOURCE_DIR
                           "/config/default.yaml";
  EXPECT_EQ(std::system((base + " >" + dir + "/ok.txt 2>&1").c_str()), 0);
  EXPECT_NE(readFile(dir + "/ok.txt").find(": OK (outer flow: free response decays, ratio 0.2"),
            std::string::npos)
      << readFile(dir + "/ok.txt");
  for (const std::string& command : {std::string("check"), std::string("run")}) {
    const int bad = std::system((std::string(SVS_VESSEL_SIM) + " " + command +
                                 " " SVS_SOURCE_DIR "/config/default.yaml "
                                 "--set outer_flow.memory_length=5 "
                                 "--set outer_flow.memory_window=none" +
                                 (command == "run" ? " --out " + dir + "/run" : "") +
                                 " >/dev/null 2>" + dir + "/bad.txt")
                                    .c_str());
    ASSERT_TRUE(WIFEXITED(bad));
    EXPECT_EQ(WEXITSTATUS(bad), 2) << command;
    EXPECT_NE(readFile(dir + "/bad.txt")
                  .find("outer_flow.memory_length: value 5 s makes the outer flow unstable"),
              std::string::npos)
        << command << readFile(dir + "/bad.txt");
  }
  EXPECT_FALSE(exists(dir + "/run"));  // the refused run wrote nothing
  EXPECT_EQ(std::system((base + " --set outer_flow.memory_length=5 >" + dir + "/short.txt 2>&1").c_str()), 0);
  EXPECT_NE(readFile(dir + "/short.txt").find("outer_flow.memory_window: bohman"), std::string::npos)
      << readFile(dir + "/short.txt");
  const int rc =
      std::system((std::string(SVS_VESSEL_SIM) + " frobnicate x.yaml 2>/dev/null").c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
}

TEST(RunnerCli, IrregularSweepWritesResponseSpectraAndSignificantAmplitudes) {
  // The free-floating default section in irregular beam seas at Hs = 0.02 and 0.04 m.
  const std::string dir = tempDir("sweep_irregular");
  const std::string cmd = std::string(SVS_VESSEL_SIM) +
                          " sweep " SVS_SOURCE_DIR
                          "/config/default.yaml --param waves.hs --values 0.02,0.04 --set "
                          "waves.type=irregular --duration 60 --jobs 2 --out " +
                          dir + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_FALSE(exists(dir + "/rao.csv"));
  const auto split = [](const std::string& line) {
    std::vector<std::string> v;
    std::stringstream ls(line);
    for (std::string x; std::getline(ls, x, ',');) v.push_back(x);
    return v;
  };
  std::stringstream table(readFile(dir + "/response.csv"));
  std::string line;
  std::getline(table, line);
  const std::vector<std::string> header = split(line);
  std::vector<std::string> expected = {"waves.hs", "omega_peak"};
  for (const char* c : {"sway", "heave", "roll", "wave.probe0.eta", "tank.tank1.eta_wall_neg",
                        "tank.tank1.eta_wall_pos"})
    for (const char* q : {".sig_amp", ".tz", ".rms", ".rao"}) expected.push_back(c + std::string(q));
  ASSERT_EQ(header, expected) << line;
  std::vector<std::vector<double>> rows;
  while (std::getline(table, line)) {
    std::vector<double> x;
    for (const auto& v : split(line)) x.push_back(std::stod(v));
    ASSERT_EQ(x.size(), header.size()) << line;
    rows.push_back(x);
  }
  ASSERT_EQ(rows.size(), 2u);
  const auto col = [&header](const std::string& name) {
    std::size_t k = 0;
    while (k < header.size() && header[k] != name) ++k;
    return k;
  };
  const std::size_t eta_amp = col("wave.probe0.eta.sig_amp"), eta_rms = col("wave.probe0.eta.rms");
  for (std::size_t i = 0; i < 2; ++i) {
    const Json summary = readJson(dir + "/case_" + std::to_string(i) + "/summary.json");
    const double record_hs = summaryNumber(summary, "record_hs_m"),
                 band_tz = summaryNumber(summary, "band_tz_s");
    // The time-domain significant height 4σ of the same record, and the spectral one 4√m0
    // (= 2 × the significant amplitude 2√m0): equal in expectation, not sample by sample.
    const double hs_sigma = 4 * rows[i][eta_rms], hs_m0 = 2 * rows[i][eta_amp];
    // spectra.csv integrates (trapezoid rule) to the table's m0.
    std::stringstream sp(readFile(dir + "/case_" + std::to_string(i) + "/spectra.csv"));
    std::getline(sp, line);
    EXPECT_EQ(line,
              "omega,S_sway,S_heave,S_roll,S_wave.probe0.eta,S_tank.tank1.eta_wall_neg,"
              "S_tank.tank1.eta_wall_pos");
    std::vector<double> om, s_eta;
    while (std::getline(sp, line)) {
      const auto v = split(line);
      ASSERT_EQ(v.size(), 7u) << line;
      om.push_back(std::stod(v[0]));
      s_eta.push_back(std::stod(v[4]));
    }
    ASSERT_GE(om.size(), 5u);
    double m0 = 0, m2 = 0;
    for (std::size_t k = 1; k < om.size(); ++k) {
      m0 += 0.5 * (s_eta[k] + s_eta[k - 1]) * (om[k] - om[k - 1]);
      m2 += 0.5 * (om[k] * om[k] * s_eta[k] + om[k - 1] * om[k - 1] * s_eta[k - 1]) *
            (om[k] - om[k - 1]);
    }
    // 60 s at 0.05 s, 9 s ramp: 1021 samples, 8 Hann segments of 2⌊1021/9⌋ = 226.
    EXPECT_NEAR(om[1], 2 * M_PI / (226 * 0.05), 1e-8);
    EXPECT_EQ(om.size(), 114u);
    std::printf("case %zu: Hs record 4 sigma %.8g (summary %.8g), spectral 4 sqrt(m0) %.6g "
                "(%+.2f %%), from spectra.csv %.6g; Tz %.4g s (target band %.4g s); omega_peak "
                "%.4g rad/s\n",
                i, hs_sigma, record_hs, hs_m0, 100 * (hs_m0 / hs_sigma - 1), 4 * std::sqrt(m0),
                rows[i][col("wave.probe0.eta.tz")], band_tz, rows[i][col("omega_peak")]);
    EXPECT_NEAR(hs_sigma / record_hs, 1.0, 1e-6);
    EXPECT_NEAR(hs_m0 / hs_sigma, 1.0, 0.05);
    EXPECT_NEAR(4 * std::sqrt(m0) / hs_m0, 1.0, 1e-6);
    EXPECT_NEAR(rows[i][col("wave.probe0.eta.tz")] / (2 * M_PI * std::sqrt(m0 / m2)), 1.0, 1e-6);
    EXPECT_NEAR(rows[i][col("wave.probe0.eta.tz")] / band_tz, 1.0, 0.05);
    EXPECT_DOUBLE_EQ(rows[i][col("wave.probe0.eta.rao")], 1.0);
    EXPECT_NEAR(rows[i][col("omega_peak")], 2 * M_PI / 1.8, om[1]);  // within a bin of ωp
  }
  // Linear response: doubling Hs doubles every significant amplitude, and the RAO stays.
  EXPECT_NEAR(rows[1][eta_amp] / rows[0][eta_amp], 2.0, 2e-6);
  for (const char* c : {"tank.tank1.eta_wall_neg", "tank.tank1.eta_wall_pos", "roll", "heave"}) {
    const std::string n(c);
    const double ratio = rows[1][col(n + ".sig_amp")] / rows[0][col(n + ".sig_amp")];
    const double rao = rows[1][col(n + ".rao")] / rows[0][col(n + ".rao")];
    std::printf("%s: significant amplitude %.5g -> %.5g (x %.4f), RAO at the peak %.4g -> %.4g\n",
                c, rows[0][col(n + ".sig_amp")], rows[1][col(n + ".sig_amp")], ratio,
                rows[0][col(n + ".rao")], rows[1][col(n + ".rao")]);
    EXPECT_NEAR(ratio, 2.0, 0.1) << c;
    EXPECT_NEAR(rao, 1.0, 0.05) << c;
  }
}

// Issue 5, ballast: every bad key of control.ballast / control.transfer is listed (unknown tank
// names with the valid ones, negative transfer flow, stop before start, ...), and a schedule's
// half-cosine ramps deliver exactly flow × (stop − start) with a bounded flow derivative.
TEST(ScenarioYaml, BallastKeysListEveryError) {
  auto p = YamlParamSource::fromString(R"(
tanks:
  - {name: port, breadth: 0.8, height: 1.0, fill_depth: 0.3}
  - {name: starboard, breadth: 0.8, height: 1.0, fill_depth: 0.3}
control:
  ballast:
    - {tank: portt, flow: 0.01, start: 0, stop: 5, rate: 1}
    - {tank: port, flow: 0.01, start: 5, stop: 2}
    - {tank: starboard, stop: 3}
  transfer:
    - {from: port, to: stbd, flow: -0.01, start: 0, stop: 1}
    - {from: port, to: port, flow: 0.01, start: 0, stop: 1, ramp: 0}
)");
  try {
    loadScenarioConfig(p);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string all = e.what();
    const char* expected[] = {
        "control.ballast.0.tank: value 'portt' is not a tank name; valid names: port | starboard",
        "control.ballast.0.rate: unknown key",
        "control.ballast.1.stop: value 2 is outside the allowed range (5, 1000000] s",
        "control.ballast.2.flow: is required",
        "control.transfer.0.to: value 'stbd' is not a tank name; valid names: port | starboard",
        "control.transfer.0.flow: value -0.01 is outside the allowed range [0, 0.",
        "control.transfer.1.to: value 'port' is the same tank as control.transfer.1.from",
        "control.transfer.1.ramp: value 0 is outside the allowed range (0, 10000] s"};
    for (const char* msg : expected)
      EXPECT_NE(all.find(msg), std::string::npos) << msg << "\n" << all;
    EXPECT_EQ(e.errors().size(), sizeof(expected) / sizeof(expected[0])) << all;
  }

  PumpSchedule s;
  s.flow_m2_s = 0.004;
  s.start_s = 1.0;
  s.stop_s = 2.5;  // shorter than two ramps: the ramps overlap, the volume is still exact
  s.ramp_s = 1.0;
  double v = 0.0, max_rate = 0.0;
  const double dt = 0.0137;
  for (int n = 0; n * dt < 5.0; ++n) {
    v += s.meanOver(n * dt, (n + 1) * dt) * dt;
    max_rate = std::max(max_rate, std::abs(s.at((n + 1) * dt) - s.at(n * dt)) / dt);
  }
  EXPECT_NEAR(v / s.volume(), 1.0, 1e-12);
  EXPECT_LE(max_rate, M_PI * s.flow_m2_s / (2 * s.ramp_s) * (1 + 1e-9));
  EXPECT_DOUBLE_EQ(s.at(0.999), 0.0);
  EXPECT_DOUBLE_EQ(s.at(3.5001), 0.0);
}

TEST(RunnerCli, BallastTransferStopsBeforeTheHeeledTankDriesAtAWall) {
  // Port (0.3 m of 0.8 m breadth) pumped out into starboard at 0.01 m²/s: the vessel heels
  // towards starboard and the port tank's liquid leaves its −y wall long before its
  // calm-equivalent depth reaches the 2 % limit. The pump must stop there (state-aware limit,
  // reported), and the run completes; with the calm-equivalent limit alone the wall dried, the
  // clipped free surface sat on the bottom for 3 s and the BEM failed at t = 22.65 s.
  const std::string dir = tempDir("ballast_dry");
  const std::string cmd =
      std::string(SVS_VESSEL_SIM) + " run " SVS_SOURCE_DIR
      "/config/two_side_tanks.yaml --duration 30 --set waves.height=0.002 --set "
      "body.damping.roll_linear=5000 --set 'control.transfer=[{from: port, to: starboard, "
      "flow: 0.01, start: 0.5, stop: 40, ramp: 0.5}]' --out " +
      dir + "/out >" + dir + "/log.txt 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << readFile(dir + "/log.txt");
  const std::string log = readFile(dir + "/log.txt");
  EXPECT_NE(log.find("tank 'port' is empty (its liquid, at a wall or calm-equivalent, within "
                     "2 % of the side-wall bottom): control.transfer[0]"),
            std::string::npos)
      << log;
  const Json summary = readJson(dir + "/out/summary.json");
  // One stop (two with the limit from the state alone, before it counted the coming step's
  // volume).
  EXPECT_EQ(summaryNumber(summary, "ballast_limit"), 1.0) << summary;
  // A sweep of the same case passes the case's ballast reports on (its progress it drops).
  const std::string sweep =
      std::string(SVS_VESSEL_SIM) + " sweep " SVS_SOURCE_DIR
      "/config/two_side_tanks.yaml --param waves.period --values 1.8 --duration 30 --set "
      "waves.height=0.002 --set body.damping.roll_linear=5000 --set 'control.transfer=[{from: "
      "port, to: starboard, flow: 0.01, start: 0.5, stop: 40, ramp: 0.5}]' --out " +
      dir + "/sweep >" + dir + "/sweep.txt 2>&1";
  ASSERT_EQ(std::system(sweep.c_str()), 0) << readFile(dir + "/sweep.txt");
  const std::string slog = readFile(dir + "/sweep.txt");
  EXPECT_NE(slog.find("  case 1/1: waves.period = 1.8\n    ballast: t = "), std::string::npos)
      << slog;
  EXPECT_NE(slog.find("tank 'port' is empty"), std::string::npos) << slog;
}

// A `vessel_sim run` of config/two_side_tanks.yaml (calm sea, no heeling moment, strong roll
// damping) transferring V = flow × duration from port to starboard: the CSV's pumped volumes
// are ±V and the final mean heel is the static one, φ = −ρ_l V Δy / (ρ ∇ GM_eff), with GM_eff
// = KB + BM − KG − Σ ρ_l l³/12 / (ρ∇) (both tanks' free surfaces) for the wall-sided box, KG
// of the dry body and the liquid after the transfer. Moving liquid towards +y heels to −roll
// (its weight moment about x is −Δm g Δy).
TEST(RunnerCli, BallastTransferPumpsTheVolumeAndGivesTheStaticHeel) {
  const std::string dir = tempDir("ballast");
  const double flow = 0.004, start = 1.0, stop = 5.0, V = flow * (stop - start);
  std::ostringstream transfer;
  transfer << "control.transfer=[{from: port, to: starboard, flow: " << flow
           << ", start: " << start << ", stop: " << stop << ", ramp: 1.0}]";
  const std::vector<std::string> sets = {"waves.type=calm", "control.constant_wrench.mx=0",
                                         "body.damping.roll_linear=5000", transfer.str()};
  std::string cmd = std::string(SVS_VESSEL_SIM) +
                    " run " SVS_SOURCE_DIR "/config/two_side_tanks.yaml --duration 20";
  for (const std::string& s : sets) cmd += " --set '" + s + "'";
  ASSERT_EQ(std::system((cmd + " --out " + dir + "/out >" + dir + "/log.txt 2>&1").c_str()), 0)
      << readFile(dir + "/log.txt");

  // The same scenario, read here for the static prediction.
  auto p = YamlParamSource::fromFile(SVS_SOURCE_DIR "/config/two_side_tanks.yaml");
  for (const std::string& s : sets) p.applyOverride(s);
  const ScenarioConfig c = loadScenarioConfig(p);
  const VesselScenario& v = c.vessel;
  ASSERT_EQ(v.sea.hull.type, HullType::kBox);
  ASSERT_EQ(v.sea.hull.bilge_radius_m, 0.0);
  ASSERT_EQ(v.tanks.size(), 2u);
  const double B = v.sea.hull.breadth_m, T = v.sea.hull.draught_m, rho = v.sea.outer.density_kg_m3;
  const double disp = B * T, kb = -0.5 * T, bm = B * B / (12.0 * T);
  double mass = v.body.rigid.mass_kg_m, mz = mass * v.body.rigid.cog_B.y(), fs = 0.0;
  for (int k = 0; k < 2; ++k) {
    const TankConfig& t = v.tanks[static_cast<std::size_t>(k)];
    const double h = t.fill_depth_m + (k == 0 ? -V : V) / t.breadth_m;  // after the transfer
    const double m = t.liquid_density_kg_m3 * t.breadth_m * h;
    mass += m;
    mz += m * (t.position_B.y() + 0.5 * h);
    fs += t.liquid_density_kg_m3 * std::pow(t.breadth_m, 3) / 12.0;
  }
  ASSERT_NEAR(mass, rho * disp, 1e-6 * mass);  // the scenario floats at its draught
  const double gm_eff = kb + bm - mz / mass - fs / (rho * disp);
  const double dy = v.tanks[1].position_B.x() - v.tanks[0].position_B.x();
  const double heel = -v.tanks[0].liquid_density_kg_m3 * V * dy / (rho * disp * gm_eff);

  std::ifstream csv(dir + "/out/timeseries.csv");
  std::string line, cell;
  std::getline(csv, line);
  std::vector<std::string> header;
  for (std::stringstream hs(line); std::getline(hs, cell, ',');) header.push_back(cell);
  const auto col = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t ct = col("t"), croll = col("roll"), cport = col("tank.port.pumped_volume"),
                    cstb = col("tank.starboard.pumped_volume");
  std::vector<double> row;
  double roll_sum = 0.0;
  int roll_n = 0;
  while (std::getline(csv, line)) {
    row.clear();
    for (std::stringstream rs(line); std::getline(rs, cell, ',');) row.push_back(std::stod(cell));
    ASSERT_EQ(row.size(), header.size());
    if (row[ct] >= 15.0) {  // settled: mean over the last 5 s
      roll_sum += row[croll];
      ++roll_n;
    }
  }
  ASSERT_GT(roll_n, 50);
  const double mean_roll = roll_sum / roll_n;
  std::printf(
      "[ MEASURED ] transfer %.4f m^2/m port -> starboard: pumped %.10g / %.10g m^2/m (rel. "
      "error %.2e); mean heel %.6f deg, static %.6f deg (GM_eff %.5f m), rel. error %.2e\n",
      V, row[cstb], -row[cport], row[cstb] / V - 1, mean_roll * 180 / M_PI, heel * 180 / M_PI,
      gm_eff, mean_roll / heel - 1);
  EXPECT_NEAR(row[cstb] / V, 1.0, 1e-6);
  EXPECT_NEAR(-row[cport] / V, 1.0, 1e-6);
  EXPECT_NEAR(mean_roll / heel, 1.0, 0.02);
  const Json summary = readJson(dir + "/out/summary.json");
  EXPECT_FALSE(std::isnan(summaryNumber(summary, "pumped_volume_m2"))) << summary;
  EXPECT_EQ(summary["tanks"][0]["ballast_limit_events"], Json::array()) << summary;
  EXPECT_EQ(summaryNumber(summary, "stopped_by_limit"), 0.0) << summary;
}

}  // namespace
}  // namespace svs
