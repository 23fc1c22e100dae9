// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// The porous-wall coefficient μ for a target first-mode damping ratio (docs/tank_flow.md), by a
// free decay of the tank under no motion.
#include <cmath>
#include <stdexcept>
#include <vector>

#include "sloshing_vessel_sim/core/common/constants.hpp"
#include "sloshing_vessel_sim/core/tank/linear_sloshing.hpp"
#include "sloshing_vessel_sim/core/tank/prescribed_tank_simulation.hpp"
#include "tank_flow_impl.hpp"

namespace svs {

double calibratePorousCoefficient(const TankConfig& config, double g, double mu0) {
  TankConfig trial = config;
  trial.dissipation = DissipationMode::kMu;
  trial.mu_s_m = mu0;
  PrescribedTankSimulation sim(trial, g, PrescribedMotion());
  const double l = config.breadth_m, k = kPi / l, a = 1e-3 * l;
  sim.setState(sim.flow().initialState([=](double y) { return a * std::cos(k * (y + 0.5 * l)); },
                                       [](double) { return 0.0; }),
               0.0);
  const double T = 2.0 * kPi /
                   naturalFrequency(1, l, config.fill_depth_m - config.sideWallBottom() / 2, g);
  const int spp = 24, n = sim.flow().numMarkers();
  // Antisymmetric wall elevation (η(−l/2) − η(+l/2))/2: the first mode's signature.
  std::vector<double> x;
  for (int i = 0; i <= 5 * spp; ++i) {
    x.push_back(0.5 * (sim.state().markers(1, 0) - sim.state().markers(1, n - 1)));
    if (i < 5 * spp) sim.step(T / spp);
  }
  // |peaks| by parabolic interpolation, then the least-squares slope of ln|peak| = −ζ ω t, and
  // ω from the mean spacing of the peaks (half periods).
  std::vector<double> tp, lp;
  for (std::size_t i = 1; i + 1 < x.size(); ++i) {
    const double p0 = std::abs(x[i - 1]), p1 = std::abs(x[i]), p2 = std::abs(x[i + 1]);
    if (p1 > p0 && p1 >= p2) {
      const double den = p0 - 2 * p1 + p2, s = den != 0 ? 0.5 * (p0 - p2) / den : 0.0;
      tp.push_back((static_cast<double>(i) + s) * T / spp);
      lp.push_back(std::log(p1 - 0.25 * (p0 - p2) * s));
    }
  }
  if (tp.size() < 4)
    throw std::runtime_error("tank '" + config.name +
                             "': damping calibration found too few oscillation peaks");
  const double m = static_cast<double>(tp.size());
  double st = 0, sl = 0, stt = 0, stl = 0;
  for (std::size_t i = 0; i < tp.size(); ++i)
    st += tp[i], sl += lp[i], stt += tp[i] * tp[i], stl += tp[i] * lp[i];
  const double slope = (m * stl - st * sl) / (m * stt - st * st);
  const double omega = kPi * (m - 1) / (tp.back() - tp.front());
  const double zeta_trial = -slope / omega;
  if (!(zeta_trial > 0))
    throw std::runtime_error("tank '" + config.name + "': damping calibration measured no decay");
  return mu0 * config.damping_ratio / zeta_trial;
}

}  // namespace svs
