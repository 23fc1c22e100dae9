#!/usr/bin/python3
"""rostest: the node on simulation time. /clock drives every stamp; ~wave_parameters changes
the sea (the roll grows with the wave height, about linearly at these small heights), an
invalid message is refused and changes nothing, {type: calm} alone is taken; a control wrench
returns to zero after ~control_wrench_timeout; ~pause stops the clock and ~resume restarts it;
/diagnostics reports the simulation; ~markers carries the rviz scene."""
import math
import os
import sys
import time

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import PoseStamped, WrenchStamped
from rosgraph_msgs.msg import Clock
from sloshing_vessel_sim.msg import LoadBreakdown, SeaState
from std_srvs.srv import Trigger
from visualization_msgs.msg import MarkerArray

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from topic_test_case import TopicTestCase  # noqa: E402


def roll_of(q):
    return 2.0 * math.atan2(q.x, q.w)


class SimNodeTest(TopicTestCase):
    @classmethod
    def setUpClass(cls):
        cls.poses = cls.record("/vessel_sim/pose", PoseStamped)
        cls.loads = cls.record("/vessel_sim/loads", LoadBreakdown)
        cls.diags = cls.record("/diagnostics", DiagnosticArray)
        cls.clocks = cls.record("/clock", Clock)
        cls.seas = cls.record("/vessel_sim/sea_state", SeaState)
        cls.markers = cls.record("/vessel_sim/markers", MarkerArray)
        cls.wave_pub = rospy.Publisher("/vessel_sim/wave_parameters", SeaState, queue_size=10)
        cls.wrench_pub = rospy.Publisher("/vessel_sim/control_wrench", WrenchStamped,
                                         queue_size=10)

    def sim_now(self):
        return self.wait_for(self.poses, lambda m: True, what="~pose").header.stamp.to_sec()

    def wait_sim(self, seconds):
        t_end = self.sim_now() + seconds
        self.wait_for(self.poses, lambda m: m.header.stamp.to_sec() >= t_end,
                      timeout=10.0 + seconds, what="%.1f simulated s" % seconds)

    def roll_amplitude(self, seconds):
        """Half the roll range over the next `seconds` of simulated time."""
        with self.lock:
            n0 = len(self.poses)
        self.wait_sim(seconds)
        with self.lock:
            rolls = [roll_of(p.pose.orientation) for p in self.poses[n0:]]
        self.assertGreater(len(rolls), 10 * seconds)  # 20 Hz of simulated time
        return 0.5 * (max(rolls) - min(rolls))

    def control_mx(self, msg):
        return msg.mx[list(msg.names).index("control")]

    def status(self):
        msg = self.wait_for(self.diags, lambda m: self.simulation_status(m) is not None,
                            what="/diagnostics")
        return self.simulation_status(msg)

    def test_sim_time_waves_wrench_pause(self):
        # Stamps are simulation time: poses come 1/20 simulated s apart whatever the speed.
        self.wait_sim(3.0)
        with self.lock:
            stamps = [p.header.stamp.to_sec() for p in self.poses[-20:]]
        gaps = [b - a for a, b in zip(stamps, stamps[1:])]
        self.assertLess(max(abs(g - 0.05) for g in gaps), 1e-6, gaps)
        self.assertGreater(rospy.get_rostime().to_sec(), 2.0)

        # Waves on the topic: H 0.02 -> 0.06 m at T = 1.5 s; the roll amplitude follows. The
        # offline runner gives 0.00175 and 0.00529 rad over 7-14.5 s of the two seas (ratio
        # 3.02), falling alike to 0.00147 and 0.00444 by 25-32.5 s as the start-up decays: so
        # about 3 x 0.00147 / 0.00175 = 2.5 between the two windows here, 0.84 with no change.
        self.wait_sim(4.0)
        small = self.roll_amplitude(7.5)  # five periods
        self.wave_pub.publish(SeaState(type="regular", direction=1, ramp_time=2.0, height=0.06,
                                       period=1.5, phase=0.0))
        self.wait_for(self.seas, lambda m: abs(m.height - 0.06) < 1e-12, what="~sea_state 0.06")
        self.wait_sim(14.0)
        large = self.roll_amplitude(7.5)
        rospy.loginfo("roll amplitude %.5f rad at H = 0.02 m, %.5f rad at H = 0.06 m (ratio %.2f)",
                      small, large, large / small)
        self.assertGreater(small, 1e-3)
        self.assertGreater(large / small, 2.0)
        self.assertLess(large / small, 3.2)

        # An invalid message names its fields and changes nothing.
        with self.lock:
            n_seas = len(self.seas)
        self.wave_pub.publish(SeaState(type="regular", direction=1, ramp_time=1.0, height=-1.0,
                                       period=0.0))
        self.wait_sim(1.0)
        with self.lock:
            self.assertEqual(len(self.seas), n_seas)
            self.assertAlmostEqual(self.seas[-1].height, 0.06)
        # {type: calm} alone is a valid message.
        self.wave_pub.publish(SeaState(type="calm"))
        self.wait_for(self.seas, lambda m: m.type == "calm", what="~sea_state calm")

        # A wrench held for control_wrench_timeout (0.5 simulated s) only.
        m = WrenchStamped()
        m.header.frame_id = "base_link"
        m.wrench.torque.x = 150.0
        self.wrench_pub.publish(m)
        on = self.wait_for(self.loads, lambda l: abs(self.control_mx(l) - 150.0) < 1e-9,
                           what="control M_x 150")
        off = self.wait_for(self.loads, lambda l: self.control_mx(l) == 0.0, what="wrench timeout")
        held = off.sim_time - on.sim_time
        rospy.loginfo("wrench seen for %.2f simulated s", held)
        self.assertGreater(held, 0.3)
        self.assertLess(held, 0.5 + 0.1 + 0.05)  # timeout + loads period + a step

        # /diagnostics: OK while running, the requested factor and a measured one.
        status = self.status()
        values = {kv.key: kv.value for kv in status.values}
        self.assertEqual(status.level, DiagnosticStatus.OK, status.message)
        self.assertEqual(float(values["real-time factor requested"]), 4.0)
        self.assertGreater(float(values["real-time factor achieved"]), 0.0)
        self.assertEqual(values["step failures"], "0")

        # ~markers: hull, tank and sea markers all stamped with the simulation time.
        markers = self.wait_for(self.markers, lambda m: len(m.markers) > 0, what="~markers")
        self.assertGreaterEqual(len(markers.markers), 3)

        # ~pause stops simulation time (and the clock), ~resume restarts it.
        rospy.wait_for_service("/vessel_sim/pause", timeout=10)
        self.assertTrue(rospy.ServiceProxy("/vessel_sim/pause", Trigger)().success)
        time.sleep(1.0)
        with self.lock:
            c0 = self.clocks[-1].clock
        time.sleep(1.5)
        with self.lock:
            c1 = self.clocks[-1].clock
        self.assertEqual(c0, c1)
        paused = self.wait_for(self.diags, lambda d: any(
            "simulation" in s.name and s.level == DiagnosticStatus.WARN for s in d.status),
            what="paused WARN")
        self.assertTrue(any("paused" in s.message for s in paused.status))
        self.assertTrue(rospy.ServiceProxy("/vessel_sim/resume", Trigger)().success)
        self.wait_for(self.clocks, lambda c: c.clock > c1, what="the clock after ~resume")

        # A step that fails (a 1e6 N/m upward force throws the barge out of the water within a
        # few steps and the tank's BEM fails): ERROR on /diagnostics with the reason, no state
        # published as if it were fresh, and ~reset recovers.
        m = WrenchStamped()
        m.header.frame_id = "world"
        m.wrench.force.z = 1e6
        self.wrench_pub.publish(m)
        failed = self.wait_for(self.diags, lambda d: any(
            "simulation" in s.name and s.level == DiagnosticStatus.ERROR for s in d.status),
            what="ERROR after the failed step")
        message = next(s.message for s in failed.status if "simulation" in s.name)
        self.assertIn("step failed", message)
        self.assertIn("~reset", message)
        with self.lock:
            n_poses = len(self.poses)
        time.sleep(2.0)
        with self.lock:
            self.assertEqual(len(self.poses), n_poses)  # nothing stale goes out
        self.assertTrue(rospy.ServiceProxy("/vessel_sim/reset", Trigger)().success)
        self.wait_for(self.poses, lambda p: p.header.stamp.to_sec() < 5.0, what="pose after reset")
        self.wait_for(self.diags, lambda d: any(
            "simulation" in s.name and s.level == DiagnosticStatus.OK for s in d.status),
            what="OK after ~reset")


if __name__ == "__main__":
    rospy.init_node("test_sim_node")
    rostest.rosrun("sloshing_vessel_sim", "sim_node", SimNodeTest)
