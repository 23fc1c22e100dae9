// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/core/coupling/slow_position.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace svs {

SlowPosition::SlowPosition(double period_s) : period_s_(period_s) {
  if (!(period_s >= 0.0) || !std::isfinite(period_s))
    throw std::invalid_argument("SlowPosition: the filter period must be finite and >= 0, got " +
                                std::to_string(period_s));
}

void SlowPosition::start(double t_s, double y_m, double v_m_s) {
  started_ = true;
  t_ = t_s;
  xi_ = y_m;
  xi_dot_ = 0.0;
  y_ = y_m;
  v_ = v_m_s;
}

double SlowPosition::at(double t_s) const { return xi_ + xi_dot_ * (t_s - t_); }

void SlowPosition::advance(double t1_s, double y1_m, double v1_m_s) {
  const double h = t1_s - t_;
  if (period_s_ > 0.0 && h > 0.0) {
    // x = (ξ, ξ̇): ẋ = A x + b(u), A = [0 1; −w² −2ζw], b = (0, 2ζw v + w² y). Trapezoidal:
    // (I − h/2 A) x1 = (I + h/2 A) x0 + h/2 (b0 + b1).
    const double w = 2.0 * 3.14159265358979323846 / period_s_, c = std::sqrt(2.0) * w;  // 2ζw
    const double k = w * w, r = 0.5 * h;
    const double b0 = c * v_ + k * y_, b1 = c * v1_m_s + k * y1_m;
    // Right-hand side (I + r A) x0 + r (b0 + b1).
    const double f0 = xi_ + r * xi_dot_;
    const double f1 = -r * k * xi_ + (1.0 - r * c) * xi_dot_ + r * (b0 + b1);
    // (I − r A) = [1 −r; r k  1 + r c]: Cramer's rule.
    const double det = (1.0 + r * c) + r * r * k;
    xi_ = ((1.0 + r * c) * f0 + r * f1) / det;
    xi_dot_ = (f1 - r * k * f0) / det;
  }
  t_ = t1_s;
  y_ = y1_m;
  v_ = v1_m_s;
}

}  // namespace svs
