#!/usr/bin/env python3
"""rostest: mlps_skills.client as an outside script uses it: list, call by name and by k,
feedback, a rejected goal, cancel, a client-side timeout, a missing server. Every call must
return (the client never hangs) within its stated wall-clock bound."""
import threading
import time
import unittest

import rospy
import rostest
from mlps_msgs.msg import ExecuteSkillResult
from mlps_msgs.srv import ResetEnv
from mlps_skills.client import Outcome, SkillClient

STARTUP = 120.0  # s: nodes start slowly on a loaded machine


class PythonClientTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_python_client")
        cls.skills = SkillClient(connect_timeout=STARTUP)
        names = [s.name for s in cls.skills.skills(timeout=STARTUP)]
        assert names == ["door", "go"], names
        rospy.wait_for_service("/sim/reset", STARTUP)
        cls.reset = rospy.ServiceProxy("/sim/reset", ResetEnv)

    def setUp(self):
        # A fresh episode per test: a goal after the episode ended would be FAILED.
        self.assertTrue(self.reset().success)

    def test_lists_the_served_skills_with_their_bounds(self):
        info = {s.name: s for s in self.skills.skills()}
        self.assertEqual(info["door"].z_dim, 1)
        self.assertEqual(list(info["go"].z_lower), [-1.0, -1.0])

    def test_a_call_by_name_succeeds_with_feedback(self):
        feedback = []
        r = self.skills.call("door", z=[0.4], timeout=60.0, feedback_cb=feedback.append)
        self.assertIs(r.outcome, Outcome.SUCCEEDED, r)
        self.assertTrue(r.succeeded)
        self.assertGreater(r.steps, 0)
        self.assertGreater(r.total_return, 0.0)
        self.assertIsNotNone(r.final_observation)
        self.assertTrue(feedback, "no feedback")

    def test_a_call_by_index_goes_through_execute(self):
        r = self.skills.call(k=1, z=[0.0, 0.0], max_steps=5, timeout=60.0)
        self.assertIn(r.outcome, (Outcome.TIMED_OUT, Outcome.SUCCEEDED, Outcome.FAILED), r)
        self.assertLessEqual(r.steps, 5)

    def test_a_bad_goal_is_rejected_with_the_reason(self):
        r = self.skills.call("door", z=[0.1, 0.2], timeout=30.0)
        self.assertIs(r.outcome, Outcome.REJECTED, r)
        self.assertIn("expects z of length 1", r.message)
        with self.assertRaises(ValueError):
            self.skills.call("door", z=[0.1], k=0)

    def test_an_answer_before_send_goal_returns_is_not_dropped(self):
        # actionlib's SimpleActionClient records a goal's handle only after publishing the goal;
        # an answer in between (a rejection, on a loaded machine) was dropped and the call timed
        # out. Forced here: send_goal lingers 1 s after publishing, while the rejection arrives.
        c = self.skills._client("door")
        publish = c.action_client.send_goal

        def slow_send(*args, **kwargs):
            gh = publish(*args, **kwargs)
            time.sleep(1.0)
            return gh

        c.action_client.send_goal = slow_send
        try:
            r = self.skills.call("door", z=[0.1, 0.2], timeout=30.0)
        finally:
            c.action_client.send_goal = publish
        self.assertIs(r.outcome, Outcome.REJECTED, r)
        self.assertLess(r.wall_s, 10.0)

    def test_cancel_ends_the_call_preempted(self):
        started = threading.Event()
        handle = self.skills.send("door", z=[-0.9], max_steps=10000, timeout=60.0,  # runs long
                                  feedback_cb=lambda f: started.set())
        self.assertTrue(started.wait(60.0), "no feedback")
        handle.cancel()
        start = time.monotonic()
        r = handle.wait()
        self.assertIs(r.outcome, Outcome.PREEMPTED, r)
        self.assertLess(time.monotonic() - start, 10.0)

    def test_a_call_past_its_timeout_is_canceled_and_returns(self):
        start = time.monotonic()
        r = self.skills.call("door", z=[-0.9], max_steps=100000, timeout=0.5)
        self.assertIs(r.outcome, Outcome.CLIENT_TIMEOUT, r)
        self.assertIn("canceled", r.message)
        self.assertLess(time.monotonic() - start, 0.5 + 5.0 + 1.0)  # timeout + grace + slack
        # The server took the cancel: the next call runs normally.
        self.assertTrue(self.reset().success)
        self.assertIs(self.skills.call("door", z=[0.4], timeout=60.0).outcome, Outcome.SUCCEEDED)

    def test_outcome_contract(self):
        """A result nobody filled in is UNKNOWN, never success; a value the client does not know
        is UNKNOWN too, not an exception; running out of steps is TIMED_OUT, not success.
        Bound: the call returns within its 60 s timeout."""
        self.assertIs(Outcome.of(ExecuteSkillResult().outcome), Outcome.UNKNOWN)
        self.assertIs(Outcome.of(42), Outcome.UNKNOWN)
        self.assertIs(Outcome.of(ExecuteSkillResult.SUCCEEDED), Outcome.SUCCEEDED)
        r = self.skills.call("go", z=[0.5, 0.5], max_steps=3, timeout=60.0)
        self.assertIs(r.outcome, Outcome.TIMED_OUT, r)
        self.assertFalse(r.succeeded)
        self.assertEqual(r.steps, 3)

    def test_a_missing_server_is_an_outcome_not_a_hang(self):
        nowhere = SkillClient(action_ns="/no_such_skills", connect_timeout=1.0)
        start = time.monotonic()
        r = nowhere.call("door", z=[0.4])
        self.assertIs(r.outcome, Outcome.NO_SERVER, r)
        self.assertIn("/no_such_skills/door", r.message)
        self.assertLess(time.monotonic() - start, 5.0)


if __name__ == "__main__":
    rostest.rosrun("mlps_hps", "python_client", PythonClientTest)
