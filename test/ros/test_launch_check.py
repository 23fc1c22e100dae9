#!/usr/bin/python3
"""rostest, run by package name: every launch file of the package resolves by name
(`roslaunch --files sloshing_vessel_sim X.launch` names exactly one file), and sim.launch as
the README starts it publishes /clock, the pose, the tf and the rviz markers."""
import os
import subprocess
import time
import unittest

import rospkg
import rospy
import rostest
from geometry_msgs.msg import PoseStamped
from rosgraph_msgs.msg import Clock
from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import MarkerArray

PKG = "sloshing_vessel_sim"


class LaunchCheck(unittest.TestCase):
    def test_launch_files_resolve_by_name(self):
        launch_dir = os.path.join(rospkg.RosPack().get_path(PKG), "launch")
        names = sorted(f for f in os.listdir(launch_dir) if f.endswith(".launch"))
        self.assertIn("sim.launch", names)
        for name in names:
            proc = subprocess.run(["roslaunch", "--files", PKG, name], capture_output=True,
                                  text=True, timeout=60)
            self.assertEqual(proc.returncode, 0, name + ": " + proc.stdout + proc.stderr)
            files = proc.stdout.split()  # the file and those it includes (a set: any order)
            self.assertEqual(sum(f.endswith("/launch/" + name) for f in files), 1, (name, files))

    def test_sim_launch_publishes(self):
        for topic, cls in (("/clock", Clock), ("/vessel_sim/pose", PoseStamped),
                           ("/tf", TFMessage), ("/vessel_sim/markers", MarkerArray)):
            start = time.time()
            msg = rospy.wait_for_message(topic, cls, timeout=60.0)
            rospy.loginfo("%s after %.1f s", topic, time.time() - start)
            self.assertIsNotNone(msg)
        self.assertTrue(rospy.get_param("/use_sim_time"))
        self.assertGreater(rospy.get_rostime().to_sec(), 0.0)


if __name__ == "__main__":
    rospy.init_node("test_launch_check")
    rostest.rosrun(PKG, "launch_check", LaunchCheck)
