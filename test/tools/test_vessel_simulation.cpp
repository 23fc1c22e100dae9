// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// VesselSimulation, the API the ROS node and the runner drive: checkpoints reproduce the run
// exactly, reset returns to the start, bad input changes nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sloshing_vessel_sim/config/yaml_param_source.hpp"
#include "sloshing_vessel_sim/core/simulation/vessel_simulation.hpp"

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

// Largest |a_i − b_i| over the common length.
double largestDifference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
    worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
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
    const double worst = largestDifference(a, b);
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

// A shipped scenario with a coarse hull and a short memory (a short set-up, for tests of the
// coupling rather than the outer flow), then `sets`.
ScenarioConfig coarseShipped(const std::string& name, const std::vector<std::string>& sets) {
  std::vector<std::string> all = {"outer_flow.max_panel_length=0.2", "outer_flow.memory_length=12"};
  all.insert(all.end(), sets.begin(), sets.end());
  return shippedWith(name, all);
}

TEST(VesselSimulation, StagesOnTwoThreadsReproduceTheSerialRunBitForBit) {
  // coupling.threads 2 evaluates each tank and the sea (hull loads, the outer flow's memory sum)
  // of a stage concurrently; each item writes its own results, summed in a fixed order, so the
  // run must equal the serial one to the last bit: two side tanks with a pump transfer under
  // mode decomposition, and the one-tank barge under ISITIMFB with the cross-check.
  struct Case {
    const char* name;
    std::vector<std::string> sets;
    int steps;
  };
  const std::vector<Case> cases = {
      {"two_side_tanks", {"control.transfer.0.start=0.5"}, 60},
      {"default", {"coupling.method=isitimfb", "coupling.cross_check=true"}, 40}};
  for (const Case& c : cases) {
    std::vector<std::vector<double>> runs;
    for (const char* threads : {"1", "2"}) {
      std::vector<std::string> sets = c.sets;
      sets.push_back(std::string("coupling.threads=") + threads);
      VesselSimulation sim(coarseShipped(c.name, sets));
      std::vector<double> r = trajectory(&sim, c.steps);
      for (const auto& l : sim.loads()) r.insert(r.end(), l.second.data(), l.second.data() + 3);
      runs.push_back(r);
    }
    const double worst = largestDifference(runs[0], runs[1]);
    EXPECT_TRUE(runs[0] == runs[1]) << c.name << ": two threads differ by up to " << worst;
    std::printf("[ MEASURED ] %s, %d steps: 1 vs 2 stage threads differ by %g (%zu values)\n",
                c.name, c.steps, worst, runs[0].size());
  }
}

TEST(VesselSimulation, OutputRowsDoNotChangeTheRun) {
  // An output row asks for the loads at the current state (one stage, with the tanks' wall
  // pressures) and the tank diagnostics; the next step's first stage is at the same state and
  // takes the tanks' solutions from it. None of that may move the run: the same steps with a
  // row after every step and with none must agree to the last bit (porous walls, whose
  // leakage lags one stage, in both cases; a pump transfer; ISITIMFB's guess).
  struct Case {
    const char* name;
    std::vector<std::string> sets;
  };
  const std::vector<Case> cases = {{"two_side_tanks", {"control.transfer.0.start=0.5"}},
                                   {"default", {"coupling.method=isitimfb", "waves.height=0.1"}}};
  for (const Case& c : cases) {
    VesselSimulation quiet(coarseShipped(c.name, c.sets));
    VesselSimulation rows(coarseShipped(c.name, c.sets));
    std::vector<double> a, b;
    for (int i = 0; i < 40; ++i) {
      a = trajectory(&quiet, 1);
      b = trajectory(&rows, 1);
      rows.loads();
      for (int k = 0; k < rows.numTanks(); ++k) rows.tankDiagnosticsAfterLoads(k);
      if (a != b) break;
    }
    const double worst = largestDifference(a, b);
    EXPECT_TRUE(a == b) << c.name << ": a row after every step moves the run by " << worst
                        << " by t = " << rows.time() << " s";
    std::printf("[ MEASURED ] %s, 40 steps: with and without output rows differ by %g\n", c.name,
                worst);
  }
}

