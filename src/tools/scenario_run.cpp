// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/tools/scenario_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <nlohmann/json.hpp>
#include <vector>

#include "sloshing_vessel_sim/core/common/constants.hpp"
#include "sloshing_vessel_sim/core/coupling/coupled_simulation.hpp"
#include "sloshing_vessel_sim/core/diagnostics/record_statistics.hpp"
#include "sloshing_vessel_sim/core/simulation/vessel_simulation.hpp"
#include "sloshing_vessel_sim/core/waves/incident_wave_field.hpp"
#include "sloshing_vessel_sim/core/waves/wave_spectrum.hpp"

namespace svs {
namespace {

using Json = nlohmann::ordered_json;  // keys in insertion order

void makeDirectory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create output directory '" + dir + "': " + ec.message());
}

void commitFile(const std::string& tmp, const std::string& final_path) {
  if (std::rename(tmp.c_str(), final_path.c_str()) != 0)
    throw std::runtime_error("cannot rename '" + tmp + "' to '" + final_path + "'");
}

std::string describeSeaState(const SeaStateConfig& w) {
  std::ostringstream s;
  s << seaStateTypeName(w.type);
  if (w.type == SeaStateType::kRegular) {
    s << " H = " << w.height_m << " m, T = " << w.period_s << " s";
  } else if (w.type == SeaStateType::kIrregular) {
    s << " " << spectrumTypeName(w.spectrum.type);
    if (w.spectrum.type != SpectrumType::kTable) s << " Hs = " << w.spectrum.hs_m << " m";
    if (w.spectrum.type == SpectrumType::kJonswap ||
        w.spectrum.type == SpectrumType::kBretschneider)
      s << ", Tp = " << w.spectrum.tp_s << " s";
    if (w.spectrum.type == SpectrumType::kJonswap) s << ", gamma = " << w.spectrum.gamma;
    s << ", " << w.components << " components, seed " << w.seed;
  }
  s << ", towards " << (w.direction > 0 ? "+y" : "-y");
  return s.str();
}

// The pumps of `control.ballast` and `control.transfer` run inside VesselSimulation::step()
// (BallastControl): the step-mean of each schedule, so the steps' volumes add up to
// flow·(stop − start) exactly; a tank at its overfill / empty limit refuses its net inflow and
// the pumps pushing it there stop for the step (a transfer at both ends), the others run on.
// Every stop is reported here (stderr as it happens, and summary.json), never silent.

/// The stderr line of a stop or a resumption.
std::string describeBallastEvent(const BallastControl& ballast, const BallastLimitEvent& e,
                                 const std::vector<TankConfig>& tanks) {
  const BallastPumpState& p = ballast.pumps()[static_cast<std::size_t>(e.pump_index)];
  std::ostringstream msg;
  msg << "ballast: t = " << e.time_s << " s: tank '" << tanks[static_cast<std::size_t>(e.tank)].name
      << "' ";
  if (e.resumed) {
    msg << "is no longer " << e.limit << ": " << e.pump << " runs again";
    return msg.str();
  }
  msg << "is " << e.limit << " (its liquid, at a wall or calm-equivalent, within 2 % of the "
      << "side-wall " << (e.limit == "full" ? "top" : "bottom") << "): " << e.pump
      << " stopped after " << e.delivered_m2;
  if (p.kind != BallastPumpState::Kind::kCommand) msg << " of " << p.schedule.volume();
  msg << " m^2/m";
  return msg.str();
}

/// summary.json: a tank's `switch_log` (TankFlow::modelSwitches).
Json switchLogJson(const std::vector<TankModelSwitch>& log) {
  Json j = Json::array();
  for (const TankModelSwitch& sw : log)
    j.push_back({{"time_s", sw.time_s}, {"to", sw.to_reduced ? "reduced" : "bem"},
                 {"reason", sw.reason}});
  return j;
}

/// summary.json: tank k's `ballast_limit_events`.
Json tankEventsJson(const BallastControl& ballast, int k) {
  Json j = Json::array();
  for (const BallastLimitEvent& e : ballast.events())
    if (e.tank == k)
      j.push_back({{"time_s", e.time_s},
                   {"limit", e.limit},
                   {"pump", e.pump},
                   {"action", e.resumed ? "resumed" : "stopped"}});
  return j;
}

/// summary.json: `ballast`, one entry per scheduled pump.
Json pumpsJson(const BallastControl& ballast, double run_end_s) {
  Json j = Json::array();
  for (int i = 0; i < ballast.numScheduled(); ++i) {
    const BallastPumpState& p = ballast.pumps()[static_cast<std::size_t>(i)];
    j.push_back({{"pump", p.label},
                 {"scheduled_volume_m2", p.schedule.volume()},
                 {"delivered_volume_m2", p.delivered_m2},
                 {"stopped_by_limit", p.stops},
                 {"schedule_within_run", p.schedule.end() <= run_end_s}});
  }
  return j;
}

/// One line per scheduled pump for the text report.
void reportPumps(const BallastControl& ballast, std::ostream& out, double run_end_s) {
  for (int i = 0; i < ballast.numScheduled(); ++i) {
    const BallastPumpState& p = ballast.pumps()[static_cast<std::size_t>(i)];
    out << "pump " << p.label << ": delivered " << p.delivered_m2 << " of "
        << p.schedule.volume() << " m^2/m"
        << (p.stops ? ", stopped by a tank limit " + std::to_string(p.stops) + " time(s)" : "")
        << (p.schedule.end() > run_end_s ? " (the schedule runs past the end of the run)" : "")
        << "\n";
  }
}

// Each tank's energy budget on its BEM (docs/tank_flow.md §Energy budget): the liquid's energy
// change since the budget's start against the walls' work and the absorber's loss, row by row;
// it starts again when the tank returns from its reduced model.
struct Budget {
  bool started = false;
  double e0 = 0, w0 = 0, d0 = 0, max_abs = 0, last = 0;
  long rows = 0;
};

// What a run gathers, besides its time series, for the report and summary.json.
struct RunOutcome {
  explicit RunOutcome(std::size_t tanks)
      : max_wall(tanks, 0.0), volume_error(tanks, 0.0), budget(tanks) {}
  std::vector<double> record;        // wave probe 0 after the ramp
  std::vector<double> max_wall;      // per tank, the largest |wall elevation|
  std::vector<double> volume_error;  // per tank, of the last row written
  std::vector<Budget> budget;
  long steps_done = 0;
  long unsolved_rows = 0;  // rows whose loads could not be solved (nan)
  std::string failure;     // the failed step's message, empty if the run completed
  double failure_time = 0.0;
  double wall_s = 0.0;
};

// The columns of timeseries.csv (docs/outputs.md), SI units, radians; `load_names` gets the
// names of the loads in their order.
std::vector<std::string> timeSeriesColumns(const ScenarioConfig& sc, VesselSimulation& vessel,
                                           bool has_vessel,
                                           std::vector<std::string>* load_names_out) {
  const auto& tanks = sc.vessel.tanks;
  std::vector<std::string>& load_names = *load_names_out;
  std::vector<std::string> columns{"t", "sway", "heave", "roll"};
  for (std::size_t i = 0; i < sc.wave_probes_y_m.size(); ++i)
    columns.push_back("wave.probe" + std::to_string(i) + ".eta");
  if (has_vessel)
    for (const auto& l : vessel.loads()) {
      load_names.push_back(l.first);
      for (const char* c : {".fy", ".fz", ".mx"}) columns.push_back("force." + l.first + c);
    }
  for (const TankConfig& t : tanks) {
    const std::string tank = "tank." + t.name + ".";
    columns.push_back(tank + "eta_wall_neg");
    columns.push_back(tank + "eta_wall_pos");
    for (std::size_t i = 0; i < t.probes_y_m.size(); ++i)
      columns.push_back(tank + "probe" + std::to_string(i) + ".eta");
    for (const char* c : {"volume_error", "kinetic_energy", "spacing_ratio", "pumped_volume",
                          "absorbed_energy", "model", "energy", "wall_work", "energy_residual"})
      columns.push_back(tank + c);
  }
  // The slow position the outer flow's calm surface follows (docs/outer_flow.md §11)
  // and its second-order load (part of force.radiation_diffraction; docs/outer_flow.md §12).
  if (vessel.hydrodynamics())
    for (const char* c : {"outer.slow_sway", "outer.second_order.fy", "outer.second_order.fz",
                          "outer.second_order.mx"})
      columns.push_back(c);
  return columns;
}

// The row of timeseries.csv at time t, for the incident elevations `eta` at the probes: the
// loads and tank diagnostics solve the tanks once more at this state.
std::vector<double> outputRow(double t, const Eigen::VectorXd& eta, const ScenarioConfig& sc,
                              VesselSimulation& vessel, bool has_vessel,
                              const std::vector<std::string>& load_names, RunOutcome* outcome,
                              std::ostream& status, bool interactive) {
  const auto& tanks = sc.vessel.tanks;
  long& unsolved_rows = outcome->unsolved_rows;
  std::vector<double>& max_wall = outcome->max_wall;
  std::vector<double>& volume_error = outcome->volume_error;
  std::vector<Budget>& budget = outcome->budget;
  const Eigen::Vector3d q = vessel.pose();
  std::vector<double> row{t, q[0], q[1], q[2]};
  row.insert(row.end(), eta.data(), eta.data() + eta.size());
  // A state whose solution is not physical gives the loads as nan (and a status line); the
  // next step then recovers from it or fails.
  std::vector<std::pair<std::string, Eigen::Vector3d>> loads;
  std::vector<TankDiagnostics> diagnostics;
  try {
    if (has_vessel) loads = vessel.loads();
    for (int k = 0; k < vessel.numTanks(); ++k)
      diagnostics.push_back(vessel.tankDiagnosticsAfterLoads(k));
  } catch (const std::exception& e) {
    loads.clear();
    diagnostics.clear();
    ++unsolved_rows;
    status << (interactive ? "\n" : "") << "t = " << t
           << " s: the loads of this row are not available (nan): " << e.what() << "\n";
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (has_vessel)
    for (std::size_t i = 0; i < load_names.size(); ++i) {
      const Eigen::Vector3d f = i < loads.size() ? loads[i].second : Eigen::Vector3d::Constant(nan);
      row.insert(row.end(), {f[0], f[1], f[2]});
    }
  for (int k = 0; k < vessel.numTanks(); ++k) {
    const TankState& s = vessel.tankState(k);
    const double h = tanks[static_cast<std::size_t>(k)].fill_depth_m;
    const double en = s.markers(1, 0) - h, ep = s.markers(1, s.markers.cols() - 1) - h;
    max_wall[static_cast<std::size_t>(k)] =
        std::max({max_wall[static_cast<std::size_t>(k)], std::abs(en), std::abs(ep)});
    row.insert(row.end(), {en, ep});
    for (double y : tanks[static_cast<std::size_t>(k)].probes_y_m)
      row.push_back(vessel.tank(k).elevationAt(s, y));
    // Monitored every output row (docs/method.md §3): volume, energy, node quality.
    if (diagnostics.empty()) {
      row.insert(row.end(), {nan, nan, nan});
    } else {
      const TankDiagnostics& d = diagnostics[static_cast<std::size_t>(k)];
      volume_error[static_cast<std::size_t>(k)] = d.volume_error;
      row.insert(row.end(), {d.volume_error, d.kinetic_energy_J_m, d.spacing_ratio});
    }
    const TankFlow& tk = vessel.tank(k);
    row.insert(row.end(),
               {tk.pumpedVolume(), tk.absorbedEnergy(), vessel.onReducedModel(k) ? 1.0 : 0.0});
    Budget& b = budget[static_cast<std::size_t>(k)];
    if (diagnostics.empty() || vessel.onReducedModel(k)) {
      if (vessel.onReducedModel(k)) b.started = false;
      row.insert(row.end(), {nan, tk.wallWork(), nan});
    } else {
      const TankDiagnostics& d = diagnostics[static_cast<std::size_t>(k)];
      const double e = d.kinetic_energy_J_m + d.potential_energy_J_m;
      if (!b.started) b = Budget{true, e, tk.wallWork(), tk.absorbedEnergy(), b.max_abs, 0, b.rows};
      b.last = (e - b.e0) - (tk.wallWork() - b.w0) + (tk.absorbedEnergy() - b.d0);
      b.max_abs = std::max(b.max_abs, std::abs(b.last));
      ++b.rows;
      row.insert(row.end(), {e, tk.wallWork(), b.last});
    }
  }
  if (const HullHydrodynamics* h = vessel.hydrodynamics()) {
    const Eigen::Vector3d& f2 = h->secondOrderLoad();
    row.insert(row.end(), {h->slowPosition().started() ? h->slowPosition().position() : q[0], f2[0],
                           f2[1], f2[2]});
  }
  return row;
}

// Tank k's lines of the report, and its entry of summary.json `tanks`.
Json reportTank(int k, const ScenarioConfig& sc, VesselSimulation& vessel,
                const RunOutcome& outcome, std::ostream& out) {
  const auto& tanks = sc.vessel.tanks;
  const BallastControl& ballast = vessel.ballast();
  const std::vector<double>& max_wall = outcome.max_wall;
  const std::vector<double>& volume_error = outcome.volume_error;
  const std::vector<Budget>& budget = outcome.budget;
  // The last row's figures: a failed run's state may not solve again.
  const double verr = volume_error[static_cast<std::size_t>(k)];
  const TankEvents& ev = vessel.tank(k).events();
  out << "tank " << tanks[static_cast<std::size_t>(k)].name << ": max |wall elevation| "
      << max_wall[static_cast<std::size_t>(k)] << " m, volume error " << verr << ", events "
      << ev.total() << " (roof " << ev.roof_contact << ", recoveries " << ev.recoveries
      << ", breaking absorber " << ev.breaking_absorber << ", ballast limit " << ev.ballast_limit
      << "), absorbed energy " << vessel.tank(k).absorbedEnergy() << " J/m, pumped volume "
      << vessel.tank(k).pumpedVolume() << " m^2/m\n";
  for (const TankModelSwitch& sw : vessel.tank(k).modelSwitches())
    out << "tank " << tanks[static_cast<std::size_t>(k)].name << ": t = " << sw.time_s << " s "
        << (sw.to_reduced ? "BEM -> reduced model: " : "reduced model -> BEM: ") << sw.reason
        << "\n";
  const Budget& b = budget[static_cast<std::size_t>(k)];
  const TankConfig& tc = tanks[static_cast<std::size_t>(k)];
  // The scale: the liquid falling the whole tank height, m g H.
  const double mgh = tc.liquid_density_kg_m3 * vessel.tank(k).liquidVolume() *
                     vessel.tank(k).gravity() * tc.height_m;
  out << "tank " << tc.name << ": energy budget on the BEM over " << b.rows
      << " rows: max |residual| " << b.max_abs << " J/m (" << b.max_abs / mgh
      << " m g H), wall work " << vessel.tank(k).wallWork() << " J/m\n";
  if (ev.model_switches > 0)
    out << "tank " << tanks[static_cast<std::size_t>(k)].name << ": " << ev.model_switches
        << " model switch(es), " << ev.reduced_model_time_s
        << " s on the reduced model, impact energy " << ev.impact_energy_J_m << " J/m"
        << (vessel.onReducedModel(k) ? " (on the reduced model at the end)" : "") << "\n";
  return Json{{"name", tc.name},
              {"max_wall_elevation_m", max_wall[static_cast<std::size_t>(k)]},
              {"volume_error", verr},
              {"events", ev.total()},
              {"roof_contact", ev.roof_contact},
              {"recoveries", ev.recoveries},
              {"breaking_absorber", ev.breaking_absorber},
              {"absorbed_energy_J_m", vessel.tank(k).absorbedEnergy()},
              {"model_switches", ev.model_switches},
              {"reduced_model_time_s", ev.reduced_model_time_s},
              {"impact_energy_J_m", ev.impact_energy_J_m},
              {"energy_budget",
               {{"wall_work_J_m", vessel.tank(k).wallWork()},
                {"max_residual_J_m", b.max_abs},
                {"final_residual_J_m", b.last},
                {"max_residual_per_mgH", b.max_abs / mgh},
                {"rows", b.rows}}},
              {"on_reduced_model", vessel.onReducedModel(k)},
              {"switch_log", switchLogJson(vessel.tank(k).modelSwitches())},
              {"first_event_time_s", ev.first_event_time_s},
              {"pumped_volume_m2", vessel.tank(k).pumpedVolume()},
              {"ballast_limit", ev.ballast_limit},
              {"ballast_limit_events", tankEventsJson(ballast, k)}};
}

// The outer flow's lines of the report, and summary.json `outer_flow`.
Json reportOuterFlow(const HullHydrodynamics* h, const VesselSimulation& vessel,
                     std::ostream& out) {
  // Stages whose pose could not carry the wetted surface (body_exact; the calm one was used).
  const OuterMemoryStability& st = vessel.outerStability();
  const OuterFlowConfig& of = h->outerModel().config();
  const Json summary = {
      {"body_exact_fallbacks", h->bodyExactFallbacks()},
      {"stability_ratio", st.ratio},
      {"stability_duration", st.duration_s},
      {"memory_length", of.memory_length_s},
      {"memory_window", of.memory_window == MemoryWindow::kBohman ? "bohman" : "none"},
      {"memory_precision", of.memory_precision == MemoryPrecision::kSingle ? "single" : "double"},
      {"hull_elements",
       of.hull_elements == HullElements::kQuadraticBspline ? "quadratic_bspline" : "constant"},
      {"panel_clustering", of.panel_clustering},
      {"panels", h->outerModel().panels().size()},
      {"slow_position_period", h->slowPosition().period()},
      {"slow_position_final", h->slowPosition().position()},
      {"second_order_loads", h->secondOrderLoadsOn()}};
  if (st.duration_s > 0)
    out << "outer flow: free response over " << st.duration_s << " s decays (ratio " << st.ratio
        << ", stability check)\n";
  out << "outer flow: the calm surface follows the slow sway (filter period "
      << h->slowPosition().period() << " s; " << h->slowPosition().position() << " m at the end)\n";
  if (h->bodyExactFallbacks() > 0)
    out << "outer flow: " << h->bodyExactFallbacks()
        << " stages used the calm wetted surface for the instantaneous part (the pose changed "
           "the wetted surface's topology)\n";
  return summary;
}

// The text report to `out` and summary.json's content (docs/outputs.md) of a run that ended at
// run_end_s (its last step, or the failed one).
Json reportAndSummary(const ScenarioConfig& sc, VesselSimulation& vessel, bool has_vessel,
                      const TimeSeries& rows, const RunOutcome& outcome, double run_end,
                      std::ostream& out) {
  const BallastControl& ballast = vessel.ballast();
  const std::vector<double>& record = outcome.record;
  const long steps_done = outcome.steps_done, unsolved_rows = outcome.unsolved_rows;
  const std::string& failure = outcome.failure;
  const double failure_time = outcome.failure_time, wall = outcome.wall_s;
  out << std::setprecision(5);
  const RecordStatistics rs = computeRecordStatistics(record, sc.output_interval_s);
  out << "sea state: " << describeSeaState(sc.waves) << "\n";
  Json json;  // summary.json, keys in this order
  json["sea_state"] = describeSeaState(sc.waves);
  if (sc.waves.type == SeaStateType::kIrregular) {
    const WaveSpectrum spectrum(sc.waves.spectrum, sc.waves.gravity_m_s2);
    const SpectralMoments full = spectrum.moments();
    const double wp = spectrum.peakOmega();
    const SpectralMoments band =
        spectrum.moments(sc.waves.omega_min_factor * wp, sc.waves.omega_max_factor * wp);
    out << "spectrum:  Hm0 = " << full.hm0() << " m, Tz = " << full.tz() << " s, T1 = " << full.t1()
        << " s, Tp = " << 2 * kPi / wp << " s\n";
    out << "band:      [" << sc.waves.omega_min_factor << ", " << sc.waves.omega_max_factor
        << "] wp holds " << 100.0 * band.m0 / full.m0 << " % of m0: Hm0 = " << band.hm0()
        << " m, Tz = " << band.tz() << " s\n";
    json["spectrum_hm0_m"] = full.hm0();
    json["spectrum_tz_s"] = full.tz();
    json["band_m0_fraction"] = band.m0 / full.m0;
    json["band_tz_s"] = band.tz();
  } else if (sc.waves.type == SeaStateType::kRegular) {
    out << "target:    amplitude = " << 0.5 * sc.waves.height_m
        << " m, period = " << sc.waves.period_s << " s\n";
  }
  out << "record:    probe 0 (y = " << (sc.wave_probes_y_m.empty() ? 0.0 : sc.wave_probes_y_m[0])
      << " m), " << rs.samples * sc.output_interval_s
      << " s after the ramp: Hs = 4 sigma = " << rs.significant_height()
      << " m, Tz = " << rs.zero_upcrossing_period_s << " s (" << rs.upcrossings
      << " up-crossings), max = " << rs.max << " m, min = " << rs.min << " m\n";
  json["record_hs_m"] = rs.significant_height();
  json["record_tz_s"] = rs.zero_upcrossing_period_s;
  const char* dof[3] = {"sway", "heave", "roll"};
  const std::vector<double>* series[3] = {&rows.column(1), &rows.column(2), &rows.column(3)};
  for (int d = 0; d < 3; ++d) {
    const RecordStatistics s = computeRecordStatistics(*series[d], sc.output_interval_s);
    const double amp = 0.5 * (s.max - s.min);
    json[std::string(dof[d]) + "_rms"] = std::sqrt(s.variance);
    json[std::string(dof[d]) + "_amplitude"] = amp;
    if (has_vessel)
      out << "body:      " << dof[d] << " rms " << std::sqrt(s.variance) << (d == 2 ? " rad" : " m")
          << ", half range " << amp << (d == 2 ? " rad" : " m") << "\n";
  }
  json["tanks"] = Json::array();
  for (int k = 0; k < vessel.numTanks(); ++k)
    json["tanks"].push_back(reportTank(k, sc, vessel, outcome, out));
  reportPumps(ballast, out, run_end);
  json["ballast"] = pumpsJson(ballast, run_end);
  if (const CoupledSimulation* c = vessel.coupled()) {
    const CouplingStatistics& st = c->statistics();
    json["isitimfb"] = {{"stages", st.stages},
                        {"mean_iterations", st.meanIterations()},
                        {"max_iterations", st.max_iterations},
                        {"max_residual", st.max_residual},
                        {"max_cross_check_difference", st.max_cross_check_difference}};
  }
  if (const HullHydrodynamics* h = vessel.hydrodynamics())
    json["outer_flow"] = reportOuterFlow(h, vessel, out);
  const double rtf = wall > 0 ? run_end / wall : 0.0;
  out << "run:       " << steps_done << " steps of " << sc.time_step_s << " s in " << wall
      << " s wall time, real-time factor " << rtf << "\n";
  if (!failure.empty())
    out << "FAILED:    the step from t = " << failure_time << " s: " << failure << "\n";
  json["status"] = failure.empty() ? "completed" : "failed";
  if (!failure.empty()) json["failure"] = {{"time_s", failure_time}, {"message", failure}};
  if (unsolved_rows > 0)
    out << "rows:      " << unsolved_rows
        << " output row(s) without loads (nan): their state's solution was not physical\n";
  json["unsolved_output_rows"] = unsolved_rows;
  json["simulated_time_s"] = run_end;
  json["steps"] = steps_done;
  json["wall_time_s"] = wall;
  json["real_time_factor"] = rtf;
  return json;
}

}  // namespace

int runScenario(const ScenarioConfig& sc, const std::string& out_dir, std::ostream& out,
                std::ostream& status, bool interactive, TimeSeries* record_out) {
  using Clock = std::chrono::steady_clock;
  // Built first: a scenario refused here (e.g. by the outer flow's growth test) leaves no
  // output behind.
  VesselSimulation vessel(sc);
  for (const std::string& w : vessel.warnings()) status << "warning: " << w << "\n";
  makeDirectory(out_dir);
  const std::string csv_path = out_dir + "/timeseries.csv";
  const std::string json_path = out_dir + "/summary.json";
  std::ofstream csv(csv_path + ".tmp");
  if (!csv) throw std::runtime_error("cannot write '" + csv_path + ".tmp'");

  const IncidentWaveField& field = vessel.waves();
  const BallastControl& ballast = vessel.ballast();
  std::size_t reported = 0;  // ballast events printed so far
  const auto reportBallastEvents = [&]() {
    for (; reported < ballast.events().size(); ++reported)
      status << (interactive ? "\n" : "")
             << describeBallastEvent(ballast, ballast.events()[reported], sc.vessel.tanks) << "\n"
             << std::flush;
  };
  const bool has_vessel = !sc.vessel.tanks.empty() || vessel.coupled();
  std::vector<std::string> load_names;
  TimeSeries own_record;
  TimeSeries& rows = record_out ? *record_out : own_record;
  rows.setColumns(timeSeriesColumns(sc, vessel, has_vessel, &load_names));
  rows.writeCsvHeader(csv);

  Eigen::VectorXd probes_y = Eigen::Map<const Eigen::VectorXd>(
      sc.wave_probes_y_m.data(), static_cast<Eigen::Index>(sc.wave_probes_y_m.size()));
  Eigen::VectorXd eta;
  const long steps = std::lround(sc.duration_s / sc.time_step_s);
  const long every = std::max(1L, std::lround(sc.output_interval_s / sc.time_step_s));
  RunOutcome outcome(sc.vessel.tanks.size());
  const auto start = Clock::now();
  auto last_status = start;
  for (long n = 0; n <= steps; ++n) {
    const double t = n * sc.time_step_s;
    if (n % every == 0 || n == steps) {
      field.elevation(probes_y, t, &eta);
      rows.append(
          outputRow(t, eta, sc, vessel, has_vessel, load_names, &outcome, status, interactive));
      rows.writeCsvRow(csv, rows.rows() - 1);
      if (eta.size() > 0 && t >= sc.waves.ramp_time_s) outcome.record.push_back(eta[0]);
    }
    const auto now = Clock::now();
    const auto interval = std::chrono::milliseconds(interactive ? 250 : 5000);
    if (now - last_status > interval || n == steps) {
      last_status = now;
      const double wall = std::chrono::duration<double>(now - start).count();
      const double rtf = wall > 0 ? t / wall : 0.0;
      const double wall_max = outcome.max_wall.empty() ? 0.0
                                                       : *std::max_element(outcome.max_wall.begin(),
                                                                           outcome.max_wall.end());
      const Eigen::Vector3d q = vessel.pose();
      char line[200];
      std::snprintf(line, sizeof(line),
                    "%s  t = %8.2f / %.2f s   roll = %+7.3f deg   sway = %+8.4f m   max wall eta "
                    "= %7.4f m   %7.1fx real time   ETA %6.1f s ",
                    interactive ? "\r" : "", t, sc.duration_s, q[2] * 180.0 / kPi, q[0], wall_max,
                    rtf, rtf > 0 ? (sc.duration_s - t) / rtf : 0.0);
      status << line << (interactive ? "" : "\n") << std::flush;
    }
    if (n < steps) {
      // The pumps' stops and resumptions are decided at the start of the step: reported even
      // if the step then fails. A failed step ends the run, but not its record: the rows up
      // to it and a summary with the reason are still written.
      try {
        vessel.step();
      } catch (const std::exception& e) {
        reportBallastEvents();
        outcome.failure = e.what();
        outcome.failure_time = t;
        break;
      }
      reportBallastEvents();
      outcome.steps_done = n + 1;
    }
  }
  if (interactive) status << "\n";
  const double run_end = outcome.steps_done * sc.time_step_s;
  outcome.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  csv.close();
  if (!csv) throw std::runtime_error("error writing '" + csv_path + ".tmp'");

  const Json json = reportAndSummary(sc, vessel, has_vessel, rows, outcome, run_end, out);
  {
    std::ofstream js(json_path + ".tmp");
    js << json.dump(2) << "\n";
    if (!js) throw std::runtime_error("error writing '" + json_path + ".tmp'");
  }
  commitFile(csv_path + ".tmp", csv_path);
  commitFile(json_path + ".tmp", json_path);
  out << "wrote:     " << csv_path << ", " << json_path << "\n";
  if (!outcome.failure.empty())
    throw std::runtime_error("step from t = " + formatValue(outcome.failure_time) +
                             " s failed: " + outcome.failure + " (" + csv_path +
                             " holds the rows up to it, " + json_path + " the reason)");
  return 0;
}

}  // namespace svs
