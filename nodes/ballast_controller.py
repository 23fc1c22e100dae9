#!/usr/bin/python3
"""Heel (list) controller: levels a steady heel by pumping ballast between two side tanks.

The roll from ~imu is low-pass filtered (two cascaded first-order lags of time constant
`filter_time_constant`, so the wave-frequency roll does not drive the pump), and a PI law on
the heel error e = α_f − reference_roll gives the transfer flow from the tank at −y
(`tank_neg`, port) to the tank at +y (`tank_pos`, starboard):

    q_u = kp e + I,   q = slew(sat(q_u)),   dI/dt = ki e  (conditionally),   |I| ≤ max_flow

where sat limits |q| to max_flow, slew limits |dq/dt| to max_flow_rate (a pump's ramp), and
q_sent is the flow actually sent: 0 where a tank is within limit_margin of its side-wall top
(filling) or bottom (emptying), or after the simulator refused. Anti-windup by conditional
integration: while q_sent differs from q_u (saturated, slewing, stopped at a tank limit or
refused) the integrator does not move in the direction that would widen the gap. (Back-
calculation, which drives I towards q_sent − kp e, was tried first: stopped at a tank limit it
pre-loads I with −kp e, and the section then over-levels by a degree once the load goes.)
A positive heel (starboard up) needs liquid moved to starboard, so q > 0.

For the section the loop acts through the roll stiffness C44: moving V lowers the heel by
ρ_l g Δy V / C44, an integrator of the flow with gain G = ρ_l g Δy / C44 [rad per m²/m]
(≈ 0.96 for config/two_side_tanks.yaml); kp and ki place the slow poles of
s² + G kp s + G ki (config/controllers/ballast.yaml).

Parameters (private): config/controllers/ballast.yaml. Services: ~enable (std_srvs/SetBool).
A simulator ~reset (time back to 0) resets the filter and the integrator.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))

import rospy  # noqa: E402

from vessel_control_common import (ControlLoop, PrivateParams, RollSensor,  # noqa: E402
                                   TransferPump, clamp, load_tanks)


class BallastController:
    def __init__(self):
        p = PrivateParams()
        self.sim_ns = p.string("sim_ns", "/vessel_sim").rstrip("/")
        enabled = p.boolean("enabled", True)
        start_time = p.number("start_time", 0.0, 0.0, 1e6, "s")
        neg = p.string("tank_neg", "port")
        pos = p.string("tank_pos", "starboard")
        self.reference = p.number("reference_roll", 0.0, -0.5, 0.5, "rad")
        self.kp = p.number("kp", 0.4, 0.0, 1e3, "m^2/s per m per rad")
        self.ki = p.number("ki", 0.04, 0.0, 1e3, "m^2/s^2 per m per rad")
        self.tau_f = p.number("filter_time_constant", 1.0, 0.0, 1e3, "s")
        self.max_flow = p.number("max_flow", 0.01, 0.0, 1e3, "m^2/s per m", lo_open=True)
        self.max_flow_rate = p.number("max_flow_rate", 0.01, 0.0, 1e6, "m^2/s^2 per m",
                                      lo_open=True)
        margin = p.number("limit_margin", 0.05, 0.02, 0.45, "of the side-wall height",
                          lo_open=True)
        rate = p.number("rate", 10.0, 1.0, 1000.0, "Hz")
        self.imu_timeout = p.number("imu_timeout", 0.5, 0.0, 1e4, "s", lo_open=True)
        if self.kp == 0.0 and self.ki == 0.0 and "kp" in p.values and "ki" in p.values:
            p.add_error("kp, ki: both are 0 (the controller would do nothing)")
        self.pump = TransferPump(self.sim_ns, neg, pos, self.max_flow, margin)
        self.pump.setup(load_tanks(self.sim_ns), p)
        p.finish()

        self.sensor = RollSensor(self.sim_ns + "/imu")
        self.reset_state()
        self.loop = ControlLoop(rate, enabled, start_time, self.step, self.on_time_jump,
                                self.on_active)

    def reset_state(self):
        self.filtered = None  # (first lag, second lag) of the roll [rad]
        self.integral = 0.0   # I [m²/s per m]
        self.flow = 0.0       # last flow sent [m²/s per m]
        self.last_stamp = None

    def on_time_jump(self):
        self.sensor.forget()
        self.pump.forget()
        self.reset_state()

    def on_active(self, active):
        if not active:
            self.pump.stop()
        self.reset_state()

    def heel(self):
        """The low-pass-filtered roll [rad] (None before the first IMU sample)."""
        return None if self.filtered is None else self.filtered[1]

    def filter(self, alpha, stamp):
        if self.filtered is None or self.last_stamp is None:
            self.filtered = (alpha, alpha)
        elif stamp > self.last_stamp:
            h = stamp - self.last_stamp
            a = 1.0 - math.exp(-h / self.tau_f) if self.tau_f > 0 else 1.0
            f1 = self.filtered[0] + a * (alpha - self.filtered[0])
            f2 = self.filtered[1] + a * (f1 - self.filtered[1])
            self.filtered = (f1, f2)
        self.last_stamp = stamp

    def step(self, now, dt):
        sample = self.sensor.latest()
        if sample is None or not self.pump.ready():
            return
        stamp, alpha, _, _ = sample
        if now - stamp > self.imu_timeout:
            rospy.logwarn_throttle(5.0, "%s: no IMU sample for %.2f s: pumps stopped" % (
                rospy.get_name(), now - stamp))
            self.pump.stop(now)
            self.reset_state()
            return
        self.filter(alpha, stamp)
        error = self.heel() - self.reference
        unsaturated = self.kp * error + self.integral
        wanted = clamp(unsaturated, -self.max_flow, self.max_flow)
        step = self.max_flow_rate * max(dt, 0.0)
        wanted = clamp(wanted, self.flow - step, self.flow + step)
        self.flow = self.pump.command(wanted, now)
        # Conditional integration (anti-windup): no integrating into a limit the pump is at.
        push = self.ki * error * max(dt, 0.0)
        if not ((push > 0.0 and self.flow < unsaturated) or
                (push < 0.0 and self.flow > unsaturated)):
            self.integral = clamp(self.integral + push, -self.max_flow, self.max_flow)
        rospy.logdebug("heel %.5f rad, flow %.5f m^2/s, integral %.5f" % (
            self.heel(), self.flow, self.integral))


def main():
    rospy.init_node("ballast_controller")
    controller = BallastController()
    # The simulator holds a pump command until the next one: stop both pumps on the way out.
    rospy.on_shutdown(controller.pump.stop)
    controller.loop.spin()


if __name__ == "__main__":
    main()
