#!/usr/bin/env python3
"""rostest: skill_server and sim_node as nodelets in one manager (launch/skills_inprocess.launch).

Robust under load (2 shared cores): every wait is on a condition (an action result, feedback on
the topic, a link in the manager's bus info) with a generous wall-clock timeout."""
import threading
import time
import unittest
from xmlrpc.client import ServerProxy

import rosgraph
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from mlps_msgs.msg import (ExecuteSkillAction, ExecuteSkillActionFeedback, ExecuteSkillActionResult,
                           ExecuteSkillGoal, ExecuteSkillResult)
from mlps_msgs.srv import ResetEnv
from rosgraph_msgs.msg import Clock
from mlps_skills.client import SimpleActionClient

STARTUP = 120.0  # s: the manager loads both libraries (libtorch) slowly on a loaded machine
RESULT = 120.0   # s: bound on one skill call (well under a second idle)
MANAGER = "/skills_manager"


class SkillsNodeletTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_skills_nodelet")
        cls.cond = threading.Condition()
        cls.feedback = {}
        cls.results = {}
        # Results straight from the topic too: with lockstep this fast the client's state machine
        # can mark a goal LOST (a status array from before the goal's acceptance overtaking the
        # feedback), which is rospy actionlib's bookkeeping, not the server's outcome.
        rospy.Subscriber("/skills/door/result", ExecuteSkillActionResult, cls.on_result,
                         queue_size=None, tcp_nodelay=True)
        rospy.Subscriber("/skills/door/feedback", ExecuteSkillActionFeedback, cls.on_feedback,
                         queue_size=None, tcp_nodelay=True)
        cls.client = SimpleActionClient("/skills/door", ExecuteSkillAction)
        deadline = time.monotonic() + STARTUP
        while not cls.client.wait_for_server(rospy.Duration(0.5)):
            assert time.monotonic() < deadline and not rospy.is_shutdown(), "no /skills/door"
        rospy.wait_for_service("/sim/reset", STARTUP)
        cls.reset_srv = rospy.ServiceProxy("/sim/reset", ResetEnv)
        cls.feedback_every = rospy.get_param("/skill_server/feedback_every")

    @classmethod
    def on_result(cls, msg):
        with cls.cond:
            cls.results[msg.status.goal_id.id] = msg
            cls.cond.notify_all()

    @classmethod
    def on_feedback(cls, msg):
        with cls.cond:
            cls.feedback.setdefault(msg.status.goal_id.id, []).append(msg.feedback)
            cls.cond.notify_all()

    def manager_links(self, topic, direction):
        """The manager's connections on `topic` (direction 'i' or 'o') as (peer, transport)."""
        master = rosgraph.Master("/test_skills_nodelet")
        _, _, bus = ServerProxy(master.lookupNode(MANAGER)).getBusInfo("/test_skills_nodelet")
        return [(c[1], c[3]) for c in bus if len(c) > 4 and c[2] == direction and c[4] == topic]

    def wait_links(self, topic, direction, pred):
        deadline = time.monotonic() + STARTUP
        links = []
        while time.monotonic() < deadline:
            links = self.manager_links(topic, direction)
            if pred(links):
                return links
            time.sleep(0.05)  # polls the graph state; bounded by the deadline above
        self.fail("%s %s links of %s: %s" % (topic, direction, MANAGER, links))

    def test_lockstep_topics_are_intraprocess(self):
        # The deployment property the launch file exists for: commands and observations never
        # leave the manager's process.
        for topic in ("/sim/command", "/sim/observation"):
            links = self.wait_links(topic, "o", lambda ls: ("INTRAPROCESS" in [t for _, t in ls]))
            self.assertIn((MANAGER, "INTRAPROCESS"), links, topic)
        # Observations to skill_server: intra-process, not also over TCP to itself.
        self.assertNotIn((MANAGER, "TCPROS"), self.manager_links("/sim/observation", "o"))

    def test_call_succeeds_with_feedback(self):
        res = self.reset_srv()
        self.assertTrue(res.success, res.message)
        done = threading.Event()
        self.client.send_goal(ExecuteSkillGoal(z=[0.4]), done_cb=lambda s, r: done.set())
        self.assertTrue(done.wait(RESULT), "no result from /skills/door")
        result = self.client.get_result()
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED, result.message)
        self.assertEqual(result.outcome, ExecuteSkillResult.SUCCEEDED)
        every = self.feedback_every
        self.assertGreater(result.steps, every)
        self.assertTrue(result.final_observation.success)
        self.assertEqual(result.final_observation.episode, res.observation.episode)
        self.assertEqual(result.final_observation.step, result.steps)
        # Feedback after steps every, 2 every, ... before the last one (which has the result).
        goal_id = self.client.gh.comm_state_machine.action_goal.goal_id.id
        expected = (result.steps - 1) // every
        with self.cond:
            self.cond.wait_for(lambda: len(self.feedback.get(goal_id, [])) >= expected, RESULT)
            feedback = list(self.feedback.get(goal_id, []))
        self.assertEqual([f.step for f in feedback], [every * (i + 1) for i in range(expected)])
        self.assertEqual([f.observation.step for f in feedback], [f.step for f in feedback])

    def test_clock_comes_every_clock_period(self):
        period = rospy.get_param("/sim/clock_period")
        self.assertGreater(period, 0.0)
        clocks = []
        sub = rospy.Subscriber("/clock", Clock, lambda m: self.on_clock(clocks, m), queue_size=None,
                               tcp_nodelay=True)
        deadline = time.monotonic() + STARTUP
        while sub.get_num_connections() == 0:
            self.assertLess(time.monotonic(), deadline, "no /clock publisher")
            time.sleep(0.05)  # polls the connection state; bounded by the deadline above
        start = self.reset_srv().observation.header.stamp.to_sec()  # a reset always publishes
        done = threading.Event()
        self.client.send_goal(ExecuteSkillGoal(z=[-0.9], max_steps=100), done_cb=lambda s, r: done.set())
        self.assertTrue(done.wait(RESULT), "no result from /skills/door")
        result = self.client.get_result()
        self.assertEqual(result.steps, 100, result.message)
        final = result.final_observation.header.stamp.to_sec()
        dt = (final - start) / result.steps
        # Other nodes' clocks lag the observations by less than the period ...
        with self.cond:
            self.assertTrue(self.cond.wait_for(lambda: clocks and clocks[-1] > final - period, RESULT), clocks)
            seen = [c for c in clocks if c >= start]
        sub.unregister()
        self.assertEqual(seen[0], start)
        # ... and get at most one /clock per period, not one per step. (Not exactly one: roscpp
        # drops messages for a subscriber that reads slower than lockstep publishes.)
        gaps = [b - a for a, b in zip(seen, seen[1:])]
        self.assertTrue(gaps and all(g >= period - 1e-6 for g in gaps), gaps)
        self.assertLessEqual(len(seen), (final - start) / period + 1)
        self.assertGreater(period, 2 * dt)  # else the test shows nothing

    def test_cancel_is_preempted_quickly_and_leaves_the_sim_still(self):
        # The server runs sim_node's steps on its own thread here: a cancel must still stop the
        # goal between two steps, and no command may follow the result.
        start = self.reset_srv().observation.header.stamp.to_sec()
        got_feedback = threading.Event()
        self.client.send_goal(ExecuteSkillGoal(z=[-0.9], max_steps=100000),  # a wrong door: runs long
                              feedback_cb=lambda f: got_feedback.set())
        goal_id = self.client.gh.comm_state_machine.action_goal.goal_id.id
        self.assertTrue(got_feedback.wait(RESULT))
        t0 = time.monotonic()
        self.client.cancel_goal()
        with self.cond:
            self.assertTrue(self.cond.wait_for(lambda: goal_id in self.results, RESULT), "no result")
            msg = self.results[goal_id]
        self.assertLess(time.monotonic() - t0, 1.0, "PREEMPTED must arrive within 1 s of the cancel")
        result = msg.result
        self.assertEqual(msg.status.status, GoalStatus.PREEMPTED, result.message)
        self.assertEqual(result.outcome, ExecuteSkillResult.PREEMPTED)
        self.assertLess(result.steps, 100000)
        # The sim is where the result says: the next reset is the very next tick after the final
        # step (sim time = ticks x dt), i.e. nothing stepped it after the result.
        final = result.final_observation
        self.assertEqual(final.step, result.steps)
        dt = (final.header.stamp.to_sec() - start) / result.steps
        obs = self.reset_srv().observation
        self.assertEqual(obs.episode, final.episode + 1)
        self.assertAlmostEqual(obs.header.stamp.to_sec(), final.header.stamp.to_sec() + dt, places=6)

    @classmethod
    def on_clock(cls, clocks, msg):
        with cls.cond:
            clocks.append(msg.clock.to_sec())
            cls.cond.notify_all()


if __name__ == "__main__":
    rostest.rosrun("mlps_hps", "test_skills_nodelet", SkillsNodeletTest)
