#!/usr/bin/python3
"""rostest: a node started with a bad configuration exits non-zero and its log names every
bad key with its value and allowed range."""
import subprocess
import unittest

import rospy
import rostest
from catkin.find_in_workspaces import find_in_workspaces


class BadConfigTest(unittest.TestCase):
    def test_refuses_to_start_listing_every_error(self):
        ns = "/bad_vessel_sim"
        rospy.set_param(ns + "/real_time_factor", 0.0)
        rospy.set_param(ns + "/waves/type", "regular")
        rospy.set_param(ns + "/waves/height", -1.0)
        rospy.set_param(ns + "/waves/period", 1.3)
        rospy.set_param(ns + "/simulation/time_step", "fast")
        rospy.set_param(ns + "/waves/heigth", 0.1)
        rospy.set_param(ns + "/base_frame", "")
        rospy.set_param(ns + "/loads_rate", 500.0)
        rospy.set_param(ns + "/control_wrench_timeout", -1.0)
        rospy.set_param(ns + "/imu/position", [0.5])
        exe = find_in_workspaces(project="sloshing_vessel_sim", path="vessel_sim_node",
                                 first_match_only=True)
        self.assertTrue(exe, "vessel_sim_node not found in the workspace")
        proc = subprocess.run([exe[0], "__name:=bad_vessel_sim"], capture_output=True,
                              text=True, timeout=60)
        out = proc.stdout + proc.stderr
        self.assertEqual(proc.returncode, 2, out)
        self.assertIn("refusing to start", out)
        self.assertIn("real_time_factor: value 0 is outside the allowed range [0.01, 1000]", out)
        self.assertIn("waves.height: value -1 is outside the allowed range (0, 30] m", out)
        self.assertIn("simulation.time_step: expected a number, got 'fast'", out)
        self.assertIn("waves.heigth: unknown key", out)
        self.assertIn("base_frame: must not be empty", out)
        self.assertIn("loads_rate: value 500 is outside the allowed range [0, 100] Hz", out)
        self.assertIn("control_wrench_timeout: value -1 is outside the allowed range [0, 10000] s",
                      out)
        self.assertIn("imu.position: must be a list [y, z] of 2 numbers (body frame, m), got 1",
                      out)


if __name__ == "__main__":
    rospy.init_node("test_bad_config")
    rostest.rosrun("sloshing_vessel_sim", "bad_config", BadConfigTest)
