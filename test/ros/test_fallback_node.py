#!/usr/bin/python3
"""rostest: a tank whose BEM cannot go on does not stop the node (docs/tank_flow.md, "Reduced
model"). The default barge in regular waves H 0.2 m, T 2.4 s: before t = 27.5 s the tank is on
its BEM and /diagnostics is OK; after it the tank runs on its reduced model,
TankFreeSurface.reduced_model is true, /diagnostics WARNs naming the tank with the switch's
time and reason, and simulation time goes on."""
import math
import os
import sys

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import PoseStamped
from sloshing_vessel_sim.msg import TankFreeSurface

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from topic_test_case import TopicTestCase  # noqa: E402


class FallbackNodeTest(TopicTestCase):
    @classmethod
    def setUpClass(cls):
        cls.poses = cls.record("/vessel_sim/pose", PoseStamped)
        cls.diags = cls.record("/diagnostics", DiagnosticArray)
        cls.surfaces = cls.record("/vessel_sim/tank/tank1/free_surface", TankFreeSurface)

    def test_the_tank_goes_on_on_its_reduced_model(self):
        early = self.wait_for(self.surfaces, lambda m: m.sim_time > 5.0, timeout=60,
                              what="the free surface at t > 5 s")
        self.assertFalse(early.reduced_model)
        switched = self.wait_for(self.surfaces, lambda m: m.reduced_model, timeout=60,
                                 what="the tank on its reduced model")
        self.assertGreater(switched.sim_time, 20.0)
        self.assertLess(switched.sim_time, 40.0)
        # (a WARN for falling behind the requested real-time factor takes precedence)
        warn = self.wait_for(self.diags, lambda d: (
            self.simulation_status(d) is not None and
            self.simulation_status(d).level == DiagnosticStatus.WARN and
            "reduced model" in self.simulation_status(d).message),
            what="the reduced-model WARN on /diagnostics")
        status = self.simulation_status(warn)
        self.assertIn("tank tank1 runs on its reduced model", status.message)
        values = {kv.key: kv.value for kv in status.values}
        self.assertEqual(values["tank tank1: model"], "reduced (modal)")
        self.assertIn("to the reduced model: vessel: step at t = ",
                      values["tank tank1: last model switch"])
        # Simulation time goes on, and the barge stays upright (the BEM reached 0.33 rad).
        t_switch = switched.sim_time
        later = self.wait_for(self.poses, lambda p: p.header.stamp.to_sec() > t_switch + 5.0,
                              timeout=60, what="poses 5 simulated s after the switch")
        q = later.pose.orientation
        self.assertLess(abs(2.0 * math.atan2(q.x, q.w)), 0.6)


if __name__ == "__main__":
    rospy.init_node("test_fallback_node")
    rostest.rosrun("sloshing_vessel_sim", "fallback_node", FallbackNodeTest)
