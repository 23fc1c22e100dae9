// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/core/common/step_recovery.hpp"

#include <algorithm>

namespace svs {

void stepWithRecovery(double dt, int base, const std::function<void(double)>& sub_step,
                      const std::function<void()>& restore,
                      const std::function<void(bool)>& recover, const std::string& what, double t) {
  for (int k = 0;; ++k) {
    try {
      const int n = base * (1 << std::min(k, 3));
      for (int i = 0; i < n; ++i) sub_step(dt / n);
      return;
    } catch (const NonRecoverableStepError&) {
      restore();
      throw;
    } catch (const std::exception& e) {
      restore();
      if (!recover) throw;
      if (k == 4)
        throw std::runtime_error(what + ": step at t = " + std::to_string(t) +
                                 " s failed after 4 recoveries: " + e.what());
      recover(/*dissipate=*/k == 3);
    }
  }
}

}  // namespace svs
