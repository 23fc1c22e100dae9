#!/usr/bin/python3
"""rostest: the node runs the default free-floating barge through VesselSimulation in a calm
sea, on simulation time (/clock): ~pose and the tf world -> base_link with the same stamps,
one ~tank/<name>/free_surface per tank, ~imu, ~loads, the roll response to ~control_wrench
(bad wrenches ignored), a ballast pump command on ~tank/<name>/pump_flow (pumped volume and
liquid area) and ~reset. Message classes are Debian's (python3-geometry-msgs, ...)."""
import math
import os
import sys
import time

import rospy
import rostest
from geometry_msgs.msg import PoseStamped, WrenchStamped
from sensor_msgs.msg import Imu
from sloshing_vessel_sim.msg import LoadBreakdown, TankFreeSurface
from std_msgs.msg import Float64
from std_srvs.srv import Trigger
from tf2_msgs.msg import TFMessage

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from topic_test_case import TopicTestCase  # noqa: E402

# The default barge (config/default.yaml): box hull B = 3 m, T = 0.6 m, so the displacement is
# ∇ = B T = 1.8 m² and ρ g ∇ = 1025 · 9.80665 · 1.8 = 18093 N/m. Centre of buoyancy
# z_B = −T/2 = −0.30 m, metacentre z_M = z_B + B³/(12 ∇) = −0.30 + 1.25 = 0.95 m. Mass: 807 kg/m
# dry at z = −0.10 m plus 1038 kg/m liquid (1.73 × 0.6 × 1000) at z = −0.5 + 0.3 = −0.20 m, so
# z_G = −0.156 m and GM = 1.106 m; the tank's free surface takes ρ_l l³/12 / (ρ ∇) = 0.234 m
# off: GM_eff = 0.872 m, C44_eff = 15780 N m/rad per m, and M_x = 200 N m/m heels the barge
# statically by 200 / C44_eff = 0.0127 rad (0.73°). The test asks for > 0.3 of it.
RHO, G, VOLUME, GM_EFF = 1025.0, 9.80665, 1.8, 0.872
TORQUE = 200.0
STATIC_HEEL = TORQUE / (RHO * G * VOLUME * GM_EFF)


def roll_of(q):
    return 2.0 * math.atan2(q.x, q.w)


