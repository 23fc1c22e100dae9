// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/core/outer/slow_position.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sloshing_vessel_sim/core/common/constants.hpp"

namespace svs {

SlowPosition::SlowPosition(double period_s)
    : period_s_(period_s), tau_(period_s / (2.0 * kPi)) {
  if (!(period_s >= 0.0) || !std::isfinite(period_s))
    throw std::invalid_argument("SlowPosition: the filter period must be finite and >= 0, got " +
                                std::to_string(period_s));
}

void SlowPosition::start(double t_s, double y_m, double v_m_s) {
  started_ = true;
  t_ = t_s;
  for (double& z : z_) z = y_m;
  u_ = y_m + 4.0 * tau_ * v_m_s;
}

double SlowPosition::at(double t_s) const { return position() + velocity() * (t_s - t_); }

void SlowPosition::advance(double t1_s, double y1_m, double v1_m_s) {
  const double h = t1_s - t_;
  const double u1 = y1_m + 4.0 * tau_ * v1_m_s;
  if (tau_ > 0.0 && h > 0.0) {
    // Lag k: τ ż_k = z_{k−1} − z_k (z_{−1} = u), trapezoidal:
    // z_k1 = [(1 − r) z_k0 + r (in0 + in1)] / (1 + r), r = h / 2τ.
    const double r = 0.5 * h / tau_;
    double in0 = u_, in1 = u1;
    for (double& z : z_) {
      const double z0 = z;
      z = ((1.0 - r) * z0 + r * (in0 + in1)) / (1.0 + r);
      in0 = z0;
      in1 = z;
    }
  }
  t_ = t1_s;
  u_ = u1;
}

}  // namespace svs
