// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/tools/sweep.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "sloshing_vessel_sim/config/yaml_param_source.hpp"
#include "sloshing_vessel_sim/core/common/config_error.hpp"
#include "sloshing_vessel_sim/core/common/constants.hpp"
#include "sloshing_vessel_sim/core/common/parallel_for.hpp"
#include "sloshing_vessel_sim/core/diagnostics/record_statistics.hpp"
#include "sloshing_vessel_sim/core/simulation/scenario_config.hpp"
#include "sloshing_vessel_sim/tools/scenario_run.hpp"

namespace svs {
namespace {

ScenarioConfig loadCase(const SweepRequest& r, const std::string& value) {
  auto params = YamlParamSource::fromFile(r.scenario_path);
  for (const auto& o : r.overrides) params.applyOverride(o);
  params.applyOverride(r.param + "=" + value);
  return loadScenarioConfig(params);
}

// The forcing frequency of a case: the swept value if it is a period, else the first prescribed
// motion term's period, else the regular wave period. 0 if there is none.
double forcingOmega(const SweepRequest& r, const std::string& value, const ScenarioConfig& sc) {
  const std::string& p = r.param;
  if (p.size() >= 6 && p.compare(p.size() - 6, 6, "period") == 0) return kTwoPi / std::stod(value);
  const PrescribedMotionConfig& pm = sc.vessel.body.prescribed;
  for (const auto* terms : {&pm.sway, &pm.heave, &pm.roll})
    if (!terms->empty()) return kTwoPi / terms->front().period_s;
  if (sc.waves.type == SeaStateType::kRegular) return kTwoPi / sc.waves.period_s;
  return 0.0;
}

// Columns whose response spectra an irregular sweep reports: the motions, wave probe 0 and
// every tank wall elevation, in the CSV's order.
bool isSpectrumColumn(const std::string& n) {
  const auto ends = [&n](const std::string& e) {
    return n.size() >= e.size() && n.compare(n.size() - e.size(), e.size(), e) == 0;
  };
  return n == "sway" || n == "heave" || n == "roll" || n == "wave.probe0.eta" ||
         (n.rfind("tank.", 0) == 0 && (ends(".eta_wall_neg") || ends(".eta_wall_pos")));
}

void writeCommitted(const std::string& path, const std::string& text) {
  {
    std::ofstream f(path + ".tmp");
    f << text;
    if (!f) throw std::runtime_error("error writing '" + path + ".tmp'");
  }
  std::filesystem::rename(path + ".tmp", path);
}

// Irregular sea: Welch response spectra of every spectrum column of case i after the ramp ->
// case_<i>/spectra.csv, and its row of response.csv (header too if `header` is empty).
// Returns an error message, empty on success.
std::string irregularResponse(const SweepRequest& r, std::size_t i, const ScenarioConfig& sc,
                              const TimeSeries& c, std::string* header, std::ostream& table) {
  const std::string dir = r.out_dir + "/case_" + std::to_string(i);
  // The rows the run wrote at multiples of the output interval, by their exact step times
  // (the last row of a run whose duration is not a whole number of intervals is off-grid).
  const long every = std::max(1L, std::lround(sc.output_interval_s / sc.time_step_s));
  double t_from = sc.waves.ramp_time_s;
  if (sc.vessel.body.motion == BodyMotionMode::kPrescribed)
    t_from = std::max(t_from, sc.vessel.body.prescribed.ramp_time_s);
  std::vector<std::size_t> rows;
  for (std::size_t j = 0; j < c.column(0).size(); ++j) {
    const long n = std::lround(c.column(0)[j] / sc.time_step_s);
    if (n % every == 0 && static_cast<double>(n) * sc.time_step_s >= t_from) rows.push_back(j);
  }
  const double dt = static_cast<double>(every) * sc.time_step_s;
  if (rows.size() < 36) {
    std::ostringstream m;
    m << "only " << rows.size() << " output rows after the ramp (t >= " << t_from
      << " s); the response spectra need >= 36: increase --duration";
    return m.str();
  }
  std::vector<std::size_t> cols;
  std::size_t probe = 0;
  for (std::size_t k = 1; k < c.names().size(); ++k)
    if (isSpectrumColumn(c.names()[k])) {
      if (c.names()[k] == "wave.probe0.eta") probe = cols.size() + 1;
      cols.push_back(k);
    }
  std::vector<WelchSpectrum> spectra;
  std::vector<double> sigma;
  for (std::size_t k : cols) {
    std::vector<double> x;
    x.reserve(rows.size());
    for (std::size_t j : rows) x.push_back(c.column(k)[j]);
    spectra.push_back(welchSpectrum(x, dt));
    sigma.push_back(std::sqrt(computeRecordStatistics(x, dt).variance));
  }
  std::ostringstream sp;
  sp << std::setprecision(10) << "omega";
  for (std::size_t k : cols) sp << ",S_" << c.names()[k];
  sp << "\n";
  for (std::size_t b = 0; b < spectra.front().omega.size(); ++b) {
    sp << spectra.front().omega[b];
    for (const auto& s : spectra) sp << "," << s.density[b];
    sp << "\n";
  }
  writeCommitted(dir + "/spectra.csv", sp.str());

  // The RAO estimate at the peak of the measured wave spectrum, averaged over its bin and the
  // two neighbours: |H| = √(Σ S_x / Σ S_η).
  std::size_t kp = 0, k_lo = 0, k_hi = 0;
  if (probe) {
    const WelchSpectrum& eta = spectra[probe - 1];
    kp = eta.peakIndex();
    k_lo = kp > 1 ? kp - 1 : 1;
    k_hi = std::min(eta.density.size() - 1, kp + 1);
  }
  if (header->empty()) {
    std::ostringstream h;
    h << r.param;
    if (probe) h << ",omega_peak";
    for (std::size_t k : cols) {
      const std::string& n = c.names()[k];
      h << "," << n << ".sig_amp," << n << ".tz," << n << ".rms";
      if (probe) h << "," << n << ".rao";
    }
    *header = h.str();
    table << *header << "\n";
  }
  table << std::setprecision(10) << r.values[i];
  if (probe) table << "," << spectra[probe - 1].omega[kp];
  for (std::size_t q = 0; q < cols.size(); ++q) {
    const SpectralMoments m = spectra[q].moments();
    table << "," << 2 * std::sqrt(m.m0) << "," << (m.m2 > 0 ? m.tz() : 0.0) << "," << sigma[q];
    if (probe) {
      double sx = 0, se = 0;
      for (std::size_t b = k_lo; b <= k_hi; ++b) {
        sx += spectra[q].density[b];
        se += spectra[probe - 1].density[b];
      }
      table << "," << (se > 0 ? std::sqrt(sx / se) : std::nan(""));
    }
  }
  table << "\n";
  return "";
}

}  // namespace

bool parseSweepValues(const std::string& list, const std::string& range,
                      std::vector<std::string>* values, std::string* error) {
  values->clear();
  if (!list.empty() == !range.empty()) {
    *error = "give exactly one of --values a,b,c or --range start:stop:count";
    return false;
  }
  if (!list.empty()) {
    std::stringstream ss(list);
    for (std::string v; std::getline(ss, v, ',');)
      if (!v.empty()) values->push_back(v);
    if (values->empty()) *error = "--values is empty";
    return !values->empty();
  }
  double a = 0, b = 0;
  int n = 0;
  char c1 = 0, c2 = 0;
  std::stringstream ss(range);
  if (!(ss >> a >> c1 >> b >> c2 >> n) || c1 != ':' || c2 != ':' || !ss.eof() || n < 2 ||
      n > 10000 || !std::isfinite(a) || !std::isfinite(b)) {
    *error =
        "--range '" + range + "' must be start:stop:count with finite ends and count in [2, 10000]";
    return false;
  }
  for (int i = 0; i < n; ++i) {
    std::ostringstream v;
    v << std::setprecision(12) << a + (b - a) * i / (n - 1);
    values->push_back(v.str());
  }
  return true;
}

int runSweep(const SweepRequest& r, std::ostream& out, std::ostream& status) {
  // 1. Validate every case before writing anything.
  std::vector<ScenarioConfig> cases;
  std::vector<std::string> errors;
  for (const auto& v : r.values) {
    try {
      cases.push_back(loadCase(r, v));
    } catch (const ConfigError& e) {
      for (const auto& m : e.errors()) errors.push_back(r.param + " = " + v + ": " + m);
    }
  }
  std::size_t irregular = 0;
  for (const auto& c : cases) irregular += c.waves.type == SeaStateType::kIrregular;
  if (irregular != 0 && irregular != cases.size())
    errors.push_back(r.param + ": the cases mix irregular and other sea states (" +
                     std::to_string(irregular) + " of " + std::to_string(cases.size()) +
                     " irregular); an irregular sweep reports spectra, a regular one RAOs");
  if (!errors.empty()) {
    status << ConfigError(errors).what() << "\n";
    return 2;
  }
  std::filesystem::create_directories(r.out_dir);

  // 2. Run the cases in parallel (each case owns all of its solver state).
  const int jobs = parallelJobs(r.jobs, cases.size());
  int done = 0;
  std::mutex io;
  std::vector<std::string> failures(cases.size());
  std::vector<TimeSeries> records(cases.size());  // each case's rows, as in its timeseries.csv
  parallelFor(cases.size(), jobs, [&](std::size_t i) {
      std::ostringstream sink, quiet;
      try {
        runScenario(cases[i], r.out_dir + "/case_" + std::to_string(i), sink, quiet, false,
                    &records[i]);
      } catch (const std::exception& e) {
        failures[i] = e.what();
      }
      // The run's status stream carries progress (dropped here) and ballast-limit reports
      // (kept: a pump stopped by a full or empty tank changes the case's response).
      std::string reports;
      std::istringstream lines(quiet.str());
      for (std::string l; std::getline(lines, l);)
        if (l.rfind("ballast: ", 0) == 0) reports += "    " + l + "\n";
      std::lock_guard<std::mutex> lock(io);
      status << "  case " << ++done << "/" << cases.size() << ": " << r.param << " = "
             << r.values[i] << (failures[i].empty() ? "" : "  FAILED: " + failures[i]) << "\n"
             << reports;
  });

  // 3a. Irregular sea: response spectra and their statistics instead of a harmonic fit.
  if (irregular) {
    std::ostringstream table;
    std::string header;
    int failed = 0;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      if (failures[i].empty()) {
        failures[i] = irregularResponse(r, i, cases[i], records[i], &header, table);
        if (!failures[i].empty())
          status << "case " << i << " (" << r.param << " = " << r.values[i]
                 << "): " << failures[i] << "\n";
      }
      if (!failures[i].empty()) ++failed;
    }
    writeCommitted(r.out_dir + "/response.csv", table.str());
    out << "sweep of " << r.param << " over " << cases.size() << " irregular-sea cases ("
        << failed << " failed) on " << jobs << " threads; wrote " << r.out_dir
        << "/response.csv and " << r.out_dir << "/case_<i>/spectra.csv\n";
    return failed ? 1 : 0;
  }

