"""Base class of the node rostests (test_vessel_node.py, test_sim_node.py): record() keeps
every message of a topic in a list under one lock, wait_for() waits (bounded in wall-clock
time) until the newest message of a list satisfies a predicate."""
import threading
import time
import unittest

import rospy


class TopicTestCase(unittest.TestCase):
    lock = threading.Lock()
    _subscribers = []

    @classmethod
    def record(cls, topic, msg_class):
        """A list that receives every message of `topic` from now on."""
        store = []

        def append(msg):
            with cls.lock:
                store.append(msg)

        cls._subscribers.append(rospy.Subscriber(topic, msg_class, append, queue_size=100))
        return store

    @staticmethod
    def simulation_status(msg):
        """The node's `vessel_sim: simulation` status of a /diagnostics message, or None."""
        return next((s for s in msg.status if "simulation" in s.name), None)

    def wait_for(self, store, predicate, timeout=30.0, what="message"):
        """The newest message of `store` once `predicate` holds for it; fails after `timeout`
        wall seconds."""
        end = time.time() + timeout
        while time.time() < end and not rospy.is_shutdown():
            with self.lock:
                if store and predicate(store[-1]):
                    return store[-1]
            time.sleep(0.02)
        self.fail("timed out waiting for " + what)
