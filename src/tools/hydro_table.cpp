// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/tools/hydro_table.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <mutex>
#include <sstream>

#include "sloshing_vessel_sim/config/yaml_param_source.hpp"
#include "sloshing_vessel_sim/core/common/config_error.hpp"
#include "sloshing_vessel_sim/core/common/constants.hpp"
#include "sloshing_vessel_sim/core/common/parallel_for.hpp"
#include "sloshing_vessel_sim/core/outer/hydrodynamic_coefficients.hpp"
#include "sloshing_vessel_sim/core/simulation/scenario_config.hpp"

namespace svs {

int runHydroTable(const HydroTableRequest& r, std::ostream& out, std::ostream& status) {
  // 1. Validate the scenario and the periods before writing anything.
  std::vector<std::string> errors;
  ScenarioConfig scenario;
  try {
    auto params = YamlParamSource::fromFile(r.scenario_path);
    for (const auto& o : r.overrides) params.applyOverride(o);
    scenario = loadScenarioConfig(params);
    if (!scenario.vessel.outer_flow_enabled)
      errors.push_back("outer_flow.enabled: value false; the hydro table needs the outer flow "
                       "(true) and body.hull");
  } catch (const ConfigError& e) {
    for (const auto& m : e.errors()) errors.push_back(m);
  }
  std::vector<double> periods;
  for (const auto& v : r.periods) {
    char* end = nullptr;
    const double p = std::strtod(v.c_str(), &end);
    if (end == v.c_str() || *end != '\0' || !std::isfinite(p) || p <= 0.0 || p > 1e4)
      errors.push_back("period: value '" + v + "' is outside the allowed range (0, 10000] s");
    else
      periods.push_back(p);
  }
  if (r.periods.empty()) errors.push_back("period: no periods given (--values or --range)");
  const bool exact = scenario.vessel.sea.memory_mode == OuterMemoryMode::kExact;
  Eigen::Vector3d amplitudes = Eigen::Vector3d::Zero();
  if (exact && r.amplitudes.empty())
    errors.push_back("--amplitudes: outer_flow.memory: exact needs the forced amplitudes Y,Z,R "
                     "[m, m, rad]");
  if (!exact && !r.amplitudes.empty())
    errors.push_back("--amplitudes: '" + r.amplitudes +
                     "' applies to outer_flow.memory: exact only (mean_position is linear)");
  if (exact && !r.amplitudes.empty()) {
    std::stringstream ss(r.amplitudes);
    std::string item;
    int k = 0;
    const char* names[3] = {"sway", "heave", "roll"};
    const double upper[3] = {100.0, 100.0, 1.0};
    while (std::getline(ss, item, ',')) {
      char* end = nullptr;
      const double a = std::strtod(item.c_str(), &end);
      if (k < 3 && (end == item.c_str() || *end != '\0' || !(a > 0.0) || !(a <= upper[k])))
        errors.push_back(std::string("--amplitudes: ") + names[k] + " value '" + item +
                         "' is outside the allowed range (0, " + formatValue(upper[k]) +
                         (k == 2 ? "] rad" : "] m"));
      else if (k < 3)
        amplitudes[k] = a;
      ++k;
    }
    if (k != 3)
      errors.push_back("--amplitudes: '" + r.amplitudes + "' must be three values Y,Z,R");
  }
  if (!errors.empty()) {
    status << ConfigError(errors).what() << "\n";
    return 2;
  }
  const HullHydrodynamicsConfig& config = scenario.vessel.sea;
  const int direction = scenario.waves.direction;

  // 2. One model, the periods in parallel (the model is read-only).
  const HullHydrodynamics sea(config, nullptr);
  const auto model = sea.sharedOuterModel();
  status << "hydro: model of " << model->panelCount() << " hull panels ("
         << model->systemSize() - model->panelCount() << " lid), " << model->memorySteps()
         << " memory steps, built in " << std::setprecision(3) << model->setupSeconds()
         << " s" << (exact ? "; memory mode exact (forced runs on the body-exact surface)" : "")
         << "\n";
  std::vector<HydrodynamicCoefficients> rows(periods.size());
  std::vector<std::string> failures(periods.size());
  const int jobs = parallelJobs(r.jobs, periods.size());
  int done = 0;
  std::mutex io;
  parallelFor(periods.size(), jobs, [&](std::size_t i) {
      try {
        const double w = 2 * kPi / periods[i];
        if (exact) {
          HydrodynamicCoefficients& c = rows[i];
          c.omega_rad_s = w;
          for (int k = 0; k < 3; ++k) {
            const Eigen::Vector3cd z =
                exactRadiationImpedance(sea.hull(), *model, k, w, amplitudes[k]).impedance;
            c.added_mass.col(k) = z.real() / (w * w);
            c.damping.col(k) = -z.imag() / w;
          }
          c.excitation = waveExcitation(config, model, w, direction);
        } else {
          rows[i] = hydrodynamicCoefficients(config, model, w, direction);
        }
      } catch (const std::exception& e) {
        failures[i] = e.what();
      }
      std::lock_guard<std::mutex> lock(io);
      status << "  period " << ++done << "/" << periods.size() << ": " << r.periods[i] << " s"
             << (failures[i].empty() ? "" : "  FAILED: " + failures[i]) << "\n";
  });

  // 3. The table, written atomically.
  std::filesystem::create_directories(r.out_dir);
  const std::string path = r.out_dir + "/hydro.csv";
  {
    std::ofstream f(path + ".tmp");
    f << "period,omega";
    for (const char* m : {"a", "b"})
      for (int j = 2; j <= 4; ++j)
        for (int k = 2; k <= 4; ++k) f << "," << m << j << k;
    for (int j = 2; j <= 4; ++j) f << ",F" << j << "_abs,F" << j << "_phase";
    f << "\n" << std::setprecision(10);
    for (std::size_t i = 0; i < periods.size(); ++i) {
      if (!failures[i].empty()) continue;
      const HydrodynamicCoefficients& c = rows[i];
      f << periods[i] << "," << c.omega_rad_s;
      for (const Eigen::Matrix3d* m : {&c.added_mass, &c.damping})
        for (int j = 0; j < 3; ++j)
          for (int k = 0; k < 3; ++k) f << "," << (*m)(j, k);
      for (int j = 0; j < 3; ++j)
        f << "," << std::abs(c.excitation[j]) << "," << std::arg(c.excitation[j]);
      f << "\n";
    }
  }
  std::filesystem::rename(path + ".tmp", path);
  const auto failed = std::count_if(failures.begin(), failures.end(),
                                    [](const std::string& s) { return !s.empty(); });
  out << "hydro: " << periods.size() - failed << " periods (" << failed << " failed) on "
      << jobs << " threads; wrote " << path << "\n";
  return failed ? 1 : 0;
}

}  // namespace svs
