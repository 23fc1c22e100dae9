#!/usr/bin/python3
"""rostest: the node publishes the core's incident wave, in scaled real time, and takes
sea-state changes through ~set_sea_state (bad requests rejected, nothing changed)."""
import math
import time
import unittest

import rospy
import rostest
from sloshing_vessel_sim.msg import SeaState, WaveProfile
from sloshing_vessel_sim.srv import SetSeaState

G = 9.80665


def airy(height, period, phase, y, t):
    w = 2 * math.pi / period
    k = w * w / G
    return 0.5 * height * math.cos(w * t - k * y + phase)


class WaveNodeTest(unittest.TestCase):
    def setUp(self):
        self.msgs = []
        self.sub = rospy.Subscriber("/vessel_sim/wave_profile", WaveProfile, self.msgs.append)

    def wait_for(self, predicate, timeout=30.0):
        end = time.time() + timeout
        while time.time() < end and not rospy.is_shutdown():
            if self.msgs and predicate(self.msgs[-1]):
                return self.msgs[-1]
            time.sleep(0.02)
        self.fail("timed out waiting for a wave_profile message")

    def assert_profile(self, msg, height, period, phase):
        self.assertEqual(len(msg.y), 41)
        for y, eta in zip(msg.y, msg.eta):
            self.assertAlmostEqual(eta, airy(height, period, phase, y, msg.sim_time), delta=1e-9)

    def test_profile_scaling_and_sea_state_changes(self):
        first = self.wait_for(lambda m: m.sim_time > 1.0)
        self.assert_profile(first, 0.04, 1.3, 0.4)
        self.assertEqual(first.header.frame_id, "world")

        # Real-time factor 2: simulated time advances twice as fast as wall time.
        t0_wall, t0_sim = time.time(), self.msgs[-1].sim_time
        time.sleep(3.0)
        ratio = (self.msgs[-1].sim_time - t0_sim) / (time.time() - t0_wall)
        self.assertGreater(ratio, 1.6)
        self.assertLess(ratio, 2.4)

        rospy.wait_for_service("/vessel_sim/set_sea_state", timeout=10)
        set_sea_state = rospy.ServiceProxy("/vessel_sim/set_sea_state", SetSeaState)
        bad = SeaState(type="regular", direction=1, ramp_time=0.5, height=-1.0, period=0.0)
        res = set_sea_state(bad)
        self.assertFalse(res.success)
        self.assertIn("sea_state.height: value -1", res.message)
        self.assertIn("sea_state.period: value 0", res.message)
        time.sleep(0.5)
        self.assert_profile(self.msgs[-1], 0.04, 1.3, 0.4)  # nothing changed

        good = SeaState(type="regular", direction=1, ramp_time=0.5, height=0.02, period=1.0,
                        phase=0.0)
        res = set_sea_state(good)
        self.assertTrue(res.success, res.message)
        t_change = self.msgs[-1].sim_time
        latest = self.wait_for(lambda m: m.sim_time > t_change + 2.0)
        self.assert_profile(latest, 0.02, 1.0, 0.0)

        state = rospy.wait_for_message("/vessel_sim/sea_state", SeaState, timeout=5)
        self.assertAlmostEqual(state.height, 0.02)


if __name__ == "__main__":
    rospy.init_node("test_wave_node")
    rostest.rosrun("sloshing_vessel_sim", "wave_node", WaveNodeTest)