TEST(VesselSimulation, AnUnstableOuterFlowMemoryIsRefusedAtConstruction) {
  // The default barge: 5 s of memory cut off (memory_window: none) grows on its own
  // (docs/outer_flow.md §10; the guard's growth test is checked against the recurrence's
  // spectrum in test_outer_flow); with the default Bohman window it decays (§4.1).
  const VesselSimulation ok(shipped("default"));
  std::printf("[ MEASURED ] default scenario: outer-flow free response ratio %.3f over %.0f s "
              "(%.2f s at set-up)\n",
              ok.outerStability().ratio, ok.outerStability().duration_s,
              ok.outerStability().seconds);
  EXPECT_LT(ok.outerStability().ratio, 1.0);
  const VesselSimulation windowed(shippedWith("default", {"outer_flow.memory_length=5"}));
  std::printf("[ MEASURED ] memory_length 5 with the Bohman window: ratio %.3f over %.0f s\n",
              windowed.outerStability().ratio, windowed.outerStability().duration_s);
  EXPECT_LT(windowed.outerStability().ratio, 1.0);
  try {
    VesselSimulation bad(shippedWith(
        "default", {"outer_flow.memory_length=5", "outer_flow.memory_window=none"}));
    ADD_FAILURE() << "a 5 s memory was accepted";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    std::printf("[ MEASURED ] memory_length 5: %s\n", what.c_str());
    EXPECT_NE(what.find("outer_flow.memory_length: value 5 s makes the outer flow unstable"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("outer_flow.stability_check: false"), std::string::npos) << what;
    // The message gives the numerics in hull units: 0.05 √(9.80665/3) = 0.090,
    // 5 / √(3/9.80665) = 9.04, and names the window.
    EXPECT_NE(what.find("the time step is 0.09 sqrt(B_wp/g) and a memory of 9.04 sqrt(B_wp/g). "
                        "Cut off without a window"),
              std::string::npos)
        << what;
  }
  // A step beyond 0.3 sqrt(B_wp/g) (0.166 s for the barge) is refused by the schema, naming the
  // limit: with the lid, the 46 m section grew at 0.4 with long memories and the boxes from 0.6
  // (docs/stability_matrix.md). Before it, 0.35 s (0.63 sqrt(B_wp/g)) reached the growth test.
  try {
    shippedWith("default", {"simulation.time_step=0.35", "output.interval=0.35"});
    ADD_FAILURE() << "a 0.35 s step with the outer flow was accepted";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    std::printf("[ MEASURED ] time_step 0.35: %s\n", what.c_str());
    EXPECT_NE(what.find("simulation.time_step: value 0.35 is outside the allowed range (0, "
                        "0.1659"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("at most 0.3 sqrt(B_wp/g) for this hull"), std::string::npos) << what;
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
  EXPECT_THROW(sim.commandPump(3, 0.01), std::out_of_range);
  VesselSimulation other(shipped("default"));
  EXPECT_THROW(sim.restore(*other.checkpoint()), std::invalid_argument);
  // A valid change is taken: a heeling moment heels the barge the right way.
  sim.setControlWrench(Eigen::Vector3d(0.0, 0.0, 200.0));
  for (int i = 0; i < 40; ++i) sim.step();
  EXPECT_GT(sim.pose()[2], 0.0);
}

// The body-axes wrench is turned by the roll and added to the earth-axes one: at α = 0.2 rad,
// F_E = R_EB(α) F_B with R_EB = [cos α, −sin α; sin α, cos α] (docs/notation.md: positive roll
// turns +y towards +z), the moment unchanged; reset() zeroes it.
TEST(VesselSimulation, AHullTooCoarseForTheLidNamesTheKeyToChange) {
  // Hull panels of 0.3 m on the default 3 m barge leave the extended lid's interior points too
  // close to the hull. The error names what the scenario can change (not the model's internal
  // lid fields) and the two ways out, each of which then builds.
  try {
    VesselSimulation sim(shippedWith("default", {"outer_flow.max_panel_length=0.3"}));
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.errors().size(), 1u) << e.what();
    const std::string& m = e.errors()[0];
    EXPECT_EQ(m.rfind("outer_flow.max_panel_length: ", 0), 0u) << m;
    EXPECT_NE(m.find("interior points are closer than"), std::string::npos) << m;
    EXPECT_NE(m.find("outer_flow.irregular_frequency_removal: none"), std::string::npos) << m;
    std::printf("[ MEASURED ] %s\n", m.c_str());
  }
  EXPECT_NO_THROW(VesselSimulation(shippedWith(
      "default", {"outer_flow.max_panel_length=0.3", "outer_flow.irregular_frequency_removal=none",
                  "outer_flow.memory_length=12"})));
  EXPECT_NO_THROW(VesselSimulation(
      shippedWith("default", {"outer_flow.max_panel_length=0.2", "outer_flow.memory_length=12"})));
}

TEST(VesselSimulation, BodyAxesControlWrenchTurnsWithTheRoll) {
  ScenarioConfig sc = shipped("default");
  sc.vessel.body.initial = Eigen::Vector3d(0.0, 0.0, 0.2);
  VesselSimulation sim(sc);
  sim.setControlWrench(Eigen::Vector3d(1.0, 2.0, 3.0));
  sim.setBodyControlWrench(Eigen::Vector3d(30.0, 100.0, 5.0));
  EXPECT_THROW(sim.setBodyControlWrench(Eigen::Vector3d(0.0, NAN, 0.0)), std::invalid_argument);
  const double a = sim.pose()[2], c = std::cos(a), s = std::sin(a);
  ASSERT_NEAR(a, 0.2, 1e-15);
  Eigen::Vector3d control = Eigen::Vector3d::Constant(NAN);
  for (const auto& [name, f] : sim.loads())
    if (name == "control") control = f;
  EXPECT_NEAR(control[0], 1.0 + c * 30.0 - s * 100.0, 1e-12);
  EXPECT_NEAR(control[1], 2.0 + s * 30.0 + c * 100.0, 1e-12);
  EXPECT_NEAR(control[2], 3.0 + 5.0, 1e-12);
  sim.reset();
  EXPECT_EQ(sim.bodyControlWrench(), Eigen::Vector3d::Zero());
}

// Ballast schedules run inside VesselSimulation::step() (BallastControl), with no runner: the
// shipped two_side_tanks.yaml transfer (0.001 m²/s from port to starboard over [10, 15.367] s,
// 1 s ramps) moves exactly flow·(stop − start) = 5.367e-3 m²/m, the step-mean flows adding up
// to the schedule's integral.
TEST(VesselSimulation, BallastSchedulesRunInsideStep) {
  const ScenarioConfig sc = shipped("two_side_tanks");
  ASSERT_EQ(sc.vessel.transfers.size(), 1u);
  const PumpSchedule& s = sc.vessel.transfers[0].schedule;
  const double V = s.flow_m2_s * (s.stop_s - s.start_s);
  ASSERT_NEAR(V, 5.367e-3, 1e-15);
  VesselSimulation sim(sc);
  EXPECT_EQ(sim.appliedPumpFlow(0), 0.0);  // before the first step
  EXPECT_THROW(sim.appliedPumpFlow(2), std::out_of_range);
  double peak = 0.0;
  while (sim.time() < s.end() + 2 * sc.time_step_s) {
    sim.step();
    EXPECT_EQ(sim.appliedPumpFlow(0), -sim.appliedPumpFlow(1));  // the same flow at both ends
    peak = std::max(peak, sim.appliedPumpFlow(1));
  }
  std::printf("[ MEASURED ] two_side_tanks transfer through step() alone: pumped %.15g / %.15g "
              "m^2/m of %.15g (rel. errors %.2e, %.2e), peak flow %.6g m^2/s\n",
              sim.tank(1).pumpedVolume(), -sim.tank(0).pumpedVolume(), V,
              sim.tank(1).pumpedVolume() / V - 1, -sim.tank(0).pumpedVolume() / V - 1, peak);
  EXPECT_NEAR(sim.tank(1).pumpedVolume() / V, 1.0, 1e-12);
  EXPECT_NEAR(-sim.tank(0).pumpedVolume() / V, 1.0, 1e-12);
  EXPECT_NEAR(sim.ballast().pumps()[0].delivered_m2 / V, 1.0, 1e-12);
  EXPECT_EQ(sim.ballast().pumps()[0].label, "control.transfer[0] ('port' -> 'starboard')");
  EXPECT_NEAR(peak, s.flow_m2_s, 1e-12 * s.flow_m2_s);
  EXPECT_EQ(sim.appliedPumpFlow(1), 0.0);  // after the ramp-down
  EXPECT_TRUE(sim.ballastEvents().empty());
  EXPECT_EQ(sim.ballast().numScheduled(), 1);
}

ScenarioConfig transferCase() {
  return shippedWith("two_side_tanks",
                     {"waves.type=calm", "control.constant_wrench.mx=0",
                      "control.transfer=[{from: port, to: starboard, flow: 0.001, start: 0.5, "
                      "stop: 5.5, ramp: 0.5}]"});
}

// A held command on either end of a transfer suspends the transfer at BOTH ends (the other
// tank's pumped volume stops changing) and releasePump() resumes it; the transfer then
// delivers its volume less what the suspension withheld.
TEST(VesselSimulation, AHeldPumpCommandSuspendsATransferAtBothEnds) {
  const ScenarioConfig sc = transferCase();
  const double dt = sc.time_step_s, flow = 0.001, q = 0.0005;
  VesselSimulation sim(sc);
  for (int i = 0; i < 30; ++i) sim.step();  // t = 1.5 s: at full flow since 1.0 s
  EXPECT_NEAR(sim.appliedPumpFlow(1), flow, 1e-12 * flow);
  EXPECT_THROW(sim.commandPump(2, q), std::out_of_range);
  EXPECT_THROW(sim.commandPump(0, NAN), std::invalid_argument);
  EXPECT_THROW(sim.commandPump(0, 2e3), std::invalid_argument);
  EXPECT_THROW(sim.releasePump(-1), std::out_of_range);
  EXPECT_FALSE(sim.ballast().commandHeld(0));

  // 1. Port's own pump (the transfer's `from` end) fills from the sea.
  sim.commandPump(0, q);
  double port = sim.tank(0).pumpedVolume();
  const double stb = sim.tank(1).pumpedVolume();
  for (int i = 0; i < 10; ++i) {
    sim.step();
    EXPECT_EQ(sim.tank(1).pumpedVolume(), stb) << "step " << i;  // the transfer stopped
    EXPECT_EQ(sim.appliedPumpFlow(1), 0.0);
    EXPECT_EQ(sim.appliedPumpFlow(0), q);
  }
  EXPECT_NEAR(sim.tank(0).pumpedVolume(), port + 10 * q * dt, 1e-15);
  EXPECT_TRUE(sim.ballast().pumps()[0].suspended);
  EXPECT_TRUE(sim.ballastEvents().empty());

  // 2. Released: the transfer runs again at both ends.
  sim.releasePump(0);
  for (int i = 0; i < 10; ++i) sim.step();
  EXPECT_NEAR(sim.appliedPumpFlow(0), -flow, 1e-12 * flow);
  EXPECT_NEAR(sim.appliedPumpFlow(1), flow, 1e-12 * flow);
  EXPECT_NEAR(sim.tank(1).pumpedVolume(), stb + 10 * flow * dt, 1e-15);
  EXPECT_FALSE(sim.ballast().pumps()[0].suspended);

  // 3. A command of 0 held on starboard (the `to` end) stops the transfer at port too.
  sim.commandPump(1, 0.0);
  port = sim.tank(0).pumpedVolume();
  for (int i = 0; i < 10; ++i) {
    sim.step();
    EXPECT_EQ(sim.tank(0).pumpedVolume(), port) << "step " << i;
    EXPECT_EQ(sim.appliedPumpFlow(0), 0.0);
  }
  sim.releasePump(1);
  while (sim.time() < 7.0) sim.step();
  const BallastPumpState& p = sim.ballast().pumps()[0];
  const double V = flow * 5.0 - flow * 20 * dt;  // 20 steps of full flow withheld
  std::printf("[ MEASURED ] transfer suspended for %.3f s by commands: delivered %.15g of "
              "%.15g m^2/m expected (rel. error %.2e)\n",
              p.suspended_s, sim.tank(1).pumpedVolume(), V, sim.tank(1).pumpedVolume() / V - 1);
  EXPECT_NEAR(p.suspended_s, 20 * dt, 1e-12);
  EXPECT_NEAR(sim.tank(1).pumpedVolume() / V, 1.0, 1e-12);
  EXPECT_NEAR(p.delivered_m2 / V, 1.0, 1e-12);
  EXPECT_NEAR(-sim.tank(0).pumpedVolume(), V - 10 * q * dt, 1e-12 * V);
  EXPECT_EQ(p.stops, 0);
}

// A command that fills a tank into its overfill limit is refused there (applied 0) with an
// event naming the command; pumping out again is accepted and reported as a resumption.
TEST(VesselSimulation, APumpCommandIntoATankLimitIsRefusedWithAnEvent) {
  VesselSimulation sim(shippedWith("prescribed_tank", {"tanks.0.fill_depth=0.9"}));
  const double q = 0.05;  // 0.029 m/s of depth in the 1.73 m tank: full within ~3 s
  sim.commandPump(0, q);
  int n = 0;
  while (sim.ballastEvents().empty() && n < 200) {
    sim.step();
    ++n;
    if (sim.ballastEvents().empty()) {
      EXPECT_EQ(sim.appliedPumpFlow(0), q) << "step " << n;
    }
  }
  ASSERT_EQ(sim.ballastEvents().size(), 1u);
  const BallastLimitEvent e = sim.ballastEvents()[0];
  std::printf("[ MEASURED ] command %.3g m^2/s refused at t = %.2f s after %.6g m^2/m pumped\n",
              q, e.time_s, sim.tank(0).pumpedVolume());
  EXPECT_EQ(e.tank, 0);
  EXPECT_EQ(e.limit, "full");
  EXPECT_EQ(e.pump, "command (tank 'tank1')");
  EXPECT_FALSE(e.resumed);
  EXPECT_NEAR(e.time_s, (n - 1) * sim.scenario().time_step_s, 1e-12);
  EXPECT_NEAR(e.delivered_m2, (n - 1) * q * sim.scenario().time_step_s, 1e-12);
  EXPECT_EQ(sim.appliedPumpFlow(0), 0.0);
  EXPECT_GE(sim.tank(0).events().ballast_limit, 1);
  const double v = sim.tank(0).pumpedVolume();
  for (int i = 0; i < 5; ++i) sim.step();  // held at the limit: refused, no new event
  EXPECT_EQ(sim.tank(0).pumpedVolume(), v);
  EXPECT_EQ(sim.ballastEvents().size(), 1u);
  EXPECT_EQ(sim.ballast().pumps()[static_cast<std::size_t>(sim.ballast().numScheduled())].stops,
            1);
  sim.commandPump(0, -q);  // pumping out is allowed
  sim.step();
  EXPECT_EQ(sim.appliedPumpFlow(0), -q);
  ASSERT_EQ(sim.ballastEvents().size(), 2u);
  EXPECT_TRUE(sim.ballastEvents()[1].resumed);
  EXPECT_EQ(sim.ballastEvents()[1].limit, "full");
  sim.reset();
  EXPECT_TRUE(sim.ballastEvents().empty());
  EXPECT_FALSE(sim.ballast().commandHeld(0));
  EXPECT_EQ(sim.appliedPumpFlow(0), 0.0);
}

// The whole command range, filling and emptying at its ends, in the free-floating default
// scenario: the flow is refused before the step that would carry the liquid past a limit
// (the step's volume counts), so the tank never overfills or runs dry and no step fails.
// Before, a command of 10 m^2/s (inside the old fixed range of ±1000) pumped 1.0 m^2/m into
// 0.69 m^2/m of free space and the free surface diverged; ±1000 failed the first step.
TEST(VesselSimulation, PumpCommandsAtTheEndsOfTheRangeNeverFailAStepOrPassALimit) {
  const double range = 0.541;  // 0.1 l sqrt(g H) = 0.5418 m^2/s, rounded down to 3 digits
  for (const double sign : {1.0, -1.0}) {
    VesselSimulation sim(shipped("default"));
    EXPECT_NEAR(sim.maxPumpFlow(0), range, 1e-12);
    try {
      sim.commandPump(0, sign * 1.01 * range);
      FAIL() << "expected invalid_argument";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("outside the allowed range [-0.541, 0.541]"),
                std::string::npos)
          << e.what();
    }
    sim.commandPump(0, sign * range);
    const TankConfig& c = sim.tankConfig(0);
    double top = 0, bottom = c.height_m;
    for (int i = 0; i < 80; ++i) {
      ASSERT_NO_THROW(sim.step()) << "step " << i;
      const TankState& st = sim.tankState(0);
      top = std::max({top, st.markers(1, 0), st.markers(1, st.markers.cols() - 1)});
      bottom = std::min({bottom, st.markers(1, 0), st.markers(1, st.markers.cols() - 1)});
    }
    const double depth = c.fill_depth_m + sim.tank(0).pumpedVolume() / c.breadth_m;
    std::printf("[ MEASURED ] command %+.4g m^2/s for 4 s: refused at t = %.2f s, calm depth "
                "%.4f m, contacts within [%.4f, %.4f] m of the 1 m wall\n",
                sign * range, sim.ballastEvents().empty() ? -1.0 : sim.ballastEvents()[0].time_s,
                depth, bottom, top);
    ASSERT_EQ(sim.ballastEvents().size(), 1u);
    EXPECT_EQ(sim.ballastEvents()[0].limit, sign > 0 ? "full" : "empty");
    EXPECT_EQ(sim.tank(0).events().recoveries, 0);
    EXPECT_LT(top, 0.98 * c.height_m);
    EXPECT_GT(bottom, 0.02 * c.height_m);
    // Stopped within one step's volume of the limit the depth is compared against.
    const double step_rise = range * sim.scenario().time_step_s / c.breadth_m;
    if (sign > 0) {
      EXPECT_GT(depth, 0.98 * c.height_m - 2 * step_rise - 0.05);
    }
  }
}

// Checkpoint / restore / reset with pumps active: a schedule, a held command suspending it at
// the checkpoint, its release and a limit stop after it: the restored run repeats the
// uninterrupted one exactly (states, pumped volumes, flows, events), reset() the first run.
TEST(VesselSimulation, CheckpointRestoreReproduceARunWithPumpsExactly) {
  VesselSimulation sim(shippedWith(
      "prescribed_tank", {"tanks.0.fill_depth=0.9",
                          "control.ballast=[{tank: tank1, flow: 0.05, start: 0.5, stop: 30}]"}));
  const auto run = [&sim](bool release, int n) {
    if (release) sim.releasePump(0);
    std::vector<double> out = trajectory(&sim, n);
    out.push_back(sim.tank(0).pumpedVolume());
    out.push_back(sim.appliedPumpFlow(0));
    out.push_back(sim.ballast().pumps()[0].delivered_m2);
    out.push_back(sim.ballast().pumps()[0].suspended_s);
    out.push_back(sim.tank(0).events().ballast_limit);
    for (const BallastLimitEvent& e : sim.ballastEvents()) {
      out.push_back(e.time_s);
      out.push_back(e.pump_index);
      out.push_back(e.resumed);
      out.push_back(e.delivered_m2);
    }
    out.push_back(static_cast<double>(sim.ballastEvents().size()));
    return out;
  };
  const std::vector<double> first = run(false, 20);  // t = 1 s: the ballast pump runs
  sim.commandPump(0, -0.02);
  for (int i = 0; i < 10; ++i) sim.step();
  const auto cp = sim.checkpoint();  // the command held, the schedule suspended
  const std::vector<double> a = run(true, 80);
  ASSERT_FALSE(sim.ballastEvents().empty()) << "the scenario must reach the full limit";
  EXPECT_EQ(sim.ballastEvents()[0].pump, "control.ballast[0] (tank 'tank1')");
  EXPECT_EQ(sim.ballastEvents()[0].limit, "full");
  sim.restore(*cp);
  EXPECT_TRUE(sim.ballast().commandHeld(0));
  EXPECT_EQ(sim.ballast().commandFlow(0), -0.02);
  EXPECT_TRUE(sim.ballastEvents().empty());
  const std::vector<double> b = run(true, 80);
  EXPECT_TRUE(a == b) << "the restored run differs";
  std::printf("[ MEASURED ] pumps through a checkpoint: %zu ballast events, pumped %.10g m^2/m; "
              "restored run identical: %s\n",
              sim.ballastEvents().size(), sim.tank(0).pumpedVolume(), a == b ? "yes" : "no");
  sim.reset();
  EXPECT_FALSE(sim.ballast().commandHeld(0));
  EXPECT_TRUE(sim.ballastEvents().empty());
  EXPECT_TRUE(run(false, 20) == first) << "the reset run differs";
}

}  // namespace
}  // namespace svs
