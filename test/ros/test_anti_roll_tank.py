#!/usr/bin/python3
"""rostest: the active anti-roll tank (nodes/anti_roll_tank_controller.py) cuts the roll of the
two-side-tank barge in the seeded irregular sea near its roll resonance to below MAX_FRACTION
of the uncontrolled roll (RMS about the mean heel over the same simulation-time window).

Run 0: controller disabled. Then it is enabled and the simulator reset (time back to 0, the same
sea), and run 1 measures again. In run 1 the pump commands come in equal and opposite pairs
within max_flow, the flows the simulator applied stay within max_flow, the pair's total volume
is conserved (a transfer), no tank was refused, and both stay clear of their limits."""
import difflib
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))

import rospy  # noqa: E402
import rostest  # noqa: E402

from controller_test_util import (Recorder, call_trigger, set_enabled,  # noqa: E402
                                  simulator_pump_refusals)

NODE = "/anti_roll_tank_controller"
T0, T1 = 10.0, 60.0
WALL = 100.0
# Measured 0.245 over this window (docs/controllers.md); with the controller off it is 1.000.
MAX_FRACTION = 0.35


class AntiRollTankTest(unittest.TestCase):
    def test_roll_reduction(self):
        neg = rospy.get_param(NODE + "/tank_neg")
        pos = rospy.get_param(NODE + "/tank_pos")
        max_flow = rospy.get_param(NODE + "/max_flow")
        tanks = {t["name"]: t for t in rospy.get_param("/vessel_sim/tanks")}
        rec = Recorder(tanks=(neg, pos))

        rec.wait_sim(T1, 0, WALL)
        off = rec.run(0)
        std_off, rms_off = off.roll_std(T0, T1), off.roll_rms(T0, T1)
        for name in (neg, pos):
            self.assertEqual(off.pump_cmds.get(name, []), [], "disabled controller pumped")

        set_enabled(NODE, True)
        call_trigger("/vessel_sim/reset")
        rec.wait_sim(T1, 1, WALL)
        on = rec.run(1)
        std_on, rms_on = on.roll_std(T0, T1), on.roll_rms(T0, T1)
        fraction = std_on / std_off
        summary = ("roll over t = %g..%g s, RMS about the mean: %.5f rad (%.3f deg) without, "
                   "%.5f rad (%.3f deg) with the controller: fraction %.3f (plain RMS %.5f / "
                   "%.5f = %.3f; mean heel %.4f / %.4f rad)" % (
                       T0, T1, std_off, math.degrees(std_off), std_on, math.degrees(std_on),
                       fraction, rms_off, rms_on, rms_on / rms_off, off.mean_roll(T0, T1),
                       on.mean_roll(T0, T1)))
        rospy.loginfo(summary)
        self.assertGreater(std_off, 0.03, summary)  # the sea excites the roll
        self.assertLess(fraction, MAX_FRACTION, summary)

        # Pump commands: pairs (+q into pos, -q into neg), |q| <= max_flow, and many of them.
        # Both topics arrive on their own connections, and a loaded machine may drop a message
        # on one of them: match the two sequences (difflib) and require all but a few to pair
        # up exactly (a wrong sign or an unequal flow pairs none).
        cmd_pos = [q for t, q in on.pump_cmds.get(pos, []) if 1.0 <= t < T1 - 1.0]
        cmd_neg = [-q for t, q in on.pump_cmds.get(neg, []) if 1.0 <= t < T1 - 1.0]
        self.assertGreater(len(cmd_pos), 0.8 * 20.0 * (T1 - 2.0), summary)
        paired = sum(b.size for b in difflib.SequenceMatcher(
            None, cmd_pos, cmd_neg, autojunk=False).get_matching_blocks())
        unpaired = max(len(cmd_pos), len(cmd_neg)) - paired
        self.assertLessEqual(unpaired, 5 + 0.01 * len(cmd_pos),
                             "pump commands not equal and opposite: %d of %d / %d unpaired" % (
                                 unpaired, len(cmd_pos), len(cmd_neg)))
        self.assertLessEqual(max(abs(q) for q in cmd_pos), max_flow)
        n, q_peak = paired, max(abs(q) for q in cmd_pos)

        # What the simulator applied: within max_flow, volume conserved, limits kept.
        sp, sn = on.surfaces[pos], on.surfaces[neg]
        worst_depth = {}
        for name, msgs in ((pos, sp), (neg, sn)):
            t = tanks[name]
            for m in msgs:
                self.assertLessEqual(abs(m.pump_flow), max_flow + 1e-12)
                calm = t["fill_depth"] + m.pumped_volume / t["breadth"]
                depths = (calm, t["fill_depth"] + m.eta_wall_neg, t["fill_depth"] + m.eta_wall_pos)
                lo, hi = worst_depth.get(name, (1e9, -1e9))
                worst_depth[name] = (min(lo, *depths), max(hi, *depths))
        last = min(sp[-1].sim_time, sn[-1].sim_time)
        vp = [m for m in sp if m.sim_time <= last][-1]
        vn = [m for m in sn if m.sim_time <= last][-1]
        imbalance = vp.pumped_volume + vn.pumped_volume
        moved = [0.5 * (a.pumped_volume - b.pumped_volume) for a, b in zip(sp, sn)]
        pumping = ("pump: %d command pairs, peak %.4f m^2/s (limit %g); transferred volume "
                   "%.4f..%.4f m^2/m; pair total %.2e m^2/m at t = %.1f s; depths %s" % (
                       n, q_peak, max_flow, min(moved), max(moved), imbalance, last,
                       ", ".join("%s %.3f..%.3f m" % (k, lo, hi)
                                 for k, (lo, hi) in sorted(worst_depth.items()))))
        rospy.loginfo(pumping)
        for name, (lo, hi) in worst_depth.items():
            h = tanks[name]["height"]
            self.assertGreater(lo, 0.02 * h, pumping)
            self.assertLess(hi, 0.98 * h, pumping)
        self.assertLess(abs(imbalance), 2e-3, pumping)
        refusals = simulator_pump_refusals()
        if refusals is None:
            rospy.logwarn("no \"pump refusals\" on /diagnostics: not checked")
        else:
            self.assertEqual(refusals, 0, "the simulator refused pump commands")


if __name__ == "__main__":
    rospy.init_node("test_anti_roll_tank")
    rostest.rosrun("sloshing_vessel_sim", "anti_roll_tank", AntiRollTankTest)
