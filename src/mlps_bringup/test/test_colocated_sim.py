#!/usr/bin/env python3
"""rostest colocated_sim.test: the shipped solve.launch steps its sim by function calls
(skill_server and sim as nodelets of one manager), with the topic path's outcomes.

Every wait is wall-clock and on a condition (a result, a diagnostics status, a pid), with
generous timeouts for a loaded machine."""
import os
import signal
import threading
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from mlps_msgs.msg import ExecuteSkillAction, ExecuteSkillGoal, ExecuteSkillResult
from mlps_msgs.srv import ResetEnv

from ros_node_util import Goal, node_pid, wait_connected, wait_for
from mlps_skills.client import SimpleActionClient

STARTUP = 150.0  # s: the manager loads both libraries slowly on a loaded machine
RESULT = 120.0


class ColocatedSimTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_colocated_sim")
        cls.cond = threading.Condition()
        cls.links = {}  # hardware_id -> the last "sim link" value
        rospy.Subscriber("/diagnostics", DiagnosticArray, cls.on_diagnostics, queue_size=None)
        cls.clients = {ns: SimpleActionClient("%s/doorway" % ns, ExecuteSkillAction)
                       for ns in ("/skills", "/skills_topics")}
        for ns, c in cls.clients.items():
            assert wait_connected(c, STARTUP), "no %s/doorway" % ns
        rospy.wait_for_service("/sim/reset", STARTUP)

    @classmethod
    def on_diagnostics(cls, msg):
        with cls.cond:
            for s in msg.status:
                for kv in s.values:
                    if kv.key == "sim link":
                        cls.links[s.hardware_id] = kv.value
            cls.cond.notify_all()

    def link_of(self, node, value):
        with self.cond:
            self.cond.wait_for(lambda: self.links.get(node) == value, STARTUP)
            return self.links.get(node)

    def reset(self, seed):
        res = rospy.ServiceProxy("/sim/reset", ResetEnv)(use_seed=True, seed=seed)
        self.assertTrue(res.success, res.message)
        return res.observation

    def call(self, ns, z, max_steps):
        g = Goal(self.clients[ns], ExecuteSkillGoal(z=z, max_steps=max_steps))
        self.assertTrue(g.done.wait(RESULT), "no result from %s/doorway" % ns)
        return g.result

    def test_a_shipped_launch_takes_the_colocated_path(self):
        self.assertEqual(self.link_of("/skill_server", "co-located"), "co-located")
        self.assertEqual(self.link_of("/skill_server_topics", "topics"), "topics")

    def test_b_same_episode_as_the_topic_path(self):
        results = {}
        for ns in ("/skills", "/skills_topics", "/skills"):
            start = self.reset(seed=7)
            r = self.call(ns, [0.3], 120)
            self.assertIn(r.outcome, (ExecuteSkillResult.SUCCEEDED, ExecuteSkillResult.TIMED_OUT,
                                      ExecuteSkillResult.FAILED), r.message)
            self.assertEqual(r.final_observation.episode, start.episode)
            self.assertEqual(r.final_observation.step, r.steps)
            results.setdefault(ns, []).append(r)
        colocated, again = results["/skills"]
        topics = results["/skills_topics"][0]
        self.assertGreater(topics.steps, 10)
        for other in (topics, again):  # the topic path, and the co-located path once more
            self.assertEqual((colocated.outcome, colocated.steps), (other.outcome, other.steps))
            self.assertEqual(colocated.total_return, other.total_return)
            self.assertEqual(list(colocated.final_observation.data),
                             list(other.final_observation.data))
            self.assertEqual(colocated.final_observation.reason, other.final_observation.reason)

    def test_c_unloading_the_sim_mid_call_aborts_the_call(self):
        self.link_of("/skill_server", "co-located")
        self.reset(seed=3)
        pid = wait_for(lambda: node_pid("/sim"), STARTUP)  # the sim's `nodelet load` process
        self.assertTrue(pid, "no /sim loader")
        g = Goal(self.clients["/skills"], ExecuteSkillGoal(z=[0.3], max_steps=100000))
        self.assertTrue(g.started.wait(RESULT), "no feedback")
        self.assertFalse(g.done.is_set(), "the goal ended before the unload: %s" % g.result)
        os.kill(pid, signal.SIGINT)  # the loader unloads the nodelet, then exits
        killed = time.monotonic()
        self.assertTrue(g.done.wait(RESULT), "no result after the unload")
        self.assertLess(g.done_at - killed, 5.0, "ABORTED must come within 5 s of the unload")
        self.assertEqual(g.result.outcome, ExecuteSkillResult.ABORTED, g.result.message)
        self.assertIn("sim_node /sim went away", g.result.message)
        # roslaunch starts the loader again, which loads a new sim: the next call runs on it.
        new_pid = wait_for(lambda: (node_pid("/sim") or pid) != pid and node_pid("/sim"), STARTUP)
        self.assertTrue(new_pid, "the sim was not loaded again")
        deadline = time.monotonic() + STARTUP
        while True:
            try:
                self.reset(seed=3)
                break
            except rospy.ServiceException:
                self.assertLess(time.monotonic(), deadline, "no /sim/reset of the new sim")
                time.sleep(0.1)  # the new sim's service is coming up; bounded by the deadline
        r = self.call("/skills", [0.3], 50)
        self.assertIn(r.outcome, (ExecuteSkillResult.SUCCEEDED, ExecuteSkillResult.TIMED_OUT),
                      r.message)
        self.assertEqual(self.link_of("/skill_server", "co-located"), "co-located")


if __name__ == "__main__":
    rostest.rosrun("mlps_bringup", "test_colocated_sim", ColocatedSimTest)
