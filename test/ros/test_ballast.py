#!/usr/bin/python3
"""rostest: the ballast controller (nodes/ballast_controller.py) levels a steady heel of >= 3 deg
to below 0.3 deg by pumping between the two side tanks, within its pump limits; it stops at a
tank limit without the simulator refusing, its integrator does not wind up there, and a
simulator ~reset puts it back to idle until its start_time (ballast.test has the numbers).

Heel = the mean roll over five wave periods (regular waves of 1.8 s), simulation time; the
settling time is where that mean (centred) stays below the bound."""
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))

import rospy  # noqa: E402
import rostest  # noqa: E402
from geometry_msgs.msg import WrenchStamped  # noqa: E402

from controller_test_util import (Recorder, call_trigger,  # noqa: E402
                                  simulator_pump_refusals)

NODE = "/ballast_controller"
PERIOD = 1.8                  # wave period [s] (config/two_side_tanks.yaml)
WINDOW = 5 * PERIOD           # heel = mean roll over this long [s]
START = 20.0                  # the controller's start_time [s]
SETTLED = 60.0                # heel checked over [SETTLED - WINDOW, SETTLED) [s]
EXTRA_ON, EXTRA_OFF = 62.0, 92.0   # the extra heeling moment [s]
BACK = 20.0                   # anti-windup: the heel is below 0.3 deg again this long after
                              # EXTRA_OFF [s] (measured 14 s; integrating through the 30 s at
                              # the limit instead leaves -2.4 deg for more than 25 s)
RECOVER = 25.0                # and over [EXTRA_OFF + RECOVER - WINDOW, EXTRA_OFF + RECOVER) [s]
EXTRA = 2600.0                # [N m/m]
WALL = 150.0
DEG = math.pi / 180.0


def heel(run, t_end):
    return run.mean_roll(t_end - WINDOW, t_end)


def settling_time(run, t_from, t_to, bound):
    """First time in [t_from, t_to - WINDOW/2] from which on the heel (mean roll over WINDOW,
    centred) stays below bound [s]."""
    imu = [(t, a) for t, a, _ in run.imu if t_from - WINDOW <= t < t_to]
    n = max(1, int(round(WINDOW / 0.05)))
    settled = None
    for i in range(n, len(imu)):
        centre = 0.5 * (imu[i - n][0] + imu[i - 1][0])
        if centre < t_from:
            continue
        m = sum(a for _, a in imu[i - n:i]) / n
        if abs(m) >= bound:
            settled = None
        elif settled is None:
            settled = centre
    return settled if settled is not None else float("inf")


