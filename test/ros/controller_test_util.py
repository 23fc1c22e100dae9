"""Helpers of the controller rostests (test_anti_roll_moment.py, test_anti_roll_tank.py,
test_ballast.py): a recorder of the simulator's ~imu, tank free surfaces and the controllers'
commands, split into runs at the simulator's ~reset (simulation time jumps back to 0), and
roll statistics over simulation-time windows. Every time here is simulation time (the stamps
of ~imu with ~publish_clock); wall clock only bounds the waits."""
import math
import threading
import time

import rospy
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import WrenchStamped
from sensor_msgs.msg import Imu
from sloshing_vessel_sim.msg import TankFreeSurface
from std_msgs.msg import Float64
from std_srvs.srv import SetBool, Trigger

SIM = "/vessel_sim"


def roll_of(q):
    return math.atan2(2.0 * (q.w * q.x + q.y * q.z), 1.0 - 2.0 * (q.x * q.x + q.y * q.y))


class Run:
    """What was received between two simulator resets (each stream is split where its own
    simulation time goes back)."""

    def __init__(self):
        self.imu = []        # (t, α, α̇)
        self.surfaces = {}   # tank name -> [TankFreeSurface]
        self.wrenches = []   # WrenchStamped
        self.pump_cmds = {}  # tank name -> [(simulation time of the latest IMU sample, q)]

    def roll_window(self, t0, t1):
        return [a for t, a, _ in self.imu if t0 <= t < t1]

    def mean_roll(self, t0, t1):
        s = self.roll_window(t0, t1)
        return sum(s) / len(s)

    def roll_rms(self, t0, t1):
        s = self.roll_window(t0, t1)
        return math.sqrt(sum(a * a for a in s) / len(s))

    def roll_std(self, t0, t1):
        """RMS about the window's mean (the oscillation, without a steady heel) [rad]."""
        s = self.roll_window(t0, t1)
        m = sum(s) / len(s)
        return math.sqrt(sum((a - m) ** 2 for a in s) / len(s))


class _Stream:
    """Run index of one stamped stream: a new run where its time goes back."""

    def __init__(self):
        self.run = 0
        self.last = -1.0

    def index(self, t):
        if t < self.last - 1e-9:
            self.run += 1
        self.last = t
        return self.run


class Recorder:
    def __init__(self, tanks=()):
        self.lock = threading.Lock()
        self.runs = [Run()]
        self.streams = {}
        self.tanks = list(tanks)
        self.subs = [rospy.Subscriber(SIM + "/imu", Imu, self._on_imu, queue_size=50),
                     rospy.Subscriber(SIM + "/control_wrench", WrenchStamped, self._on_wrench,
                                      queue_size=50)]
        for name in self.tanks:
            self.subs.append(rospy.Subscriber(SIM + "/tank/%s/free_surface" % name,
                                              TankFreeSurface, self._on_surface(name),
                                              queue_size=50))
            self.subs.append(rospy.Subscriber(SIM + "/tank/%s/pump_flow" % name, Float64,
                                              self._on_pump(name), queue_size=50))

    def _run_of(self, stream, t):
        """(locked) The Run a message of `stream` stamped t belongs to. The IMU (20 Hz,
        never silent) splits at each reset by its own time going back; any other stream
        takes the IMU's run, except a message stamped well after the IMU's time (one of the
        run before, late) or well before it (one of the next run, early): a stream that was
        silent in a run (a disabled controller) cannot shift its later messages into it."""
        if stream == "imu":
            k = self.streams.setdefault(stream, _Stream()).index(t)
        else:
            imu = self.streams.get("imu")
            k = imu.run if imu else 0
            if imu and t > imu.last + 1.0 and k > 0:
                k -= 1
            elif imu and t < imu.last - 1.0:
                k += 1
        while len(self.runs) <= k:
            self.runs.append(Run())
        return self.runs[k]

    def _on_imu(self, msg):
        t = msg.header.stamp.to_sec()
        with self.lock:
            self._run_of("imu", t).imu.append((t, roll_of(msg.orientation),
                                               msg.angular_velocity.x))

    def _on_wrench(self, msg):
        with self.lock:
            self._run_of("wrench", msg.header.stamp.to_sec()).wrenches.append(msg)

    def _on_surface(self, name):
        def cb(msg):
            with self.lock:
                self._run_of("surface/" + name, msg.sim_time).surfaces.setdefault(
                    name, []).append(msg)
        return cb

    def _on_pump(self, name):
        def cb(msg):
            with self.lock:
                imu = self.streams.get("imu")
                t = imu.last if imu else -1.0
                self.runs[imu.run if imu else 0].pump_cmds.setdefault(name, []).append(
                    (t, msg.data))
        return cb

    def sim_time(self):
        with self.lock:
            imu = self.streams.get("imu")
            return imu.last if imu else -1.0

    def run(self, k):
        with self.lock:
            return self.runs[k]

    def wait_sim(self, t, run, wall_timeout):
        """Waits until run `run` has IMU samples up to simulation time t."""
        end = time.time() + wall_timeout
        while time.time() < end and not rospy.is_shutdown():
            with self.lock:
                if len(self.runs) > run and self.runs[run].imu and \
                        self.runs[run].imu[-1][0] >= t:
                    return True
            time.sleep(0.05)
        raise AssertionError("simulation time %.1f s of run %d not reached in %.0f s wall "
                             "(at %.2f s, %d run(s))" % (t, run, wall_timeout, self.sim_time(),
                                                        len(self.runs)))


def call_trigger(name):
    rospy.wait_for_service(name, timeout=30)
    res = rospy.ServiceProxy(name, Trigger)()
    assert res.success, res.message


def set_enabled(node, flag):
    rospy.wait_for_service(node + "/enable", timeout=30)
    res = rospy.ServiceProxy(node + "/enable", SetBool)(flag)
    assert res.success, res.message


def simulator_pump_refusals(wall_timeout=10.0):
    """The simulator's own count of refused pump commands (its /diagnostics value
    "pump refusals"), or None if it published none within wall_timeout."""
    found = []

    def cb(msg):
        for status in msg.status:
            for kv in status.values:
                if kv.key == "pump refusals":
                    found.append(int(kv.value))

    sub = rospy.Subscriber("/diagnostics", DiagnosticArray, cb)
    end = time.time() + wall_timeout
    while not found and time.time() < end and not rospy.is_shutdown():
        time.sleep(0.05)
    sub.unregister()
    return found[-1] if found else None
