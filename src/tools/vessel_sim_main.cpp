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

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "sloshing_vessel_sim/config/yaml_param_source.hpp"
#include "sloshing_vessel_sim/core/common/config_error.hpp"
#include "sloshing_vessel_sim/core/simulation/scenario_config.hpp"
#include "sloshing_vessel_sim/core/simulation/vessel_simulation.hpp"
#include "sloshing_vessel_sim/tools/hydro_table.hpp"
#include "sloshing_vessel_sim/tools/scenario_run.hpp"
#include "sloshing_vessel_sim/tools/sweep.hpp"

namespace {

// The scenario's values after `--set` (and `--duration`, a shorthand for
// --set simulation.duration=S, applied last).
struct Common {
  std::string scenario;
  std::vector<std::string> overrides;
  std::string duration;
  std::string out_dir;
  std::vector<std::string> withDuration() const {
    std::vector<std::string> o = overrides;
    if (!duration.empty()) o.push_back("simulation.duration=" + duration);
    return o;
  }
};

// `--out DIR` of run, sweep and hydro, defaulting to `dir`.
void addOutputDirectory(CLI::App* c, Common* a, const std::string& dir) {
  a->out_dir = dir;
  c->add_option("--out", a->out_dir, "output directory")
      ->type_name("DIR")
      ->capture_default_str()
      ->check(CLI::Validator(
          [](const std::string& v) { return v.empty() ? std::string("must not be empty") : ""; },
          ""));
}

void addScenario(CLI::App* c, Common* a) {
  c->add_option("scenario", a->scenario, "scenario YAML file")->required();
  c->add_option("--set", a->overrides, "override a scenario key: dotted.key=value (repeatable)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
}

// `vessel_sim check`: the scenario as built, with what the loader chose for the outer flow.
void printCheck(const svs::VesselSimulation& sim, const std::string& path, std::ostream& out) {
  out << path << ": OK";
  if (sim.outerStability().duration_s > 0)
    out << " (outer flow: free response decays, ratio " << sim.outerStability().ratio << " over "
        << sim.outerStability().duration_s << " s)";
  if (const svs::HullHydrodynamics* h = sim.hydrodynamics()) {
    const svs::OuterFlowModel& model = h->outerModel();
    const svs::OuterFlowConfig& of = model.config();
    out << "\n  outer_flow.max_panel_length: " << of.max_panel_length_m << " m ("
        << model.panels().size() << " hull panels), max_panel_turn " << of.max_panel_turn_rad
        << " rad";
    out << "\n  outer_flow.hull_elements: "
        << (of.hull_elements == svs::HullElements::kQuadraticBspline
                ? "quadratic_bspline (" + std::to_string(model.unknownCount()) + " unknowns)"
                : std::string("constant"))
        << ", panel_clustering " << of.panel_clustering;
    out << "\n  outer_flow.memory_length: " << of.memory_length_s << " s (" << model.memorySteps()
        << " lags, " << of.memory_length_s / h->upright().froudeTime(of.gravity_m_s2)
        << " sqrt(B_wp/g))";
    const int lid_panels = model.systemSize() - model.unknownCount();
    out << "\n  outer_flow.irregular_frequency_removal: "
        << (lid_panels > 0 ? "extended_lid (" + std::to_string(lid_panels) +
                                 " lid panels; every step up to the allowed " +
                                 svs::formatValue(svs::kMaxOuterTimeStepScale) +
                                 " sqrt(B_wp/g) measured stable at memories of "
                                 "10-200 sqrt(B_wp/g))"
                           : std::string("none"));
    out << "\n  outer_flow.memory_window: "
        << (of.memory_window == svs::MemoryWindow::kBohman
                ? "bohman (passive: the memory tapered to zero at memory_length)"
                : "none (cut off at memory_length: short memories can grow)");
    out << "\n  outer_flow.slow_position_period: " << h->slowPosition().period()
        << " s (the calm surface follows the sway filtered over this period)";
    out << "\n  outer_flow.second_order_loads: "
        << (h->secondOrderLoadsOn() ? "true (mean drift and sum-frequency loads)"
                                    : "false (linear scattered + radiated loads)");
  }
  out << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vessel_sim: the offline runner of sloshing_vessel_sim (no ROS master needed)."};
  app.require_subcommand(1);
  Common run_args, check_args, sweep_args, hydro_args;
  std::string param, values, range, amplitudes;
  int jobs = 0;

  CLI::App* run = app.add_subcommand("run", "run a scenario: DIR/timeseries.csv, summary.json");
  addScenario(run, &run_args);
  run->add_option("--duration", run_args.duration, "simulated time [s]")->type_name("S");
  addOutputDirectory(run, &run_args, "out");

  CLI::App* check = app.add_subcommand("check", "validate and build a scenario, run nothing");
  addScenario(check, &check_args);

  CLI::App* sweep = app.add_subcommand(
      "sweep", "run a scenario for each value of one key: DIR/rao.csv (or response.csv)");
  addScenario(sweep, &sweep_args);
  sweep->add_option("--param", param, "the dotted key swept")->required()->type_name("KEY");
  sweep->add_option("--duration", sweep_args.duration, "simulated time [s]")->type_name("S");
  addOutputDirectory(sweep, &sweep_args, "out/sweep");

  CLI::App* hydro = app.add_subcommand(
      "hydro", "added mass, damping and excitation per wave period: DIR/hydro.csv");
  addScenario(hydro, &hydro_args);
  hydro->add_option("--amplitudes", amplitudes,
                    "forced sway, heave [m] and roll [rad] amplitudes, required with "
                    "outer_flow.memory: exact")
      ->type_name("Y,Z,R");
  addOutputDirectory(hydro, &hydro_args, "out/hydro");

  for (CLI::App* c : {sweep, hydro}) {
    CLI::Option* v = c->add_option("--values", values,
                                   c == hydro ? "wave periods [s]: T1,T2,..." : "values: a,b,c");
    CLI::Option* r = c->add_option("--range", range, "start:stop:count, ends included")
                         ->type_name("START:STOP:COUNT");
    v->excludes(r);
    c->add_option("--jobs", jobs, "threads (default: one per core)")
        ->check(CLI::Range(1, 9999))
        ->type_name("N");
  }
  const std::vector<std::string> commands{"run", "check", "sweep", "hydro"};
  if (argc > 1 && argv[1][0] != '-' &&
      std::find(commands.begin(), commands.end(), argv[1]) == commands.end()) {
    std::cerr << "vessel_sim: unknown command '" << argv[1] << "'\n" << app.help();
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;  // --help: 0; a usage error: 2, as an invalid scenario
  }

  if (sweep->parsed()) {
    svs::SweepRequest req;
    req.scenario_path = sweep_args.scenario;
    req.overrides = sweep_args.withDuration();
    req.param = param;
    req.jobs = jobs;
    req.out_dir = sweep_args.out_dir;
    std::string error;
    if (!svs::parseSweepValues(values, range, &req.values, &error)) {
      std::cerr << "vessel_sim sweep: " << error << "\n" << sweep->help();
      return 2;
    }
    try {
      return svs::runSweep(req, std::cout, std::cerr);
    } catch (const std::exception& e) {
      std::cerr << "vessel_sim: sweep failed: " << e.what() << "\n";
      return 1;
    }
  }
  if (hydro->parsed()) {
    svs::HydroTableRequest req;
    req.scenario_path = hydro_args.scenario;
    req.overrides = hydro_args.overrides;
    req.jobs = jobs;
    req.out_dir = hydro_args.out_dir;
    req.amplitudes = amplitudes;
    std::string error;
    if (!svs::parseSweepValues(values, range, &req.periods, &error)) {
      std::cerr << "vessel_sim hydro: " << error << "\n" << hydro->help();
      return 2;
    }
    try {
      return svs::runHydroTable(req, std::cout, std::cerr);
    } catch (const std::exception& e) {
      std::cerr << "vessel_sim: hydro failed: " << e.what() << "\n";
      return 1;
    }
  }
  const Common& args = run->parsed() ? run_args : check_args;
  svs::ScenarioConfig scenario;
  try {
    auto params = svs::YamlParamSource::fromFile(args.scenario);
    for (const auto& o : args.withDuration()) params.applyOverride(o);
    scenario = svs::loadScenarioConfig(params);
  } catch (const svs::ConfigError& e) {
    std::cerr << args.scenario << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vessel_sim: " << e.what() << "\n";
    return 2;
  }
  for (const auto& w : scenario.waves.warnings("waves")) std::cerr << "warning: " << w << "\n";
  if (check->parsed()) {
    // Also what only the built simulation can tell: the outer flow's growth test
    // (outer_flow.stability_check), the wetted surface and the tank meshes.
    try {
      const svs::VesselSimulation sim(scenario);
      for (const auto& w : sim.warnings()) std::cerr << "warning: " << w << "\n";
      printCheck(sim, args.scenario, std::cout);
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
