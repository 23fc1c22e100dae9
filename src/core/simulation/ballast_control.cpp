// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/core/simulation/ballast_control.hpp"

namespace svs {

BallastControl::BallastControl(const VesselScenario& v) {
  const std::size_t n = v.tanks.size();
  driven_.assign(n, false);
  const auto add = [this](BallastPumpState::Kind kind, const std::string& label, int from, int to,
                          const PumpSchedule& schedule) {
    BallastPumpState p;
    p.kind = kind;
    p.label = label;
    p.from = from;
    p.to = to;
    p.schedule = schedule;
    pumps_.push_back(p);
  };
  for (std::size_t i = 0; i < v.ballast.size(); ++i) {
    const BallastPump& b = v.ballast[i];
    add(BallastPumpState::Kind::kBallast,
        "control.ballast[" + std::to_string(i) + "] (tank '" + b.tank + "')", -1, b.tank_index,
        b.schedule);
  }
  for (std::size_t i = 0; i < v.transfers.size(); ++i) {
    const BallastTransfer& t = v.transfers[i];
    add(BallastPumpState::Kind::kTransfer,
        "control.transfer[" + std::to_string(i) + "] ('" + t.from + "' -> '" + t.to + "')",
        t.from_index, t.to_index, t.schedule);
  }
  scheduled_ = static_cast<int>(pumps_.size());
  for (const BallastPumpState& p : pumps_) {  // a command drives its tank once it is held
    if (p.from >= 0) driven_[static_cast<std::size_t>(p.from)] = true;
    driven_[static_cast<std::size_t>(p.to)] = true;
  }
  for (std::size_t k = 0; k < n; ++k)
    add(BallastPumpState::Kind::kCommand, "command (tank '" + v.tanks[k].name + "')", -1,
        static_cast<int>(k), PumpSchedule());
  held_.assign(n, false);
  command_.assign(n, 0.0);
}

void BallastControl::command(int k, double q) {
  // The command's pump keeps its limit state (like a schedule between its runs): stopped at a
  // limit, it is reported again when it runs (resumed), not for every new value refused.
  const auto kk = static_cast<std::size_t>(k);
  held_[kk] = true;
  command_[kk] = q;
  driven_[kk] = true;
}

void BallastControl::release(int k) {
  const auto kk = static_cast<std::size_t>(k);
  held_[kk] = false;
  command_[kk] = 0.0;
}

void BallastControl::beginStep(double t, double dt, const SetInflow& set_inflow) {
  const std::size_t n = held_.size();
  bool any = false;
  for (std::size_t k = 0; k < n; ++k) any = any || driven_[k];
  if (!any) return;
  const auto heldAt = [this](int k) { return k >= 0 && held_[static_cast<std::size_t>(k)]; };
  for (std::size_t i = 0; i < pumps_.size(); ++i) {
    BallastPumpState& p = pumps_[i];
    if (p.kind == BallastPumpState::Kind::kCommand) {
      p.applied_m2_s = command_[static_cast<std::size_t>(p.to)];
      continue;
    }
    // A command on either end replaces the schedule for the step (a transfer at both ends).
    p.applied_m2_s = p.schedule.meanOver(t, t + dt);
    p.suspended = p.applied_m2_s != 0.0 && (heldAt(p.from) || heldAt(p.to));
    if (p.suspended) p.applied_m2_s = 0.0;
  }
  std::vector<int> stopped_by(pumps_.size(), -1);  // tank whose limit stops pump i
  std::vector<bool> refused(n, false);
  std::vector<std::string> limit(n);
  for (std::size_t pass = 0; pass <= n; ++pass) {
    std::vector<double> net(n, 0.0);
    for (std::size_t i = 0; i < pumps_.size(); ++i) {
      if (stopped_by[i] >= 0) continue;
      const BallastPumpState& p = pumps_[i];
      if (p.from >= 0) net[static_cast<std::size_t>(p.from)] -= p.applied_m2_s;
      net[static_cast<std::size_t>(p.to)] += p.applied_m2_s;
    }
    bool changed = false;
    for (std::size_t k = 0; k < n; ++k) {
      if (!driven_[k]) continue;
      // A refused tank's inflow is 0 already (and the tank counted its event once): set it
      // again only if pumps the other way remain.
      if (refused[k] && net[k] == 0.0) continue;
      const double got = set_inflow(static_cast<int>(k), net[k]);
      if (net[k] == 0.0 || got != 0.0) continue;
      refused[k] = true;
      limit[k] = net[k] > 0 ? "full" : "empty";
      changed = true;
      // Stop the pumps that push this tank towards the limit (at both ends of a transfer).
      const int kk = static_cast<int>(k);
      for (std::size_t i = 0; i < pumps_.size(); ++i) {
        const BallastPumpState& p = pumps_[i];
        const double into_k =
            (p.to == kk ? p.applied_m2_s : 0.0) - (p.from == kk ? p.applied_m2_s : 0.0);
        if (stopped_by[i] < 0 && into_k != 0.0 && (into_k > 0) == (net[k] > 0))
          stopped_by[i] = kk;
      }
    }
    if (!changed) break;
  }
  for (std::size_t i = 0; i < pumps_.size(); ++i) {
    BallastPumpState& p = pumps_[i];
    if (p.applied_m2_s == 0.0) continue;  // not running in this step: its state unchanged
    const bool limited = stopped_by[i] >= 0;
    if (limited) p.applied_m2_s = 0.0;
    if (limited == p.limited) continue;
    p.limited = limited;
    const int k = limited ? stopped_by[i] : p.last_limit_tank;
    const std::string lim = limited ? limit[static_cast<std::size_t>(k)] : p.last_limit;
    p.last_limit_tank = k;
    p.last_limit = lim;
    if (limited) ++p.stops;
    BallastLimitEvent e;
    e.time_s = t;
    e.tank = k;
    e.limit = lim;
    e.pump = p.label;
    e.pump_index = static_cast<int>(i);
    e.resumed = !limited;
    e.delivered_m2 = p.delivered_m2;
    events_.push_back(e);
  }
}

void BallastControl::endStep(double dt) {
  for (BallastPumpState& p : pumps_) {
    p.delivered_m2 += p.applied_m2_s * dt;
    if (p.suspended) p.suspended_s += dt;
  }
}

}  // namespace svs
