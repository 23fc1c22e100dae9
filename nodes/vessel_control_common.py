"""Shared pieces of the example controller nodes (nodes/*_controller.py).

- PrivateParams: private parameters with defaults, ranges and units; every bad or unknown one
  is collected and the node refuses to start (exit 2) naming all of them.
- RollSensor: the latest ~imu sample (roll angle α and rate α̇) with its simulation-time stamp.
- TransferPump: a pump between two tanks of the simulated section (the same flow q leaves one
  tank and enters the other through ~tank/<name>/pump_flow), keeping both tanks out of their
  full / empty limits as seen on ~tank/<name>/free_surface and zeroing both commands when a
  tank refuses.
- ControlLoop: a fixed-rate loop on ROS (simulation) time that survives the backwards time
  jump of the simulator's ~reset and its ~pause, with the ~enable service (std_srvs/SetBool)
  and a start time.

Sign conventions are the simulator's (docs/notation.md): earth/body y to port (base_link,
REP-103), z up, positive roll α turns +y towards +z (port side up), M_x positive in the same sense.
"""
import collections
import math
import sys
import threading
import time

import rospy
from sensor_msgs.msg import Imu
from sloshing_vessel_sim.msg import TankFreeSurface
from std_msgs.msg import Float64
from std_srvs.srv import SetBool, SetBoolResponse

EXIT_BAD_CONFIG = 2


class PrivateParams:
    """Reads `~name` parameters, checking each against its range; `finish()` refuses to start
    with every bad (and every unknown private) parameter named."""

    def __init__(self):
        self.errors = []
        self.known = set()
        self.values = {}

    def _get(self, name, default):
        self.known.add(name)
        return rospy.get_param("~" + name, default)

    def number(self, name, default, lo, hi, unit="", lo_open=False, hi_open=False):
        value = self._get(name, default)
        unit_text = " " + unit if unit else ""
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.errors.append("%s: %r is not a number%s" % (name, value, unit_text))
            return default
        value = float(value)
        low_ok = value > lo if lo_open else value >= lo
        high_ok = value < hi if hi_open else value <= hi
        if not (math.isfinite(value) and low_ok and high_ok):
            self.errors.append("%s: value %r is outside the allowed range %s%g, %g%s%s" % (
                name, value, "(" if lo_open else "[", lo, hi, ")" if hi_open else "]", unit_text))
            return default
        self.values[name] = value
        return value

    def boolean(self, name, default):
        value = self._get(name, default)
        if not isinstance(value, bool):
            self.errors.append("%s: %r is not a boolean (true or false)" % (name, value))
            return default
        self.values[name] = value
        return value

    def string(self, name, default, allowed=None, non_empty=True):
        value = self._get(name, default)
        if not isinstance(value, str):
            self.errors.append("%s: %r is not a string" % (name, value))
            return default
        if non_empty and not value:
            self.errors.append("%s: must not be empty" % name)
        elif allowed is not None and value not in allowed:
            self.errors.append("%s: '%s' is not one of %s" % (name, value, ", ".join(allowed)))
        self.values[name] = value
        return value

    def add_error(self, message):
        self.errors.append(message)

    def finish(self):
        """Unknown private parameters are errors (a misspelt gain must not pass silently)."""
        prefix = rospy.get_name().rstrip("/") + "/"
        for full in rospy.get_param_names():
            if full.startswith(prefix):
                top = full[len(prefix):].split("/")[0]
                if top not in self.known:
                    self.errors.append("%s: unknown parameter (known: %s)" % (
                        top, ", ".join(sorted(self.known))))
        if self.errors:
            unique = list(dict.fromkeys(self.errors))
            rospy.logfatal("%s: refusing to start, %d bad parameter(s):\n  %s",
                           rospy.get_name(), len(unique), "\n  ".join(unique))
            sys.exit(EXIT_BAD_CONFIG)
        rospy.loginfo("%s: %s", rospy.get_name(), ", ".join(
            "%s=%s" % (k, self.values[k]) for k in sorted(self.values)))


def roll_from_quaternion(q):
    """Roll about +x of an orientation quaternion (x, y, z, w) [rad], in (−π, π]."""
    return math.atan2(2.0 * (q.w * q.x + q.y * q.z), 1.0 - 2.0 * (q.x * q.x + q.y * q.y))


def from_before_reset(stamp):
    """A message stamped well after the current ROS time: sent before the simulator's ~reset
    sent its clock back, and delivered late (with wall-clock stamps never true)."""
    return stamp > rospy.get_time() + 1.0


