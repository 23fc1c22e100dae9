// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/core/waves/incident_wave_field.hpp"

#include <cmath>

#include "sloshing_vessel_sim/core/common/constants.hpp"

namespace svs {
namespace {

/// One component's contribution at n points (the hot loop of kinematics()). Vectorised with
/// glibc's vector math (this file: -ffast-math -fopenmp-simd); an AVX2 clone is chosen at run
/// time where the CPU has it.
__attribute__((target_clones("avx2", "default"))) void accumulateComponent(
    Eigen::Index n, const double* __restrict ys, const double* __restrict zs, double base,
    double dk, double k, double amp, double om, double wl, double dwl, double* __restrict phi,
    double* __restrict phi_y, double* __restrict phi_z, double* __restrict phi_t,
    double* __restrict phi_yt, double* __restrict phi_zt) {
#pragma omp simd
  for (Eigen::Index p = 0; p < n; ++p) {
    const double s = base - dk * ys[p];
    const double e = amp * std::exp(k * zs[p]);
    // cos S as sin(S + π/2): GCC fuses sin and cos of one argument into sincos, which has no
    // vector variant and would keep the loop scalar.
    const double sn = std::sin(s), cs = std::sin(s + 0.5 * kPi);
    // φ = −(g a/ω) e^{kz} sin S
    phi[p] -= wl * e * sn;
    phi_y[p] += wl * e * dk * cs;
    phi_z[p] -= wl * e * k * sn;
    phi_t[p] -= wl * e * om * cs + dwl * e * sn;
    phi_yt[p] += e * dk * (dwl * cs - wl * om * sn);
    phi_zt[p] -= e * k * (wl * om * cs + dwl * sn);
  }
}

}  // namespace

void WaveKinematics::resize(Eigen::Index n) {
  phi.setZero(n);
  phi_y.setZero(n);
  phi_z.setZero(n);
  phi_t.setZero(n);
  phi_yt.setZero(n);
  phi_zt.setZero(n);
}

SeaStateConfig IncidentWaveField::calmConfig() {
  SeaStateConfig c;
  c.type = SeaStateType::kCalm;
  return c;
}

IncidentWaveField::IncidentWaveField(const SeaStateConfig& config, double start_time_s) {
  setSeaState(config, start_time_s);
}

void IncidentWaveField::setSeaState(const SeaStateConfig& config, double t_s) {
  Layer layer;
  layer.components = synthesiseComponents(config);  // throws before anything changes
  layer.t_on_s = t_s;
  layer.ramp_s = config.ramp_time_s;
  layers_.push_back(std::move(layer));
  active_config_ = config;
  prune(t_s);
}

IncidentWaveField::Fade IncidentWaveField::fade(const Layer& layer, double t) {
  const double s = t - layer.t_on_s;
  if (s <= 0) return {0.0, 0.0};
  if (s >= layer.ramp_s) return {1.0, 0.0};
  const double a = kPi / layer.ramp_s;
  return {0.5 * (1.0 - std::cos(a * s)), 0.5 * a * std::sin(a * s)};
}

void IncidentWaveField::weights(double t, std::vector<double>* w, std::vector<double>* dw) const {
  const std::size_t n = layers_.size();
  w->assign(n, 0.0);
  dw->assign(n, 0.0);
  // Walk from the newest layer down: P = Π_{j>i}(1 − f_j) and its derivative.
  double p = 1.0, dp = 0.0;
  for (std::size_t k = n; k-- > 0;) {
    const Fade f = fade(layers_[k], t);
    (*w)[k] = f.f * p;
    (*dw)[k] = f.df * p + f.f * dp;
    dp = dp * (1.0 - f.f) - p * f.df;
    p *= 1.0 - f.f;
  }
}

void IncidentWaveField::prune(double t) {
  // Once layer j is fully on at t it stays on, so every older layer has weight 0 from t on.
  for (std::size_t k = layers_.size(); k-- > 0;) {
    if (fade(layers_[k], t).f >= 1.0) {
      layers_.erase(layers_.begin(), layers_.begin() + static_cast<std::ptrdiff_t>(k));
      return;
    }
  }
}

bool IncidentWaveField::fading(double t_s) const {
  for (const auto& l : layers_) {
    const double s = t_s - l.t_on_s;
    if (s > 0 && s < l.ramp_s) return true;
  }
  return false;
}

void IncidentWaveField::elevation(const Eigen::Ref<const Eigen::VectorXd>& y_E, double t_s,
                                  Eigen::VectorXd* eta, Eigen::VectorXd* eta_t) const {
  const Eigen::Index n = y_E.size();
  eta->setZero(n);
  if (eta_t) eta_t->setZero(n);
  std::vector<double> w, dw;
  weights(t_s, &w, &dw);
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    if (w[l] == 0.0 && dw[l] == 0.0) continue;
    const WaveComponents& c = layers_[l].components;
    const double d = c.direction;
    for (std::size_t i = 0; i < c.size(); ++i) {
      const double a = c.amplitude_m[i], om = c.omega_rad_s[i], k = c.wavenumber_rad_m[i];
      const double base = om * t_s + c.phase_rad[i];
      for (Eigen::Index p = 0; p < n; ++p) {
        const double s = base - d * k * y_E[p];
        const double cs = std::cos(s);
        (*eta)[p] += w[l] * a * cs;
        if (eta_t) (*eta_t)[p] += -w[l] * a * om * std::sin(s) + dw[l] * a * cs;
      }
    }
  }
}

void IncidentWaveField::kinematics(const Eigen::Ref<const Eigen::VectorXd>& y_E,
                                   const Eigen::Ref<const Eigen::VectorXd>& z_E, double t_s,
                                   WaveKinematics* out) const {
  const Eigen::Index n = y_E.size();
  out->resize(n);
  std::vector<double> w, dw;
  weights(t_s, &w, &dw);
  // Raw arrays (no aliasing: the outputs are distinct vectors) for accumulateComponent().
  const double* __restrict ys = y_E.data();
  const double* __restrict zs = z_E.data();
  double* __restrict phi = out->phi.data();
  double* __restrict phi_y = out->phi_y.data();
  double* __restrict phi_z = out->phi_z.data();
  double* __restrict phi_t = out->phi_t.data();
  double* __restrict phi_yt = out->phi_yt.data();
  double* __restrict phi_zt = out->phi_zt.data();
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    if (w[l] == 0.0 && dw[l] == 0.0) continue;
    const WaveComponents& c = layers_[l].components;
    const double d = c.direction, g = c.gravity_m_s2, wl = w[l], dwl = dw[l];
    for (std::size_t i = 0; i < c.size(); ++i) {
      const double om = c.omega_rad_s[i], k = c.wavenumber_rad_m[i];
      const double amp = g * c.amplitude_m[i] / om;  // g a / ω
      const double base = om * t_s + c.phase_rad[i], dk = d * k;
      accumulateComponent(n, ys, zs, base, dk, k, amp, om, wl, dwl, phi, phi_y, phi_z, phi_t,
                          phi_yt, phi_zt);
    }
  }
}

}  // namespace svs