class BallastTest(unittest.TestCase):
    def send_extra(self, pub, mx):
        w = WrenchStamped()
        w.header.stamp = rospy.Time.now()
        w.header.frame_id = "world"
        w.wrench.torque.x = mx
        pub.publish(w)

    def test_levels_heel(self):
        neg = rospy.get_param(NODE + "/tank_neg")
        pos = rospy.get_param(NODE + "/tank_pos")
        max_flow = rospy.get_param(NODE + "/max_flow")
        margin = rospy.get_param(NODE + "/limit_margin")
        tanks = {t["name"]: t for t in rospy.get_param("/vessel_sim/tanks")}
        rec = Recorder(tanks=(neg, pos))
        wrench_pub = rospy.Publisher("/vessel_sim/control_wrench", WrenchStamped, queue_size=2,
                                     latch=True)

        # (1) Before the controller starts: a steady heel >= 3 deg and no pumping.
        rec.wait_sim(START - 0.2, 0, WALL)
        run = rec.run(0)
        before = heel(run, START - 0.2)
        rospy.loginfo("heel before the controller: %.3f deg", before / DEG)
        self.assertGreaterEqual(before, 3.0 * DEG)
        self.assertTrue(all(q == 0.0 for t, q in run.pump_cmds.get(pos, []) if t < START - 0.2))

        # (2) Levelled: < 0.3 deg by SETTLED; the settling time is logged.
        rec.wait_sim(SETTLED, 0, WALL)
        after = heel(run, SETTLED)
        settle = settling_time(run, START, SETTLED, 0.3 * DEG)
        moved = [m for m in run.surfaces[pos] if m.sim_time < SETTLED][-1].pumped_volume
        rospy.loginfo("heel after: %.4f deg over t = %.1f..%.1f s; below 0.3 deg from t = %.2f s "
                      "(%.2f s after the start); %.4f m^2/m moved", after / DEG,
                      SETTLED - WINDOW, SETTLED, settle, settle - START, moved)
        self.assertLess(abs(after), 0.3 * DEG)
        self.assertLess(settle - START, 30.0)

        # (3) More heeling moment than the tanks can take within limit_margin: the transfer
        # stops at the port tank's limit, which the simulator never has to enforce.
        rec.wait_sim(EXTRA_ON, 0, WALL)
        self.send_extra(wrench_pub, EXTRA)
        rec.wait_sim(EXTRA_OFF, 0, WALL)
        stuck = heel(run, EXTRA_OFF)
        self.send_extra(wrench_pub, 0.0)
        rec.wait_sim(EXTRA_OFF + RECOVER, 0, WALL)
        t_neg = tanks[neg]
        low = min(t_neg["fill_depth"] + min(m.pumped_volume / t_neg["breadth"], m.eta_wall_neg,
                                            m.eta_wall_pos)
                  for m in run.surfaces[neg] if EXTRA_ON <= m.sim_time < EXTRA_OFF)
        overshoot = min(a for t, a, _ in run.imu if EXTRA_OFF <= t < EXTRA_OFF + RECOVER)
        at_limit = [m for m in run.surfaces[pos] if m.sim_time < EXTRA_OFF][-1].pumped_volume
        reversed_at = min((t for t, q in run.pump_cmds.get(pos, []) if t >= EXTRA_OFF and q < 0),
                          default=float("inf"))
        recovered = heel(run, EXTRA_OFF + RECOVER)
        back = settling_time(run, EXTRA_OFF, EXTRA_OFF + RECOVER, 0.3 * DEG)
        rospy.loginfo("extra %.0f N m/m: heel %.3f deg at the tank limit (%.4f m^2/m moved, "
                      "port down to %.4f m, limit %.3f m); removed at t = %.1f s: pump reversed "
                      "%.2f s after, roll down to %.3f deg, heel below 0.3 deg %.2f s after, "
                      "%.4f deg over t = %.1f..%.1f s", EXTRA, stuck / DEG, at_limit, low,
                      margin * t_neg["height"],
                      EXTRA_OFF, reversed_at - EXTRA_OFF, overshoot / DEG, back - EXTRA_OFF,
                      recovered / DEG, EXTRA_OFF + RECOVER - WINDOW, EXTRA_OFF + RECOVER)
        self.assertGreater(stuck, 1.0 * DEG)  # it could not level this one ...
        self.assertGreater(low, 0.02 * t_neg["height"] + 0.05)  # ... and stopped at its margin
        self.assertLess(low, margin * t_neg["height"] + 0.01)
        # No wound-up integrator holding the flow towards the limit once the load has gone.
        self.assertLess(back - EXTRA_OFF, BACK)
        self.assertLess(abs(recovered), 0.3 * DEG)

        # Pump limits over the whole run: applied |q| <= max_flow on both, never refused
        # (applied = commanded, seen as equal and opposite flows), commands equal and opposite.
        sp = {round(m.sim_time, 3): m for m in run.surfaces[pos]}
        sn = {round(m.sim_time, 3): m for m in run.surfaces[neg]}
        common = sorted(set(sp) & set(sn))
        self.assertGreater(len(common), 0.8 * 20 * (EXTRA_OFF + RECOVER))
        unequal = 0
        for t in common:
            self.assertLessEqual(abs(sp[t].pump_flow), max_flow + 1e-12)
            self.assertLessEqual(abs(sn[t].pump_flow), max_flow + 1e-12)
            if sp[t].pump_flow != -sn[t].pump_flow:
                unequal += 1
        last = common[-1]
        imbalance = sp[last].pumped_volume + sn[last].pumped_volume
        rospy.loginfo("pump: %d samples, %d with unequal applied flows (a command taken by one "
                      "tank a step before the other); pair total %.2e m^2/m", len(common),
                      unequal, imbalance)
        self.assertLess(unequal, 0.02 * len(common))
        self.assertLess(abs(imbalance), 1e-3)
        cmds = run.pump_cmds.get(pos, [])
        self.assertGreater(len(cmds), 0)
        self.assertLessEqual(max(abs(q) for _, q in cmds), max_flow)

        refusals = simulator_pump_refusals()
        if refusals is None:
            rospy.logwarn("no \"pump refusals\" on /diagnostics: not checked")
        else:
            self.assertEqual(refusals, 0, "the simulator refused pump commands")

        # (4) ~reset: time back to 0, the controller idle (filter and integrator reset) until
        # its start_time, the heel building up again.
        call_trigger("/vessel_sim/reset")
        rec.wait_sim(START - 0.2, 1, WALL)
        again = rec.run(1)
        self.assertGreaterEqual(heel(again, START - 0.2), 3.0 * DEG)
        early = [m for m in again.surfaces[pos] if 1.0 <= m.sim_time < START - 0.2]
        self.assertGreater(len(early), 0)
        self.assertTrue(all(m.pump_flow == 0.0 for m in early), "pumping before start_time")


if __name__ == "__main__":
    rospy.init_node("test_ballast")
    rostest.rosrun("sloshing_vessel_sim", "ballast", BallastTest)