def clamp(value, lo, hi):
    return lo if value < lo else hi if value > hi else value


class RollSensor:
    """The latest ~imu sample: roll α [rad] from the orientation, roll rate α̇ [rad/s] from
    angular_velocity.x (body axes), and the stamp (simulation time with /use_sim_time)."""

    def __init__(self, topic):
        self._lock = threading.Lock()
        self._sample = None  # (stamp [s], alpha, alpha_dot)
        self._count = 0
        self.topic = topic
        # tcp_nodelay: without it Nagle batching can hold a sample back on the link.
        self._sub = rospy.Subscriber(topic, Imu, self._on_imu, queue_size=5, tcp_nodelay=True)

    def _on_imu(self, msg):
        if from_before_reset(msg.header.stamp.to_sec()):
            return
        sample = (msg.header.stamp.to_sec(), roll_from_quaternion(msg.orientation),
                  msg.angular_velocity.x)
        if not all(math.isfinite(v) for v in sample):
            rospy.logwarn_throttle(5.0, "%s: non-finite IMU sample ignored" % self.topic)
            return
        with self._lock:
            self._sample = sample
            self._count += 1

    def latest(self):
        """(stamp, α, α̇, count) of the newest sample, or None before the first one."""
        with self._lock:
            if self._sample is None:
                return None
            return self._sample + (self._count,)

    def forget(self):
        """Drops the held sample (after a backwards time jump it belongs to the old run)."""
        with self._lock:
            self._sample = None


class TankGeometry:
    """One tank of the scenario (`<sim_ns>/tanks[]`): what its limits are in body terms."""

    def __init__(self, entry):
        self.name = entry["name"]
        self.y, self.z = (float(v) for v in entry.get("position", [0.0, -0.3]))
        self.breadth = float(entry.get("breadth", 1.73))
        self.height = float(entry.get("height", 1.0))
        self.fill_depth = float(entry.get("fill_depth", 0.6))
        self.density = float(entry.get("liquid_density", 1000.0))
        chamfers = entry.get("chamfers", {}) or {}
        # The pump limits apply between the bottom and top of the vertical side walls.
        self.wall_bottom = float((chamfers.get("lower") or {}).get("height", 0.0))
        self.wall_top = self.height - float((chamfers.get("upper") or {}).get("height", 0.0))


def load_tanks(sim_ns):
    tanks = rospy.get_param(sim_ns.rstrip("/") + "/tanks", None)
    if not isinstance(tanks, list):
        return None
    return {t.get("name"): TankGeometry(t) for t in tanks if isinstance(t, dict)}


class _TankState:
    def __init__(self, geometry):
        self.geometry = geometry
        self.msg = None  # latest TankFreeSurface


