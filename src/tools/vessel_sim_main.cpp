// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// vessel_sim: the offline command-line runner (no ROS master needed).
//
//   vessel_sim run SCENARIO.yaml [--duration S] [--out DIR] [--set dotted.key=value]...
//   vessel_sim check SCENARIO.yaml [--set dotted.key=value]...
//   vessel_sim sweep SCENARIO.yaml --param dotted.key (--values a,b,c | --range start:stop:count)
//                    [--jobs N] [--out DIR] [--duration S] [--set dotted.key=value]...
//   vessel_sim hydro SCENARIO.yaml (--values T1,T2,... | --range start:stop:count) [--jobs N]
//                    [--amplitudes Y,Z,R] [--out DIR] [--set dotted.key=value]...
//                    (periods [s] -> DIR/hydro.csv; --amplitudes for outer_flow.memory: exact)
//
// Exit codes: 0 success, 1 runtime failure, 2 bad usage or invalid scenario.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "sloshing_vessel_sim/core/common/config_error.hpp"
#include "sloshing_vessel_sim/core/simulation/scenario_config.hpp"
#include "sloshing_vessel_sim/core/simulation/vessel_simulation.hpp"
#include "sloshing_vessel_sim/tools/hydro_table.hpp"
#include "sloshing_vessel_sim/tools/scenario_run.hpp"
#include "sloshing_vessel_sim/tools/sweep.hpp"
#include "sloshing_vessel_sim/tools/yaml_param_source.hpp"

