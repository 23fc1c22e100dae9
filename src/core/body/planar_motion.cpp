// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/core/body/planar_motion.hpp"

#include <cmath>

#include "sloshing_vessel_sim/core/common/constants.hpp"

namespace svs {
namespace {

void validateTerms(const std::vector<HarmonicTerm>& terms, const std::string& key,
                   ConfigErrors& errors) {
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    errors.requireInRange(k + ".amplitude", terms[i].amplitude, -1e3, 1e3, "");
    errors.requireAboveAtMost(k + ".period", terms[i].period_s, 0.0, 1e4, "s");
    errors.requireInRange(k + ".phase", terms[i].phase_rad, -1e3, 1e3, "rad");
  }
}

// Adds Σ A cos(ω t + θ) and its first two derivatives.
void addTerms(const std::vector<HarmonicTerm>& terms, double t, int dof, PlanarMotion* m) {
  for (const HarmonicTerm& h : terms) {
    const double w = kTwoPi / h.period_s, s = w * t + h.phase_rad;
    const double c = std::cos(s), sn = std::sin(s);
    m->q[dof] += h.amplitude * c;
    m->v[dof] -= h.amplitude * w * sn;
    m->a[dof] -= h.amplitude * w * w * c;
  }
}

}  // namespace

void PrescribedMotionConfig::validate(const std::string& prefix, ConfigErrors& errors) const {
  validateTerms(sway, prefix + ".sway", errors);
  validateTerms(heave, prefix + ".heave", errors);
  validateTerms(roll, prefix + ".roll", errors);
  errors.requireInRange(prefix + ".ramp_time", ramp_time_s, 0.0, 1e4, "s");
}

PrescribedMotion::PrescribedMotion(const PrescribedMotionConfig& config) : config_(config) {
  ConfigErrors errors;
  config.validate("body.prescribed", errors);
  errors.throwIfAny();
}

PlanarMotion PrescribedMotion::at(double t) const {
  PlanarMotion m;
  addTerms(config_.sway, t, 0, &m);
  addTerms(config_.heave, t, 1, &m);
  addTerms(config_.roll, t, 2, &m);
  const double tr = config_.ramp_time_s;
  if (tr > 0.0 && t < tr) {
    // x_r = r x: v_r = r v + r' x, a_r = r a + 2 r' v + r'' x.
    const double w = kTwoPi / (2.0 * tr), s = w * std::max(t, 0.0);
    const double r = 0.5 * (1.0 - std::cos(s)), r1 = 0.5 * w * std::sin(s),
                 r2 = 0.5 * w * w * std::cos(s);
    PlanarMotion out;
    out.q = r * m.q;
    out.v = r * m.v + r1 * m.q;
    out.a = r * m.a + 2.0 * r1 * m.v + r2 * m.q;
    return out;
  }
  return m;
}

ImuReading imuReading(const PlanarMotion& m, const Eigen::Vector2d& p_B, double g) {
  const double c = std::cos(m.q[2]), s = std::sin(m.q[2]);
  const Eigen::Vector2d r_E(c * p_B.x() - s * p_B.y(), s * p_B.x() + c * p_B.y());  // R p_B
  const Eigen::Vector2d turned(-r_E.y(), r_E.x());                                  // J R p_B
  const Eigen::Vector2d a_E =
      m.a.head<2>() + m.a[2] * turned - m.v[2] * m.v[2] * r_E - Eigen::Vector2d(0.0, -g);
  ImuReading out;
  out.specific_force_B = Eigen::Vector2d(c * a_E.x() + s * a_E.y(), -s * a_E.x() + c * a_E.y());
  out.roll_rad = m.q[2];
  out.roll_rate_rad_s = m.v[2];
  return out;
}

}  // namespace svs
