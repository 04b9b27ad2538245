#!/usr/bin/env python3
"""rostest: skill_server publishes one DiagnosticStatus per skill on /diagnostics ("skill_server:
<skill>", hardware_id /skill_server) that counts every call by outcome and names the last one.
Every wait is on a condition with a wall-clock timeout (the sim clock stands still in lockstep)."""
import threading
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from mlps_msgs.srv import ResetEnv
from rosgraph_msgs.msg import Log
from mlps_skills.client import Outcome, SkillClient

STARTUP = 120.0  # s: nodes start slowly on a loaded machine
WAIT = 30.0      # s: bound on a status update that should come within a second


class SkillServerDiagnosticsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_skill_server_diagnostics")
        cls.cond = threading.Condition()
        cls.statuses = {}  # name -> (the latest DiagnosticStatus, wall time it arrived)
        cls.messages = 0
        rospy.Subscriber("/diagnostics", DiagnosticArray, cls.on_diagnostics, queue_size=None)
        cls.logs = []  # (wall time, rosgraph_msgs/Log) of /skill_server on /rosout
        cls.log_sub = rospy.Subscriber("/rosout", Log, cls.on_log, queue_size=None)
        cls.skills = SkillClient(connect_timeout=STARTUP)
        rospy.wait_for_service("/sim/reset", STARTUP)
        cls.reset = rospy.ServiceProxy("/sim/reset", ResetEnv)

    @classmethod
    def on_diagnostics(cls, msg):
        with cls.cond:
            cls.messages += 1
            for s in msg.status:
                cls.statuses[s.name] = (s, time.monotonic())
            cls.cond.notify_all()

    @classmethod
    def on_log(cls, msg):
        if msg.name == "/skill_server":
            with cls.cond:
                cls.logs.append((time.monotonic(), msg))
                cls.cond.notify_all()

    @classmethod
    def wait_status(cls, name, pred, timeout=WAIT):
        """The latest status `name` once pred(status, values) holds, or None after timeout."""
        with cls.cond:
            ok = cls.cond.wait_for(
                lambda: name in cls.statuses and pred(cls.statuses[name][0],
                                                      values(cls.statuses[name][0])), timeout)
            return cls.statuses[name][0] if ok else None

    def test_a_success_and_a_rejection_are_counted_with_the_last_outcome(self):
        # Every served skill has a status from the start, OK with zero calls, sim connected.
        for skill in ("door", "go"):
            s = self.wait_status("skill_server: " + skill,
                                 lambda s, v: v["sim connected"] == "true", STARTUP)
            self.assertIsNotNone(s, "no status of %s with sim connected" % skill)
            self.assertEqual(s.hardware_id, "/skill_server")
        go_before = values(self.wait_status("skill_server: go", lambda s, v: True))["calls"]
        before = values(self.wait_status("skill_server: door", lambda s, v: True))
        self.assertEqual(before["calls"], "0", before)
        self.assertEqual(before["last outcome"], "none", before)

        self.assertTrue(self.reset().success)
        ok = self.skills.call("door", z=[0.4], timeout=60.0)
        self.assertIn(ok.outcome, (Outcome.SUCCEEDED, Outcome.TIMED_OUT), ok)
        first = self.wait_status("skill_server: door", lambda s, v: v["calls"] == "1")
        self.assertIsNotNone(first, "the first call was not counted")
        v = values(first)
        self.assertEqual(v["last outcome"], ok.outcome.name, v)
        self.assertEqual(first.level, DiagnosticStatus.OK, first)
        self.assertEqual(int(v["last steps"]), ok.steps, v)
        self.assertGreater(float(v["last duration (s)"]), 0.0, v)

        bad = self.skills.call("door", z=[0.1, 0.2, 0.3], timeout=30.0)
        self.assertIs(bad.outcome, Outcome.REJECTED, bad)
        second = self.wait_status("skill_server: door", lambda s, v: v["calls"] == "2")
        self.assertIsNotNone(second, "the rejected call was not counted")
        v = values(second)
        self.assertEqual(v["last outcome"], "REJECTED", v)
        self.assertIn("expects z of length 1", v["last message"])
        self.assertEqual(v["rejected"], "1", v)
        self.assertEqual(int(v["succeeded"]) + int(v["timed out"]), 1, v)
        self.assertEqual(v["failed"], "0", v)
        self.assertEqual(v["aborted"], "0", v)
        self.assertEqual(second.level, DiagnosticStatus.WARN, second)
        # The other skill is untouched.
        go = values(self.wait_status("skill_server: go", lambda s, v: True))
        self.assertEqual(go["calls"], go_before, go)

    def test_a_goal_on_execute_counts_under_the_skill_of_its_index(self):
        r = self.skills.call(k=1, z=[0.0], timeout=30.0)  # go takes z of length 2
        self.assertIs(r.outcome, Outcome.REJECTED, r)
        s = self.wait_status("skill_server: go", lambda s, v: v["rejected"] == "1")
        self.assertIsNotNone(s, "the rejected goal on /skills/execute was not counted under go")
        self.assertEqual(values(s)["last outcome"], "REJECTED")

    def test_calls_in_a_loop_do_not_flood_rosout(self):
        # 20 short calls (5 steps: TIMED_OUT or SUCCEEDED) and 20 bad goals, as fast as a client
        # can send them: skill_server logs calls at DEBUG and throttles the rejection warning to
        # one a second, so /rosout sees at most about one line per second of the loop.
        # Connected to skill_server's /rosout once a warning of a bad goal comes through.
        probe = self.skills.call("door", z=[0.1, 0.2], timeout=30.0)
        self.assertIs(probe.outcome, Outcome.REJECTED, probe)
        with self.cond:
            self.assertTrue(self.cond.wait_for(lambda: any(
                "goal rejected" in m.msg for (_, m) in self.logs), WAIT), "no /rosout link")
        self.assertTrue(self.reset().success)
        start = time.monotonic()
        for _ in range(20):
            r = self.skills.call("door", z=[0.4], max_steps=5, timeout=30.0)
            self.assertIn(r.outcome, (Outcome.SUCCEEDED, Outcome.TIMED_OUT, Outcome.FAILED), r)
            bad = self.skills.call("door", z=[0.1, 0.2], timeout=30.0)
            self.assertIs(bad.outcome, Outcome.REJECTED, bad)
        end = time.monotonic()
        s = self.wait_status("skill_server: door",
                             lambda s, v: v["last outcome"] == "REJECTED" and
                             int(v["rejected"]) >= 20)
        self.assertIsNotNone(s, "the rejections were not all counted")
        time.sleep(1.0)  # lines still in flight (a margin for the count, not a wait on state)
        with self.cond:  # what was logged during the loop (arrival within 0.5 s of its end)
            lines = [m.msg for (w, m) in self.logs if start <= w <= end + 0.5]
        # Throttled to 1/s: one line per started second of the window, plus one at its edge.
        self.assertLessEqual(len(lines), int(end + 0.5 - start) + 2,
                             "%d /rosout lines from skill_server in %.1f s of 40 calls: %s" % (
                                 len(lines), end - start, lines[:5]))

    def test_the_status_is_republished_between_calls(self):
        with self.cond:
            start = self.messages
            # diagnostics_period 0.5 s: three more messages without any call.
            self.assertTrue(self.cond.wait_for(lambda: self.messages >= start + 3, WAIT),
                            "no periodic /diagnostics")


def values(status):
    return {kv.key: kv.value for kv in status.values}


if __name__ == "__main__":
    rostest.rosrun("mlps_bringup", "skill_server_diagnostics", SkillServerDiagnosticsTest)