class VesselNodeTest(TopicTestCase):
    @classmethod
    def setUpClass(cls):
        cls.tfs = {}
        cls.tanks = rospy.get_param("/vessel_sim/tanks")
        cls.poses = cls.record("/vessel_sim/pose", PoseStamped)
        cls.loads = cls.record("/vessel_sim/loads", LoadBreakdown)
        cls.imus = cls.record("/vessel_sim/imu", Imu)
        cls.surfaces = {t["name"]: cls.record("/vessel_sim/tank/%s/free_surface" % t["name"],
                                              TankFreeSurface) for t in cls.tanks}
        cls.tf_sub = rospy.Subscriber("/tf", TFMessage, cls._on_tf)
        cls.wrench_pub = rospy.Publisher("/vessel_sim/control_wrench", WrenchStamped,
                                         queue_size=10)
        cls.pump_pub = rospy.Publisher("/vessel_sim/tank/%s/pump_flow" % cls.tanks[0]["name"],
                                       Float64, queue_size=10)

    @classmethod
    def _on_tf(cls, msg):
        with cls.lock:
            for t in msg.transforms:
                cls.tfs[(t.child_frame_id, t.header.stamp)] = t

    def sim_time(self):
        with self.lock:
            return self.surfaces[self.tanks[0]["name"]][-1].sim_time

    def control_mx(self, msg):
        self.assertIn("control", msg.names)
        return msg.mx[list(msg.names).index("control")]

    def send_wrench(self, **kw):
        m = WrenchStamped()
        m.header.frame_id = kw.get("frame", "world")
        w = m.wrench
        w.force.x, w.force.y, w.force.z = kw.get("fx", 0.0), kw.get("fy", 0.0), kw.get("fz", 0.0)
        w.torque.x, w.torque.y, w.torque.z = kw.get("mx", 0.0), kw.get("my", 0.0), kw.get("mz", 0.0)
        self.wrench_pub.publish(m)

    def assert_pose_and_tf(self, pose):
        self.assertEqual(pose.header.frame_id, "world")
        q = pose.pose.orientation
        self.assertAlmostEqual(q.x ** 2 + q.y ** 2 + q.z ** 2 + q.w ** 2, 1.0, delta=1e-12)
        self.assertEqual((q.y, q.z), (0.0, 0.0))  # a rotation about +x only
        self.assertEqual(pose.pose.position.x, 0.0)
        # The tf of the same publication (same stamp) carries the same transform.
        end = time.time() + 5.0
        while time.time() < end:
            with self.lock:
                tf = self.tfs.get(("base_link", pose.header.stamp))
            if tf is not None:
                break
            time.sleep(0.02)
        self.assertIsNotNone(tf, "no tf world -> base_link with the pose's stamp")
        self.assertEqual(tf.header.frame_id, "world")
        r, p = tf.transform, pose.pose
        self.assertEqual((r.translation.x, r.translation.y, r.translation.z),
                         (p.position.x, p.position.y, p.position.z))
        self.assertEqual((r.rotation.x, r.rotation.y, r.rotation.z, r.rotation.w),
                         (q.x, q.y, q.z, q.w))
        return roll_of(q)

    def check_surfaces(self):
        for t in self.tanks:
            fs = self.wait_for(self.surfaces[t["name"]], lambda m: True, what=t["name"])
            self.assertEqual(fs.header.frame_id, "base_link")
            self.assertGreaterEqual(len(fs.y), 9)
            self.assertEqual(len(fs.y), len(fs.z))
            y0, z0 = t["position"]
            half = 0.5 * t["breadth"]
            for y, z in zip(fs.y, fs.z):
                self.assertTrue(y0 - half - 1e-9 <= y <= y0 + half + 1e-9, (t["name"], y))
                self.assertTrue(z0 <= z <= z0 + t["height"], (t["name"], z))
            for eta in (fs.eta_wall_neg, fs.eta_wall_pos):
                self.assertTrue(math.isfinite(eta))
                self.assertLess(abs(eta), t["height"] - t["fill_depth"])
            # calm sea, at rest: the walls are where the markers end
            self.assertAlmostEqual(fs.eta_wall_neg, fs.z[0] - z0 - t["fill_depth"], delta=1e-9)
            self.assertAlmostEqual(fs.eta_wall_pos, fs.z[-1] - z0 - t["fill_depth"], delta=1e-9)

    def test_vessel_node(self):
        # (1) + (2): pose in the world frame and the same transform on /tf.
        self.wait_for(self.poses, lambda m: True, timeout=30.0, what="~pose")
        end = time.time() + 10.0
        while time.time() < end:  # /tf connected, and the pose below published after that
            with self.lock:
                first_tf = min((k[1] for k in self.tfs if k[0] == "base_link"), default=None)
            if first_tf is not None:
                break
            time.sleep(0.02)
        self.assertIsNotNone(first_tf, "no tf world -> base_link on /tf")
        pose = self.wait_for(self.poses, lambda m: m.header.stamp > first_tf, what="~pose")
        self.assertAlmostEqual(self.assert_pose_and_tf(pose), 0.0, delta=1e-3)  # calm, upright
        # (3): a free surface per tank, inside its tank, in the body frame.
        self.check_surfaces()
        # (3b): simulation time: every stamp is the simulation time of the state it carries,
        # and the pose, the tf and the free surfaces of one state share it.
        with self.lock:
            fs = self.surfaces[self.tanks[0]["name"]][-1]
            stamps = {p.header.stamp for p in self.poses}
        self.assertAlmostEqual(fs.header.stamp.to_sec(), fs.sim_time, delta=1e-9)
        self.assertIn(fs.header.stamp, stamps)
        self.assertGreater(rospy.get_rostime().to_sec(), 0.0)  # /clock drives this test too
        # (3c): ~imu at rest in a calm sea: upright, reading +g along body z.
        imu = self.wait_for(self.imus, lambda m: True, what="~imu")
        self.assertEqual(imu.header.frame_id, "imu_link")
        self.assertAlmostEqual(imu.linear_acceleration.z, G, delta=1e-3)
        self.assertAlmostEqual(imu.linear_acceleration.y, 0.0, delta=1e-3)
        self.assertAlmostEqual(roll_of(imu.orientation), 0.0, delta=1e-3)
        loads = self.wait_for(self.loads, lambda m: True, what="~loads")
        self.assertEqual(loads.header.frame_id, "world")
        self.assertEqual(len(loads.names), len(loads.mx))
        self.assertAlmostEqual(self.control_mx(loads), 0.0)

        # (4): M_x = +200 N m/m heels the barge to positive roll (force.x is ignored, warned);
        # a frame that is neither the body's nor the earth's is refused (nothing changes).
        rospy.sleep(0.5)  # let the publisher connect
        self.send_wrench(mx=-TORQUE, frame="map")
        t0 = self.sim_time()
        self.send_wrench(mx=TORQUE, fx=5.0)
        self.wait_for(self.loads, lambda m: abs(self.control_mx(m) - TORQUE) < 1e-9,
                      what="control M_x = 200 in ~loads")
        rolls = []
        end = time.time() + 20.0
        while self.sim_time() < t0 + 20.0 and time.time() < end:
            with self.lock:
                rolls.append((self.poses[-1].header.stamp, roll_of(self.poses[-1].pose.orientation)))
            time.sleep(0.05)
            if len(rolls) == 100:  # bad wrenches midway: ignored, nothing changes
                for bad in (float("nan"), 1e13):
                    self.send_wrench(mx=bad)
                self.send_wrench(fy=float("inf"), mx=-TORQUE)  # one bad field rejects all
        late = [r for _, r in rolls[len(rolls) // 2:]]
        mean_late = sum(late) / len(late)
        rospy.loginfo("static heel %.4f rad; roll max %.4f, last half: mean %.4f, min %.4f",
                      STATIC_HEEL, max(r for _, r in rolls), mean_late, min(late))
        self.assertGreater(max(r for _, r in rolls), 0.3 * STATIC_HEEL)
        self.assertGreater(mean_late, 0.3 * STATIC_HEEL)
        self.assertLess(mean_late, 3.0 * STATIC_HEEL)
        self.assertGreater(min(late), -0.2 * STATIC_HEEL)  # no material swing to port
        rospy.sleep(0.6)
        with self.lock:
            last_loads = self.loads[-1]
        self.assertAlmostEqual(self.control_mx(last_loads), TORQUE)  # the bad ones changed nothing
        with self.lock:
            pose = self.poses[-1]
        self.assertGreater(self.assert_pose_and_tf(pose), 0.0)
        self.check_surfaces()

        # (4b): a ballast pump command on ~tank/<name>/pump_flow: applied from the next step,
        # held, the pumped volume grows by Q per second of simulated time, and the liquid area
        # of the tank (the BEM's free surface) by as much; bad values are refused.
        tank = self.tanks[0]
        store = self.surfaces[tank["name"]]
        q = 0.002
        self.pump_pub.publish(Float64(q))
        first = self.wait_for(store, lambda m: m.pump_flow == q, what="pump_flow applied")
        for bad in (float("nan"), 1e4):
            self.pump_pub.publish(Float64(bad))
        later = self.wait_for(store, lambda m: m.sim_time > first.sim_time + 3.0, what="3 s pumping")
        self.assertEqual(later.pump_flow, q)  # the bad ones changed nothing
        self.assertAlmostEqual(later.pumped_volume - first.pumped_volume,
                               q * (later.sim_time - first.sim_time), delta=1e-12)
        y0, z0 = tank["position"]
        area = sum(0.5 * (later.z[i] + later.z[i + 1] - 2 * z0) * (later.y[i + 1] - later.y[i])
                   for i in range(len(later.y) - 1))
        calm = tank["fill_depth"] * tank["breadth"]
        rospy.loginfo("pumped %.6f m^2/m; liquid area above the calm fill %.6f m^2/m",
                      later.pumped_volume, area - calm)
        self.assertGreater(later.pumped_volume, 0.005)
        self.assertAlmostEqual(area - calm, later.pumped_volume, delta=1e-4)
        self.pump_pub.publish(Float64(0.0))
        self.wait_for(store, lambda m: m.pump_flow == 0.0, what="pump stopped")

        # (5): ~reset brings the simulation back to its start.
        self.assertGreater(self.sim_time(), 15.0)
        rospy.wait_for_service("/vessel_sim/reset", timeout=10)
        res = rospy.ServiceProxy("/vessel_sim/reset", Trigger)()
        self.assertTrue(res.success, res.message)
        fs = self.wait_for(self.surfaces[self.tanks[0]["name"]], lambda m: m.sim_time < 2.0,
                           timeout=10.0, what="sim_time near 0 after ~reset")
        self.assertLess(fs.sim_time, 2.0)
        loads = self.wait_for(self.loads, lambda m: m.sim_time < 2.0, timeout=5.0,
                              what="~loads after reset")
        self.assertAlmostEqual(self.control_mx(loads), 0.0)  # the scenario's wrench again
        self.assertEqual(fs.pumped_volume, 0.0)  # and the tank's volume


if __name__ == "__main__":
    rospy.init_node("test_vessel_node")
    rostest.rosrun("sloshing_vessel_sim", "vessel_node", VesselNodeTest)