  // 3b. Harmonic fit of every column over the last fit_periods periods of each case.
  std::ofstream rao(r.out_dir + "/rao.csv.tmp");
  bool header = false;
  int failed = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (!failures[i].empty()) {
      ++failed;
      continue;
    }
    const double w = forcingOmega(r, r.values[i], cases[i]);
    const TimeSeries& c = records[i];
    if (!header) {
      rao << r.param << ",omega";
      for (std::size_t k = 1; k < c.names().size(); ++k)
        rao << "," << c.names()[k] << ".amp," << c.names()[k] << ".phase";
      rao << "\n";
      header = true;
    }
    rao << std::setprecision(10) << r.values[i] << "," << w;
    const std::vector<double>& t = c.column(0);
    const double t_from = w > 0 ? t.back() - r.fit_periods * kTwoPi / w : t.front();
    // What drives the response: the prescribed motion, or (free body) the waves.
    const double ramp_end = cases[i].vessel.body.motion == BodyMotionMode::kPrescribed
                                ? cases[i].vessel.body.prescribed.ramp_time_s
                                : cases[i].waves.ramp_time_s;
    if (t_from < ramp_end)
      status << "warning: case " << i << " (" << r.param << " = " << r.values[i]
             << "): the fit window starts at t = " << t_from << " s, inside the start-up ramp "
             << "(ends at " << ramp_end
             << " s); the amplitudes are not steady: increase --duration\n";
    // x ≈ m + A cos ωt + B sin ωt by least squares over the fit window: amp cos(ωt + phase).
    std::vector<double> tw;
    std::size_t first = 0;
    while (first < t.size() && t[first] < t_from) ++first;
    tw.assign(t.begin() + static_cast<std::ptrdiff_t>(first), t.end());
    std::optional<HarmonicAnalysis> h;
    if (w > 0 && tw.size() >= 3) h.emplace(tw, w, 0);
    for (std::size_t k = 1; k < c.names().size(); ++k) {
      const std::vector<double> y(c.column(k).begin() + static_cast<std::ptrdiff_t>(first),
                                  c.column(k).end());
      const std::complex<double> a = h ? h->amplitude(y) : 0.0;
      rao << "," << std::abs(a) << "," << std::arg(a);
    }
    rao << "\n";
  }
  rao.close();
  std::filesystem::rename(r.out_dir + "/rao.csv.tmp", r.out_dir + "/rao.csv");
  out << "sweep of " << r.param << " over " << cases.size() << " cases (" << failed
      << " failed) on " << jobs << " threads; wrote " << r.out_dir << "/rao.csv\n";
  return failed ? 1 : 0;
}

}  // namespace svs