namespace {

constexpr const char* kUsage =
    "usage:\n"
    "  vessel_sim run SCENARIO.yaml [--duration S] [--out DIR] [--set dotted.key=value]...\n"
    "  vessel_sim check SCENARIO.yaml [--set dotted.key=value]...\n"
    "  vessel_sim sweep SCENARIO.yaml --param dotted.key (--values a,b,c | --range "
    "start:stop:count)\n"
    "                   [--jobs N] [--out DIR] [--duration S] [--set dotted.key=value]...\n"
    "  vessel_sim hydro SCENARIO.yaml (--values T1,T2,... | --range start:stop:count) [--jobs N]\n"
    "                   [--amplitudes Y,Z,R] [--out DIR] [--set dotted.key=value]...\n"
    "                   (wave periods [s]; --amplitudes [m, m, rad] of the forced sway, heave\n"
    "                   and roll, required with outer_flow.memory: exact)\n";

struct Args {
  std::string command, scenario, out_dir = "out";
  std::string param, values, range, amplitudes;
  int jobs = 0;
  std::vector<std::string> overrides;
  bool ok = true;
  std::string error;
};

Args parseArgs(int argc, char** argv) {
  Args a;
  if (argc < 3) {
    a.ok = false;
    a.error = "expected a command and a scenario file";
    return a;
  }
  a.command = argv[1];
  a.scenario = argv[2];
  for (int i = 3; i < argc; ++i) {
    const std::string flag = argv[i];
    const bool has_value = i + 1 < argc;
    if (flag == "--set" && has_value) {
      a.overrides.push_back(argv[++i]);
    } else if (flag == "--duration" && has_value && a.command != "check" &&
               a.command != "hydro") {
      a.overrides.push_back(std::string("simulation.duration=") + argv[++i]);
    } else if (flag == "--out" && has_value && a.command != "check") {
      a.out_dir = argv[++i];
    } else if (flag == "--param" && has_value && a.command == "sweep") {
      a.param = argv[++i];
    } else if (flag == "--values" && has_value && (a.command == "sweep" || a.command == "hydro")) {
      a.values = argv[++i];
    } else if (flag == "--range" && has_value && (a.command == "sweep" || a.command == "hydro")) {
      a.range = argv[++i];
    } else if (flag == "--amplitudes" && has_value && a.command == "hydro") {
      a.amplitudes = argv[++i];
    } else if (flag == "--jobs" && has_value && (a.command == "sweep" || a.command == "hydro")) {
      const std::string v = argv[++i];
      a.jobs = v.find_first_not_of("0123456789") == std::string::npos && !v.empty() && v.size() < 5
                   ? std::stoi(v)
                   : -1;
      if (a.jobs < 1) {
        a.ok = false;
        a.error = "--jobs '" + v + "' must be a whole number in [1, 9999]";
        return a;
      }
    } else {
      a.ok = false;
      a.error = "unexpected or incomplete argument '" + flag + "'";
      return a;
    }
  }
  if (a.command == "sweep" && a.param.empty()) {
    a.ok = false;
    a.error = "sweep needs --param dotted.key";
  }
  if (a.command != "run" && a.command != "check" && a.command != "sweep" && a.command != "hydro") {
    a.ok = false;
    a.error = "unknown command '" + a.command + "'";
  }
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parseArgs(argc, argv);
  if (!args.ok) {
    std::cerr << "vessel_sim: " << args.error << "\n" << kUsage;
    return 2;
  }
  if (args.command == "sweep") {
    svs::SweepRequest req;
    req.scenario_path = args.scenario;
    req.overrides = args.overrides;
    req.param = args.param;
    req.jobs = args.jobs;
    req.out_dir = args.out_dir == "out" ? "out/sweep" : args.out_dir;
    std::string error;
    if (!svs::parseSweepValues(args.values, args.range, &req.values, &error)) {
      std::cerr << "vessel_sim: " << error << "\n" << kUsage;
      return 2;
    }
    try {
      return svs::runSweep(req, std::cout, std::cerr);
    } catch (const std::exception& e) {
      std::cerr << "vessel_sim: sweep failed: " << e.what() << "\n";
      return 1;
    }
  }
  if (args.command == "hydro") {
    svs::HydroTableRequest req;
    req.scenario_path = args.scenario;
    req.overrides = args.overrides;
    req.jobs = args.jobs;
    req.out_dir = args.out_dir == "out" ? "out/hydro" : args.out_dir;
    req.amplitudes = args.amplitudes;
    std::string error;
    if (!svs::parseSweepValues(args.values, args.range, &req.periods, &error)) {
      std::cerr << "vessel_sim: " << error << "\n" << kUsage;
      return 2;
    }
    try {
      return svs::runHydroTable(req, std::cout, std::cerr);
    } catch (const std::exception& e) {
      std::cerr << "vessel_sim: hydro failed: " << e.what() << "\n";
      return 1;
    }
  }
  svs::ScenarioConfig scenario;
  try {
    auto params = svs::YamlParamSource::fromFile(args.scenario);
    for (const auto& o : args.overrides) params.applyOverride(o);
    scenario = svs::loadScenarioConfig(params);
  } catch (const svs::ConfigError& e) {
    std::cerr << args.scenario << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vessel_sim: " << e.what() << "\n";
    return 2;
  }
  for (const auto& w : scenario.waves.warnings("waves")) std::cerr << "warning: " << w << "\n";
  if (args.command == "check") {
    // Also what only the built simulation can tell: the outer flow's growth test
    // (outer_flow.stability_check), the wetted surface and the tank meshes.
    try {
      const svs::VesselSimulation sim(scenario);
      for (const auto& w : sim.warnings()) std::cerr << "warning: " << w << "\n";
      std::cout << args.scenario << ": OK";
      if (sim.outerStability().duration_s > 0)
        std::cout << " (outer flow: free response decays, ratio " << sim.outerStability().ratio
                  << " over " << sim.outerStability().duration_s << " s)";
      if (const svs::HullHydrodynamics* h = sim.hull()) {
        const svs::OuterFlowConfig& of = h->outerModel().config();
        std::cout << "\n  outer_flow.max_panel_length: " << of.max_panel_length_m << " m ("
                  << h->outerModel().panels().size() << " hull panels), max_panel_turn "
                  << of.max_panel_turn_rad << " rad";
        std::cout << "\n  outer_flow.hull_elements: "
                  << (of.hull_elements == svs::HullElements::kQuadraticBspline
                          ? "quadratic_bspline (" + std::to_string(h->outerModel().unknownCount()) +
                                " unknowns)"
                          : std::string("constant"))
                  << ", panel_clustering " << of.panel_clustering;
        std::cout << "\n  outer_flow.memory_length: " << h->outerModel().config().memory_length_s
                  << " s (" << h->outerModel().memorySteps() << " lags, "
                  << h->outerModel().config().memory_length_s /
                         h->upright().froudeTime(h->outerModel().config().gravity_mps2)
                  << " sqrt(B_wp/g))";
        const int lid_panels = h->outerModel().systemSize() - h->outerModel().unknownCount();
        std::cout << "\n  outer_flow.irregular_frequency_removal: "
                  << (lid_panels > 0 ? "extended_lid (" + std::to_string(lid_panels) +
                                           " lid panels; every step up to the allowed " +
                                           svs::formatValue(svs::kMaxOuterTimeStepScale) +
                                           " sqrt(B_wp/g) measured stable at memories of "
                                           "10-200 sqrt(B_wp/g))"
                                     : std::string("none"));
        std::cout << "\n  outer_flow.memory_window: "
                  << (h->outerModel().config().memory_window == svs::MemoryWindow::kBohman
                          ? "bohman (passive: the memory tapered to zero at memory_length)"
                          : "none (cut off at memory_length: short memories can grow)");
        std::cout << "\n  outer_flow.slow_position_period: " << h->slowPosition().period()
                  << " s (the calm surface follows the sway filtered over this period)";
        std::cout << "\n  outer_flow.second_order_loads: "
                  << (h->secondOrderLoadsOn() ? "true (mean drift and sum-frequency loads)"
                                              : "false (linear scattered + radiated loads)");
      }
      std::cout << "\n";
      return 0;
    } catch (const svs::ConfigError& e) {
      std::cerr << args.scenario << ": " << e.what() << "\n";
      return 2;
    } catch (const std::exception& e) {
      std::cerr << "vessel_sim: " << args.scenario << " cannot be built: " << e.what() << "\n";
      return 2;
    }
  }
  try {
    return svs::runScenario(scenario, args.out_dir, std::cout, std::cerr, isatty(2) != 0);
  } catch (const svs::ConfigError& e) {
    std::cerr << args.scenario << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vessel_sim: run failed: " << e.what() << "\n";
    return 1;
  }
}
