#!/usr/bin/python3
"""rostest: the anti-roll moment controller (nodes/anti_roll_moment_controller.py) at least
halves the roll RMS of the default barge in the seeded irregular sea at its roll resonance.

Run 0: controller disabled, roll measured over simulation time [T0, T1). Then the controller
is enabled and the simulator reset (time jumps back to 0; the same seed gives the same sea),
and run 1 measures the same window with the controller on. The wrench it sent in run 1 stays
within max_moment and max_moment_rate and is in body axes; it sent nothing while disabled."""
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))

import rospy  # noqa: E402
import rostest  # noqa: E402

from controller_test_util import Recorder, call_trigger, set_enabled  # noqa: E402

NODE = "/anti_roll_moment_controller"
T0, T1 = 10.0, 60.0   # measurement window [s] of simulation time (the sea ramps up over 9 s)
WALL = 100.0          # wall-clock bound of each run [s] (5x real time: ~12 s)
MAX_FRACTION = 0.5    # controlled / uncontrolled roll RMS (measured: see docs/controllers.md)


class AntiRollMomentTest(unittest.TestCase):
    def test_roll_reduction(self):
        rec = Recorder()
        max_moment = rospy.get_param(NODE + "/max_moment")
        max_rate = rospy.get_param(NODE + "/max_moment_rate")

        rec.wait_sim(T1, 0, WALL)
        off = rec.run(0)
        rms_off, std_off = off.roll_rms(T0, T1), off.roll_std(T0, T1)
        self.assertEqual(len(off.wrenches), 0, "the disabled controller sent a wrench")

        set_enabled(NODE, True)
        call_trigger("/vessel_sim/reset")
        rec.wait_sim(T1, 1, WALL)
        on = rec.run(1)
        rms_on, std_on = on.roll_rms(T0, T1), on.roll_std(T0, T1)
        fraction = rms_on / rms_off
        rospy.loginfo("roll RMS over t = %g..%g s: %.5f rad (%.3f deg) without, %.5f rad "
                      "(%.3f deg) with the controller: fraction %.3f (about the mean: %.5f / "
                      "%.5f = %.3f)", T0, T1, rms_off, math.degrees(rms_off), rms_on,
                      math.degrees(rms_on), fraction, std_off, std_on, std_on / std_off)
        # The sea does excite the roll (else the comparison proves nothing) ...
        self.assertGreater(rms_off, 0.03)
        # ... and the controller at least halves it.
        self.assertLess(fraction, MAX_FRACTION)

        # The wrench of run 1: body axes, torque.x only, within the actuator's limits.
        w = [m for m in on.wrenches if m.header.stamp.to_sec() < T1]
        self.assertGreater(len(w), 0.8 * 20.0 * T1, "the controller sent too few wrenches")
        moments = [m.wrench.torque.x for m in w]
        peak = max(abs(x) for x in moments)
        worst_rate = 0.0
        for a, b in zip(w, w[1:]):
            dt = (b.header.stamp - a.header.stamp).to_sec()
            if dt > 0:
                worst_rate = max(worst_rate, abs(b.wrench.torque.x - a.wrench.torque.x) / dt)
        rospy.loginfo("moment: %d messages, peak %.1f N m/m (limit %g), RMS %.1f N m/m, "
                      "fastest change %.0f N m/m/s (limit %g)", len(w), peak, max_moment,
                      math.sqrt(sum(x * x for x in moments) / len(moments)), worst_rate,
                      max_rate)
        for m in w:
            self.assertIn(m.header.frame_id, ("base_link", ""))
            self.assertEqual((m.wrench.force.x, m.wrench.force.y, m.wrench.force.z,
                              m.wrench.torque.y, m.wrench.torque.z), (0.0,) * 5)
        self.assertLessEqual(peak, max_moment + 1e-9)
        self.assertAlmostEqual(peak, max_moment, delta=1e-9, msg="saturation never reached")
        self.assertLessEqual(worst_rate, max_rate * (1 + 1e-6))


if __name__ == "__main__":
    rospy.init_node("test_anti_roll_moment")
    rostest.rosrun("sloshing_vessel_sim", "anti_roll_moment", AntiRollMomentTest)
