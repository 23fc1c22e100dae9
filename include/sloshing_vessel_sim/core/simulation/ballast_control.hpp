// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// The ballast pumps of a scenario run before every step: `control.ballast` (the sea ↔ one
/// tank, through its bottom), `control.transfer` (tank → tank) and a held per-tank command
/// (the ROS node's `~tank/<name>/pump_flow`), applied to the tanks through
/// TankFlow::setInflow as one constant flow per step:
///  - a schedule gives the step-mean of its flow (PumpSchedule::meanOver), so the steps'
///    volumes add up to flow·(stop − start) exactly;
///  - a command held on tank k replaces every schedule touching k (a ballast on k, a transfer
///    with k at either end: a transfer never runs at one end only) until it is released;
///  - a tank at its overfill / empty limit refuses its net inflow: the pumps pushing it towards
///    that limit (both ends of a transfer) are stopped for the step, the others run on; every
///    stop and every resumption is recorded as a BallastLimitEvent, never silent.
/// No reporting here: the callers read events() and pumps() (the runner prints them, the node
/// publishes them).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "sloshing_vessel_sim/core/simulation/vessel_params.hpp"

namespace svs {

/// A pump stopped by a tank's full / empty limit, or running again after one.
struct BallastLimitEvent {
  double time_s = 0.0;  ///< start of the step whose inflows were set [s]
  int tank = -1;        ///< index of the tank at (or no longer at) its limit
  std::string limit;    ///< "full" | "empty"
  std::string pump;     ///< the pump's label, e.g. "control.transfer[0] ('port' -> 'starboard')"
  int pump_index = -1;  ///< index into BallastControl::pumps()
  bool resumed = false;  ///< false: the limit stopped the pump; true: it runs again
  double delivered_m2 = 0.0;  ///< volume the pump had delivered before that step [m²/m]
};

/// One pump and its account.
struct BallastPumpState {
  enum class Kind { kBallast, kTransfer, kCommand };
  Kind kind = Kind::kBallast;
  /// "control.ballast[i] (tank 'NAME')", "control.transfer[i] ('FROM' -> 'TO')" or
  /// "command (tank 'NAME')".
  std::string label;
  int from = -1;  ///< tank the flow leaves (−1: the sea)
  int to = -1;    ///< tank the flow enters
  PumpSchedule schedule;  ///< kBallast / kTransfer (unused for kCommand)
  double applied_m2_s = 0.0;  ///< flow of the last step [m²/s per m] (0: idle, stopped, suspended)
  double delivered_m2 = 0.0;  ///< volume delivered over the accepted steps [m²/m]
  bool limited = false;       ///< stopped by a tank limit (the last step it had a flow)
  int stops = 0;              ///< times a tank limit stopped it
  bool suspended = false;     ///< the last step: suspended by a command on one of its tanks
  double suspended_s = 0.0;   ///< time suspended by commands, summed over accepted steps [s]
  int last_limit_tank = -1;   ///< tank of the last stop (for the resumption's event)
  std::string last_limit;     ///< "full" | "empty" of the last stop
};

class BallastControl {
 public:
  /// Sets tank k's inflow q [m²/s per m] for the coming step and returns the flow applied
  /// (0 when refused at a limit): TankFlow::setInflow(q, state).
  using SetInflow = std::function<double(int k, double q_m2_s)>;

  BallastControl() = default;
  /// The schedules of `v` (their tank indices must be valid in v.tanks) and one command slot
  /// per tank, none held.
  explicit BallastControl(const VesselScenario& v);

  /// control.ballast[] in order, then control.transfer[], then one kCommand entry per tank
  /// (tank k's at numScheduled() + k).
  const std::vector<BallastPumpState>& pumps() const { return pumps_; }
  int numScheduled() const { return scheduled_; }
  int numTanks() const { return static_cast<int>(held_.size()); }

  /// Holds flow q [m²/s per m] (+ fills) for tank k's own pump from the next step on, until
  /// the next command, release(k) or a new BallastControl. No checks (VesselSimulation checks).
  void command(int k, double q_m2_s);
  void release(int k);
  bool commandHeld(int k) const { return held_[static_cast<std::size_t>(k)]; }
  /// The held command of tank k [m²/s per m] (0 when none is held).
  double commandFlow(int k) const { return command_[static_cast<std::size_t>(k)]; }
  /// True if the control sets tank k's inflow in step(): a schedule touches it, or a command
  /// was held on it since construction (after release its inflow is the schedules' or 0).
  bool drives(int k) const { return driven_[static_cast<std::size_t>(k)]; }

  /// Sets the inflow of every driven tank for the step [t, t + dt] [s] through `set_inflow`,
  /// stopping pumps at tank limits and recording their events.
  void beginStep(double t_s, double dt_s, const SetInflow& set_inflow);
  /// After the step of dt [s] was accepted: the pumps' delivered volumes and suspended times.
  void endStep(double dt_s);

  /// Every stop and resumption since construction, in time order.
  const std::vector<BallastLimitEvent>& events() const { return events_; }

 private:
  std::vector<BallastPumpState> pumps_;
  int scheduled_ = 0;
  std::vector<bool> held_;
  std::vector<double> command_;
  std::vector<bool> driven_;
  std::vector<BallastLimitEvent> events_;
};

}  // namespace svs
