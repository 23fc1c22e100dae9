#!/usr/bin/python3
"""Active anti-roll tank: two side tanks connected by a reversible pump.

Moving a volume V [m²/m] from the tank at −y (`tank_neg`, port) into the tank at +y
(`tank_pos`, starboard) puts the roll moment M_x = −a V on the section, a = ρ_l g Δy
(Δy: the tanks' distance). The controller asks the tanks for the damping moment of a roll
stabiliser,

    M_ref = −(kp α + kd α̇),   V_ref = −M_ref / a   (|V_ref| ≤ max_volume),

and servoes the transferred volume V (from the tanks' pumped volumes on
~tank/<name>/free_surface, relative to where it was when the controller was enabled) to it:

    q = (V_ref − V) / volume_time_constant + feedforward · dV_ref/dt,   |q| ≤ max_flow,

sent as +q on tank_pos's and −q on tank_neg's ~tank/<name>/pump_flow. Near a tank's full or
empty limit (limit_margin of its side-wall height, judged on the calm-equivalent depth and both
wall contact points) the transfer in that direction stops on both tanks; a refusal by the
simulator stops both too. For a roll oscillation α = A sin ωt the volume then lags the roll by
90°, like a tuned passive U-tube, but at any frequency and with no natural period of its own.

Parameters (private): config/controllers/anti_roll_tank.yaml. Services: ~enable
(std_srvs/SetBool). A simulator ~reset (time back to 0) restarts the servo from the tanks' state.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))

import rospy  # noqa: E402

from vessel_control_common import (ControlLoop, PrivateParams, RollSensor,  # noqa: E402
                                   TransferPump, clamp, load_tanks)


class AntiRollTankController:
    def __init__(self):
        p = PrivateParams()
        self.sim_ns = p.string("sim_ns", "/vessel_sim").rstrip("/")
        enabled = p.boolean("enabled", True)
        start_time = p.number("start_time", 0.0, 0.0, 1e6, "s")
        neg = p.string("tank_neg", "port")
        pos = p.string("tank_pos", "starboard")
        self.kp = p.number("kp", 0.0, 0.0, 1e8, "N m/m per rad")
        self.kd = p.number("kd", 3000.0, 0.0, 1e8, "N m s/m per rad")
        self.max_volume = p.number("max_volume", 0.05, 0.0, 1e4, "m^2/m", lo_open=True)
        max_flow = p.number("max_flow", 0.05, 0.0, 1e3, "m^2/s per m", lo_open=True)
        self.tau = p.number("volume_time_constant", 0.15, 0.0, 100.0, "s", lo_open=True)
        self.feedforward = p.number("feedforward", 1.0, 0.0, 2.0, "")
        margin = p.number("limit_margin", 0.05, 0.02, 0.45, "of the side-wall height",
                          lo_open=True)
        rate = p.number("rate", 20.0, 1.0, 1000.0, "Hz")
        self.imu_timeout = p.number("imu_timeout", 0.5, 0.0, 1e4, "s", lo_open=True)
        if self.tau < 2.0 / rate and "volume_time_constant" in p.values and "rate" in p.values:
            p.add_error("volume_time_constant: %g s is shorter than two control periods "
                        "(2 / rate = %g s): the volume servo would oscillate" % (
                            self.tau, 2.0 / rate))
        self.pump = TransferPump(self.sim_ns, neg, pos, max_flow, margin)
        if self.pump.setup(load_tanks(self.sim_ns), p):
            self.arm = self.pump.arm()
        p.finish()
        rospy.loginfo("%s: tanks '%s' (y = %.3f m) <-> '%s' (y = %.3f m): %.1f N m/m per "
                      "m^2/m moved; max_volume gives up to %.0f N m/m" % (
                          rospy.get_name(), neg, self.pump.neg.y, pos, self.pump.pos.y,
                          self.arm, self.arm * self.max_volume))

        self.sensor = RollSensor(self.sim_ns + "/imu")
        self.reset_state()
        self.loop = ControlLoop(rate, enabled, start_time, self.step, self.on_time_jump,
                                self.on_active)

    def reset_state(self):
        self.v0 = None          # transferred volume when the servo (re)started [m²/m]
        self.v_ref = None       # last reference [m²/m]
        self.v_ref_rate = 0.0   # its rate [m²/s per m]
        self.last_count = None  # IMU sample counter of v_ref
        self.last_stamp = None
        self.flowing = False

    def on_time_jump(self):
        self.sensor.forget()
        self.pump.forget()  # the simulator's reset stopped the pumps and zeroed the volumes
        self.reset_state()

    def on_active(self, active):
        if not active:
            self.pump.stop()
        self.reset_state()

    def step(self, now, dt):
        sample = self.sensor.latest()
        volume = self.pump.transferred_volume()
        if sample is None or volume is None:
            return
        stamp, alpha, alpha_dot, count = sample
        if now - stamp > self.imu_timeout:
            rospy.logwarn_throttle(5.0, "%s: no IMU sample for %.2f s: pumps stopped" % (
                rospy.get_name(), now - stamp))
            if self.flowing:
                self.pump.stop(now)
            self.reset_state()
            return
        if self.v0 is None:
            self.v0 = volume
        v_ref = clamp((self.kp * alpha + self.kd * alpha_dot) / self.arm,
                      -self.max_volume, self.max_volume)
        if count != self.last_count:  # a new IMU sample: differentiate the reference
            if self.v_ref is not None and stamp > self.last_stamp:
                self.v_ref_rate = (v_ref - self.v_ref) / (stamp - self.last_stamp)
            self.v_ref, self.last_count, self.last_stamp = v_ref, count, stamp
        q = (v_ref - (volume - self.v0)) / self.tau + self.feedforward * self.v_ref_rate
        self.pump.command(q, now)
        self.flowing = True


def main():
    rospy.init_node("anti_roll_tank_controller")
    controller = AntiRollTankController()
    # The simulator holds a pump command until the next one: stop both pumps on the way out.
    rospy.on_shutdown(controller.pump.stop)
    controller.loop.spin()


if __name__ == "__main__":
    main()