class TransferPump:
    """A transfer pump between the tank at −y (`neg`) and the tank at +y (`pos`).

    `command(q)` with q > 0 moves liquid from `neg` into `pos` (publishes +q on pos's and −q on
    neg's ~tank/<name>/pump_flow; both always carry the same magnitude). The flow allowed is
    q limited to ±max_flow and set to 0 in a direction that would bring the emptied tank within
    `margin` (fraction of its side-wall height) of its side-wall bottom, or the filled one within
    `margin` of its top, judged on the lowest/highest of the calm-equivalent depth and the two
    wall contact points from ~tank/<name>/free_surface (the simulator itself refuses at 2 %).
    If the simulator still reports a tank refusing (applied flow 0 while commanded), both are
    zeroed and that direction is blocked for `refusal_hold` s. Returns the flow allowed, so the
    caller can stop integrating (anti-windup)."""

    def __init__(self, sim_ns, neg, pos, max_flow, margin, refusal_hold=1.0):
        self.sim_ns = sim_ns.rstrip("/")
        self.neg_name, self.pos_name = neg, pos
        self.max_flow = max_flow
        self.margin = margin
        self.refusal_hold = refusal_hold
        self._lock = threading.Lock()
        self._tanks = {}
        self._pubs = {}
        self._subs = []
        self._last_q = 0.0
        self._history = collections.deque(maxlen=64)  # (simulation time when sent, q)
        self._blocked_sign = 0
        self._blocked_until = -1.0
        self.refusals = 0
        self.limit_stops = 0

    def setup(self, tanks, params):
        """Checks the two tanks against the scenario's (errors to `params`) and connects."""
        ok = True
        if tanks is None:
            params.add_error("tank_neg/tank_pos: no tank list at %s/tanks (is the simulator's "
                             "scenario loaded?)" % self.sim_ns)
            return False
        for role, name in (("tank_neg", self.neg_name), ("tank_pos", self.pos_name)):
            if name not in tanks:
                params.add_error("%s: tank '%s' is not in %s/tanks (%s)" % (
                    role, name, self.sim_ns, ", ".join(sorted(map(str, tanks)))))
                ok = False
        if not ok:
            return False
        if self.neg_name == self.pos_name:
            params.add_error("tank_pos: must differ from tank_neg ('%s')" % self.neg_name)
            return False
        neg, pos = tanks[self.neg_name], tanks[self.pos_name]
        if pos.y <= neg.y:
            params.add_error("tank_pos: '%s' (y = %g m) must lie at larger body y than tank_neg "
                             "'%s' (y = %g m)" % (pos.name, pos.y, neg.name, neg.y))
            return False
        for geometry in (neg, pos):
            state = _TankState(geometry)
            self._tanks[geometry.name] = state
            base = "%s/tank/%s/" % (self.sim_ns, geometry.name)
            # A dropped command would leave one pump on the old flow (the pair's volume no
            # longer conserved): a queue that rides out a busy machine's latency spikes.
            self._pubs[geometry.name] = rospy.Publisher(base + "pump_flow", Float64,
                                                        queue_size=20)
            self._subs.append(rospy.Subscriber(base + "free_surface", TankFreeSurface,
                                               self._on_surface(state), queue_size=5,
                                               tcp_nodelay=True))
        return True

    @property
    def neg(self):
        return self._tanks[self.neg_name].geometry

    @property
    def pos(self):
        return self._tanks[self.pos_name].geometry

    def arm(self):
        """Moment of the transfer: M_x = −arm · V [N m/m per m²/m] for V moved into `pos`."""
        rho = 0.5 * (self.neg.density + self.pos.density)
        g = rospy.get_param(self.sim_ns + "/gravity", 9.80665)
        return rho * g * (self.pos.y - self.neg.y)

    def _on_surface(self, state):
        def cb(msg):
            if from_before_reset(msg.sim_time):
                return
            with self._lock:
                state.msg = msg
        return cb

    def ready(self):
        with self._lock:
            return all(s.msg is not None for s in self._tanks.values())

    def forget(self):
        """After a simulator reset: drop the surfaces of the old run and the held command."""
        with self._lock:
            for s in self._tanks.values():
                s.msg = None
            self._last_q = 0.0
            self._history.clear()
            self._blocked_sign = 0
            self._blocked_until = -1.0

    def transferred_volume(self):
        """Volume moved into `pos` since the simulator's start / reset [m²/m]: half the
        difference of the two pumped volumes (each tank's total is ±V). None before data."""
        with self._lock:
            p, n = self._tanks[self.pos_name].msg, self._tanks[self.neg_name].msg
            if p is None or n is None:
                return None
            return 0.5 * (p.pumped_volume - n.pumped_volume)

    def imbalance(self):
        """pumped(pos) + pumped(neg): liquid gained by the pair in total (0 for a pure transfer)."""
        with self._lock:
            p, n = self._tanks[self.pos_name].msg, self._tanks[self.neg_name].msg
            return None if p is None or n is None else p.pumped_volume + n.pumped_volume

    def _depths(self, state):
        """(lowest, highest) liquid depth of the tank above its bottom [m]."""
        g, m = state.geometry, state.msg
        calm = g.fill_depth + m.pumped_volume / g.breadth
        walls = (g.fill_depth + m.eta_wall_neg, g.fill_depth + m.eta_wall_pos)
        return min(calm, *walls), max(calm, *walls)

    def headroom(self, sign):
        """True if a transfer of this sign (+1: neg -> pos) keeps both tanks off their limits."""
        with self._lock:
            src = self._tanks[self.neg_name if sign > 0 else self.pos_name]
            dst = self._tanks[self.pos_name if sign > 0 else self.neg_name]
            if src.msg is None or dst.msg is None:
                return False
            src_low, _ = self._depths(src)
            _, dst_high = self._depths(dst)
            gs, gd = src.geometry, dst.geometry
            return (src_low > gs.wall_bottom + self.margin * (gs.wall_top - gs.wall_bottom) and
                    dst_high < gd.wall_top - self.margin * (gd.wall_top - gd.wall_bottom))

    def _sim_now(self):
        """(locked) Simulation time of the newest free surface [s] (−1 before any)."""
        times = [s.msg.sim_time for s in self._tanks.values() if s.msg is not None]
        return max(times) if times else -1.0

    def _refused(self):
        """A tank reports 0 applied flow for a state before which the last three commands had
        one sign (so whichever the simulator had taken was non-zero): it refused at its 2 %
        limit. Commands are dated by the simulation time of the newest free surface when sent,
        so this holds with simulation- and wall-clock stamps alike."""
        with self._lock:
            for s in self._tanks.values():
                if s.msg is None or s.msg.pump_flow != 0.0:
                    continue
                held = [q for t, q in self._history if t <= s.msg.sim_time - 0.1][-3:]
                if len(held) == 3 and (all(q > 0.0 for q in held) or
                                       all(q < 0.0 for q in held)):
                    return True
        return False

    def command(self, q, now):
        """Sends the transfer flow q [m²/s per m] (limited); returns the flow sent."""
        q = clamp(q, -self.max_flow, self.max_flow)
        if self._last_q != 0.0 and self._refused():
            self.refusals += 1
            self._blocked_sign = 1 if self._last_q > 0 else -1
            self._blocked_until = now + self.refusal_hold
            rospy.logwarn("transfer %s -> %s refused by the simulator at t = %.2f s; both pumps "
                          "stopped, this direction blocked for %.1f s" % (
                              self.neg_name if self._last_q > 0 else self.pos_name,
                              self.pos_name if self._last_q > 0 else self.neg_name, now,
                              self.refusal_hold))
        sign = 1 if q > 0 else -1 if q < 0 else 0
        if sign != 0 and sign == self._blocked_sign and now < self._blocked_until:
            q = 0.0
        elif sign != 0 and not self.headroom(sign):
            if self._last_q != 0.0:
                self.limit_stops += 1
                rospy.loginfo_throttle(5.0, "transfer towards '%s' stopped at t = %.2f s: tank "
                                       "limit (margin %.0f %% of the wall height)" % (
                                           self.pos_name if sign > 0 else self.neg_name, now,
                                           100 * self.margin))
            q = 0.0
        self._send(q, now)
        return q

    def _send(self, q, now):
        self._last_q = q
        with self._lock:
            self._history.append((self._sim_now(), q))
        self._pubs[self.pos_name].publish(Float64(q))
        self._pubs[self.neg_name].publish(Float64(-q))

    def stop(self, now=None):
        self._send(0.0, rospy.get_time() if now is None else now)


