#!/usr/bin/python3
"""Active anti-roll moment (fin stabilisers or a gyro stabiliser) for the simulated section.

Feedback from the simulator's ~imu (roll α from the orientation, roll rate α̇ from
angular_velocity.x):

    M_x = −(kp α + kd α̇)                       [N m/m]

limited to |M_x| ≤ max_moment and |dM_x/dt| ≤ max_moment_rate (the actuator), computed at
`rate` Hz of ROS time (simulation time under /use_sim_time) and sent as a body-axes
geometry_msgs/WrenchStamped (torque.x) on <sim_ns>/control_wrench. The simulator drops the
wrench after its ~control_wrench_timeout without a message, so a stopped controller leaves no
moment behind. `kd` adds roll damping (the main effect near the roll resonance), `kp` roll
stiffness (it shifts the resonance up and reduces a steady heel).

Parameters (private, defaults and ranges: config/controllers/anti_roll_moment.yaml); a bad or
unknown one stops the node at start (exit 2) with every problem named.
Services: ~enable (std_srvs/SetBool) switches the controller on and off (off: a zero wrench,
then nothing). A simulator ~reset (time jumps back to 0) resets the actuator state.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))

import rospy  # noqa: E402
from geometry_msgs.msg import WrenchStamped  # noqa: E402

from vessel_control_common import ControlLoop, PrivateParams, RollSensor, clamp  # noqa: E402


class AntiRollMomentController:
    def __init__(self):
        p = PrivateParams()
        self.sim_ns = p.string("sim_ns", "/vessel_sim").rstrip("/")
        enabled = p.boolean("enabled", True)
        start_time = p.number("start_time", 0.0, 0.0, 1e6, "s")
        self.kp = p.number("kp", 0.0, 0.0, 1e8, "N m/m per rad")
        self.kd = p.number("kd", 1500.0, 0.0, 1e8, "N m s/m per rad")
        self.max_moment = p.number("max_moment", 500.0, 0.0, 1e9, "N m/m", lo_open=True)
        self.max_rate = p.number("max_moment_rate", 5000.0, 0.0, 1e12, "N m/m/s", lo_open=True)
        rate = p.number("rate", 20.0, 1.0, 1000.0, "Hz")
        self.imu_timeout = p.number("imu_timeout", 0.5, 0.0, 1e4, "s", lo_open=True)
        self.frame_id = p.string("frame_id", "base_link", non_empty=False)
        if self.kp == 0.0 and self.kd == 0.0 and "kp" in p.values and "kd" in p.values:
            p.add_error("kp, kd: both are 0 (the controller would do nothing); set kd > 0")
        p.finish()

        self.sensor = RollSensor(self.sim_ns + "/imu")
        self.pub = rospy.Publisher(self.sim_ns + "/control_wrench", WrenchStamped, queue_size=2)
        self.moment = 0.0
        self.publishing = False
        self.loop = ControlLoop(rate, enabled, start_time, self.step, self.on_time_jump,
                                self.on_active)

    def publish(self, moment, stamp=None):
        msg = WrenchStamped()
        msg.header.stamp = rospy.Time.now() if stamp is None else rospy.Time.from_sec(stamp)
        msg.header.frame_id = self.frame_id
        msg.wrench.torque.x = moment
        self.pub.publish(msg)

    def release(self):
        """Zero moment now (instead of waiting for the simulator's wrench timeout)."""
        self.moment = 0.0
        if self.publishing:
            self.publish(0.0)
        self.publishing = False

    def on_time_jump(self):
        self.sensor.forget()
        self.moment = 0.0
        self.publishing = False  # the simulator's reset cleared its wrench

    def on_active(self, active):
        if not active:
            self.release()

    def target(self, alpha, alpha_dot):
        return -(self.kp * alpha + self.kd * alpha_dot)

    def step(self, now, dt):
        sample = self.sensor.latest()
        if sample is None:
            return
        stamp, alpha, alpha_dot, _ = sample
        if now - stamp > self.imu_timeout:
            rospy.logwarn_throttle(5.0, "%s: no IMU sample for %.2f s (imu_timeout %.2f s): "
                                   "moment released" % (rospy.get_name(), now - stamp,
                                                        self.imu_timeout))
            self.release()
            return
        step = self.max_rate * max(dt, 0.0)
        wanted = clamp(self.target(alpha, alpha_dot), -self.max_moment, self.max_moment)
        self.moment = clamp(wanted, self.moment - step, self.moment + step)
        self.publish(self.moment, now)
        self.publishing = True


def main():
    rospy.init_node("anti_roll_moment_controller")
    controller = AntiRollMomentController()
    rospy.on_shutdown(controller.release)  # (the simulator's wrench timeout would do it too)
    controller.loop.spin()


if __name__ == "__main__":
    main()
