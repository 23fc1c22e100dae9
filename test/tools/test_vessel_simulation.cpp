// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// VesselSimulation, the API the ROS node and the runner drive: checkpoints reproduce the run
// exactly, reset returns to the start, bad input changes nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sloshing_vessel_sim/core/simulation/vessel_simulation.hpp"
#include "sloshing_vessel_sim/tools/yaml_param_source.hpp"

namespace svs {
namespace {

ScenarioConfig shipped(const std::string& name) {
  auto p = YamlParamSource::fromFile(std::string(SVS_SOURCE_DIR "/config/") + name + ".yaml");
  return loadScenarioConfig(p);
}

// Pose and every tank's markers and Φ after n steps, flattened.
std::vector<double> trajectory(VesselSimulation* sim, int n) {
  std::vector<double> out;
  for (int i = 0; i < n; ++i) {
    sim->step();
    const Eigen::Vector3d q = sim->pose();
    out.insert(out.end(), q.data(), q.data() + 3);
  }
  for (int k = 0; k < sim->numTanks(); ++k) {
    const TankState& s = sim->tankState(k);
    out.insert(out.end(), s.markers.data(), s.markers.data() + s.markers.size());
    out.insert(out.end(), s.phi.data(), s.phi.data() + s.phi.size());
  }
  return out;
}

TEST(VesselSimulation, CheckpointRestoreAndResetReproduceTheRunExactly) {
  for (const char* name : {"default", "prescribed_tank"}) {
    VesselSimulation sim(shipped(name));
    const std::vector<double> first = trajectory(&sim, 30);  // into the wave ramp
    const auto cp = sim.checkpoint();
    const double t_cp = sim.time();
    const std::vector<double> a = trajectory(&sim, 30);
    sim.restore(*cp);
    EXPECT_DOUBLE_EQ(sim.time(), t_cp);
    const std::vector<double> b = trajectory(&sim, 30);
    double worst = 0.0;
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
      worst = std::max(worst, std::abs(a[i] - b[i]));
    EXPECT_TRUE(a == b) << name << ": restored run differs by up to " << worst;
    sim.reset();
    EXPECT_DOUBLE_EQ(sim.time(), 0.0);
    EXPECT_TRUE(trajectory(&sim, 30) == first) << name << ": reset run differs";
    std::printf("[ MEASURED ] %s: checkpoint at t = %.2f s; 30 steps after restore differ from "
                "the uninterrupted run by at most %g (%zu values compared)\n",
                name, t_cp, worst, a.size());
  }
}

ScenarioConfig shippedWith(const std::string& name, const std::vector<std::string>& sets) {
  auto p = YamlParamSource::fromFile(std::string(SVS_SOURCE_DIR "/config/") + name + ".yaml");
  for (const std::string& s : sets) p.applyOverride(s);
  return loadScenarioConfig(p);
}

TEST(VesselSimulation, AnUnstableOuterFlowMemoryIsRefusedAtConstruction) {
  // The default barge: 10 s of memory is stable, 5 s grows on its own (docs/outer_flow.md §10;
  // the guard's growth test is checked against the recurrence's spectrum in test_outer_flow).
  const VesselSimulation ok(shipped("default"));
  std::printf("[ MEASURED ] default scenario: outer-flow free response ratio %.3f over %.0f s "
              "(%.2f s at set-up)\n",
              ok.outerStability().ratio, ok.outerStability().duration_s,
              ok.outerStability().seconds);
  EXPECT_LT(ok.outerStability().ratio, 1.0);
  EXPECT_DOUBLE_EQ(ok.outerStability().duration_s, 200.0);
  try {
    VesselSimulation bad(shippedWith("default", {"outer_flow.memory_length=5"}));
    ADD_FAILURE() << "a 5 s memory was accepted";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    std::printf("[ MEASURED ] memory_length 5: %s\n", what.c_str());
    EXPECT_NE(what.find("outer_flow.memory_length: value 5 s makes the outer flow unstable"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("outer_flow.stability_check: false"), std::string::npos) << what;
  }
  // Switched off, the same scenario is built (and its memory is then the user's choice).
  const VesselSimulation unchecked(
      shippedWith("default", {"outer_flow.memory_length=5", "outer_flow.stability_check=false"}));
  EXPECT_DOUBLE_EQ(unchecked.outerStability().duration_s, 0.0);
}

TEST(VesselSimulation, BadInputIsRefusedAndChangesNothing) {
  VesselSimulation sim(shipped("default"));
  for (int i = 0; i < 5; ++i) sim.step();
  SeaStateConfig bad = sim.waves().activeConfig();
  bad.height_m = -1.0;
  EXPECT_THROW(sim.setSeaState(bad), ConfigError);
  EXPECT_EQ(sim.waves().layerCount(), 1u);
  EXPECT_DOUBLE_EQ(sim.waves().activeConfig().height_m, 0.04);
  try {
    sim.setControlWrench(Eigen::Vector3d(0.0, 0.0, 2e12));
    FAIL() << "expected invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mx: value 2000000000000 is outside the allowed range"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(sim.controlWrench(), Eigen::Vector3d::Zero());
  EXPECT_THROW(sim.setBallastFlow(3, 0.01), std::out_of_range);
  VesselSimulation other(shipped("default"));
  EXPECT_THROW(sim.restore(*other.checkpoint()), std::invalid_argument);
  // A valid change is taken: a heeling moment heels the barge the right way.
  sim.setControlWrench(Eigen::Vector3d(0.0, 0.0, 200.0));
  for (int i = 0; i < 40; ++i) sim.step();
  EXPECT_GT(sim.pose()[2], 0.0);
}

}  // namespace
}  // namespace svs