class ControlLoop:
    """Runs `step(now, dt)` at `rate` Hz of ROS time (simulation time under /use_sim_time).

    The controller is active while it is enabled (`enabled` parameter, ~enable service,
    std_srvs/SetBool) and the time is at least `start_time` (so a demo shows the uncontrolled
    motion first, again after every simulator ~reset). `on_active(flag)` is called from the
    loop thread on every change. A backwards time jump (the simulator's ~reset) calls
    `on_time_jump()` (drop filter and integrator states) instead of raising; a ~pause simply
    stops the loop until time moves again."""

    def __init__(self, rate, enabled, start_time, step, on_time_jump, on_active):
        self.rate_hz = rate
        self.start_time = start_time
        self.active = False
        self._step = step
        self._on_time_jump = on_time_jump
        self._on_active = on_active
        self._enabled = enabled
        self._lock = threading.Lock()
        self._srv = rospy.Service("~enable", SetBool, self._on_enable_request)

    @property
    def enabled(self):
        with self._lock:
            return self._enabled

    def _on_enable_request(self, req):
        with self._lock:
            self._enabled = bool(req.data)
        return SetBoolResponse(success=True, message="enabled" if req.data else "disabled")

    def spin(self):
        # Under /use_sim_time, time is 0 until the first /clock.
        while not rospy.is_shutdown() and rospy.get_time() <= 0.0:
            time.sleep(0.01)  # wall time: ROS time does not move yet
        rate = rospy.Rate(self.rate_hz, reset=True)
        last = rospy.get_time()
        while not rospy.is_shutdown():
            now = rospy.get_time()
            if now < last:
                rospy.loginfo("%s: time moved backwards (%.3f -> %.3f s; simulator reset): "
                              "controller state reset" % (rospy.get_name(), last, now))
                self._on_time_jump()
                last = now
            active = self.enabled and now >= self.start_time
            if active != self.active:
                self.active = active
                rospy.loginfo("%s: %s at t = %.2f s" % (
                    rospy.get_name(), "active" if active else "inactive", now))
                self._on_active(active)
            if active:
                self._step(now, now - last)
            last = now
            try:
                rate.sleep()
            except rospy.exceptions.ROSTimeMovedBackwardsException:
                pass  # handled at the top of the next pass
            except rospy.exceptions.ROSInterruptException:
                break
