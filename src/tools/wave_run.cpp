// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/tools/wave_run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "sloshing_vessel_sim/core/diagnostics/record_statistics.hpp"
#include "sloshing_vessel_sim/core/waves/incident_wave_field.hpp"
#include "sloshing_vessel_sim/core/waves/wave_spectrum.hpp"

namespace svs {
namespace {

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

}  // namespace

int runWaveScenario(const ScenarioConfig& sc, const std::string& out_dir, std::ostream& out,
                    std::ostream& status, bool interactive) {
  using Clock = std::chrono::steady_clock;
  makeDirectory(out_dir);
  const std::string csv_path = out_dir + "/timeseries.csv";
  const std::string json_path = out_dir + "/summary.json";
  std::ofstream csv(csv_path + ".tmp");
  if (!csv) throw std::runtime_error("cannot write '" + csv_path + ".tmp'");
  csv << "t";
  for (std::size_t i = 0; i < sc.wave_probes_y_m.size(); ++i) csv << ",wave.probe" << i << ".eta";
  csv << "\n" << std::setprecision(10);

  const IncidentWaveField field(sc.waves, 0.0);
  Eigen::VectorXd probes_y = Eigen::Map<const Eigen::VectorXd>(
      sc.wave_probes_y_m.data(), static_cast<Eigen::Index>(sc.wave_probes_y_m.size()));
  Eigen::VectorXd eta;
  const long steps = std::lround(sc.duration_s / sc.time_step_s);
  std::vector<double> record;  // probe 0 after the start-up ramp
  const auto start = Clock::now();
  auto last_status = start;
  for (long n = 0; n <= steps; ++n) {
    const double t = n * sc.time_step_s;
    field.elevation(probes_y, t, &eta);
    csv << t;
    for (Eigen::Index i = 0; i < eta.size(); ++i) csv << "," << eta[i];
    csv << "\n";
    if (eta.size() > 0 && t >= sc.waves.ramp_time_s) record.push_back(eta[0]);
    const auto now = Clock::now();
    // A terminal gets one line rewritten in place; a log gets a line every 5 s.
    const auto interval = std::chrono::milliseconds(interactive ? 250 : 5000);
    if (now - last_status > interval || n == steps) {
      last_status = now;
      const double wall = std::chrono::duration<double>(now - start).count();
      const double rtf = wall > 0 ? t / wall : 0.0;
      const double eta_left = rtf > 0 ? (sc.duration_s - t) / rtf : 0.0;
      char line[160];
      std::snprintf(
          line, sizeof(line),
          "\r  t = %8.2f / %.2f s   eta(probe0) = %+8.4f m   %7.0fx real time   ETA %5.1f s ", t,
          sc.duration_s, eta.size() > 0 ? eta[0] : 0.0, rtf, eta_left);
      status << line << (interactive ? "" : "\n") << std::flush;
    }
  }
  if (interactive) status << "\n";
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  csv.close();
  if (!csv) throw std::runtime_error("error writing '" + csv_path + ".tmp'");

  const RecordStatistics rs = computeRecordStatistics(record, sc.time_step_s);
  out << std::setprecision(5);
  out << "sea state: " << describeSeaState(sc.waves) << "\n";
  std::ostringstream json;
  json << std::setprecision(10) << "{\n  \"sea_state\": \"" << describeSeaState(sc.waves)
       << "\",\n";
  if (sc.waves.type == SeaStateType::kIrregular) {
    const WaveSpectrum spectrum(sc.waves.spectrum, sc.waves.gravity_m_s2);
    const SpectralMoments full = spectrum.moments();
    const double wp = spectrum.peakOmega();
    const SpectralMoments band =
        spectrum.moments(sc.waves.omega_min_factor * wp, sc.waves.omega_max_factor * wp);
    out << "spectrum:  Hm0 = " << full.hm0() << " m, Tz = " << full.tz() << " s, T1 = " << full.t1()
        << " s, Tp = " << 2 * M_PI / wp << " s\n";
    out << "band:      [" << sc.waves.omega_min_factor << ", " << sc.waves.omega_max_factor
        << "] wp holds " << 100.0 * band.m0 / full.m0 << " % of m0: Hm0 = " << band.hm0()
        << " m, Tz = " << band.tz() << " s\n";
    json << "  \"spectrum_hm0_m\": " << full.hm0() << ",\n  \"spectrum_tz_s\": " << full.tz()
         << ",\n  \"band_m0_fraction\": " << band.m0 / full.m0
         << ",\n  \"band_tz_s\": " << band.tz() << ",\n";
  } else if (sc.waves.type == SeaStateType::kRegular) {
    out << "target:    amplitude = " << 0.5 * sc.waves.height_m
        << " m, period = " << sc.waves.period_s << " s\n";
  }
  out << "record:    probe 0 (y = " << (sc.wave_probes_y_m.empty() ? 0.0 : sc.wave_probes_y_m[0])
      << " m), " << rs.samples * sc.time_step_s
      << " s after the ramp: Hs = 4 sigma = " << rs.significant_height()
      << " m, Tz = " << rs.zero_upcrossing_period_s << " s (" << rs.upcrossings
      << " up-crossings), max = " << rs.max << " m, min = " << rs.min << " m\n";
  out << "run:       " << steps << " steps of " << sc.time_step_s << " s in " << wall
      << " s wall time, real-time factor " << (wall > 0 ? sc.duration_s / wall : 0.0) << "\n";
  json << "  \"record_hs_m\": " << rs.significant_height()
       << ",\n  \"record_tz_s\": " << rs.zero_upcrossing_period_s
       << ",\n  \"record_max_m\": " << rs.max << ",\n  \"record_min_m\": " << rs.min
       << ",\n  \"steps\": " << steps << ",\n  \"wall_time_s\": " << wall
       << ",\n  \"real_time_factor\": " << (wall > 0 ? sc.duration_s / wall : 0.0) << "\n}\n";
  {
    std::ofstream js(json_path + ".tmp");
    js << json.str();
    if (!js) throw std::runtime_error("error writing '" + json_path + ".tmp'");
  }
  commitFile(csv_path + ".tmp", csv_path);
  commitFile(json_path + ".tmp", json_path);
  out << "wrote:     " << csv_path << ", " << json_path << "\n";
  return 0;
}

}  // namespace svs
